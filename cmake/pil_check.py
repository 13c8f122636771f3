#!/usr/bin/env python3
"""Processor-in-the-loop check: runs a replay image (through its emulator) on a golden trace and requires its
output to equal, byte for byte, the expected output hostsim recorded for that trace (docs/trace-format.md).
On a mismatch it prints the first differing line. --require CONDITION asserts that some step's status word
in the (then identical) output shows the condition, so that a trace that stopped reaching a path fails:
rejection=R (R = 1 flagged invalid, 2 not finite, 3 out of range, 4 innovation gate), degraded, saturated,
norm_limited. With --must-differ the replay must run to its end and differ (the proof that the comparison
sees a change: another lane's replay of the same trace).

  pil_check.py --expected FILE [--require CONDITION]... [--must-differ] -- [EMULATOR ARGS...] PROGRAM ARGS...
  pil_check.py --hostsim HOSTSIM --mission FILE --arith A --work DIR [--steps N] [--sensor-faults SPEC]
               [--baremetal] [--require CONDITION]... -- [EMULATOR ARGS...] PROGRAM
The second form first records the golden trace: `hostsim run FILE --method own --arith A --golden` (the
mission's own design, the one its replay image carries) into DIR, then replays DIR/<method>-A.trace through
lane A (PROGRAM TRACE A; bare metal: -append "TRACE A", read through semihosting).
Exit status: 0 identical (and every condition met; with --must-differ: different), 77 skipped (the mission
emits no such arithmetic), 1 otherwise.
"""
import glob
import os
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


def record(args):
    """The golden trace of the mission's own design in args.arith: (trace, expected), None when skipped."""
    cmd = [args.hostsim, "run", args.mission, "--method", "own", "--arith", args.arith, "--golden", "--out", args.work]
    if args.steps:
        cmd += ["--steps", args.steps]
    if args.sensor_faults:
        cmd += ["--sensor-faults", args.sensor_faults]
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=600, check=False)
    if run.returncode == 2 and "emits no q31 tables" in run.stderr:
        print("pil: skipped: the mission emits no q31 tables")
        return None
    if run.returncode != 0:
        print(f"pil: hostsim exited with status {run.returncode}:", " ".join(cmd))
        print(run.stderr)
        sys.exit(1)
    traces = glob.glob(os.path.join(args.work, f"*-{args.arith}.trace"))
    if len(traces) != 1:
        print("pil: expected one golden trace in", args.work, "found", traces)
        sys.exit(1)
    return traces[0], traces[0][: -len(".trace")] + ".expected"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--expected")  # required unless --hostsim records it
    parser.add_argument("--require", action="append", default=[], choices=sorted(CONDITIONS))
    parser.add_argument("--must-differ", action="store_true")
    parser.add_argument("--hostsim")
    parser.add_argument("--mission")
    parser.add_argument("--arith")
    parser.add_argument("--work")
    parser.add_argument("--steps")
    parser.add_argument("--sensor-faults")
    parser.add_argument("--baremetal", action="store_true")
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        parser.error("no program to run")
    if args.hostsim:
        recorded = record(args)
        if recorded is None:
            return 77
        trace, args.expected = recorded
        command += ["-append", f"{trace} {args.arith}"] if args.baremetal else [trace, args.arith]
    elif not args.expected:
        parser.error("--expected or --hostsim is required")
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
    if args.hostsim and run.returncode == 2 and "expected one this image has" in out:
        print("pil: skipped: the mission emits no", args.arith, "tables (" + actual[-1] + ")")
        return 77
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
