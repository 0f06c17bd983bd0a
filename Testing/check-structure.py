#!/usr/bin/env python3
"""The source's shape limits: no file over MAX_FILE lines, no function (lambdas included) over
MAX_FUNCTION lines, at most MAX_LONG over LONG lines. Prints the offenders and exits 1.

usage: check-structure.py SOURCE_DIR"""
import shutil
import subprocess
import sys
from pathlib import Path

MAX_FILE = 1200
MAX_FUNCTION = 200
LONG, MAX_LONG = 150, 3
# The library and the command line; tests, benchmarks and fuzzers are not counted.
ROOTS = ("Filters", "Modules", "Rendering")


def sources(root):
    for top in ROOTS:
        for path in sorted((root / top).rglob("*")):
            if path.suffix in (".h", ".cxx") and "Testing" not in path.parts:
                yield path


def functions(paths):
    """(lines, where, name) of each function and lambda universal-ctags finds."""
    # Debian installs universal-ctags as ctags-universal, and as ctags by an alternative.
    ctags = shutil.which("ctags-universal") or shutil.which("ctags")
    if not ctags:
        sys.exit("check-structure.py: no ctags (install universal-ctags: make test-deps)")
    out = subprocess.run([ctags, "-f", "-", "--fields=+ne", "--kinds-c++=f", "--language-force=c++"]
                         + [str(p) for p in paths], capture_output=True, text=True, check=True)
    for line in out.stdout.splitlines():
        fields = line.split("\t")
        extra = dict(f.split(":", 1) for f in fields[3:] if ":" in f)
        if "line" in extra and "end" in extra:
            start, end = int(extra["line"]), int(extra["end"])
            yield end - start + 1, "%s:%d" % (fields[1], start), fields[0]


def main():
    root = Path(sys.argv[1]).resolve()
    paths = list(sources(root))
    problems = []
    for path in paths:
        n = len(path.read_text(errors="replace").splitlines())
        if n > MAX_FILE:
            problems.append("%s: %d lines (at most %d)" % (path.relative_to(root), n, MAX_FILE))
    found = sorted(functions(paths), reverse=True)
    if len(found) < 100:
        problems.append("ctags found only %d functions: is it universal-ctags?" % len(found))
    for lines, where, name in found:
        if lines > MAX_FUNCTION:
            problems.append("%s %s: %d lines (at most %d)" %
                            (Path(where).relative_to(root) if where.startswith("/") else where,
                             name, lines, MAX_FUNCTION))
    long = [f for f in found if f[0] > LONG]
    if len(long) > MAX_LONG:
        problems.append("%d functions over %d lines (at most %d): %s" % (
            len(long), LONG, MAX_LONG, ", ".join("%s (%d)" % (f[1], f[0]) for f in long)))
    for p in problems:
        print(p)
    print("%d files, %d functions; longest %d lines" % (len(paths), len(found), found[0][0] if found else 0))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
