# Board mps2: Arm's MPS2 FPGA images as QEMU models them, mps2-an386 (Cortex-M4F, preset cortex-m4f) and
# mps2-an500 (Cortex-M7, preset cortex-m7); the machine is the one the toolchain's emulator names.
# The link is the CMSDK APB UART0 (link_transport.cpp), the clock a fixed 25 MHz (board.cpp).
include("${CMAKE_CURRENT_LIST_DIR}/../arm-m/arm-m.cmake")
list(APPEND SRPCTL_BOARD_SOURCES "${CMAKE_CURRENT_LIST_DIR}/board.cpp" "${CMAKE_CURRENT_LIST_DIR}/link_transport.cpp")
set(SRPCTL_BOARD_LINKER_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/mps2.ld")
srpctl_qemu_system_peer_command(SRPCTL_BOARD_PEER_COMMAND "mps2-an386|mps2-an500")
set(SRPCTL_BOARD_HIL_STEPS 200)  # each step a round trip through the emulated processor (bench/hil)
set(SRPCTL_BOARD_EXPECT_CLOCK "fixed 25000000 Hz")
