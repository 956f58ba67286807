#!/usr/bin/env python3
"""Tests check_layering.py itself: on fixture/ (a tiny tree with known violations) it must exit 1
and report exactly the lines marked VIOLATION there; on a tree without violations it must exit 0.
Run by ctest as `layering_checker_detects_violations`."""
import re
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

HERE = Path(__file__).resolve().parent
CHECKER = HERE / "check_layering.py"
FIXTURE = HERE / "fixture"


def run_checker(root):
    return subprocess.run([sys.executable, str(CHECKER), "--root", str(root)],
                          capture_output=True, text=True, timeout=60)


def marked_violations(root):
    """(file, line) of every line marked `// VIOLATION` in the tree under root/pantopt."""
    marked = set()
    for path in sorted((root / "pantopt").rglob("*")):
        if not path.is_file():
            continue
        for number, text in enumerate(path.read_text().splitlines(), start=1):
            if re.match(r'^\s*#\s*include.*// VIOLATION', text):
                marked.add((path.relative_to(root).as_posix(), number))
    return marked


class CheckLayering(unittest.TestCase):
    def test_fixture_violations_fail_the_check_and_are_each_reported(self):
        result = run_checker(FIXTURE)
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        reported = set()
        for line in result.stdout.splitlines():
            file, number, _ = line.split(":", 2)
            reported.add((file, int(number)))
        expected = marked_violations(FIXTURE)
        self.assertEqual(len(expected), 6)
        self.assertEqual(reported, expected, result.stdout)
        self.assertIn('core may not use surrogate', result.stdout)
        self.assertIn('internal to core', result.stdout)
        self.assertIn('internal to surrogate', result.stdout)
        self.assertIn('not a known layer', result.stdout)

    def test_a_tree_without_the_violations_passes(self):
        with tempfile.TemporaryDirectory(prefix="pantopt-layering-") as scratch:
            root = Path(scratch)
            shutil.copytree(FIXTURE / "pantopt", root / "pantopt")
            for path in (root / "pantopt").rglob("*"):
                if path.is_file():
                    kept = [t for t in path.read_text().splitlines() if "// VIOLATION" not in t]
                    path.write_text("\n".join(kept) + "\n")
            result = run_checker(root)
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)

    def test_a_file_outside_the_known_layers_is_a_violation(self):
        with tempfile.TemporaryDirectory(prefix="pantopt-layering-") as scratch:
            root = Path(scratch)
            (root / "pantopt" / "plugins").mkdir(parents=True)
            (root / "pantopt" / "plugins" / "x.cpp").write_text('#include "pantopt/core/a.hpp"\n')
            result = run_checker(root)
            self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
            self.assertIn("pantopt/plugins/x.cpp:0: not in a known layer", result.stdout)

    def test_a_missing_tree_is_an_error_not_a_pass(self):
        with tempfile.TemporaryDirectory(prefix="pantopt-layering-") as scratch:
            self.assertEqual(run_checker(Path(scratch)).returncode, 2)


if __name__ == "__main__":
    unittest.main(verbosity=2)
