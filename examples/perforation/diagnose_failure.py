#!/usr/bin/env python3
"""Where, when and by which term of eq. (21) the target's elements fail, from a dump of every step.

  lmp -in in.perforation -var mesh perforation_small.msh -var t_end 40 -var dump_every 1 -var tag diag
  diagnose_failure.py perforation_diag.dump [BINS]

BINS: the distance classes in mm, comma-separated (default 0,5,10,15,20,30,40,50,80). The elements
examined are atom type 3: the target of in.perforation, the sphere of in.crushing (whose dumps carry
the same columns; there the impact point is (0, 0, 0) too, e.g. bins 0,20,40,60,80,100,150).

For each target element that fails (D reaches 1) the script takes, from the step before, its
effective plastic strain and its pressure, and bins the elements by their initial distance from the
impact point (0, 0, 0). An element failing with a plastic strain well above 1/kappa_hat = 0.0033
failed by the plastic term kappa_hat lambda <1 - pi_D p / sigma_0>; one failing with almost no
plastic strain and p near -T_bar sigma_0 = -4 MPa failed by the tensile term <-p_dot / sigma_0> /
T_bar (reading note N3 of doc/paper_notes.md). doc/validation.md quotes its output.
"""
import sys

import numpy as np

TARGET_ELEMENT = 3    # atom type of the target's elements in in.perforation
BINS_MM = [0, 5, 10, 15, 20, 30, 40, 50, 80]


def frames(path):
    """Yields (step, columns dict of arrays) for each frame of a LAMMPS custom dump."""
    with open(path) as f:
        while True:
            line = f.readline()
            if not line:
                return
            if line.startswith("ITEM: TIMESTEP"):
                step = int(f.readline())
            elif line.startswith("ITEM: NUMBER OF ATOMS"):
                n = int(f.readline())
            elif line.startswith("ITEM: ATOMS"):
                names = line.split()[2:]
                rows = np.array([f.readline().split() for _ in range(n)], dtype=float).reshape(n, len(names))
                yield step, {name: rows[:, k] for k, name in enumerate(names)}


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    bins = [int(b) for b in sys.argv[2].split(",")] if len(sys.argv) == 3 else BINS_MM
    start, failed_at, before = {}, {}, {}
    last = {}
    for step, a in frames(sys.argv[1]):
        for k in np.nonzero(a["type"] == TARGET_ELEMENT)[0]:
            i = int(a["id"][k])
            if i not in start:
                start[i] = np.array([a["x"][k], a["y"][k], a["z"][k]])
            if a["f_tet[2]"][k] >= 0.999 and i not in failed_at:
                failed_at[i] = step
                before[i] = last.get(i, (0.0, 0.0))
            last[i] = (a["f_tet[5]"][k], a["f_tet[1]"][k])
    if not failed_at:
        sys.exit("no target element failed in this dump")
    ids = np.array(sorted(failed_at))
    r = np.array([np.linalg.norm(start[i]) for i in ids]) * 1e3
    step = np.array([failed_at[i] for i in ids])
    strain = np.array([before[i][0] for i in ids])
    pressure = np.array([before[i][1] for i in ids]) / 1e6
    print(f"{len(ids)} of {len(start)} target elements failed")
    print("distance from impact (mm) | failed | failure step 10/50/90% | median plastic strain | median p (MPa), the step before")
    for lo, hi in zip(bins[:-1], bins[1:]):
        m = (r >= lo) & (r < hi)
        if m.any():
            q = np.percentile(step[m], [10, 50, 90]).round().astype(int)
            print(f"{lo:3d} - {hi:3d} | {m.sum():6d} | {q[0]:5d} {q[1]:5d} {q[2]:5d} | {np.median(strain[m]):.4f} | {np.median(pressure[m]):7.2f}")


if __name__ == "__main__":
    main()
