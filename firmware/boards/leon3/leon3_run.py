#!/usr/bin/env python3
"""Runs a LEON3 image on QEMU's leon3_generic and exits with the image's status: the emulator of the leon3
preset (toolchains/leon3.cmake), standing in for semihosting, which QEMU's LEON3 lacks.

  leon3_run.py IMAGE.elf [-append "PATH [ARG]"]

SRPCTL_QEMU_OPTIONS, when set, are further QEMU options (words), put before the machine's: bench/firmware's
instruction counts pass QEMU's trace options so (count-qemu-instructions.sh).

The APBUART is connected to this script (stdio character device, pipes): what the image writes goes to
stdout, except the status line, EOT (0x04), the digits and a newline (firmware/boards/leon3/test_runtime.cpp),
the end of the run with that exit status; QEMU then shuts down (ta 0 with traps off). The input named by
-append "PATH ARG" is loaded by QEMU into the image's RAM before it starts (-device loader at the image's
symbol srpctl_leon3_input, leon3.ld) as "LENGTH\n", "ARG\n" and the bytes of PATH (LENGTH -1 if PATH cannot
be read; "0\n\n" without -append).
A run that ends without the status line (QEMU aborted in error mode, was killed, or the image hung until the
caller's timeout) exits with status 1: a missing status is a failure, never a pass.
"""
import os
import subprocess
import sys
import tempfile

EOT = 0x04


def input_address(image):
    """The image's srpctl_leon3_input and the size of its region (leon3.ld), from its symbol table."""
    nm = subprocess.run(["sparc64-linux-gnu-nm", image], capture_output=True, text=True, check=True).stdout
    symbols = {name: int(value, 16) for value, _, name in (line.split() for line in nm.splitlines()
                                                            if len(line.split()) == 3)}
    start, end = symbols["srpctl_leon3_input"], symbols["srpctl_leon3_input_end"]
    return start, end - start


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


def run_until_status(qemu):
    """Copies what the image writes to stdout until its status line; the status, None if the run ended
    without one."""
    out = sys.stdout.buffer
    digits = None  # the status line's digits once EOT was seen
    while True:
        chunk = qemu.stdout.read(4096)
        if not chunk:
            return None
        text = bytearray()
        for byte in chunk:
            if digits is not None:
                if byte == ord("\n"):
                    out.write(bytes(text))
                    out.flush()
                    return int(digits) if digits.isdigit() else None
                digits += chr(byte)
            elif byte == EOT:
                digits = ""
            else:
                text.append(byte)
        out.write(bytes(text))
        out.flush()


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
    blob = input_bytes(append)
    try:
        address, capacity = input_address(image)
    except (OSError, subprocess.CalledProcessError, KeyError) as e:
        print(f"leon3_run: {image}: no input region (srpctl_leon3_input, leon3.ld): {e}", file=sys.stderr)
        return 1
    if len(blob) > capacity:
        print(f"leon3_run: the input ({len(blob)} bytes) exceeds the image's region of {capacity}", file=sys.stderr)
        return 1
    with tempfile.NamedTemporaryFile(prefix="leon3-input-", suffix=".bin") as blob_file:
        blob_file.write(blob)
        blob_file.flush()
        qemu = subprocess.Popen(
            ["qemu-system-sparc"] + os.environ.get("SRPCTL_QEMU_OPTIONS", "").split() +
            ["-M", "leon3_generic", "-display", "none", "-monitor", "none", "-parallel", "none",
             "-chardev", "stdio,id=uart,mux=off,signal=off", "-serial", "chardev:uart",
             "-device", f"loader,file={blob_file.name},addr={address:#x},force-raw=on", "-kernel", image],
            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, bufsize=0)
        status = run_until_status(qemu)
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
