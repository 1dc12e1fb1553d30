#!/usr/bin/env python3
"""scripts/crushable-fragments on the records and on the dump of tests/lammps
(Fragments.RecordsForThePostProcessingTool) gives what compute crushable/fragments gave in the run.
usage: check_fragments_tool.py tool dir"""
import csv
import os
import subprocess
import sys

tool, work = sys.argv[1], sys.argv[2]
os.chdir(work)
bins = ["--mass-bins", "0,1e-9,1e-8,1e-7,1e-6,1e-5,1e-4,1e-3,1e3", "--speed-bins", "0,500,1000,1500,2000,1e7"]
expected = [float(x) for x in open("fragments_np1_compute.txt").read().split()]
failed = False
for source, extra in (("fragments_np1.csv", []), ("fragments_np1.dump", ["--density", "2440"])):
    subprocess.run([sys.executable, tool, source, "--out", "tool_np1"] + bins + extra, check=True)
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
        worst = max(worst, abs(g - e) / abs(e) if abs(e) > 1e-9 else abs(g - e))
    print(f"tool on {source} vs compute: {len(got)} values, worst relative difference {worst:.2e}")
    # the records and LAMMPS's dump hold 9 and 6 significant digits
    failed = failed or worst > (1e-6 if source.endswith(".csv") else 1e-4)
sys.exit(1 if failed else 0)
