"""The HIL link's framing (docs/protocol.md) written from the specification, independently of
srpctl::link: COBS after Cheshire & Baker (1999), CRC-32 from zlib, and a peer process driven through its
stdin/stdout. Shared by the peer's protocol test (tests/hil), the fuzzer's seed corpus (tests/fuzz) and the
link benchmark (bench/hil)."""
import os
import select
import struct
import subprocess
import zlib


def cobs(block):
    out, run = bytearray(), bytearray()
    for i, b in enumerate(block):
        if b == 0:
            out += bytes([len(run) + 1]) + run
            run = bytearray()
        else:
            run.append(b)
            if len(run) == 254 and i + 1 < len(block):
                out += b"\xff" + run
                run = bytearray()
    return bytes(out + bytes([len(run) + 1]) + run)


def uncobs(enc):
    out, i = bytearray(), 0
    while i < len(enc):
        c = enc[i]
        out += enc[i + 1:i + c]
        i += c
        if c != 0xFF and i < len(enc):
            out.append(0)
    return bytes(out)


def frame(payload):
    """0x00 | COBS(payload | CRC-32 little-endian) | 0x00."""
    return b"\0" + cobs(payload + struct.pack("<I", zlib.crc32(payload))) + b"\0"


def header(message_type, seq, version=1):
    return struct.pack("<BBI", version, message_type, seq)


class Peer:
    """A peer program (or emulator) with the link on its stdin/stdout."""

    def __init__(self, argv):
        self.p = subprocess.Popen(argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE, bufsize=0)
        self.buf = b""
        self.raw = []  # every COBS block received, as received

    def send(self, payload):
        self.p.stdin.write(frame(payload))

    def receive(self, timeout=None):
        """The next good frame's payload; None when nothing arrives within `timeout` seconds."""
        while True:
            while b"\0" in self.buf:
                enc, self.buf = self.buf.split(b"\0", 1)
                if enc:
                    block = uncobs(enc)
                    if zlib.crc32(block[:-4]) != struct.unpack("<I", block[-4:])[0]:
                        raise RuntimeError("bad CRC from the peer")
                    self.raw.append(enc)
                    return block[:-4]
            if timeout is not None:
                ready, _, _ = select.select([self.p.stdout], [], [], timeout)
                if not ready:
                    return None
            chunk = os.read(self.p.stdout.fileno(), 4096)
            if not chunk:
                raise RuntimeError("the peer closed the link")
            self.buf += chunk

    def close(self):
        self.p.kill()
        self.p.wait()
