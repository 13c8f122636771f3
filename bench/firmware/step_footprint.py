#!/usr/bin/env python3
"""The step's exact instruction count and footprint from two QEMU single-step traces of one bare-metal image built
for 0 and for 100 steps (count-instructions.sh, count-step-paths.sh), printed as one row:
  LABEL instr/step in-step step-code (check) tables controller stack libraries
  "instr/step"  every executed instruction: the step and the benchmark loop around it (main);
  "in step"     every executed instruction outside main: the step and everything it calls, library code included;
  "step code"   the flash of every function the step executed (from the trace) and of every srpctl::fw function but
                the construction check (cold paths the run did not take included); "(check)" that one-time check;
  "tables"      the mission's Gains objects; "controller" g_controller's RAM; "stack" the frames of the step's
                functions summed (-fstack-usage: an upper bound of the deepest path).
  step_footprint.py LOG_DIR LABEL STACK_USAGE_FILE MISSION
LOG_DIR holds trace_0, trace_100 (QEMU -d exec,nochain) and nm_0, nm_100 (nm -C -S of the two images)."""
import collections
import re
import sys

log, label, su, mission = sys.argv[1:5]

def symbols(path):
    out = []
    for line in open(path):
        parts = line.split(None, 3)
        if len(parts) == 4 and parts[2] in "tTwW":
            out.append((int(parts[0], 16) & ~1, int(parts[1], 16), parts[3].strip()))
    return out

def hits(path):
    c = collections.Counter()
    for line in open(path):
        m = re.match(r"Trace [0-9]+: 0x[0-9a-f]+ \[[0-9a-f]+/([0-9a-f]+)/", line)
        if m:
            c[int(m.group(1), 16)] += 1
    return c

def tally(nm, trace):
    """The image's functions, and the instructions executed in each (by symbol; None: outside every symbol)."""
    funcs = symbols(nm)
    executed = collections.Counter()
    for pc, n in hits(trace).items():
        executed[next((f for f in funcs if f[0] <= pc < f[0] + f[1]), None)] += n
    return funcs, executed

_, executed0 = tally(log + "/nm_0", log + "/trace_0")
funcs, executed100 = tally(log + "/nm_100", log + "/trace_100")
# The difference of the two runs, function by function: what the 100 steps ran at least once per step (100 or more
# instructions more). A smaller difference is the start-up's and the exit's, not the step's, and is left out: the
# memcpy of .data differs by a few words between the images, and the LEON3's exit polls its UART a number of times
# that varies from run to run (by some hundred instructions), where the step itself is the same every run.
by_name0 = collections.Counter({(f[2] if f else None): n for f, n in executed0.items()})
by_name100 = collections.Counter({(f[2] if f else None): n for f, n in executed100.items()})
step_difference = {name: by_name100[name] - by_name0[name] for name in by_name100
                   if by_name100[name] - by_name0[name] >= 100}
per_step = sum(step_difference.values()) // 100
in_step = sum(n for name, n in step_difference.items() if name != "main") // 100
# The step's functions: those of step_difference but main, and every firmware function but check_tables.
# The one-time check of construction: check_tables, its Headroom helper, and the constructor when
# check_tables is inlined into it.
def construction_check(name):
    return "check_tables" in name or "::Headroom::" in name or "::ObserverController(" in name

step_funcs = {f for f in executed100 if f is not None and f[2] in step_difference and f[2] != "main"}
step_funcs |= {f for f in funcs if "srpctl::fw::" in f[2] and not construction_check(f[2])}
code = sum(size for _, size in {(f[0], f[1]) for f in step_funcs})  # aliases (C1/C2) once
libraries = sorted({f[2] for f in step_funcs if "srpctl::fw::" not in f[2] and "step_once" not in f[2]})
check = tables = ram = 0
check_addresses = set()
for line in open(log + "/nm_100"):
    parts = line.split(None, 3)
    if len(parts) < 4:
        continue
    address, size, name = int(parts[0], 16), int(parts[1], 16), parts[3]
    if "gains::%s::k" % mission in name:
        tables += size
    elif construction_check(name) and address not in check_addresses:
        check_addresses.add(address)
        check += size
    elif "g_controller" in name:
        ram += size
# The step's frames: step_once, the controller's members but the construction check, the sums, and the
# norm limit (norm_limit.hpp: limit_norm, ieee_norm_factor).
def step_frame(line):
    if "step_once" in line or "QHeadroomAccumulator" in line:
        return True
    if "srpctl::fw::limit_norm" in line or "::ieee_norm_factor" in line:
        return True
    return "ObserverController" in line and not construction_check(line)

stack = 0
for line in open(su):
    if step_frame(line):
        stack += int(line.split()[-2])
print("%-8s %10d %9d %8d B %8d B %6d B %8d B %6d B  %s" % (
    label, per_step, in_step, code, check, tables, ram, stack, " ".join(libraries) or "-"))
