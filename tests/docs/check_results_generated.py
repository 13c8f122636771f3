#!/usr/bin/python3
"""Fails when docs/results.md is not what bench/results/write_results.py makes of the committed captures in
bench/results/captured/: a hand edit of the page, or a capture changed without regenerating it.

    check_results_generated.py [REPO]        REPO: the repository's root (default: the one this script is in)

Regenerates the page into a temporary file and compares it with docs/results.md; prints a unified diff and
the command that regenerates the page on a difference. Standard library only.
"""
import difflib
import os
import subprocess
import sys
import tempfile


def main(argv):
    root = argv[1] if len(argv) > 1 else os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    script = os.path.join(root, "bench", "results", "write_results.py")
    captured = os.path.join(root, "bench", "results", "captured")
    committed = os.path.join(root, "docs", "results.md")
    with tempfile.TemporaryDirectory() as work:
        generated = os.path.join(work, "results.md")
        subprocess.run(["/usr/bin/python3", script, captured, generated], check=True)
        with open(generated) as f:
            new = f.read()
    if not os.path.isfile(committed):
        print("docs/results.md is missing: run /usr/bin/python3 bench/results/write_results.py bench/results/captured "
              "docs/results.md")
        return 1
    with open(committed) as f:
        old = f.read()
    if old == new:
        print("docs/results.md is what bench/results/write_results.py makes of bench/results/captured/")
        return 0
    sys.stdout.writelines(difflib.unified_diff(old.splitlines(True), new.splitlines(True), "docs/results.md (committed)",
                                               "docs/results.md (generated)"))
    print("\ndocs/results.md differs from what bench/results/write_results.py makes of bench/results/captured/: "
          "do not edit it by hand; regenerate it with\n"
          "  /usr/bin/python3 bench/results/write_results.py bench/results/captured docs/results.md")
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
