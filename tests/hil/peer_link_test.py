#!/usr/bin/python3
"""hostsim hil over the links of --peer (docs/hil.md): serial lines and TCP, without hardware.

  peer_link_test.py CASE --hostsim H --mission M --work DIR [--peer-image IMG] [--qemu-image ELF]
                    [--arith A] [--steps N] [--faults SPEC]

A serial line is a pseudo-terminal pair made by socat (Debian's package) with the host peer on the other
side (`socat PTY,link=... EXEC:peer`), or QEMU's `-serial pty` with the bare-metal image; TCP is socat's
TCP-LISTEN with the host peer or QEMU's `-chardev socket` server. CASEs:

  fly-pty, fly-tcp          lock-step, identical to SIL (cmp with hostsim run's CSV), with --faults
  qemu-pty, qemu-socket     a bare-metal board's image on its QEMU machine, identical to SIL
  realtime                  --realtime at the mission's rate: no deadline misses, latency statistics sane
  overruns                  --realtime with a deadline the peer cannot meet: grace period, halt after 5
  board-clock               --board-clock, the peer image on its build's emulator (bin/hil-peer.json): the board's
                            timer releases the samples at the period, identical to SIL, the board's figures sane
  board-overruns            --board-clock at a 1 us period: every measurement late, the steps overrun, counted
                            and reported, identical to SIL with the late ones withheld; the halt after 5
  board-faults              --board-clock through a dropped MEASUREMENT and a dropped TIMED_COMMAND: the board steps
                            without the one, the host holds the last command for the other, the flight goes on
  no-device, busy, refused, peer-killed, unplugged
                            exit 1 within a bounded time, a clear message, the outputs complete files
"""
import argparse, fcntl, json, os, re, signal, socket, subprocess, sys, tempfile, termios, time


def peer_build(image):
    """The image's build's bin/hil-peer.json."""
    with open(os.path.join(os.path.dirname(image), "hil-peer.json")) as f:
        return json.load(f)


def qemu_machine(image):
    """The emulator command of the image's build (the board's machine) up to its link's character device, which
    these cases put on a pty or a socket instead of stdio."""
    command = peer_build(image)["command"]
    return command[:command.index("-chardev")]


def fail(what):
    print("FAIL " + what)
    sys.exit(1)


def wait_for(predicate, seconds, what):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.01)
    fail("timed out waiting for " + what)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


STARTED = []  # every helper started, ended by main's finally whatever failed


class Background:
    """A helper process (socat, QEMU) in its own process group, ended with it."""

    def __init__(self, argv, err):
        STARTED.append(self)
        self.err = err  # stdout too: QEMU names its pty there
        with open(err, "w") as f:
            self.p = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=f, stderr=subprocess.STDOUT,
                                      start_new_session=True)

    def stderr(self):
        with open(self.err) as f:
            return f.read()

    def kill(self):
        if self.p.poll() is None:
            os.killpg(self.p.pid, signal.SIGKILL)
        self.p.wait()


def socat_pty(a, work, peer_argv):
    link = os.path.join(work, "pty")
    helper = Background(["socat", "-d", "-d", f"PTY,link={link},raw,echo=0",
                         "EXEC:" + " ".join(peer_argv)], os.path.join(work, "socat.err"))
    wait_for(lambda: os.path.exists(link), 10, "socat's pty")
    return helper, "serial:" + link + ",115200"


def socat_tcp(a, work, peer_argv):
    helper = Background(["socat", "-d", "-d", "TCP-LISTEN:0,bind=127.0.0.1", "EXEC:" + " ".join(peer_argv)],
                        os.path.join(work, "socat.err"))
    port = wait_for(lambda: re.search(r"listening on AF=2 127\.0\.0\.1:(\d+)", helper.stderr()), 10, "socat's port")
    return helper, "tcp:127.0.0.1:" + port.group(1)


def qemu_pty(a, work):
    helper = Background(qemu_machine(a.qemu_image) + ["-serial", "pty", "-kernel", a.qemu_image],
                        os.path.join(work, "qemu.err"))
    dev = wait_for(lambda: re.search(r"char device redirected to (/dev/pts/\d+)", helper.stderr()), 20, "QEMU's pty")
    return helper, "serial:" + dev.group(1)


def qemu_socket(a, work):
    port = free_port()
    helper = Background(qemu_machine(a.qemu_image) + ["-chardev", f"socket,id=link,host=127.0.0.1,port={port},server=on,wait=off,nodelay=on",
                                    "-serial", "chardev:link", "-kernel", a.qemu_image], os.path.join(work, "qemu.err"))

    # QEMU listens before it boots; hostsim's connect is not retried, so wait until the port answers (a probe
    # connection that QEMU drops, listening again).
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
            break
        except OSError:
            time.sleep(0.05)
    time.sleep(0.2)
    return helper, f"tcp:127.0.0.1:{port}"


