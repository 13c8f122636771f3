# STM32F405 (Cortex-M4F): the cortex-m4f toolchain (the same compiler and flags, so the same code), run on QEMU's
# netduinoplus2 machine (an STM32F405 board; preset stm32f405, board firmware/boards/stm32f405).
include("${CMAKE_CURRENT_LIST_DIR}/cortex-m4f.cmake")
# The emulator test programs run under: semihosting for the console, the exit status and files.
set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-system-arm;-M;netduinoplus2;-nographic;-monitor;none;-serial;none;-semihosting-config;enable=on,target=native;-kernel")
