#!/usr/bin/env python3
"""Contact time and peak force of each log of in.hertz against Hertz's solution for a sphere on a
rigid half-space: t_c = 2.868 (m^2 / (R E*^2 v))^(1/5), F_max = 4/3 E* sqrt(R) alpha^(3/2),
alpha = (15 m v^2 / (16 E* sqrt(R)))^(2/5). The contact time is the span of positive contact energy.
usage: collect.py log.hertz_... (also imported by tests/contact_hertz_convergence.py)"""
import math
import re
import sys

R, V = 0.005, 5.0
K = 7830 * 4578**2
G = 81.8e9
E = 9 * K * G / (3 * K + G)
NU = (3 * K - 2 * G) / (2 * (3 * K + G))
ESTAR = E / (1 - NU * NU)


def measure(name):
    """{contact, hertz_contact (s), peak, hertz_peak (N), balance} of one log of in.hertz."""
    rows, m = [], None
    for line in open(name):
        found = re.match(r"ball mass (\S+)", line)
        if found:
            m = float(found.group(1))
        p = line.split()
        if len(p) == 6 and p[0].isdigit():
            try:
                rows.append([float(x) for x in p])
            except ValueError:
                pass
    on = [r for r in rows if r[2] > 0]
    if m is None or not on:
        raise ValueError(f"{name}: no ball mass or no contact in the log")
    alpha = (15 * m * V * V / (16 * ESTAR * math.sqrt(R))) ** 0.4
    return {"contact": (on[-1][1] - on[0][1]) * 1e-6,
            "hertz_contact": 2.868 * (m * m / (R * ESTAR * ESTAR * V)) ** 0.2,
            "peak": max(abs(r[3]) for r in rows),
            "hertz_peak": 4 / 3 * ESTAR * math.sqrt(R) * alpha**1.5,
            "balance": rows[-1][4]}


def main():
    for name in sys.argv[1:]:
        r = measure(name)
        t, th, f, fh = 1e6 * r["contact"], 1e6 * r["hertz_contact"], r["peak"], r["hertz_peak"]
        print(f"{name}: contact {t:.2f} us (Hertz {th:.2f}, {100 * (t / th - 1):+.1f}%), "
              f"peak force {f:.0f} N (Hertz {fh:.0f}, {100 * (f / fh - 1):+.1f}%), "
              f"energy balance {r['balance']:.1e}")


if __name__ == "__main__":
    main()
