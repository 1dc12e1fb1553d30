#!/usr/bin/env python3
"""Keeps the docs' inputs real: every file under examples/, bench/, potentials/ or scripts/ that a
page of doc/ or README.md names exists, and every example input it names (examples/DIR/in.NAME)
is run by a ctest (a crushable_example() or add_test() line of tests/CMakeLists.txt); and no
single-quoted string of an input under examples/ or bench/ holds an apostrophe (LAMMPS ends the
string there and stops with "Unmatched single quote", in a branch that only some meshes reach).

    check_doc_inputs.py REPOSITORY

Exits 1 and lists each page, line and path that fails. A path under examples/ whose folder is not
the repository's, on a line that names LAMMPS, is LAMMPS's own (examples/peri) and is skipped.
"""
import pathlib
import re
import sys

# a repository path as the pages write it, in backticks or plain; trailing punctuation is not part of it
PATH = re.compile(r"(?<![\w/.-])((?:examples|bench|potentials|scripts)/[\w./+-]*[\w+-])")


def pages(repo):
    yield repo / "README.md"
    for p in sorted((repo / "doc").glob("*")):
        if p.suffix in (".md", ".rst"):
            yield p


def apostrophes_in_strings(repo):
    """Each 'string '...'' argument of the inputs, up to its closing quote ('" inside an if branch)."""
    failures = []
    for path in sorted(list(repo.glob("examples/*/in.*")) + list(repo.glob("bench/*/in.*"))):
        for number, line in enumerate(path.read_text().splitlines(), 1):
            for m in re.finditer(r"string '", line):
                rest = line[m.end():]
                end = rest.find("'\"")
                inner = rest[:end] if end >= 0 else rest[:rest.rfind("'")]
                if "'" in inner:
                    failures.append(f"{path.relative_to(repo)}:{number}: an apostrophe inside a single-quoted "
                                    f"string ends it early: ...{inner[max(0, inner.index(chr(39)) - 20):][:40]}...")
    return failures


def main():
    repo = pathlib.Path(sys.argv[1]).resolve()
    cmake = (repo / "tests" / "CMakeLists.txt").read_text()
    # the inputs the ctests run: crushable_example(NAME DIR/GEO DIR/INPUT ...) and add_test lines
    run_by_ctest = set(re.findall(r"crushable_example\(\s*\S+\s+\S+\s+(\S+)", cmake))
    run_by_ctest |= {m for m in re.findall(r"\$\{EXAMPLES\}/(\S+?/in\.[\w.]+)", cmake)}
    failures, checked = [], 0
    for page in pages(repo):
        for number, line in enumerate(page.read_text().splitlines(), 1):
            for path in PATH.findall(line):
                if any(ch in path for ch in "*{}<>") or path.endswith("/"):
                    continue    # a pattern or a folder, not a file
                top = pathlib.PurePosixPath(path).parts[:2]
                if top[0] == "examples" and not (repo / "/".join(top)).exists() and "LAMMPS" in line:
                    continue    # an example of LAMMPS's own source tree, e.g. examples/peri
                checked += 1
                where = f"{page.relative_to(repo)}:{number}"
                if not (repo / path).exists():
                    failures.append(f"{where}: {path} does not exist")
                    continue
                m = re.match(r"examples/(\S+/in\.[\w.]+)$", path)
                if m and m.group(1) not in run_by_ctest:
                    failures.append(f"{where}: {path} is not run by any ctest (tests/CMakeLists.txt)")
    failures += apostrophes_in_strings(repo)
    for f in failures:
        print(f)
    print(f"check_doc_inputs: {checked} paths checked, {len(failures)} failing")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
