#!/usr/bin/env python3
"""Contact time and peak force of each log of in.hertz against Hertz's solution for a sphere on a
rigid half-space: t_c = 2.868 (m^2 / (R E*^2 v))^(1/5), F_max = 4/3 E* sqrt(R) alpha^(3/2),
alpha = (15 m v^2 / (16 E* sqrt(R)))^(2/5). The contact time is the span of positive contact energy."""
import math
import re
import sys

R, V = 0.005, 5.0
K = 7830 * 4578**2
G = 81.8e9
E = 9 * K * G / (3 * K + G)
NU = (3 * K - 2 * G) / (2 * (3 * K + G))
ESTAR = E / (1 - NU * NU)

for name in sys.argv[1:]:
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
    t_contact = on[-1][1] - on[0][1]
    f_max = max(abs(r[3]) for r in rows)
    t_hertz = 2.868 * (m * m / (R * ESTAR * ESTAR * V)) ** 0.2 * 1e6
    alpha = (15 * m * V * V / (16 * ESTAR * math.sqrt(R))) ** 0.4
    f_hertz = 4 / 3 * ESTAR * math.sqrt(R) * alpha**1.5
    print(f"{name}: contact {t_contact:.2f} us (Hertz {t_hertz:.2f}, {100 * (t_contact / t_hertz - 1):+.1f}%), "
          f"peak force {f_max:.0f} N (Hertz {f_hertz:.0f}, {100 * (f_max / f_hertz - 1):+.1f}%), "
          f"energy balance {rows[-1][4]:.1e}")
