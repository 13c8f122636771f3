#!/usr/bin/env bash
# Installs the Debian 12 packages srpctl builds and tests with, and only those that are missing.
# Idempotent: a second run finds nothing to do and touches nothing. Nothing is downloaded except
# through apt-get from the machine's configured Debian mirrors.
#
#   toolchains/install-debian-packages.sh            everything: make test, make demo, make bench
#   toolchains/install-debian-packages.sh gains      only what gaingen and the firmware headers need
#                                                    (make gains, preset gains: no hostsim, tests, targets)
#   toolchains/install-debian-packages.sh reference  the same as no argument: kept for callers (make bench;
#                                                    tests/reference/), Octave being in the default list
set -euo pipefail

# make gains: the host compiler, CMake and gaingen's libraries (docs/design.md 1.5).
gains_packages=(
  cmake make g++ ninja-build pkgconf ccache
  libeigen3-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
)
packages=(
  "${gains_packages[@]}"
  # hostsim's, the tests' and the benchmarks' libraries (docs/design.md 1.5)
  catch2 libboost-dev libbenchmark-dev
  # sanitizers and fuzzing runtime
  clang libclang-rt-14-dev
  # cross compilers and their C/C++ libraries
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib
  g++-aarch64-linux-gnu g++-riscv64-linux-gnu g++-powerpc-linux-gnu
  # SPARC V8 LEON3 (preset leon3): the sparc64 compiler's 32-bit multilib and its C/C++ headers
  g++-sparc64-linux-gnu libc6-dev-sparc-sparc64-cross lib32gcc-12-dev-sparc64-cross lib32stdc++-12-dev-sparc64-cross
  # emulators
  qemu-system-arm qemu-user qemu-system-sparc
  # hostsim hil --peer serial:/tcp: without hardware: pseudo-terminal pairs and TCP servers (tests/hil, bench/hil)
  socat
  # figures, reference scripts, instruction counts
  python3 python3-numpy python3-scipy python3-matplotlib valgrind
  # the formatting check of make test (.clang-format)
  clang-format
  # the report's browser test (headless)
  chromium
  # Monte Carlo shards under GNU parallel (docs/montecarlo.md, tests/host/hostsim/montecarlo_cli_test.py)
  parallel
  # ... and as a Slurm job array: the test cluster.slurm (tests/cluster/slurm_test.sh) starts its own munged,
  # slurmctld and slurmd. Without systemd or init the packages' own services are not started: invoke-rc.d
  # finds no runlevel and skips them (as does a container's policy-rc.d), and the install goes on.
  slurm-wlm munge
  # a SIGKILL delivered exactly while a campaign renames its outputs (strace's syscall fault injection) and
  # prlimit's RLIMIT_FSIZE: tests/host/hostsim/montecarlo_cli_test.py's killed and disk-full
  strace util-linux
  # Octave + octave-control: the tests docs.example.reproduce_design.* (docs/examples/reproduce_design.m),
  # the reference scripts (tests/reference/) and make bench's comparison
  octave octave-control
)
case "${1:-}" in
  "" | reference) ;;  # reference: what it installed (Octave) is now installed by default
  gains) packages=("${gains_packages[@]}") ;;
  *) echo "install-debian-packages: unknown argument '$1' (none, gains or reference)" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-debian-packages: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-debian-packages: installing ${#missing[@]} missing: ${missing[*]}"
sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
