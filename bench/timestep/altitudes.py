#!/usr/bin/env python3
"""Stable time steps of a mesh's tetrahedra at rest, per body, from a Gmsh 4.1 ASCII mesh.

For each tetrahedron: its smallest altitude l = 3 V / (largest face area), the length fix
crushable/tet uses, and l / c with c the body's longitudinal wave speed at rest (no bulk
viscosity: at rest nothing is compressed). Prints per body the smallest, the 0.1%, 1%, 10% and 50%
quantiles, and a histogram of l / c against the body's median, so one can tell slivers (a tail far
below the median) from a mesh that is simply fine.

    altitudes.py MESH [--speed NAME=C ...]

Default speeds (m/s): target 3829 (SAC-7, sqrt((K_E + 4G/3)/rho_0), Table 1), projectile 5152
(tungsten alloy, K = rho_0 c_0^2 of its Mie-Gruneisen constants with G = 145 GPa).
"""
import argparse
import math
import sys


def read_msh(path):
    """Node coordinates and, per physical volume name, the list of tetrahedra (node tags)."""
    with open(path) as f:
        lines = iter(f.read().split("\n"))
    names, entity_phys, nodes, tets = {}, {}, {}, {}
    for line in lines:
        if line == "$PhysicalNames":
            for _ in range(int(next(lines))):
                dim, tag, name = next(lines).split(maxsplit=2)
                if dim == "3":
                    names[int(tag)] = name.strip('"')
        elif line == "$Entities":
            npts, ncur, nsurf, nvol = map(int, next(lines).split())
            for _ in range(npts + ncur + nsurf):
                next(lines)
            for _ in range(nvol):
                w = next(lines).split()
                nphys = int(w[7])
                entity_phys[int(w[0])] = [int(t) for t in w[8:8 + nphys]]
        elif line == "$Nodes":
            nblocks = int(next(lines).split()[0])
            for _ in range(nblocks):
                _, _, param, n = map(int, next(lines).split())
                tags = [int(next(lines)) for _ in range(n)]
                for t in tags:
                    nodes[t] = tuple(map(float, next(lines).split()[:3]))
        elif line == "$Elements":
            nblocks = int(next(lines).split()[0])
            for _ in range(nblocks):
                dim, entity, etype, n = map(int, next(lines).split())
                rows = [next(lines) for _ in range(n)]
                if dim != 3 or etype != 4:
                    continue
                for ph in entity_phys.get(entity, []):
                    name = names.get(ph, str(ph))
                    tets.setdefault(name, []).extend(tuple(map(int, r.split()[1:5])) for r in rows)
    return nodes, tets


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    return math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])


def min_altitude(p):
    e1, e2, e3 = sub(p[1], p[0]), sub(p[2], p[0]), sub(p[3], p[0])
    c = cross(e1, e2)
    volume = abs(c[0] * e3[0] + c[1] * e3[1] + c[2] * e3[2]) / 6.0
    faces = [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)]
    largest = max(0.5 * norm(cross(sub(p[b], p[a]), sub(p[d], p[a]))) for a, b, d in faces)
    return 3.0 * volume / largest


def quantile(sorted_values, q):
    return sorted_values[min(len(sorted_values) - 1, int(q * len(sorted_values)))]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mesh")
    ap.add_argument("--speed", action="append", default=[], help="NAME=C: wave speed of body NAME (m/s)")
    args = ap.parse_args()
    speeds = {"target": 3829.0, "projectile": 5152.0}
    for s in args.speed:
        name, value = s.split("=")
        speeds[name] = float(value)
    nodes, tets = read_msh(args.mesh)
    overall = []
    for name, elems in tets.items():
        if name not in speeds:
            sys.exit(f"altitudes.py: no wave speed for body {name}; give --speed {name}=C")
        c = speeds[name]
        alt = sorted(min_altitude([nodes[t] for t in e]) for e in elems)
        dt = [a / c for a in alt]
        med = quantile(dt, 0.5)
        overall.append((dt[0], name))
        print(f"{name}: {len(alt)} tetrahedra, c = {c:.0f} m/s")
        print(f"  smallest altitude {alt[0] * 1e3:.4f} mm, median {quantile(alt, 0.5) * 1e3:.4f} mm")
        print("  l/c (ns): min {:.2f} | 0.1% {:.2f} | 1% {:.2f} | 10% {:.2f} | median {:.2f}".format(
            *(1e9 * v for v in (dt[0], quantile(dt, 0.001), quantile(dt, 0.01), quantile(dt, 0.1), med))))
        edges = [0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0]
        counts = [0] * len(edges)
        for v in dt:
            for k, e in enumerate(edges):
                if v < e * med:
                    counts[k] += 1
                    break
        print("  tetrahedra with l/c below a fraction of the median: " +
              ", ".join(f"<{e:g}: {n}" for e, n in zip(edges, counts)))
    dtmin, body = min(overall)
    print(f"mesh: smallest l/c {dtmin * 1e9:.2f} ns ({body}); with dt/safety 0.5 the first step is "
          f"{0.5 * dtmin * 1e9:.2f} ns")


if __name__ == "__main__":
    main()
