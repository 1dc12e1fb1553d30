#!/usr/bin/env python3
"""One CSV row per log of bench/damage_variants/run.sh: the variant, the Table 3 row of
bench/perforation/collect.py, the exit face's opening (mm) and the energy balance error.

  collect.py LOG [LOG ...] > results.csv
"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "perforation"))
import collect as perforation    # noqa: E402

COLUMNS = ["variant", "elements", "steps", "V_R", "hole", "opening", "crater", "M_L", "M", "v_bar", "balance"]


def row(path):
    r = perforation.row(path)
    with open(path) as f:
        text = f.read()
    r["variant"] = os.path.basename(path).removeprefix("log.")
    opening = re.search(r"^exit face: opening (\S+) mm", text, re.M)
    r["opening"] = opening.group(1) if opening else ""
    return r


def main():
    perforation.print_rows(row, COLUMNS, __doc__)


if __name__ == "__main__":
    main()
