# SPARC V8 LEON3 (GR712RC / GR740 class), bare metal: Debian's sparc64 GCC emitting 32-bit V8 code with
# the LEON3's FPU (-m32 -mcpu=leon3, hard float); no libc and no libgcc (the board's runtime.cpp:
# Debian's 32-bit libgcc is V8+ code, which a LEON3 cannot run).
# Runs on QEMU's leon3_generic through firmware/boards/leon3/leon3_run.py, which carries the console and the
# exit status over the APBUART and loads the input file into RAM (QEMU's LEON3 has no semihosting).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR sparc)
set(CMAKE_C_COMPILER sparc64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER sparc64-linux-gnu-g++)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
# -fno-pie: the Debian compiler builds position-independent executables by default, which bare metal
# cannot relocate. -fno-math-errno: std::sqrt is then the fsqrtd instruction (correctly rounded, as the
# library's), not a call into a libm this target does not link.
set(SRPCTL_CPU_FLAGS "-m32 -mcpu=leon3 -fno-pie -fno-math-errno")
set(CMAKE_CXX_FLAGS_INIT "${SRPCTL_CPU_FLAGS} -ffp-contract=off")
set(CMAKE_C_FLAGS_INIT "${SRPCTL_CPU_FLAGS} -ffp-contract=off")
# The board (firmware/boards/leon3/board.cmake) adds -nostdlib and its start-up.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-m32 -no-pie -static")
# The runner is in the board's folder: firmware/boards/leon3 beside toolchains/ in the source tree,
# share/srpctl/boards/leon3 beside share/srpctl/toolchains/ in an installed srpctl.
set(_srpctl_leon3_run "${CMAKE_CURRENT_LIST_DIR}/../firmware/boards/leon3/leon3_run.py")
if(NOT EXISTS "${_srpctl_leon3_run}")
  set(_srpctl_leon3_run "${CMAKE_CURRENT_LIST_DIR}/../boards/leon3/leon3_run.py")
endif()
set(CMAKE_CROSSCOMPILING_EMULATOR "/usr/bin/python3;${_srpctl_leon3_run}")
