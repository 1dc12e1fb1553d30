#!/usr/bin/env python3
"""One CSV row per perforation log, for the run-time-against-error study of bench/perforation: our
finite elements (examples/perforation/in.perforation) and the peers of bench/peers (MACHDYN TLSPH,
in.tlsph, and PERI, in.peri, with measure.py's Table 3 line appended by bench/peers/run.sh).

  collect.py LOG [LOG ...] > results.csv

Columns: elements (tetrahedra; particles for the peers), ranks, safety (dt/safety; the peers' time
step factor), steps, loop_s, the Table 3 quantities V_R (m/s), hole (mm), crater (mm), M_L (kg),
M (kg), v_bar (m/s), the energy balance error (FE only), and the relative errors of V_R, hole and M_L
against the experiment (Table 3: 854 m/s, 21 mm, 0.1 kg); then method (crushable FE, MACHDYN TLSPH,
PERI), spacing_mm (the peers' particle spacing) and momentum (the peers' relative change of the total
x-momentum over the run).
"""
import re
import sys

EXPERIMENT = {"V_R": 854.0, "hole": 21.0, "M_L": 0.1}
COLUMNS = ["log", "elements", "ranks", "safety", "steps", "loop_s", "V_R", "hole", "crater", "M_L", "M",
           "v_bar", "balance", "err_V_R", "err_hole", "err_M_L", "method", "spacing_mm", "momentum"]
PEERS = {"tlsph": "MACHDYN TLSPH", "peri": "PERI"}


def first(pattern, text, what, path):
    m = re.search(pattern, text, re.M)
    if not m:
        sys.exit(f"{path}: no {what} (did the run reach its end?)")
    return m.group(1)


def row(path):
    with open(path) as f:
        text = f.read()
    r = {"log": path}
    peer = re.search(r"^(tlsph|peri) particles: (\d+) .*spacing (\S+) m, dt factor (\S+), x-momentum change (\S+)$",
                     text, re.M)
    if peer:
        r["method"] = PEERS[peer.group(1)]
        r["elements"] = int(peer.group(2))
        r["spacing_mm"] = float(peer.group(3)) * 1e3
        r["safety"] = float(peer.group(4))
        r["momentum"] = float(peer.group(5))
        r["balance"] = ""
    else:
        r["method"] = "crushable FE"
        r["spacing_mm"] = ""
        r["momentum"] = ""
        r["elements"] = int(first(r"crushable/read_mesh: \d+ nodes and (\d+) tetrahedra", text, "mesh line", path))
        r["safety"] = float(first(r"dt/safety ([0-9][0-9.eE+-]*)(?:\s|$)", text, "dt/safety", path))
        r["balance"] = float(first(r"^conservation: .*energy balance error (\S+),", text, "energy balance", path))
    loops = re.findall(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps", text, re.M)
    loop, ranks, steps = max(loops, key=lambda m: int(m[2]))    # the run, not the 'run 0's
    r["loop_s"], r["ranks"], r["steps"] = float(loop), int(ranks), int(steps)
    table = first(r"^(Table 3: V_R .*)$", text, "Table 3 line", path)
    for key, unit in (("V_R", "m/s"), ("hole", "mm"), ("crater", "mm"), ("M_L", "kg"), ("M", "kg"), ("v_bar", "m/s")):
        r[key] = float(first(rf"(?:: |\| ){re.escape(key)} (\S+) {re.escape(unit)}", table, key, path))
    for key, value in EXPERIMENT.items():
        r["err_" + key] = (r[key] - value) / value
    return r


def print_rows(row_of, columns, usage):
    """The CSV of the logs named on the command line: a header of columns, then row_of(log) for each
    (bench/robustness and bench/damage_variants print their own columns with it)."""
    if len(sys.argv) < 2:
        sys.exit(usage)
    print(",".join(columns))
    for path in sys.argv[1:]:
        r = row_of(path)
        print(",".join(str(r[c]) for c in columns))


def main():
    print_rows(row, COLUMNS, __doc__)


if __name__ == "__main__":
    main()
