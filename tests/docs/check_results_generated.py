#!/usr/bin/python3
"""Fails when docs/results.md, or the README's generated blocks, are not what bench/results/write_results.py makes of
the committed captures in bench/results/captured/: a hand edit of the page, or a capture changed without
regenerating it.

    check_results_generated.py [REPO]        REPO: the repository's root (default: the one this script is in)

Regenerates the page into a temporary file and compares it with docs/results.md; prints a unified diff and
the command that regenerates the page on a difference. Standard library only.
"""
import difflib
import os
import shutil
import subprocess
import sys
import tempfile


REGENERATE = ("  /usr/bin/python3 bench/results/write_results.py bench/results/captured docs/results.md README.md")


def compare(name, old, new):
    """0 when the committed text is the generated one, else prints the diff and returns 1."""
    if old == new:
        print("%s is what bench/results/write_results.py makes of bench/results/captured/" % name)
        return 0
    sys.stdout.writelines(difflib.unified_diff(old.splitlines(True), new.splitlines(True), name + " (committed)",
                                               name + " (generated)"))
    print("\n%s differs from what bench/results/write_results.py makes of bench/results/captured/: do not edit its "
          "generated parts by hand; regenerate them with\n%s" % (name, REGENERATE))
    return 1


def main(argv):
    root = argv[1] if len(argv) > 1 else os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    script = os.path.join(root, "bench", "results", "write_results.py")
    captured = os.path.join(root, "bench", "results", "captured")
    committed = os.path.join(root, "docs", "results.md")
    readme = os.path.join(root, "README.md")
    if not os.path.isfile(committed):
        print("docs/results.md is missing: run" + REGENERATE)
        return 1
    with tempfile.TemporaryDirectory() as work:
        generated = os.path.join(work, "results.md")
        generated_readme = os.path.join(work, "README.md")
        shutil.copyfile(readme, generated_readme)
        subprocess.run(["/usr/bin/python3", script, captured, generated, generated_readme], check=True)
        with open(generated) as f:
            new = f.read()
        with open(generated_readme) as f:
            new_readme = f.read()
    with open(committed) as f:
        old = f.read()
    with open(readme) as f:
        old_readme = f.read()
    return compare("docs/results.md", old, new) | compare("README.md", old_readme, new_readme)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
