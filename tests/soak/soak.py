#!/usr/bin/env python3
"""The soak test (docs/soak.md): a mission flown for HOURS of mission time in HIL over the host link with
the random link-fault mix, then in SIL, and checked: identical bit for bit, nothing lost, the counters
consistent, memory flat.

  soak.py --hostsim HOSTSIM --peer HIL_IMAGE --mission MISSION.toml --hours H --work DIR
          [--arith double|float|q31] [--link-faults SPEC] [--timeout-ms N] [--attempts N] [--json FILE]

The mission is flown with its horizon set to H hours (a copy of the mission file in DIR with
scenario.horizon replaced; the peer's tables do not depend on the horizon, so the peer built from the
mission flies it). `hostsim hil` flies it with the firmware in the peer process and compares it with SIL
itself (`identical over N steps`); `hostsim run --method own` flies it again in SIL, and the two CSVs must be
byte-identical. While `hostsim hil` runs, VmRSS of hostsim and of the peer is sampled from /proc.

Checks (each failure is printed, naming the check; exit status 1):
  identical      hostsim hil exits 0 with "identical over N steps", N = horizon / sample time + 1, and its CSV
                 is byte-identical to hostsim run's
  lost           no sample lost (host lost_samples 0, peer gap_steps 0) and faults injected
  counters       firmware steps = samples; steps = measurements used + the rejections by reason; the used and
                 invalid flags of the CSV rows add up to measurements_used and flagged_invalid; SIL's firmware
                 counters (hostsim run's metrics.json) equal HIL's; messages sent = 1 (HELLO) + samples +
                 retries; timeouts <= retries <= timeouts + malformed replies; the good frames the host
                 decoded = received + malformed + those still queued at the end (at most --attempts); damaged
                 frames injected into a direction (corrupt, truncate, oversize) are counted by its decoder
  memory         the peer's VmRSS at the end of the flight equals its VmRSS at the start (the firmware has no
                 heap); hostsim's grew by no more than the trace it stores (the rows flown times the bytes of
                 a row, docs/soak.md) plus MEMORY_SLACK_KIB
It prints one JSON summary (also to --json FILE, written atomically): the figures docs/results.md shows.
Exit status: 0 every check passed, 1 a check failed or hostsim failed, 2 bad input (a missing file, a mission
without [scenario] or of no physical plant, hours not positive, or hostsim's exit status 2: a peer of other
tables, a bad --link-faults).
"""
import argparse
import json
import os
import re
import subprocess
import sys
import threading
import time
import tomllib

# The random link-fault mix of tests/hil (hil.<target>.fault.mixed): every kind, both directions.
DEFAULT_FAULTS = "seed=7,corrupt=0.01,truncate=0.01,oversize=0.005,duplicate=0.01,reorder=0.01,drop=0.01,garbage=0.01"
# What hostsim may grow by besides the trace: allocator and stdio buffers (measured: docs/soak.md).
MEMORY_SLACK_KIB = 1024
REJECTIONS = ("flagged_invalid", "not_finite", "out_of_range", "innovation_gate")


def bad_input(message):
    print(f"soak.py: error: {message}", file=sys.stderr)
    sys.exit(2)


