#!/usr/bin/env python3
"""Runs a LEON3 image on QEMU's leon3_generic and exits with the image's status: the emulator of the leon3
preset (toolchains/leon3.cmake), standing in for semihosting, which QEMU's LEON3 lacks.

  leon3_run.py IMAGE.elf [-append "PATH [ARG]"]

The APBUART is connected to this script (stdio character device, pipes). What the image writes goes to
stdout, except two control bytes (firmware/boards/leon3/test_runtime.cpp):
  ENQ (0x05)            the image asks for its input: the script sends "LENGTH\\n", "ARG\\n" and the bytes of
                        PATH (LENGTH -1 if PATH cannot be read; LENGTH 0 without -append);
  EOT (0x04) DIGITS \\n  the end of the run with that exit status; QEMU then shuts down (ta 0 with traps off).
A run that ends without the status line (QEMU aborted in error mode, was killed, or the image hung until the
caller's timeout) exits with status 1: a missing status is a failure, never a pass.
"""
import os
import subprocess
import sys
import threading

ENQ, EOT = 0x05, 0x04


def input_bytes(append):
    words = append.split()
    if not words:
        return b"0\n\n"
    argument = words[1] if len(words) > 1 else ""
    try:
        with open(words[0], "rb") as f:
            data = f.read()
    except OSError as e:
        print(f"leon3_run: cannot read {words[0]}: {e.strerror}", file=sys.stderr)
        return f"-1\n{argument}\n".encode()
    return f"{len(data)}\n{argument}\n".encode() + data


def feed(pipe, data):
    try:
        pipe.write(data)
        pipe.flush()
    except (BrokenPipeError, ValueError):  # the image ended before reading it all
        pass


def main():
    args = sys.argv[1:]
    if not args:
        print(__doc__, file=sys.stderr)
        return 2
    image, append = args[0], ""
    rest = args[1:]
    while rest:
        if rest[0] == "-append" and len(rest) >= 2:
            append, rest = rest[1], rest[2:]
        else:
            print(f"leon3_run: unknown argument {rest[0]!r}", file=sys.stderr)
            return 2
    qemu = subprocess.Popen(
        ["qemu-system-sparc", "-M", "leon3_generic", "-display", "none", "-monitor", "none", "-parallel", "none",
         "-chardev", "stdio,id=uart,mux=off,signal=off", "-serial", "chardev:uart", "-kernel", image],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, bufsize=0)
    out = sys.stdout.buffer
    status = None
    digits = None  # the status line's digits once EOT was seen
    fed = False
    while status is None:
        chunk = qemu.stdout.read(4096)
        if not chunk:
            break
        text = bytearray()
        for byte in chunk:
            if digits is not None:
                if byte == ord("\n"):
                    status = int(digits) if digits.isdigit() else None
                    break
                digits += chr(byte)
            elif byte == EOT:
                digits = ""
            elif byte == ENQ and not fed:
                fed = True
                threading.Thread(target=feed, args=(qemu.stdin, input_bytes(append)), daemon=True).start()
            else:
                text.append(byte)
        out.write(bytes(text))
        out.flush()
    try:
        qemu.wait(timeout=10)
    except subprocess.TimeoutExpired:
        qemu.kill()
        qemu.wait()
    if status is None:
        print(f"leon3_run: {image}: the run ended without a status (QEMU exit status {qemu.returncode})",
              file=sys.stderr)
        return 1
    return status


if __name__ == "__main__":
    sys.exit(main())
