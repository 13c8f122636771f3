# 32-bit big-endian PowerPC Linux, the PowerPC 750 (G3: the RAD750's core) with its hardware binary64 FPU
# (Debian's cross GCC and sysroot). Runs under qemu-ppc -cpu 750 -L /usr/powerpc-linux-gnu: -cpu 750 is
# qemu-ppc's default CPU, named so that the emulated core is the one the code is compiled for.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR powerpc)
set(CMAKE_C_COMPILER powerpc-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER powerpc-linux-gnu-g++)
# Debian's cross GCC already knows its target tree; --sysroot would break its multiarch paths.
set(CMAKE_FIND_ROOT_PATH /usr/powerpc-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
# Packages both ways: a host-side package such as an installed srpctl (its gaingen runs at build time) is
# found outside the target tree through CMAKE_PREFIX_PATH.
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
# -mcpu=750: hard float, binary64 in the FPU, no AltiVec, no fsqrt (optional in the architecture, absent on
# the 750); fmadd exists, hence -ffp-contract=off as on every target.
set(CMAKE_CXX_FLAGS_INIT "-mcpu=750 -ffp-contract=off")
set(CMAKE_C_FLAGS_INIT "-mcpu=750 -ffp-contract=off")
# The emulator test programs run under, with the target tree for the dynamic loader.
set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-ppc;-cpu;750;-L;/usr/powerpc-linux-gnu")