def soak_mission(source, hours, work):
    """A copy of the mission file in `work` with scenario.horizon = hours * 3600 s; returns (path, mission)."""
    try:
        with open(source, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        bad_input(f"{source}: {e.strerror}")
    horizon = f"horizon = {hours * 3600.0!r}  # s: soak.py --hours {hours!r}"
    section = re.search(r"^\[scenario\][^\n]*\n", text, re.M)
    if section is None:
        bad_input(f"{source}: no [scenario] section (soak.py sets scenario.horizon)")
    end = re.search(r"^\[", text[section.end():], re.M)
    body_end = section.end() + (end.start() if end else len(text) - section.end())
    body = text[section.end():body_end]
    body, n = re.subn(r"^horizon\s*=[^\n]*$", horizon, body, flags=re.M)
    if n == 0:
        body = horizon + "\n" + body
    text = text[:section.end()] + body + text[body_end:]
    os.makedirs(work, exist_ok=True)
    path = os.path.join(work, os.path.basename(source))
    write_atomically(path, text)
    return path, tomllib.loads(text)


def write_atomically(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def status_kib(pid, key):
    """VmRSS or VmHWM of a process [KiB] from /proc/PID/status; None once it is gone."""
    try:
        with open(f"/proc/{pid}/status", encoding="ascii") as f:
            for line in f:
                if line.startswith(key + ":"):
                    return int(line.split()[1])
    except (FileNotFoundError, ProcessLookupError):
        return None
    return None


def write_calls(pid):
    """syscw of /proc/PID/io: the write(2) calls a process made (the peer writes each reply frame at once)."""
    try:
        with open(f"/proc/{pid}/io", encoding="ascii") as f:
            for line in f:
                if line.startswith("syscw:"):
                    return int(line.split()[1])
    except (FileNotFoundError, ProcessLookupError, PermissionError):
        return None
    return None


def children(pid):
    try:
        with open(f"/proc/{pid}/task/{pid}/children", encoding="ascii") as f:
            return [int(c) for c in f.read().split()]
    except FileNotFoundError:
        return []


class RssSampler(threading.Thread):
    """Samples VmRSS of hostsim and of its peer (its child running `peer`) every `interval` seconds, from the
    peer's second write on (HELLO_ACK and the first COMMAND sent: the flight has started) to its end."""

    def __init__(self, pid, peer, interval):
        super().__init__(daemon=True)
        self.pid, self.peer, self.interval = pid, os.path.realpath(peer), interval
        self.samples = []  # (t [s], hostsim VmRSS, peer VmRSS, peer VmHWM) while the peer runs
        self.done = threading.Event()

    def peer_pid(self):
        for c in children(self.pid):
            try:
                if os.path.realpath(f"/proc/{c}/exe") == self.peer:
                    return c
            except OSError:
                pass
        return None

    def run(self):
        t0 = time.monotonic()
        while not self.done.is_set():
            peer = self.peer_pid()
            writes = write_calls(peer) if peer is not None else None
            if writes is not None and writes >= 2:
                host_rss = status_kib(self.pid, "VmRSS")
                peer_rss = status_kib(peer, "VmRSS")
                peer_hwm = status_kib(peer, "VmHWM")
                if None not in (host_rss, peer_rss, peer_hwm):
                    self.samples.append((time.monotonic() - t0, host_rss, peer_rss, peer_hwm))
            self.done.wait(self.interval)


def run_measured(argv):
    """Runs argv; returns (exit status, stdout + stderr, wall time [s], peak RSS [KiB] from wait4)."""
    t0 = time.monotonic()
    p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    out = p.stdout.read()
    _, status, usage = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    return p.returncode, out, time.monotonic() - t0, usage.ru_maxrss


def csv_rows(path):
    with open(path, encoding="ascii") as f:
        header = f.readline().rstrip("\n").split(",")
        valid, used = header.index("valid"), header.index("used")
        rows = invalid = used_rows = 0
        for line in f:
            cells = line.split(",")
            rows += 1
            invalid += cells[valid] == "0"
            used_rows += cells[used] == "1"
    return rows, invalid, used_rows


def trace_row_bytes(mission):
    """The bytes hostsim stores per trace row (hostsim Trace, simulate.hpp): t, x (n), e (ny), z (n + nd),
    command, u (nu each), y (ny) as doubles; valid, used, rejection, degraded as bytes; saturated as u32.
    A physical plant: n = 2 dimension, ny = nu = nd = dimension (nd 0 without disturbance states)."""
    d = mission["plant"]["dimension"]
    nd = d if mission.get("observer", {}).get("disturbance", False) else 0
    n, nu, ny = 2 * d, d, d
    return 8 * (1 + n + ny + (n + nd) + 2 * nu + ny) + 4 + 4


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hostsim", required=True)
    ap.add_argument("--peer", required=True, help="the mission's HIL peer image (hil_<mission>) for the host")
    ap.add_argument("--mission", required=True)
    ap.add_argument("--hours", type=float, required=True, help="mission time [h]")
    ap.add_argument("--work", required=True)
    ap.add_argument("--arith", default="double")
    ap.add_argument("--link-faults", default=DEFAULT_FAULTS)
    # A failed attempt costs a timeout; a reply later than it is only a retry (stale, dropped).
    ap.add_argument("--timeout-ms", type=int, default=20)
    # About 9 % of attempts fail under the mix (a frame dropped, damaged or held back in either direction):
    # with 4 attempts a sample is lost about once in 15000 (docs/soak.md); with 10, once in ~3e10.
    ap.add_argument("--attempts", type=int, default=10)
    ap.add_argument("--interval", type=float, default=0.1, help="RSS sampling period [s]")
    ap.add_argument("--json", help="also write the summary here")
    a = ap.parse_args()
    if a.hours <= 0:
        bad_input(f"--hours {a.hours}: expected a mission time > 0 h")
    for what, path in (("--hostsim", a.hostsim), ("--peer", a.peer), ("--mission", a.mission)):
        if not os.path.isfile(path):
            bad_input(f"{what}: no file {path}")

    mission_path, mission = soak_mission(a.mission, a.hours, a.work)
    if "dimension" not in mission.get("plant", {}):
        bad_input(f"{a.mission}: plant.dimension: the soak flies physical plants (the trace's size is theirs)")
    sample_time = float(mission["controller"]["sample_time"])
    samples = round(a.hours * 3600.0 / sample_time) + 1  # k = 0 ... N
    hil_dir, sil_dir = os.path.join(a.work, "hil"), os.path.join(a.work, "sil")
    failures = []

    def check(name, ok, what):
        if not ok:
            failures.append(f"{name}: {what}")

    hil_argv = [a.hostsim, "hil", mission_path, "--target", "host", "--image", a.peer, "--arith", a.arith,
                "--timeout-ms", str(a.timeout_ms), "--attempts", str(a.attempts), "--link-faults", a.link_faults,
                "--out", hil_dir]
    t0 = time.monotonic()
    p = subprocess.Popen(hil_argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    sampler = RssSampler(p.pid, a.peer, a.interval)
    sampler.start()
    hil_out = p.stdout.read()
    _, status, hil_usage = os.wait4(p.pid, 0)
    hil_wall = time.monotonic() - t0
    sampler.done.set()
    sampler.join()
    hil_rc = os.waitstatus_to_exitcode(status)
    sys.stderr.write(hil_out)
    if hil_rc != 0:
        print(f"soak.py: hostsim hil exited {hil_rc}", file=sys.stderr)
        sys.exit(2 if hil_rc == 2 else 1)  # hostsim's bad input (a peer of other tables, ...) is the soak's
    check("identical", f"identical over {samples} steps" in hil_out,
          f"hostsim hil did not print 'identical over {samples} steps'")

    sil_rc, sil_out, sil_wall, sil_maxrss = run_measured(
        [a.hostsim, "run", mission_path, "--method", "own", "--arith", a.arith, "--out", sil_dir])
    if sil_rc != 0:
        sys.stderr.write(sil_out)
        print(f"soak.py: hostsim run exited {sil_rc}", file=sys.stderr)
        sys.exit(2 if sil_rc == 2 else 1)
    with open(os.path.join(hil_dir, "metrics.json"), encoding="utf-8") as f:
        hil_metrics = json.load(f)
    with open(os.path.join(sil_dir, "metrics.json"), encoding="utf-8") as f:
        sil_metrics = json.load(f)
    method = next(k for k in hil_metrics if k not in ("link", "sil"))
    csv_name = method + ".csv"
    with open(os.path.join(hil_dir, csv_name), "rb") as f:
        hil_csv = f.read()
    with open(os.path.join(sil_dir, csv_name), "rb") as f:
        check("identical", f.read() == hil_csv, f"the CSVs of hostsim hil and hostsim run ({csv_name}) differ")
    check("identical", hil_metrics["sil"] == "identical", f"metrics.json sil: {hil_metrics['sil']}")

    link = hil_metrics["link"]
    host, peer, fw, injected = link["host"], link["peer"], link["firmware"], link["injected"]
    kinds = [k for k in injected["tx"]]
    injected_total = sum(injected[d][k] for d in ("tx", "rx") for k in kinds)
    check("lost", host["lost_samples"] == 0, f"{host['lost_samples']} samples lost")
    check("lost", peer["gap_steps"] == 0, f"the peer stepped {peer['gap_steps']} samples without a measurement")
    check("lost", injected_total > 0, "no fault injected")

    rows, invalid_rows, used_rows = csv_rows(os.path.join(hil_dir, csv_name))
    check("counters", fw["steps"] == samples == rows,
          f"firmware steps {fw['steps']}, samples {samples}, CSV rows {rows}: expected equal")
    rejected = sum(fw[r] for r in REJECTIONS)
    check("counters", fw["measurements_used"] + rejected == fw["steps"],
          f"measurements_used {fw['measurements_used']} + rejected {rejected} != steps {fw['steps']}")
    check("counters", used_rows == fw["measurements_used"],
          f"CSV rows used {used_rows}, firmware measurements_used {fw['measurements_used']}")
    check("counters", invalid_rows == fw["flagged_invalid"],
          f"CSV rows invalid {invalid_rows}, firmware flagged_invalid {fw['flagged_invalid']}")
    sil_fw = sil_metrics[method]["firmware"]
    hil_fw = {"measurements_used": fw["measurements_used"], "rejected": rejected,
              "saturated_steps": fw["saturated_steps"]}
    check("counters", sil_fw == hil_fw, f"SIL firmware counters {sil_fw}, HIL {hil_fw}")
    check("counters", host["sent"] == 2 + samples + host["retries"],
          f"sent {host['sent']} != 1 HELLO + {samples} samples + 1 BOARD_STATUS + {host['retries']} retries")
    check("counters", host["timeouts"] <= host["retries"] <= host["timeouts"] + host["malformed"],
          f"retries {host['retries']} outside timeouts {host['timeouts']} + malformed {host['malformed']}")
    queued = host["frames"] - host["received"] - host["malformed"]  # decoded, still queued when the flight ended
    check("counters", 0 <= queued <= a.attempts,
          f"host frames {host['frames']} != received {host['received']} + malformed {host['malformed']} + at most "
          f"{a.attempts} queued at the end")
    detected = {}
    for direction, decoder in (("tx", peer), ("rx", host)):
        damaged = sum(injected[direction][k] for k in ("corrupt", "truncate", "oversize"))
        detected[direction] = decoder["crc_errors"] + decoder["truncated"] + decoder["oversized"]
        check("counters", damaged == 0 or detected[direction] > 0,
              f"{damaged} damaged frames injected ({direction}), none detected")

    run = [s for s in sampler.samples]
    check("memory", len(run) >= 2, f"{len(run)} RSS samples while the peer ran: the flight was too short to sample")
    memory = {}
    if len(run) >= 2:
        (_, host_start, peer_start, _), (_, host_end, peer_end, peer_hwm) = run[0], run[-1]
        trace_kib = samples * trace_row_bytes(mission) / 1024.0
        memory = {
            "hostsim_rss_start_kib": host_start, "hostsim_rss_end_kib": host_end,
            "hostsim_trace_kib": round(trace_kib), "hostsim_peak_rss_kib": hil_usage.ru_maxrss,
            "peer_rss_start_kib": peer_start, "peer_rss_end_kib": peer_end, "peer_hwm_kib": peer_hwm,
            "sil_peak_rss_kib": sil_maxrss, "rss_samples": len(run),
        }
        check("memory", peer_end == peer_start and peer_hwm == peer_start,
              f"the peer's VmRSS went from {peer_start} to {peer_end} KiB (peak {peer_hwm})")
        check("memory", host_end - host_start <= trace_kib + MEMORY_SLACK_KIB,
              f"hostsim's VmRSS grew by {host_end - host_start} KiB, beyond its trace's {trace_kib:.0f} KiB "
              f"+ {MEMORY_SLACK_KIB} KiB")

    summary = {
        "mission": mission["mission"]["name"], "hours": a.hours, "samples": samples, "arith": a.arith,
        "method": method, "link_faults": a.link_faults, "timeout_ms": a.timeout_ms, "attempts": a.attempts,
        "identical": not any(f.startswith("identical") for f in failures),
        "injected": {d: injected[d] for d in ("tx", "rx")}, "injected_total": injected_total,
        "detected_damaged_frames": detected, "survived": injected_total if not failures else None,
        "host": host, "peer": peer, "firmware": fw, "memory": memory,
        "hil_wall_s": round(hil_wall, 1), "sil_wall_s": round(sil_wall, 1),
        "checks_failed": failures,
    }
    text = json.dumps(summary, indent=2) + "\n"
    print(text, end="")
    if a.json:
        write_atomically(a.json, text)
    for f in failures:
        print(f"soak.py: FAILED {f}", file=sys.stderr)
    if failures:
        return 1
    print(f"soak.py: passed: {samples} samples ({a.hours:g} h of mission time), {injected_total} faults injected "
          f"and survived, hostsim VmRSS {memory['hostsim_rss_start_kib']} -> {memory['hostsim_rss_end_kib']} KiB "
          f"(trace {memory['hostsim_trace_kib']} KiB), peer {memory['peer_rss_start_kib']} -> "
          f"{memory['peer_rss_end_kib']} KiB", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
