#!/usr/bin/python3
"""The peer's message rules (docs/protocol.md "Sequence numbers"), driven directly over its stdin/stdout
with frames built here (zlib's CRC-32, COBS from Cheshire & Baker), independently of srpctl::link:
ERROR before HELLO, ERROR for another version and for a wrong NY, HELLO_ACK (the tables' sha256, dimensions), a
repeated MEASUREMENT answered with the same bytes without a second step, a stale one dropped, a gap in k
stepped without measurements, RESET, a repeated HELLO that does not reset; a board-clocked session (HELLO with a
period): no release before the first MEASUREMENT, then one a period apart whether the measurement came or not, a
late one dropped, a repeat dropped, RESET stopping the clock.

  peer_protocol_test.py PEER SHA256
"""
import hashlib, os, struct, sys, time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "reference", "link"))
import link_frames  # noqa: E402  (the framing, independent of srpctl::link)


class Peer(link_frames.Peer):
    def send(self, t, seq, body=b"", version=1):
        super().send(link_frames.header(t, seq, version) + body)

    def receive(self, timeout=5.0):
        return super().receive(timeout)


def measurement(k, valid, y):
    return struct.pack("<IBB", k, 1 if valid else 0, len(y)) + b"".join(struct.pack("<d", v) for v in y)


def command(p):
    assert p[1] == 4, f"expected COMMAND, got type {p[1]}"
    k, status, nu, n = struct.unpack("<IIBB", p[6:16])
    counters = struct.unpack("<21I", p[16 + 8 * (nu + n):])
    return k, status, counters[:11], counters[11:]


def timed_command(p):
    """TIMED_COMMAND (type 10): k, seq, the status word, and the timing: measured, step_ns, lateness_ns, overruns,
    missed; the link counters."""
    assert p[1] == 10, f"expected TIMED_COMMAND, got type {p[1]}"
    seq, k, status, nu, n = struct.unpack("<IIIBB", p[2:16])
    at = 16 + 8 * (nu + n)
    counters = struct.unpack("<21I", p[at:at + 84])
    measured, step_ns, lateness_ns, overruns, missed = struct.unpack("<BIIII", p[at + 84:])
    assert len(p) == at + 84 + 17
    return dict(seq=seq, k=k, status=status, measured=measured, step_ns=step_ns, lateness_ns=lateness_ns,
                overruns=overruns, missed=missed, link=counters[11:], steps=counters[0])


