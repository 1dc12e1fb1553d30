#!/usr/bin/env python3
"""One CSV row per log of bench/robustness/run.sh: bench/perforation/collect.py's columns (mesh size,
ranks, steps, loop time, the Table 3 row, the energy balance error) and what these runs test besides:
the impact speed v0 (m/s), the end time (us), the particles at the end, the conservation of mass and
x-momentum, whether the sphere perforated (in.perforation's check), the processor grid, and the
time-step warning of fix crushable/tet, if any.

  collect.py LOG [LOG ...] > results.csv
"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "perforation"))
import collect as perforation    # noqa: E402

COLUMNS = ["log", "v0", "t_end_us", "grid", "elements", "ranks", "steps", "loop_s", "V_R", "hole", "crater",
           "M_L", "M", "v_bar", "balance", "particles", "mass", "x_momentum", "perforated", "step_warning"]


def row(path):
    r = perforation.row(path)
    with open(path) as f:
        text = f.read()
    v0 = re.search(r"^velocity\s+projectile set ([0-9.eE+-]+) 0 0", text, re.M)
    r["v0"] = v0.group(1) if v0 else ""
    end = re.search(r"^perforation \S+ at (\S+) us: \d+ elements left, (\d+) particles", text, re.M)
    r["t_end_us"], r["particles"] = (end.group(1), end.group(2)) if end else ("", "")
    grid = re.search(r"^\s*(\d+) by (\d+) by (\d+) MPI processor grid", text, re.M)
    r["grid"] = "x".join(grid.groups()) if grid else ""
    cons = re.search(r"^conservation: mass (\S+), x-momentum (\S+);", text, re.M)
    r["mass"], r["x_momentum"] = (cons.group(1), cons.group(2).rstrip(";")) if cons else ("", "")
    r["perforated"] = "no" if re.search(r"^PERFORATION CHECK FAILED", text, re.M) else "yes"
    warn = re.search(r"^WARNING: (fix crushable/tet: element .*limits the time step.*)$", text, re.M)
    r["step_warning"] = '"' + warn.group(1).replace('"', "'") + '"' if warn else ""
    return r


def main():
    perforation.print_rows(row, COLUMNS, __doc__)


if __name__ == "__main__":
    main()
