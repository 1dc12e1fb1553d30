#!/usr/bin/env python3
"""scripts/crushable-fragments on the records and on the dump of tests/lammps
(Fragments.RecordsForThePostProcessingTool) gives what compute crushable/fragments gave in the run;
on small records written here: its --help explains every option, it says which snapshot it took
(the last, --step, --time), what a file without snapshots holds, and what to do when the
interpreter cannot import matplotlib.
usage: check_fragments_tool.py tool dir"""
import csv
import os
import re
import subprocess
import sys
import tempfile

tool, work = os.path.abspath(sys.argv[1]), sys.argv[2]
failures = []


def check(what, ok, detail=""):
    print(f"{'ok    ' if ok else 'FAILED'} {what}" + ("" if ok else f"\n       {detail}"))
    if not ok:
        failures.append(what)


def run_tool(args, env=None, merged=False):
    """The tool run by this test's interpreter; merged: its stderr into its stdout, in order."""
    return subprocess.run([sys.executable, tool] + args, stdout=subprocess.PIPE, text=True, env=env,
                          stderr=subprocess.STDOUT if merged else subprocess.PIPE)


def echo(text):
    # the tool's own lines, among them which interpreter it ran the plots with if it changed
    for line in text.splitlines():
        print(f"  | {line}")


def can_import(module):
    try:
        __import__(module)
    except ImportError:
        return False
    return True


# ---- the run's records and dump against the in-run compute ----

def compare_with_compute():
    bins = ["--mass-bins", "0,1e-9,1e-8,1e-7,1e-6,1e-5,1e-4,1e-3,1e3", "--speed-bins", "0,500,1000,1500,2000,1e7"]
    expected = [float(x) for x in open("fragments_np1_compute.txt").read().split()]
    for source, extra in (("fragments_np1.csv", []), ("fragments_np1.dump", ["--density", "2440"])):
        for png in ("tool_np1_mass.png", "tool_np1_speed.png"):
            if os.path.exists(png):
                os.remove(png)
        done = run_tool([source, "--out", "tool_np1"] + bins + extra, merged=True)
        echo(done.stdout)
        check(f"tool on {source} runs, plots included", done.returncode == 0 and os.path.exists("tool_np1_mass.png")
              and os.path.exists("tool_np1_speed.png"), f"exit {done.returncode}")
        if not can_import("matplotlib"):
            check("  this interpreter has no matplotlib: the tool ran itself with another",
                  "cannot import matplotlib; running with " in done.stdout)
        if done.returncode != 0:
            continue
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
        # the records and LAMMPS's dump hold 9 and 6 significant digits
        check(f"tool on {source} vs compute: {len(got)} values, worst relative difference {worst:.2e}",
              worst <= (1e-6 if source.endswith(".csv") else 1e-4))


# ---- small records written here ----

HEADER = ("# crushable fragment records (fix crushable/fragments/output); kind 0 = conversion event, "
          "1 = snapshot; SI units\n"
          "kind,step,time,id,type,x,y,z,vx,vy,vz,mass,b,fragments,fragment_mass,D,strain_rate,t_F,rho_0\n")


def record(kind, step, time, pid, ptype, speed):
    b, rho, mass = 1e-3, 2440.0, 1e-5
    values = [kind, step, time, pid, ptype, 0.0, 0.0, 0.0, speed, 0.0, 0.0, mass, b, mass / (rho * b ** 3),
              rho * b ** 3, 1.0, 1e5, 1e-7, rho]
    return ",".join(str(v) for v in values) + "\n"


def write_records(path, events, snapshots, tail=""):
    """events: (step, time, id); snapshots: (step, time), each of particles 1, 2 (type 5), 3 (type 6)."""
    with open(path, "w") as f:
        f.write(HEADER)
        for step, time, pid in events:
            f.write(record(0, step, time, pid, 5, 100.0))
        for step, time in snapshots:
            for pid, ptype in ((1, 5), (2, 5), (3, 6)):
                f.write(record(1, step, time, pid, ptype, 100.0 * pid))
        f.write(tail)


def help_entries(text):
    """{option: its help text} of the argument sections of argparse's --help."""
    entries, current, section = {}, None, ""
    for line in text.splitlines():
        if line and not line.startswith(" "):
            section, current = line, None
        elif section.endswith("arguments:") or section == "options:":
            start = re.match(r"  (\S(?:.*?\S)?)(?:\s{2,}(.*))?$", line)
            if start and not line.startswith("   "):
                name = start.group(1).split(",")[-1].split()[0]    # "-h, --help" -> --help, "--step S" -> --step
                current = entries.setdefault(name, [])
                current.append(start.group(2) or "")
            elif current is not None:
                current.append(line.strip())
    return {name: " ".join(words).strip() for name, words in entries.items()}