def main():
    peer_path, header = sys.argv[1], sys.argv[2]
    # The tables' SHA-256, recomputed here from the generated header: its tables section runs from the line
    # after kTablesSha256 to the blank line before the Lanes comment (gaingen/design/src/emit_header.cpp).
    text = open(header).read()
    start = text.index("\n", text.index("inline constexpr char kTablesSha256[]")) + 1
    sha = hashlib.sha256(text[start:text.index("\n// The emitted arithmetics", start)].encode()).hexdigest()
    # The peer subtracts its guidance arc from the raw position (srpctl/firmware/guidance.hpp): at k = 0 the arc is
    # its first epoch's position (the MECO point), read from the header's kGuidance; 100 m and -50 m off it.
    epoch = text[text.index("{{{", text.index("/*epochs", text.index("kGuidance{"))) + 3:]
    r0 = [float.fromhex(v.strip()) for v in epoch[:epoch.index("}")].split(",")]
    at_k0 = [r0[0] + 100.0, r0[1] - 50.0]
    p = Peer([peer_path])
    failures = []

    def check(cond, what):
        print(("ok   " if cond else "FAIL ") + what)
        if not cond:
            failures.append(what)

    p.send(3, 1, measurement(0, True, [1.0, 2.0]))
    r = p.receive()
    check(r is not None and r[1] == 7 and r[6] == 3, "MEASUREMENT before HELLO: ERROR 3 (not ready)")
    p.send(1, 1, bytes([0]), version=2)
    r = p.receive()
    check(r is not None and r[1] == 7 and r[6] == 1 and struct.unpack("<I", r[7:11])[0] == 1,
          "HELLO of version 2: ERROR 1 with the peer's version 1")
    p.send(1, 2, bytes([0]))
    r = p.receive()
    check(r is not None and r[1] == 2 and struct.unpack("<I", r[2:6])[0] == 2, "HELLO: HELLO_ACK with its sequence number")
    check(r[11:43].hex() == sha and r[7:11] == bytes([4, 2, 2, 2]) and r[44:] == b"paper",
          "HELLO_ACK: the tables' sha256, NX ND NU NY = 4 2 2 2, name paper")
    p.send(3, 3, measurement(0, True, [1.0, 2.0, 3.0]))
    r = p.receive()
    check(r is not None and r[1] == 7 and r[6] == 4, "MEASUREMENT with NY = 3: ERROR 4 (dimensions)")
    p.send(3, 4, measurement(0, True, at_k0))
    first = p.receive()
    k, status, fw, link = command(first)
    check(k == 0 and fw[0] == 1 and (status >> 17) & 1 == 1, "MEASUREMENT k = 0: COMMAND k = 0, one step, measurement used")
    p.send(3, 4, measurement(0, True, at_k0))
    again = p.receive()
    check(again == first and p.raw[-1] == p.raw[-2], "repeated sequence number: the same COMMAND bytes again")
    p.send(3, 5, measurement(1, True, [99.0, -49.0]))
    k, status, fw, link = command(p.receive())
    check(k == 1 and fw[0] == 2 and link[6] == 1, "next sample: second step; the repeat was counted as a duplicate, not stepped")
    p.send(3, 3, measurement(1, True, [99.0, -49.0]))
    check(p.receive(timeout=0.3) is None, "older sequence number: dropped, no reply")
    p.send(3, 6, measurement(4, True, [98.0, -48.0]))
    k, status, fw, link = command(p.receive())
    check(k == 4 and fw[0] == 5 and link[8] == 2 and fw[2] == 2 and link[7] == 1,
          "k jumps 1 -> 4: samples 2 and 3 stepped flagged invalid (gap_steps 2), then 4; the stale one counted")
    p.send(5, 7)
    r = p.receive()
    check(r is not None and r[1] == 6 and struct.unpack("<I", r[2:6])[0] == 7, "RESET: RESET_ACK")
    p.send(3, 8, measurement(0, True, at_k0))
    k, status, fw, link = command(p.receive())
    check(k == 0 and fw[10] == 1 and (status >> 17) & 1 == 1, "after RESET: k = 0 again, resets counted, re-initialised")
    p.send(1, 2, bytes([0]))
    r = p.receive()
    p.send(3, 9, measurement(1, True, [99.0, -49.0]))
    k, status, fw, link = command(p.receive())
    check(r[1] == 2 and k == 1 and fw[0] == 7, "the session's HELLO repeated: HELLO_ACK again, no new session (steps go on)")
    p.send(1, 10, bytes([2]))
    p.receive()
    p.send(3, 11, measurement(0, True, at_k0))
    k, status, fw, link = command(p.receive())
    check(k == 0 and fw[0] == 1, "a new HELLO (q31): a fresh controller, k = 0")
    # A board-clocked session at 200 ms: HELLO's body is the arithmetic and the period in us.
    p.send(1, 100, struct.pack("<BI", 0, 200000))
    r = p.receive()
    check(r is not None and r[1] == 2, "HELLO with a period: HELLO_ACK")
    check(p.receive(timeout=0.5) is None, "board clock: nothing released before the first MEASUREMENT")
    t0 = time.monotonic()
    p.send(3, 101, measurement(0, True, at_k0))
    c0 = timed_command(p.receive())
    check(c0["k"] == 0 and c0["seq"] == 101 and c0["measured"] == 1 and (c0["status"] >> 17) & 1 == 1
          and c0["steps"] == 1 and c0["missed"] == 0 and c0["overruns"] == 0 and c0["lateness_ns"] < 100000000,
          "the first MEASUREMENT starts the clock: k = 0 released at once, stepped with it")
    c1 = timed_command(p.receive(timeout=2.0))
    t1 = time.monotonic() - t0
    check(c1["k"] == 1 and c1["seq"] == 102 and c1["measured"] == 0 and c1["missed"] == 1 and
          (c1["status"] >> 17) & 1 == 0 and c1["steps"] == 2 and 0.15 < t1 < 0.6,
          f"no MEASUREMENT for k = 1: released a period later anyway ({t1:.3f} s), stepped without one, missed 1")
    p.send(3, 103, measurement(2, True, [99.0, -49.0]))
    c2 = timed_command(p.receive(timeout=2.0))
    t2 = time.monotonic() - t0
    check(c2["k"] == 2 and c2["seq"] == 103 and c2["measured"] == 1 and c2["missed"] == 1 and 0.35 < t2 < 0.8,
          f"MEASUREMENT k = 2 before its release: stepped with it at its release ({t2:.3f} s), not at once")
    p.send(3, 104, measurement(2, True, [99.0, -49.0]))  # a new number for a sample already released
    p.send(3, 104, measurement(3, True, [98.0, -48.0]))  # a repeat of a number: dropped, whatever it holds
    c3 = timed_command(p.receive(timeout=2.0))
    check(c3["k"] == 3 and c3["measured"] == 0 and c3["missed"] == 2 and c3["link"][7] >= 1 and c3["link"][6] >= 1,
          "after its release a MEASUREMENT is stale, a repeated number a duplicate: k = 3 stepped without one")
    p.send(5, 200)
    r = p.receive(timeout=2.0)
    while r is not None and r[1] == 10:  # a release that crossed the RESET on the way
        r = p.receive(timeout=2.0)
    check(r is not None and r[1] == 6, "RESET in a board-clocked session: RESET_ACK")
    check(p.receive(timeout=0.6) is None, "after RESET the board's clock stands: no more releases")
    p.p.stdin.close()
    check(p.p.wait(timeout=5) == 0, "end of input: the peer exits with status 0")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
