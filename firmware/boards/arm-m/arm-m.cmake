# What every Arm M-profile board (mps2, stm32f405) shares, included by its board.cmake (docs/porting.md):
# the vector table and reset handler, the SysTick tick clock, the two runtimes and the sections of the
# linker script (sections.ld, found through -L by the board's INCLUDE). Not a board itself: no board.cmake.
set(_srpctl_arm_m "${CMAKE_CURRENT_LIST_DIR}")
set(SRPCTL_PLATFORM_KIND baremetal)
list(APPEND SRPCTL_BOARD_SOURCES "${_srpctl_arm_m}/systick_clock.cpp")
list(APPEND SRPCTL_BOARD_INCLUDE_DIRS "${_srpctl_arm_m}")
set(SRPCTL_BOARD_TEST_RUNTIME "${_srpctl_arm_m}/vectors.cpp" "${_srpctl_arm_m}/test_runtime.cpp"
                              "${_srpctl_arm_m}/semihosting_console.cpp")
set(SRPCTL_BOARD_FLIGHT_RUNTIME "${_srpctl_arm_m}/vectors.cpp" "${_srpctl_arm_m}/flight_runtime.cpp"
                                "${_srpctl_arm_m}/../flight_console.cpp")
list(APPEND SRPCTL_BOARD_LINK_DIRS "${_srpctl_arm_m}")
set(SRPCTL_BOARD_SUFFIX ".elf")
set(SRPCTL_BOARD_SEMIHOSTING_TRAP "\tbkpt")  # BKPT 0xAB in objdump's disassembly
