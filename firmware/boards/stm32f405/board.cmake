# Board stm32f405: the STM32F405 (Cortex-M4F, 1 MiB flash, 192 KiB SRAM of which 128 are used) as QEMU 7.2's
# netduinoplus2 machine models it (preset stm32f405; docs/porting.md walks through this folder). The link is
# USART1 (link_transport.cpp, its receive errors in usart_rx.hpp), the clocks HSE + PLL to 168 MHz with a bounded
# fall-back to HSI (clock.cpp), the tick clock the core's SysTick (arm-m).
include("${CMAKE_CURRENT_LIST_DIR}/../arm-m/arm-m.cmake")
list(APPEND SRPCTL_BOARD_SOURCES "${CMAKE_CURRENT_LIST_DIR}/clock.cpp" "${CMAKE_CURRENT_LIST_DIR}/link_transport.cpp")
list(APPEND SRPCTL_BOARD_INCLUDE_DIRS "${CMAKE_CURRENT_LIST_DIR}")
set(SRPCTL_BOARD_LINKER_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/stm32f405.ld")
srpctl_qemu_system_peer_command(SRPCTL_BOARD_PEER_COMMAND "netduinoplus2")
set(SRPCTL_BOARD_HIL_STEPS 200)
# QEMU's USART drops the bytes that arrive before the program enables it (as silicon does): the first HELLO,
# sent while the emulator boots, is lost, and the host's retry after this wait is the one answered.
set(SRPCTL_BOARD_HELLO_TIMEOUT_MS 1000)
# QEMU has no RCC: the clock set-up must fall back to the internal oscillator (tests/target board_check).
set(SRPCTL_BOARD_EXPECT_CLOCK "internal 16000000 Hz")
# ... while QEMU clocks the core, and so SysTick, at the part's 168 MHz whatever RCC says (hw/arm/netduinoplus2.c,
# SYSCLK_FRQ): the board's 16 MHz time runs 168 / 16 = 10.5 times fast against the host's (systick_clock.cpp).
set(SRPCTL_BOARD_EMULATOR_CLOCK_SCALE 10.5)
# The board's own test image (run by tests/target like board_check): its USART error accounting.
set(SRPCTL_BOARD_TESTS "${CMAKE_CURRENT_LIST_DIR}/usart_rx_test.cpp")
