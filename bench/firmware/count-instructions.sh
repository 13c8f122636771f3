#!/usr/bin/env bash
# Instructions per firmware step on an emulated Arm M-profile core, counted exactly: QEMU runs each
# image one instruction per translation block (-singlestep) and logs every block it executes
# (-d exec,nochain). Each image is built for 0 and for 100 steps (step_cost.cpp), so a difference of the
# two runs divided by 100 is the cost of one step, start-up and exit in neither:
#   "instr/step"  every executed instruction: the step and the benchmark loop around it (main);
#   "in step"     every executed instruction outside main: the step and everything it calls, library
#                 code included (the soft-float routines of double, memcpy, out-of-line helpers).
# From the linked image: "step code", the flash of every function the step executed (from the trace)
# and of every srpctl::fw function except check_tables, its Headroom helper and the constructor they
# may be inlined into (cold paths the run did not take included); that one-time check of construction
# is listed apart ("check"); "tables", the Gains object; RAM:
# "controller", g_controller's symbol, and "stack", the frames of the step's functions summed
# (-fstack-usage; an upper bound of the deepest path). "libraries" names the library functions in
# "step code". Images: the cortex-m4f preset's -O3, and "_os" the same step at -Os.
# With a host build dir, also host instructions per step from valgrind --tool=callgrind (same difference).
#   bench/firmware/count-instructions.sh BUILD_DIR MACHINE [HOST_BUILD_DIR]
set -euo pipefail
build=$1
machine=$2
host_build=${3:-}
dir="$build/bench/firmware"
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT
trace() {
  qemu-system-arm -M "$machine" -nographic -monitor none -serial none -semihosting-config enable=on,target=native \
    -singlestep -d exec,nochain -D "$2" -kernel "$1" > /dev/null 2>&1
}
# Lower bound (controller.hpp): 64 multiply-accumulates and 64 coefficient loads per step for this loop.
printf '%-8s %10s %9s %10s %10s %8s %10s %8s  %s\n' \
  arithmetic "instr/step" "in step" "step code" "(check)" tables controller stack libraries
for arithmetic in float q31 double float_os q31_os; do
  image="$dir/step_cost_${arithmetic}"
  trace "${image}_0.elf" "$log/trace_0"
  trace "${image}_100.elf" "$log/trace_100"
  arm-none-eabi-nm -C -S "${image}_0.elf" > "$log/nm_0"
  arm-none-eabi-nm -C -S "${image}_100.elf" > "$log/nm_100"
  /usr/bin/python3 - "$log" "$arithmetic" "$dir/CMakeFiles/step_cost_${arithmetic}_100.dir/step_cost.cpp.su" <<'PY'
import collections, re, sys
log, arithmetic, su = sys.argv[1:4]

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
    funcs = symbols(nm)
    total = outside_main = 0
    executed = collections.Counter()
    for pc, n in hits(trace).items():
        total += n
        f = next((f for f in funcs if f[0] <= pc < f[0] + f[1]), None)
        if f is None or f[2] != "main":
            outside_main += n
        if f is not None:
            executed[f] += n
    return funcs, total, outside_main, executed

_, total0, outside0, executed0 = tally(log + "/nm_0", log + "/trace_0")
funcs, total100, outside100, executed100 = tally(log + "/nm_100", log + "/trace_100")
per_step = (total100 - total0) // 100
in_step = (outside100 - outside0) // 100
# The step's functions: those the 100-step run executed at least 100 instructions more of than the
# 0-step run (one or more per step; start-up and exit run in both, their memcpy of .data differs by a
# few words between the images), and every firmware function but check_tables.
# The one-time check of construction: check_tables, its Headroom helper, and the constructor when
# check_tables is inlined into it.
def construction_check(name):
    return "check_tables" in name or "::Headroom::" in name or "::ObserverController(" in name

executed0_by_name = {f[2]: n for f, n in executed0.items()}
step_funcs = {f for f, n in executed100.items() if n >= executed0_by_name.get(f[2], 0) + 100 and f[2] != "main"}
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
    if "gains::paper::k" in name:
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
    arithmetic, per_step, in_step, code, check, tables, ram, stack, " ".join(libraries) or "-"))
PY
done
echo "lower bound of the paper loop: 64 multiply-accumulates + 64 coefficient loads per step (controller.hpp)"
if [[ -n "$host_build" ]]; then
  echo "host (x86-64), valgrind --tool=callgrind, instructions per step:"
  for arithmetic in float q31 double; do
    ir() {
      valgrind --tool=callgrind --callgrind-out-file="$log/cg" "$1" > /dev/null 2> "$log/err"
      sed -n 's/^summary: //p' "$log/cg"
    }
    zero=$(ir "$host_build/bin/step_cost_${arithmetic}_0")
    hundred=$(ir "$host_build/bin/step_cost_${arithmetic}_100")
    printf '  %-8s %8d\n' "$arithmetic" $(( (hundred - zero) / 100 ))
  done
fi
