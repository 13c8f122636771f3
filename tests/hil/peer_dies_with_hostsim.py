#!/usr/bin/python3
"""A peer never outlives hostsim: SIGKILL hostsim while it waits for the peer and the peer process (started
with PR_SET_PDEATHSIG) must be gone within 2 s. The peer is tests/hil/silent-peer.sh, which ignores its
input (so closing the pipe would not end it) and sleeps: only the death signal can end it in time.
Usage: peer_dies_with_hostsim.py HOSTSIM MISSION SILENT_PEER WORKDIR"""
import os
import signal
import subprocess
import sys
import time

HOSTSIM, MISSION, IMAGE, WORK = sys.argv[1:5]


def children(pid):
    found = []
    for task in os.listdir(f"/proc/{pid}/task"):
        try:
            with open(f"/proc/{pid}/task/{task}/children") as f:
                found += [int(c) for c in f.read().split()]
        except FileNotFoundError:
            pass
    return found


def alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split()[2] != "Z"  # a zombie has died (only its parent's wait is missing)
    except FileNotFoundError:
        return False


host = subprocess.Popen([HOSTSIM, "hil", MISSION, "--target", "host", "--image", IMAGE, "--out", WORK,
                         "--hello-timeout-ms", "20000", "--attempts", "1"],
                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
peers = []
deadline = time.monotonic() + 10
while not peers and time.monotonic() < deadline and host.poll() is None:
    peers = children(host.pid)
    time.sleep(0.01)
if not peers:
    sys.exit("hostsim hil started no peer (or ended before it was seen)")
time.sleep(0.2)  # hostsim waits for the HELLO_ACK that never comes
host.send_signal(signal.SIGKILL)
host.wait()
deadline = time.monotonic() + 2
while any(alive(p) for p in peers) and time.monotonic() < deadline:
    time.sleep(0.01)
left = [p for p in peers if alive(p)]
if left:
    for p in left:
        os.kill(p, signal.SIGKILL)
    sys.exit(f"peer {left} outlived the killed hostsim")
print(f"peer {peers} ended with hostsim")
