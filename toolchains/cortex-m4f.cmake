# Arm Cortex-M4F (ARMv7E-M, single-precision FPv4), bare metal, newlib. Runs on QEMU mps2-an386.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR cortex-m4f)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(SRPCTL_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(CMAKE_CXX_FLAGS_INIT "${SRPCTL_CPU_FLAGS} -ffp-contract=off")
set(CMAKE_C_FLAGS_INIT "${SRPCTL_CPU_FLAGS} -ffp-contract=off")
# The emulator test programs run under: the MPS2 FPGA image with a Cortex-M4F, semihosting for the
# console, the exit status and files.
set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-system-arm;-M;mps2-an386;-nographic;-monitor;none;-serial;none;-semihosting-config;enable=on,target=native;-kernel")
