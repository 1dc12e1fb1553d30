#!/usr/bin/env python3
"""The Table 3 row of a peer run (in.tlsph or in.peri) from its initial and final dumps.

  measure.py tlsph|peri INITIAL.dump FINAL.dump

Prints, in the format of examples/perforation/in.perforation,
  Table 3: V_R .. m/s | hole .. mm | crater .. mm | M_L .. kg | M .. kg | v_bar .. m/s
and a 'measure:' line with the counts behind it. Atom type 1 is the plate, 2 the sphere; the plate's
exit face is its largest initial x. Definitions (bench/peers/README.md, as close to doc/validation.md as
particles allow):
  D      damage of a plate particle: the fraction of its initial bonds (PERI: compute damage/atom,
         volume-weighted) or SPH partners (TLSPH: 1 - nn/nn0 from compute smd/tlsph/num/neighs; a
         particle MACHDYN deleted, mol < 0, has D = 1) that are broken.
  V_R    mass-weighted x-velocity of the sphere's particles.
  hole   the exit layer (the plate particles of the last lattice layer) seen along x: each particle is
         the square cell of the lattice at its initial (y, z); a cell is open when its particle is gone,
         D = 1 (no bond left) or carried off along x by more than half the thickness; the open region
         4-connected to the axis, as the circle of equal area.
  crater the same with cells open or D >= 0.95 (ours: open or D >= 0.95).
  M_L    sum of m D over the plate (ours: eq. (61), sum of m D).
  M      mass of the plate particles with D = 1 (free particles: the debris; ours: the eroded mass),
  v_bar  their mass-weighted mean speed (eq. (62)).
"""
import math
import sys

import numpy as np


def read_dump(path):
    with open(path) as f:
        lines = f.read().splitlines()
    i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[i].split()[2:]
    data = np.array([[float(v) for v in l.split()] for l in lines[i + 1:] if l.strip()])
    d = {c: data[:, k] for k, c in enumerate(cols)}
    order = np.argsort(d["id"])
    return {c: v[order] for c, v in d.items()}


def connected_from_axis(open_cells, ny):
    """Cells (j, k) of the ny x ny exit-face grid 4-connected to the axis through open cells."""
    start = [(j, k) for j in (ny // 2 - 1, ny // 2) for k in (ny // 2 - 1, ny // 2)]
    seen = set()
    stack = [c for c in start if c in open_cells]
    while stack:
        c = stack.pop()
        if c in seen:
            continue
        seen.add(c)
        j, k = c
        for n in ((j + 1, k), (j - 1, k), (j, k + 1), (j, k - 1)):
            if n in open_cells and n not in seen:
                stack.append(n)
    return seen


def measure(method, initial, final):
    a = read_dump(initial)
    b = read_dump(final)
    if not np.array_equal(a["id"], b["id"]):
        sys.exit("the two dumps hold different atoms")
    plate = b["type"] == 1
    sphere = b["type"] == 2
    if method == "tlsph":
        mass = b["mass"]
        nn0 = np.maximum(a["c_nn"], 1)
        dmg = 1.0 - b["c_nn"] / nn0
        dmg[b["mol"] < 0] = 1.0
    elif method == "peri":
        mass = b["mass"] * b["c_vf"]          # atom style peri: 'mass' is the density
        dmg = b["c_dmg"].copy()
    else:
        sys.exit(f"unknown method {method} (tlsph or peri)")
    dmg = np.clip(dmg, 0.0, 1.0)
    free = plate & (dmg >= 1.0 - 1e-9)

    v_r = np.sum(mass[sphere] * b["vx"][sphere]) / np.sum(mass[sphere])
    m_l = np.sum(mass[plate] * dmg[plate])
    m_free = np.sum(mass[free])
    speed = np.sqrt(b["vx"] ** 2 + b["vy"] ** 2 + b["vz"] ** 2)
    v_bar = np.sum(mass[free] * speed[free]) / m_free if m_free > 0 else 0.0

    # exit layer and its lattice cells
    x0, y0, z0 = a["x"], a["y"], a["z"]
    xs = np.unique(np.round(x0[plate], 9))
    d = float(np.median(np.diff(xs)))                # the lattice spacing
    x_exit = xs.max()
    thick = x_exit - xs.min() + d
    layer = plate & (x0 > x_exit - 0.5 * d)
    half = np.max(np.abs(y0[layer])) + 0.5 * d
    ny = int(round(2 * half / d))
    jj = np.floor((y0 + half) / d).astype(int)
    kk = np.floor((z0 + half) / d).astype(int)
    gone = free | (b["x"] - x0 > 0.5 * thick)
    open_hole = {(jj[i], kk[i]) for i in np.nonzero(layer & gone)[0]}
    open_crater = {(jj[i], kk[i]) for i in np.nonzero(layer & (gone | (dmg >= 0.95)))[0]}
    hole = connected_from_axis(open_hole, ny)
    crater = connected_from_axis(open_crater, ny)
    diameter = lambda cells: 2.0 * math.sqrt(len(cells) * d * d / math.pi)

    print(f"Table 3: V_R {v_r:.1f} m/s | hole {diameter(hole) * 1e3:.1f} mm | crater {diameter(crater) * 1e3:.1f} mm"
          f" | M_L {m_l:.4f} kg | M {m_free:.4f} kg | v_bar {v_bar:.1f} m/s")
    print(f"measure: {method}, spacing {d:.6g} m, plate {int(plate.sum())} particles {np.sum(mass[plate]):.4f} kg"
          f" ({thick * 1e3:.2f} mm x {2 * half * 1e3:.1f} mm x {2 * half * 1e3:.1f} mm), sphere {int(sphere.sum())}"
          f" particles {np.sum(mass[sphere]) * 1e3:.3f} g; exit layer {int(layer.sum())} cells, hole {len(hole)},"
          f" crater {len(crater)}; plate particles with D = 1: {int(free.sum())}, D >= 0.5: {int(np.sum(plate & (dmg >= 0.5)))}")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    measure(*sys.argv[1:])
