#!/usr/bin/python3
"""`hostsim --version`: prints "hostsim VERSION" (the project's, srpctl/version.hpp) and exits 0, with no
subcommand although every other use requires one.
   version_cli_test.py HOSTSIM VERSION"""
import subprocess
import sys

hostsim, version = sys.argv[1], sys.argv[2]
p = subprocess.run([hostsim, "--version"], capture_output=True, text=True)
assert p.returncode == 0 and p.stdout == f"hostsim {version}\n" and p.stderr == "", (p.returncode, p.stdout, p.stderr)
