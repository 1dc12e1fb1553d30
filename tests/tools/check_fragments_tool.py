#!/usr/bin/env python3
"""scripts/crushable-fragments on the records of tests/lammps (Fragments.RecordsForThePostProcessingTool)
gives what compute crushable/fragments gave in the run. usage: check_fragments_tool.py tool dir"""
import csv
import os
import subprocess
import sys

tool, work = sys.argv[1], sys.argv[2]
os.chdir(work)
subprocess.run([sys.executable, tool, "fragments_np1.csv", "--out", "tool_np1",
                "--mass-bins", "0,1e-9,1e-8,1e-7,1e-6,1e-5,1e-4,1e-3,1e3",
                "--speed-bins", "0,500,1000,1500,2000,1e7"], check=True)
expected = [float(x) for x in open("fragments_np1_compute.txt").read().split()]
with open("tool_np1_totals.csv") as f:
    rows = list(csv.reader(f))
got = [float(x) for x in rows[1][2:7]]    # M, v_bar, energetic, E, statistical
for name in ("mass", "speed"):
    with open(f"tool_np1_{name}.csv") as f:
        for r in list(csv.reader(f))[1:]:
            got += [float(x) for x in r[2:5]]
assert len(got) == len(expected), (len(got), len(expected))
worst = 0.0
for g, e in zip(got, expected):
    err = abs(g - e) / max(abs(e), 1e-12)
    worst = max(worst, err if abs(e) > 1e-9 else abs(g - e))
print(f"tool vs compute: {len(got)} values, worst relative difference {worst:.2e}")
# the records carry 9 significant digits
sys.exit(0 if worst < 1e-6 else 1)
