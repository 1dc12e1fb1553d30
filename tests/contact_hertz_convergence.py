#!/usr/bin/env python3
"""Node-on-face contact converges towards Hertz as the contact mesh is refined (issue 31).

usage: contact_hertz_convergence.py LMP GMSH GEO INPUT WORKDIR

An elastic steel sphere (R = 5 mm) at 5 m/s on a rigid block (bench/contact_hertz/in.hertz,
pair crushable/contact with 'bodies faces', penalty 10 E*), meshed 0.4 and 0.2 mm within 1.2 mm of
the contact point, starting 20 um above it. The finer mesh's peak force must be no farther from
Hertz's than the coarser's, the finer mesh's peak force and contact time within 10% of Hertz's,
and the energy balance closed to 1e-5 on both (bench/contact_hertz measures 0.1 mm too:
doc/pair_crushable_contact.rst). The contact time is not compared between the meshes: the first
and the last node to touch set it, and on the 0.4 mm mesh the sphere's facets (chord error
h^2 / 8R = 4 um, 12% of Hertz's approach) move it by about 2% with where the nodes fall (-4.1% from
20 um above the block, -6.4% from 150 um).
"""
import re
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "bench" / "contact_hertz"))
import collect  # noqa: E402


def elastic_steel(work):
    """The 4340 file with its yield stress out of reach, as bench/contact_hertz/run.sh writes it."""
    text = (REPO / "potentials" / "steel_4340.crushable").read_text()
    text = re.sub(r"^A  .*$", "A           1e6       MPa        raised out of reach: an elastic sphere", text,
                  flags=re.M)
    (work / "steel_elastic.crushable").write_text(text)


def run(lmp, gmsh, geo, inp, work, h):
    mesh = work / f"hertz_{h}.msh"
    subprocess.run([gmsh, "-3", str(geo), "-setnumber", "h_fine", str(h), "-setnumber", "fine_radius", "0.0012",
                    "-setnumber", "gap", "0.00002", "-o", str(mesh), "-v", "2"], check=True)
    log = work / f"log.hertz_{h}"
    subprocess.run([lmp, "-in", str(inp), "-var", "mesh", str(mesh), "-var", "bodies", "faces", "-log", str(log),
                    "-screen", "none"], check=True, cwd=work)
    r = collect.measure(log)
    t = r["contact"] / r["hertz_contact"] - 1
    f = r["peak"] / r["hertz_peak"] - 1
    print(f"h = {h} m: contact time {100 * t:+.1f}% from Hertz, peak force {100 * f:+.1f}%, "
          f"energy balance {r['balance']:.1e}")
    return t, f, r["balance"]


def main():
    lmp, gmsh, geo, inp, work = sys.argv[1:6]
    work = Path(work)
    work.mkdir(parents=True, exist_ok=True)
    elastic_steel(work)
    coarse = run(lmp, gmsh, geo, inp, work, 0.0004)
    fine = run(lmp, gmsh, geo, inp, work, 0.0002)
    failures = []
    for k, name in ((0, "contact time"), (1, "peak force")):
        if name == "peak force" and abs(fine[k]) > abs(coarse[k]):
            failures.append(f"{name}: the finer mesh is farther from Hertz ({100 * fine[k]:+.1f}% against "
                            f"{100 * coarse[k]:+.1f}%)")
        if abs(fine[k]) > 0.10:
            failures.append(f"{name}: {100 * fine[k]:+.1f}% from Hertz on the finer mesh, beyond 10%")
    for b in (coarse[2], fine[2]):
        if abs(b) > 1e-5:
            failures.append(f"energy balance error {b:.1e} beyond 1e-5")
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
