# RISC-V 64 Linux, RV64GC (Debian's cross GCC and sysroot). Runs under qemu-riscv64 -L /usr/riscv64-linux-gnu.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR riscv64)
set(CMAKE_C_COMPILER riscv64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER riscv64-linux-gnu-g++)
# Debian's cross GCC already knows its target tree; --sysroot would break its multiarch paths.
set(CMAKE_FIND_ROOT_PATH /usr/riscv64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
# Packages both ways: a host-side package such as an installed srpctl (its gaingen runs at build time) is
# found outside the target tree through CMAKE_PREFIX_PATH.
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
set(CMAKE_CXX_FLAGS_INIT "-march=rv64gc -mabi=lp64d -ffp-contract=off")
set(CMAKE_C_FLAGS_INIT "-march=rv64gc -mabi=lp64d -ffp-contract=off")
# The emulator test programs run under, with the target tree for the dynamic loader.
set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-riscv64;-L;/usr/riscv64-linux-gnu")