def hostsim(a, args, timeout=120):
    t0 = time.monotonic()
    r = subprocess.run([a.hostsim] + args, capture_output=True, text=True, timeout=timeout)
    print(f"$ hostsim {' '.join(args)}\n{r.stdout}{r.stderr}(exit {r.returncode}, {time.monotonic() - t0:.2f} s)")
    return r, time.monotonic() - t0


def steps_args(a):
    return ["--max-steps", str(a.steps)] if a.steps else []  # at most: the whole horizon when shorter


def sil_csv(a, work):
    r, _ = hostsim(a, ["run", a.mission, "--method", "own", "--arith", a.arith] + steps_args(a) +
                   ["--out", os.path.join(work, "run")])
    if r.returncode != 0:
        fail("hostsim run failed")
    (name,) = [n for n in os.listdir(os.path.join(work, "run")) if n.endswith(".csv")]
    with open(os.path.join(work, "run", name)) as f:
        return name, f.read()


def fly(a, work, address, extra=()):
    r, took = hostsim(a, ["hil", a.mission, "--peer", address, "--arith", a.arith] + steps_args(a) + list(extra) +
                      ["--out", os.path.join(work, "hil")])
    return r, took


def identical(a, work, address, extra=()):
    name, sil = sil_csv(a, work)
    r, _ = fly(a, work, address, extra)
    if r.returncode != 0 or not re.search(r"identical over \d+ steps", r.stdout):
        fail(f"hostsim hil --peer {address}: not identical to SIL")
    with open(os.path.join(work, "hil", name)) as f:
        if f.read() != sil:
            fail("the CSVs of hostsim run and hostsim hil differ")
    print(f"ok   {address}: identical to SIL, {name} byte-identical")
    return json.load(open(os.path.join(work, "hil", "metrics.json")))


def check_distribution(d, count, what):
    keys = ("min", "median", "p90", "p99", "max", "mean")
    if d.get("count") != count or any(k not in d for k in keys):
        fail(f"{what}: expected {count} values and {keys}: {d}")
    if not (0 <= d["min"] <= d["median"] <= d["p90"] <= d["p99"] <= d["max"] and d["min"] <= d["mean"] <= d["max"]):
        fail(f"{what}: percentiles out of order: {d}")
    if sum(b[2] for b in d["histogram"]) != count or any(not (lo < hi) for lo, hi, _ in d["histogram"]):
        fail(f"{what}: the histogram does not hold the {count} values: {d['histogram']}")
    print(f"ok   {what}: {count} values, median {d['median'] * 1e6:.0f} us, p99 {d['p99'] * 1e6:.0f} us, "
          f"max {d['max'] * 1e6:.0f} us")


def expect_failure(a, work, r, took, message, bound_s, sil=None):
    if r.returncode != 1:
        fail(f"expected exit 1, got {r.returncode}")
    if not re.search(message, r.stderr):
        fail(f"the message does not match {message!r}")
    if took > bound_s:
        fail(f"took {took:.1f} s, more than {bound_s} s")
    out = os.path.join(work, "hil")
    if os.path.exists(os.path.join(out, "metrics.json")):
        m = json.load(open(os.path.join(out, "metrics.json")))  # a complete JSON document
        (name,) = [n for n in os.listdir(out) if n.endswith(".csv")]
        rows = open(os.path.join(out, name)).read()
        if sil is not None:
            lines, sil_lines = rows.splitlines(True), sil[1].splitlines(True)
            flown = m["samples_flown"]
            if len(lines) - flown < 1 or lines != sil_lines[:len(lines)] or "error" not in m:
                fail(f"the outputs are not the {flown} samples flown as SIL flew them")
            print(f"ok   outputs written: {flown} samples, a prefix of SIL's CSV; metrics.json with the error")
    print(f"ok   exit 1 in {took:.2f} s: {message}")


