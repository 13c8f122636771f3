#!/usr/bin/python3
"""Round-trip latency per transport of `hostsim hil --peer` and the highest sample rate each sustains.

Transports: pipe (exec: the host peer), pty (a socat pseudo-terminal pair with the host peer: serial:), TCP
loopback (socat TCP-LISTEN with the host peer: tcp:), QEMU pty (-serial pty, the Cortex-M4F image on
mps2-an386: serial:) and QEMU socket (-chardev socket,server=on,nodelay=on: tcp:); the helpers are
tests/hil/peer_link_test.py's. For each: `hostsim hil missions/paper.toml` in lock-step over N samples, the
round trip's median, p99 and max from metrics.json link.timing; then `--realtime --period-ms P` over N
samples for P on a ladder from the first period above the lock-step p99 upwards, until one has no
overrun (a miss after the first 10 samples, the start-up grace period): the highest rate sustained (1/P).
A period is abandoned at its first overrun (--max-overruns 1: hostsim halts), so only the sustained one
runs all N samples. The real-time tries run under SCHED_FIFO (chrt -f 20) where the machine allows it.

  bench/hil/transport_bench.py [--root DIR] [--samples N] [--qemu-samples N] [--transports pipe,pty,...]
                               [--json FILE]
"""
import argparse, json, os, subprocess, sys, tempfile
from types import SimpleNamespace

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "hil"))
import peer_link_test as links  # noqa: E402  (socat and QEMU helpers)

LADDER_MS = [0.2, 0.5, 1, 2, 5, 10, 20, 50]
GRACE = 10  # start-up samples whose misses are not overruns (docs/hil.md)


def fifo_prefix():
    """chrt -f 20 where the machine allows it (a real-time rig runs so, docs/hil.md): the real-time tries then
    measure the link and the peer rather than the other processes of a shared machine. Else nothing."""
    ok = subprocess.run(["chrt", "-f", "1", "true"], capture_output=True).returncode == 0
    return ["chrt", "-f", "20"] if ok else []


def fly(hostsim, mission, address, samples, extra, out, prefix=()):
    r = subprocess.run(list(prefix) + [hostsim, "hil", mission, "--peer", address, "--steps", str(samples), "--hello-timeout-ms",
                        "3000", "--out", out] + extra, capture_output=True, text=True)
    try:
        with open(os.path.join(out, "metrics.json")) as f:
            m = json.load(f)
    except (OSError, ValueError):
        return r.returncode, None
    timing = m["link"]["timing"]
    timing["halted_at"] = m.get("samples_flown") if "error" in m else None  # halted: not flown to the end
    return r.returncode, timing


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
    ap.add_argument("--samples", type=int, default=10000)
    ap.add_argument("--qemu-samples", type=int, default=10000)
    ap.add_argument("--transports", default="pipe,pty,tcp,qemu-pty,qemu-socket")
    ap.add_argument("--json", metavar="FILE")
    a = ap.parse_args()
    hostsim = os.path.join(a.root, "build/host/bin/hostsim")
    mission = os.path.join(a.root, "missions/paper.toml")
    peer = os.path.join(a.root, "build/host/bin/hil_paper")
    env = SimpleNamespace(qemu_image=os.path.join(a.root, "build/cortex-m4f/bin/hil_paper.elf"))
    rows = []
    prefix = fifo_prefix()
    print("hostsim hil --peer, paper mission (206 B an exchange), double", flush=True)
    print(f"{'transport':<12} {'samples':>7} {'median':>10} {'p99':>10} {'max':>10}   highest rate, no overrun")
    for t in a.transports.split(","):
        qemu = t.startswith("qemu")
        samples = a.qemu_samples if qemu else a.samples
        if not os.path.exists(env.qemu_image if qemu else peer):
            print(f"{t:<12} no image")
            rows.append({"transport": t, "image": None})
            continue
        with tempfile.TemporaryDirectory() as work:
            def start():
                if t == "pipe":
                    return None, "exec:" + peer
                if t in ("pty", "tcp"):
                    return (links.socat_pty if t == "pty" else links.socat_tcp)(env, work, [peer])
                return (links.qemu_pty if t == "qemu-pty" else links.qemu_socket)(env, work)

            helper, address = start()
            try:
                rc, timing = fly(hostsim, mission, address, samples, [], os.path.join(work, "lock"))
            finally:
                if helper is not None:
                    helper.kill()
            if rc != 0 or timing is None:
                print(f"{t:<12} hostsim hil exited {rc}")
                rows.append({"transport": t, "exit_status": rc})
                continue
            rt = timing["round_trip_s"]
            row = {"transport": t, "samples": samples, "round_trip_median_s": rt["median"],
                   "round_trip_p99_s": rt["p99"], "round_trip_max_s": rt["max"], "sustained": None, "tried": []}
            for period in [p for p in LADDER_MS if p * 1e-3 > rt["p99"]]:
                helper, address = start()
                try:
                    rc, timing = fly(hostsim, mission, address, samples, ["--realtime", "--period-ms", str(period), "--grace-samples", str(GRACE),
                                      "--max-overruns", "1"],
                                     os.path.join(work, f"rt-{period}"), prefix)
                finally:
                    if helper is not None:
                        helper.kill()
                halted = timing["halted_at"] if timing else None
                row["tried"].append({"period_ms": period, "exit_status": rc, "halted_at_sample": halted,
                                     "overruns": timing["overruns"] if timing else None,
                                     "grace_misses": timing["grace_misses"] if timing else None})
                if timing and halted is None and timing["overruns"] == 0:
                    row["sustained"] = {"period_ms": period, "rate_hz": 1e3 / period,
                                        "response_p99_s": timing["response_s"]["p99"],
                                        "response_max_s": timing["response_s"]["max"]}
                    break
        rows.append(row)
        s = row["sustained"]
        best = f"{s['rate_hz']:.0f} Hz (period {s['period_ms']} ms)" if s else "none on the ladder"
        print(f"{t:<12} {samples:>7} {rt['median'] * 1e6:8.0f} us {rt['p99'] * 1e6:8.0f} us "
              f"{rt['max'] * 1e6:8.0f} us   {best}", flush=True)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"mission": "missions/paper.toml", "samples": a.samples, "qemu_samples": a.qemu_samples,
                       "grace_samples": GRACE, "ladder_ms": LADDER_MS,
                       "scheduling": " ".join(prefix) if prefix else "SCHED_OTHER", "transports": rows}, f, indent=2)
            f.write("\n")


if __name__ == "__main__":
    sys.exit(main())
