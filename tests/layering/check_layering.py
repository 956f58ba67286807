#!/usr/bin/env python3
"""Checks pantopt's layering: every `#include "pantopt/<layer>/..."` in pantopt/<layer>/** names a
layer the including layer may use, and an internal header only from within its own layer.

    tests/layering/check_layering.py [--root DIR]     # DIR holds pantopt/; default: this repo

Layers, lowest first: core < surrogate < optimize < doe < app; pantograph uses only core, and doe
and app may use pantograph. A layer may include itself and the layers it may use. Prints one line
per violation, `file:line: reason`, and exits 1 when there is any (0 when there is none, 2 when the
tree cannot be read). Run by ctest as `layering`; tests/layering/check_layering_test.py checks the
checker on the fixture tree in tests/layering/fixture/.
"""
import argparse
import re
import sys
from pathlib import Path

# The layers each layer may include, besides itself.
USES = {
    "core": set(),
    "pantograph": {"core"},
    "surrogate": {"core"},
    "optimize": {"surrogate", "core"},
    "doe": {"optimize", "surrogate", "pantograph", "core"},
    "app": {"doe", "optimize", "surrogate", "pantograph", "core"},
}

# Internal headers: a folder (ends in "/") or a file, only included from within its own layer and
# not installed; the one list is cmake/internal_headers.txt.
INTERNAL = [line.strip() for line in
            (Path(__file__).resolve().parents[2] / "cmake" / "internal_headers.txt").read_text().splitlines()
            if line.startswith("pantopt/")]

SOURCE_SUFFIXES = {".hpp", ".cpp", ".h", ".cc", ".cxx", ".hxx", ".ipp", ".inl", ".tpp"}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"](pantopt/[^">]*)[">]')


def internal_owner(header):
    """The layer owning `header` when it is internal, else None."""
    for entry in INTERNAL:
        if header == entry or (entry.endswith("/") and header.startswith(entry)):
            return entry.split("/")[1]
    return None


def violations_in(root):
    """(relative file, line number, reason) for every violation under root/pantopt, sorted."""
    found = []
    tree = root / "pantopt"
    if not tree.is_dir():
        raise FileNotFoundError(f"no pantopt/ folder in {root}")
    for path in sorted(tree.rglob("*")):
        if not path.is_file() or path.suffix not in SOURCE_SUFFIXES:
            continue
        relative = path.relative_to(root).as_posix()
        parts = path.relative_to(tree).parts
        layer = parts[0] if len(parts) > 1 else None
        if layer not in USES:
            found.append((relative, 0, f"not in a known layer ({', '.join(USES)})"))
            continue
        lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
        for number, text in enumerate(lines, start=1):
            match = INCLUDE.match(text)
            if not match:
                continue
            header = match.group(1)
            included = header.split("/")[1] if header.count("/") >= 2 else None
            if included not in USES:
                found.append((relative, number, f'{layer} includes "{header}": not a known layer'))
                continue
            if included != layer and included not in USES[layer]:
                may = ", ".join(sorted(USES[layer]))
                may = f"it may use {may}" if may else "it may use no other layer"
                found.append((relative, number,
                              f'{layer} includes "{header}": {layer} may not use {included} '
                              f'({may})'))
                continue
            owner = internal_owner(header)
            if owner is not None and owner != layer:
                found.append((relative, number,
                              f'{layer} includes "{header}": internal to {owner}'))
    return found


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", type=Path, default=Path(__file__).resolve().parents[2],
                        help="the folder holding pantopt/ (default: this repository)")
    args = parser.parse_args(argv)
    try:
        found = violations_in(args.root)
    except OSError as error:
        print(f"layering: {error}", file=sys.stderr)
        return 2
    for relative, number, reason in found:
        print(f"{relative}:{number}: {reason}")
    if found:
        print(f"layering: {len(found)} violation(s)", file=sys.stderr)
        return 1
    print("layering: no violations")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