def check_help():
    done = run_tool(["--help"])
    entries = help_entries(done.stdout)
    # each option with the word its unit or value is named by
    expected = {"records": "CSV", "--step": "timestep", "--time": "seconds", "--types": "types", "--nominal": " m",
                "--mass-bins": "kg", "--speed-bins": "m/s", "--density": "kg/m^3", "--out": "prefix",
                "--no-plots": "matplotlib"}
    check("--help runs", done.returncode == 0, done.stderr)
    check("--help lists the options", set(expected) <= set(entries), f"missing {set(expected) - set(entries)}")
    for name, text in entries.items():
        if name in ("--help", "records"):
            continue
        check(f"--help explains {name}: '{text[:60]}...'", len(text.split()) >= 5 and "default" in text
              and expected.get(name, "") in text, f"'{text}'")
    examples = [line for line in done.stdout.splitlines() if line.startswith("  crushable-fragments ")]
    check(f"--help ends with examples ({len(examples)} command lines)", "examples:" in done.stdout and len(examples) >= 2)


def check_chosen_snapshot(d):
    path = os.path.join(d, "three.csv")
    # the steps of varying length: a time is not a step times one dt
    write_records(path, [(1, 1e-8, 1), (2, 2e-8, 2), (2, 2e-8, 3)], [(100, 1.0e-6), (200, 2.5e-6), (300, 2.9e-6)],
                  tail="1,310,2.95e-06,1,5,0.0,0.0")    # the line the fix was writing when the file was read
    out = ["--no-plots", "--out", os.path.join(d, "three")]
    cases = [
        ([], 300, "snapshot used: step 300, time 2.9e-06 s, 3 particle rows; the last of 3 snapshots"),
        (["--step", "200"], 200, "snapshot used: step 200, time 2.5e-06 s, 3 particle rows; snapshot 2 of 3 in "
                                 f"{path}, not the last (the last: step 300, time 2.9e-06 s)"),
        (["--time", "2.8e-6"], 300, "snapshot nearest to time 2.8e-06 s: step 300, time 2.9e-06 s, "
                                    "3 particle rows; the last of 3"),
        (["--time", "1.7e-6"], 100, "snapshot nearest to time 1.7e-06 s: step 100, time 1e-06 s, "
                                    "3 particle rows; snapshot 1 of 3"),
        (["--step", "100", "--types", "5"], 100, "step 100, time 1e-06 s, 3 particle rows (2 of types 5)"),
    ]
    for args, step, want in cases:
        done = run_tool([path] + args + out)
        check(f"chosen snapshot, {' '.join(args) or 'default'}: '{want[:70]}...'",
              done.returncode == 0 and want in done.stdout, done.stdout + done.stderr)
        if done.returncode == 0:
            with open(os.path.join(d, "three_totals.csv")) as f:
                totals = list(csv.reader(f))[1]
            check(f"  its totals are of step {step}", totals[0] == str(step), str(totals))
    done = run_tool([path, "--step", "150"] + out)
    check("--step of no snapshot lists the steps", done.returncode == 1
          and "no snapshot at step 150; its 3 snapshots are at steps 100, 200, 300" in done.stderr, done.stderr)
    done = run_tool([path, "--step", "200", "--time", "1e-6"] + out)
    check("--step and --time exclude each other", done.returncode == 2 and "not allowed with" in done.stderr,
          done.stderr)


def check_no_snapshot(d):
    path = os.path.join(d, "events.csv")
    # a run of 990 steps with N = 1000: conversion events only
    write_records(path, [(1, 1e-8, 1), (5, 5e-8, 2), (990, 9.9e-6, 3)], [])
    done = run_tool([path, "--no-plots", "--out", os.path.join(d, "events")])
    message = done.stderr
    for want in ("holds no snapshot (kind 1)", "every N steps", "at the end of each run",
                 "3 conversion events (kind 0)", "reaches step 990, time 9.9e-06 s"):
        check(f"no-snapshot message says '{want}'", done.returncode == 1 and want in message, message)
    check("no-snapshot message does not ask for N > 0", "N > 0" not in message, message)


def check_interpreter(d):
    # an interpreter with the standard library only: this one without site-packages
    bare = os.path.join(d, "python3-standard-library")
    with open(bare, "w") as f:
        f.write(f'#!/bin/sh\nexec "{sys.executable}" -I -S "$@"\n')
    os.chmod(bare, 0o755)
    if subprocess.run([bare, "-c", "import matplotlib"], capture_output=True).returncode == 0:
        print("skip   interpreter checks: matplotlib is importable without site-packages")
        return
    path = os.path.join(d, "three.csv")
    env = dict(os.environ, CRUSHABLE_PYTHON=bare)
    done = run_tool([path, "--no-plots", "--out", os.path.join(d, "bare")], env=env)
    check("CRUSHABLE_PYTHON with the standard library only: --no-plots works",
          done.returncode == 0 and "snapshot used: step 300" in done.stdout, done.stdout + done.stderr)
    done = run_tool([path, "--out", os.path.join(d, "bare")], env=env)
    echo(done.stderr)
    for want in ("matplotlib", f"CRUSHABLE_PYTHON={bare} cannot import", "--no-plots", "/usr/bin/python3 "):
        check(f"plots without matplotlib: the message says '{want}'", done.returncode == 1 and want in done.stderr,
              done.stderr)


os.chdir(work)
print(f"interpreter of the test: {sys.executable}")
compare_with_compute()
check_help()
with tempfile.TemporaryDirectory() as d:
    check_chosen_snapshot(d)
    check_no_snapshot(d)
    check_interpreter(d)
print(f"{len(failures)} failed" + "".join(f"\n  {f}" for f in failures))
sys.exit(1 if failures else 0)
