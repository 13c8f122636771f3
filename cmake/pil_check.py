#!/usr/bin/env python3
"""Processor-in-the-loop check: runs a replay image (through its emulator) on a golden trace and requires its
output to equal, byte for byte, the expected output hostsim recorded for that trace (docs/trace-format.md).
On a mismatch it prints the first differing line. --require CONDITION asserts that some step's status word
in the (then identical) output shows the condition, so that a trace that stopped reaching a path fails:
rejection=R (R = 1 flagged invalid, 2 not finite, 3 out of range, 4 innovation gate), degraded, saturated,
norm_limited. With --must-differ the replay must run to its end and differ (the proof that the comparison
sees a change: another lane's replay of the same trace).

  pil_check.py --expected FILE [--require CONDITION]... [--must-differ] -- [EMULATOR ARGS...] PROGRAM ARGS...
Exit status: 0 identical (and every condition met; with --must-differ: different), 1 otherwise.
"""
import argparse
import subprocess
import sys

CONDITIONS = {
    "degraded": lambda s: s & (1 << 16) != 0,
    "saturated": lambda s: (s >> 8) & 0xFF != 0,
    "norm_limited": lambda s: s & (1 << 19) != 0,
}
for r in range(1, 5):
    CONDITIONS[f"rejection={r}"] = lambda s, r=r: s & 0xFF == r


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--expected", required=True)
    parser.add_argument("--require", action="append", default=[], choices=sorted(CONDITIONS))
    parser.add_argument("--must-differ", action="store_true")
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        parser.error("no program to run")
    with open(args.expected, encoding="ascii") as f:
        expected = f.read().splitlines()
    try:
        run = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=300, check=False)
    except subprocess.TimeoutExpired:
        print("pil: the replay did not finish within 300 s:", " ".join(command))
        return 1
    # Bare-metal images write through semihosting, which QEMU may put on either stream.
    out = (run.stdout + run.stderr).decode("ascii", errors="replace")
    actual = out.splitlines()
    if run.returncode != 0:
        print(f"pil: the replay exited with status {run.returncode}:", " ".join(command))
        print("\n".join(actual[-10:]))
        return 1
    if args.must_differ:
        if actual == expected:
            print("pil: the replay is identical to", args.expected, "although it must differ")
            return 1
        first = next(i for i, (e, a) in enumerate(zip(expected + [""], actual + [""])) if e != a)
        print(f"pil: differs from line {first + 1} on, as it must ({len(actual)} lines replayed)")
        return 0
    for i, (e, a) in enumerate(zip(expected, actual)):
        if e != a:
            print(f"pil: line {i + 1} differs ({args.expected}):\n  expected: {e}\n  replayed: {a}")
            return 1
    if len(expected) != len(actual):
        shorter = "replay" if len(actual) < len(expected) else "expected output"
        print(f"pil: the {shorter} ends after line {min(len(expected), len(actual))}: "
              f"{len(expected)} lines expected, {len(actual)} replayed")
        longer = expected if len(expected) > len(actual) else actual
        print("  next line:", longer[min(len(expected), len(actual))])
        return 1
    statuses = [int(line.split()[3], 16) for line in expected if line.startswith("u ")]
    counts = {c: sum(1 for s in statuses if CONDITIONS[c](s)) for c in sorted(CONDITIONS)}
    print(f"pil: {len(actual)} lines identical ({len(statuses)} steps); steps with " +
          ", ".join(f"{c} {n}" for c, n in counts.items() if n))
    missing = [c for c in args.require if counts[c] == 0]
    if missing:
        print("pil: the trace reaches no step with", ", ".join(missing))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
