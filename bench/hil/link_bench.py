#!/usr/bin/python3
"""Round-trip latency and steps per second over the HIL link (docs/protocol.md), per target.

For each target the peer image hil_paper is started as hostsim hil starts it (same emulator command
lines), HELLO is exchanged, then N MEASUREMENT -> COMMAND round trips are timed one by one (stop and
wait, as hostsim hil does). The frames are built here with zlib's CRC-32 and a COBS written from the
paper, independently of srpctl::link. Then the whole `hostsim hil` process on the paper mission is timed
for the same targets (loop, link, SIL comparison and outputs).

  bench/hil/link_bench.py [--root DIR] [--steps N] [--targets host,aarch64,...] [--json FILE]

--json also writes the measurements as JSON (bench/results/write_results.py).
"""
import argparse, json, os, statistics, struct, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "reference", "link"))
from link_frames import Peer, header  # noqa: E402  (the framing, independent of srpctl::link)

def find_targets(root):
    """The HIL targets of the builds under ROOT/build: each build's bin/hil-peer.json (cmake/SrpctlTargets.cmake,
    from its board), by target name: (bin directory, image suffix, emulator argv, wait per HELLO attempt [s])."""
    found = {}
    build = os.path.join(root, "build")
    for d in sorted(os.listdir(build)) if os.path.isdir(build) else []:
        path = os.path.join(build, d, "bin", "hil-peer.json")
        if os.path.exists(path):
            with open(path) as f:
                j = json.load(f)
            found.setdefault(j["target"], (os.path.dirname(path), j["suffix"], j["command"],
                                           j.get("hello_timeout_ms", 10000) / 1e3))
    return found


def bench_link(argv, steps, hello_timeout):
    peer = Peer(argv)
    t0 = time.perf_counter()
    ack = None
    for _ in range(4):  # as hostsim: a board whose UART drops what arrives before it is enabled loses the first
        peer.send(header(1, 1) + bytes([0]))  # HELLO, double
        ack = peer.receive(timeout=hello_timeout)
        if ack is not None:
            break
    boot = time.perf_counter() - t0
    assert ack is not None and ack[1] == 2, "no HELLO_ACK"
    lat = []
    for k in range(steps):
        y = (100.0 * (1 - k / steps), -50.0 * (1 - k / steps))
        m = header(3, k + 2) + struct.pack("<IBB", k, 1, 2) + struct.pack("<dd", *y)
        t = time.perf_counter()
        peer.send(m)
        c = peer.receive()
        lat.append(time.perf_counter() - t)
        assert c[1] == 4 and struct.unpack("<I", c[6:10])[0] == k
    peer.close()
    return boot, lat


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--hostsim-steps", type=int, default=1000)
    ap.add_argument("--targets", default="host,aarch64,riscv64,cortex-m4f,cortex-m7,stm32f405")
    ap.add_argument("--json", metavar="FILE", help="also write the measurements as JSON")
    a = ap.parse_args()
    measured = []
    hostsim = os.path.join(a.root, "build/host/bin/hostsim")
    mission = os.path.join(a.root, "missions/paper.toml")
    print("HIL link, paper mission (4 + 2 states, 2 inputs, 2 outputs; MEASUREMENT 28 B, COMMAND 164 B payloads), double")
    print(f"{'target':<11} {'boot+HELLO':>11} {'median RTT':>11} {'p99 RTT':>9} {'steps/s':>8}   hostsim hil --steps {a.hostsim_steps} (whole process)")
    targets = find_targets(a.root)
    for t in a.targets.split(","):
        if t not in targets:
            print(f"{t:<11} no build names this target (bin/hil-peer.json)")
            measured.append({"target": t, "image": None})
            continue
        bin_dir, suffix, emulator, hello_timeout = targets[t]
        image = os.path.join(bin_dir, "hil_paper" + suffix)
        if not os.path.exists(image):
            print(f"{t:<11} no image {image}")
            measured.append({"target": t, "image": None})
            continue
        boot, lat = bench_link(emulator + [image], a.steps, hello_timeout)
        lat.sort()
        med = statistics.median(lat)
        p99 = lat[int(0.99 * (len(lat) - 1))]
        whole = ""
        row = {"target": t, "image": os.path.relpath(image, a.root), "boot_s": boot, "round_trips": len(lat),
               "round_trip_total_s": sum(lat), "round_trip_median_s": med, "round_trip_p99_s": p99, "hostsim_hil": None}
        measured.append(row)
        if os.path.exists(hostsim):
            with tempfile.TemporaryDirectory() as d:
                t0 = time.perf_counter()
                r = subprocess.run([hostsim, "hil", mission, "--target", t, "--image", image, "--steps", str(a.hostsim_steps),
                                    "--out", d], capture_output=True, text=True)
                wall = time.perf_counter() - t0
                agree = r.stdout.strip().splitlines()[-1] if r.stdout.strip() else r.stderr.strip()
                whole = f"{wall:6.2f} s, {a.hostsim_steps / wall:7.0f} steps/s ({agree})"
                row["hostsim_hil"] = {"steps": a.hostsim_steps, "wall_s": wall, "exit_status": r.returncode,
                                      "last_line": agree}
        print(f"{t:<11} {boot * 1e3:8.1f} ms {med * 1e6:8.0f} us {p99 * 1e6:6.0f} us {len(lat) / sum(lat):8.0f}   {whole}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"mission": "missions/paper.toml", "arithmetic": "double", "steps": a.steps, "targets": measured},
                      f, indent=2)
            f.write("\n")


if __name__ == "__main__":
    sys.exit(main())