def board_clock(a, work):
    build = peer_build(a.peer_image)
    address = "exec:" + " ".join(build["command"] + [a.peer_image])
    hello = ["--hello-timeout-ms", str(build["hello_timeout_ms"])]
    # The emulator's clock against the board's belief (hil-peer.json): QEMU's netduinoplus2 counts SysTick at
    # 168 MHz while the board on its fall-back believes 16 MHz (docs/porting.md); 1 on silicon and elsewhere.
    scale = build.get("emulator_clock_scale", 1.0)
    name, sil = sil_csv(a, work)
    if a.case == "board-clock":
        extra = ["--board-clock"] + (["--period-ms", str(a.period_ms)] if a.period_ms else [])
        r, _ = fly(a, work, address, extra + hello)
        m = json.load(open(os.path.join(work, "hil", "metrics.json")))
        t = m["link"]["timing"]
        n = t["step_s"]["count"]
        period = t["period_s"]
        if t["mode"] != "board-clock" or (a.period_ms and abs(period - a.period_ms * 1e-3) > 1e-12):
            fail(f"board clock: mode or period: {t}")
        # A shared, loaded machine can stall the host for longer than a period (make test runs in parallel): the
        # measurement is then after its release and the board steps without it; SIL's firmware is then given none
        # either, and the run is identical all the same.
        missed = t["board_missed"]
        same = open(os.path.join(work, "hil", name)).read() == sil
        if r.returncode != 0 or not re.search(r"identical over \d+ steps", r.stdout) or m["sil"] != "identical":
            fail(f"board clock: not identical to SIL (exit {r.returncode}, {missed} measurements missed): {m['sil']}")
        if missed == 0 and not same:
            fail("board clock: every measurement in time, and the CSV differs from hostsim run's")
        for key in ("step_s", "board_lateness_s", "round_trip_s"):
            check_distribution(t[key], n, key)
        check_distribution(t["interval_s"], n - 1, "interval_s")
        if t["board_overruns"] != 0 or t["step_s"]["max"] >= period or m["link"]["board"]["timer_overruns"] != 0:
            fail(f"board clock: a step overran its period of {period} s: {t}")
        # The board keeps its time: the host receives a command a period apart (of the board's time, which the
        # emulator may run at another rate), within 20 % at the median.
        expected = period / scale
        if abs(t["interval_s"]["median"] - expected) > 0.2 * expected:
            fail(f"board clock: commands {t['interval_s']['median']} s apart at the median, the board's period "
                 f"{period} s is {expected} s here")
        print(f"ok   board clock: {n} releases {t['interval_s']['median'] * 1e3:.2f} ms apart at the median "
              f"(period {period * 1e3:g} ms, {expected * 1e3:.2f} ms of this emulator's time), step max "
              f"{t['step_s']['max'] * 1e6:.0f} us, identical to SIL" +
              (f", {missed} measurements late (a host stall) withheld in SIL too" if missed else ""))
        return
    if a.case == "board-faults":
        r, _ = fly(a, work, address, ["--board-clock", "--period-ms", str(a.period_ms or 20), "--timeout-ms", "50",
                                      "--link-faults", "drop@5,rx.drop@10"] + hello)
        m = json.load(open(os.path.join(work, "hil", "metrics.json")))
        t, host = m["link"]["timing"], m["link"]["host"]
        rows = open(os.path.join(work, "hil", name)).read().splitlines()
        held = "not compared: with the board's clock, the thrusters held the last command for 1 lost commands"
        if r.returncode != 0 or held not in m["sil"] or len(rows) != a.steps + 1:
            fail(f"board faults: expected exit 0, all {a.steps} samples, SIL not compared: exit {r.returncode}, "
                 f"{m['sil']}")
        if host["lost_samples"] != 1 or t["first_missed"] != 5 or t["board_missed"] < 1:
            fail(f"board faults: expected the command of sample 10 lost and sample 5 stepped without its "
                 f"measurement first: {host}, {t}")
        print(f"ok   a dropped measurement (sample 5) and a dropped command (sample 10): {t['board_missed']} "
              f"steps without a measurement, 1 command held, {a.steps} samples flown")
        return
    # A period of 1 us, shorter than any exchange: every step ends after the next release, and the measurements
    # come after their release too, unless the host answers faster than the peer gets back to its link (an emulated
    # peer may be that slow); the two dropped ones (samples 3 and 7) are missed for certain. The board propagates
    # without them, and so does SIL's firmware, given none at the same samples: identical all the same.
    r, _ = fly(a, work, address, ["--board-clock", "--period-ms", "0.001", "--link-faults", "drop@3,drop@7"] + hello)
    m = json.load(open(os.path.join(work, "hil", "metrics.json")))
    t = m["link"]["timing"]
    n = t["step_s"]["count"]
    if r.returncode != 0 or m["sil"] != "identical" or "withheld from SIL's firmware as from the board's" not in r.stdout:
        fail(f"board overruns: expected exit 0, identical to SIL with the late measurements withheld: "
             f"exit {r.returncode}, {m['sil']}")
    if not (2 <= t["board_missed"] <= n and 1 <= t["first_missed"] <= 3 and 1 <= t["board_overruns"] <= n):
        fail(f"board overruns: expected late measurements and overruns among the {n} samples: {t}")
    if m["link"]["board"]["timer_overruns"] < t["board_overruns"]:
        fail(f"board overruns: the board counted fewer timer overruns than its session: {m['link']['board']}")
    print(f"ok   1 us period: {t['board_missed']} of {n} measurements late, {t['board_overruns']} overruns, "
          f"counted and reported; identical to SIL with those measurements withheld")
    r, took = fly(a, work, address, ["--board-clock", "--period-ms", "0.001", "--grace-samples", "2",
                                     "--max-overruns", "5"] + hello)
    expect_failure(a, work, r, took, r"link: halted after 5 board overruns \(--max-overruns 5\): the board's step of "
                   r"sample \d+ ended after the next release", 30)
    m = json.load(open(os.path.join(work, "hil", "metrics.json")))
    t = m["link"]["timing"]
    if t["overruns"] != 5 or t["grace_overruns"] > 2 or m["samples_flown"] < 5:
        fail(f"expected 5 overruns after at most 2 in the grace period: {t}")
    print(f"ok   halted after 5 overruns ({t['grace_overruns']} in the grace period), {m['samples_flown']} samples "
          "written")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--hostsim", required=True)
    ap.add_argument("--mission", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--peer-image")
    ap.add_argument("--qemu-image")
    ap.add_argument("--arith", default="double")
    ap.add_argument("--steps", type=int, default=0)
    ap.add_argument("--faults", default="")
    ap.add_argument("--period-ms", type=float, default=0.0)
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    work = tempfile.mkdtemp(dir=a.work)
    faults = ["--timeout-ms", "100", "--link-faults", a.faults] if a.faults else []
    try:
        if a.case in ("fly-pty", "fly-tcp"):
            helper, address = (socat_pty if a.case == "fly-pty" else socat_tcp)(a, work, [a.peer_image])
            m = identical(a, work, address, faults)
            if a.faults and m["link"]["host"]["retries"] == 0:
                fail("the link faults cost no retry: were they injected?")
            check_distribution(m["link"]["timing"]["round_trip_s"], m["link"]["timing"]["round_trip_s"]["count"],
                               "round trip")
        elif a.case in ("qemu-pty", "qemu-socket"):
            helper, address = (qemu_pty if a.case == "qemu-pty" else qemu_socket)(a, work)
            # QEMU drops what the UART gets before the firmware enables it: HELLO is retried (short timeouts).
            # 500 ms a reply: above the emulator's p99 round trip (bench/hil), a late reply is only a retry.
            timeouts = ["--hello-timeout-ms", "2000", "--timeout-ms", "500"]
            identical(a, work, address, timeouts + (["--link-faults", a.faults] if a.faults else []))
        elif a.case == "realtime":
            # At the mission's rate, its sample time the deadline. A shared, loaded machine can stall the host
            # longer than a sample (make test runs in parallel): such a miss is reported, the run then differs
            # from SIL by the held command (exit 1); without one it is identical. Either way the statistics hold
            # every sample: answered ones in the distributions, the others counted as misses.
            name, sil = sil_csv(a, work)
            r, _ = fly(a, work, "exec:" + a.peer_image, ["--realtime"])
            m = json.load(open(os.path.join(work, "hil", "metrics.json")))
            t = m["link"]["timing"]
            misses = t["deadline_misses"]
            same = open(os.path.join(work, "hil", name)).read() == sil
            if t["mode"] != "realtime" or t["overruns"] != misses or t["period_s"] != 0.1 or t["deadline_s"] != 0.1:
                fail(f"realtime: mode, period, deadline or counters: {t}")
            if (misses == 0) != (r.returncode == 0 and same):
                fail(f"realtime: {misses} deadline misses, exit {r.returncode}, CSV identical to SIL: {same}")
            n = a.steps
            check_distribution(t["round_trip_s"], n - misses, "round_trip_s")
            check_distribution(t["response_s"], n - misses, "response_s")
            check_distribution(t["release_lateness_s"], n, "release_lateness_s")
            if t["response_s"]["max"] > t["deadline_s"]:
                fail("realtime: a response above the deadline was taken")
            if t["exchange_bytes"] != t["measurement_bytes"] + t["command_bytes"] or t["lowest_baud"] <= 0:
                fail(f"realtime: bytes per exchange or lowest baud: {t}")
            print(f"ok   realtime: {misses} deadline misses" + (", identical to SIL" if misses == 0 else
                                                                " (a host stall), the run differs from SIL"))
        elif a.case == "overruns":
            sil = sil_csv(a, work)
            r, took = fly(a, work, "exec:" + a.peer_image,
                          ["--realtime", "--deadline-ms", "0.001", "--grace-samples", "3", "--max-overruns", "5"])
            expect_failure(a, work, r, took, r"link: halted after 5 overruns \(--max-overruns 5\): no command within "
                           r"the deadline of 0\.001 ms at sample 7", 10 + a.steps * 0.2)
            m = json.load(open(os.path.join(work, "hil", "metrics.json")))
            t = m["link"]["timing"]
            if (t["deadline_misses"], t["grace_misses"], t["overruns"], m["samples_flown"]) != (8, 3, 5, 7):
                fail(f"expected 8 misses (3 in the grace period, 5 overruns) and 7 samples flown: {t}")
            lines = open(os.path.join(work, "hil", sil[0])).read().splitlines()
            if len(lines) != len(sil[1].splitlines()[:len(lines)]) or lines[0] != sil[1].splitlines()[0]:
                fail("the CSV of the samples flown is no complete CSV")
            print("ok   8 misses: 3 in the grace period, then 5 overruns and the halt; 7 samples written")
        elif a.case in ("board-clock", "board-overruns", "board-faults"):
            board_clock(a, work)
        elif a.case == "no-device":
            r, took = fly(a, work, "serial:" + os.path.join(work, "ttyUSB9"))
            expect_failure(a, work, r, took, r"link: serial:.*ttyUSB9: no such device", 5)
        elif a.case == "busy":
            master, slave = os.openpty()
            name = os.ttyname(slave)
            fcntl.flock(slave, fcntl.LOCK_EX | fcntl.LOCK_NB)  # as a second hostsim would hold it
            fcntl.ioctl(slave, termios.TIOCEXCL)
            r, took = fly(a, work, "serial:" + name)
            expect_failure(a, work, r, took, r"link: serial:/dev/pts/\d+: the port is busy", 5)
        elif a.case == "refused":
            r, took = fly(a, work, f"tcp:127.0.0.1:{free_port()}")
            expect_failure(a, work, r, took, r"link: tcp:127\.0\.0\.1:\d+: cannot connect: Connection refused", 5)
        elif a.case in ("peer-killed", "unplugged"):
            # A real-time run (0.1 s samples; a 10 s deadline, so that a stall of a loaded machine is no miss and
            # the samples flown are SIL's), ended after about 1 s: the peer killed behind TCP, or the pty's
            # other side (socat, the "adapter") killed under the serial line.
            sil = sil_csv(a, work)
            make = socat_tcp if a.case == "peer-killed" else socat_pty
            helper, address = make(a, work, [a.peer_image])
            p = subprocess.Popen([a.hostsim, "hil", a.mission, "--peer", address, "--arith", a.arith, "--realtime",
                                  "--deadline-ms", "10000"] +
                                 steps_args(a) + ["--out", os.path.join(work, "hil")],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            time.sleep(1.0)
            t0 = time.monotonic()
            if a.case == "peer-killed":
                peers = subprocess.run(["pgrep", "-s", str(helper.p.pid), "-f", a.peer_image], capture_output=True,
                                       text=True).stdout.split()
                if not peers:
                    fail("no peer under socat")
                for pid in peers:
                    os.kill(int(pid), signal.SIGKILL)
            else:
                helper.kill()
            out, err = p.communicate(timeout=30)
            print(f"{out}{err}(exit {p.returncode})")
            r = subprocess.CompletedProcess(p.args, p.returncode, out, err)
            # Killed, the peer's end closes (EOF) or, with a MEASUREMENT still unread in its socket, resets (RST):
            # both are the peer gone.
            message = (r"link: the peer \(tcp:127\.0\.0\.1:\d+\) (closed the connection|lost the connection "
                       r"\(Connection reset by peer\))" if a.case == "peer-killed"
                       else r"link: the peer \(serial:.*\) hung up \(.*\): the other end closed the line or the "
                       r"adapter was unplugged")
            expect_failure(a, work, r, time.monotonic() - t0, message, 5, sil)
            if not os.path.exists(os.path.join(work, "hil", "metrics.json")):
                fail("no outputs of the samples flown")
        else:
            fail("unknown case " + a.case)
    finally:
        for started in STARTED:
            started.kill()
    return 0


if __name__ == "__main__":
    sys.exit(main())
