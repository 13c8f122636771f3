# Board leon3: a SPARC V8 LEON3 (GR712RC / GR740 class) as QEMU 7.2's leon3_generic models it (preset leon3,
# toolchains/leon3.cmake). Its start-up is its own (start.cpp: trap table, register-window handlers; startup.cpp),
# the console, the input and the link share the one APBUART (apbuart.hpp), the tick clock is GPTIMER timer 1
# (board.cpp). No semihosting: test images send their status over the console to leon3_run.py, the toolchain's
# emulator, which also feeds them their input file (test_runtime.cpp). Images link no libc and no libgcc
# (runtime.cpp: Debian's 32-bit SPARC libgcc is V8+ code, which a LEON3 cannot execute).
set(SRPCTL_PLATFORM_KIND baremetal)
set(_srpctl_leon3 "${CMAKE_CURRENT_LIST_DIR}")
list(APPEND SRPCTL_BOARD_SOURCES "${_srpctl_leon3}/board.cpp" "${_srpctl_leon3}/link_transport.cpp")
list(APPEND SRPCTL_BOARD_INCLUDE_DIRS "${_srpctl_leon3}")
set(SRPCTL_BOARD_TEST_RUNTIME "${_srpctl_leon3}/start.cpp" "${_srpctl_leon3}/startup.cpp"
                              "${_srpctl_leon3}/runtime.cpp" "${_srpctl_leon3}/test_runtime.cpp")
set(SRPCTL_BOARD_FLIGHT_RUNTIME "${_srpctl_leon3}/start.cpp" "${_srpctl_leon3}/startup.cpp"
                                "${_srpctl_leon3}/runtime.cpp" "${_srpctl_leon3}/flight_runtime.cpp"
                                "${_srpctl_leon3}/../flight_console.cpp")
set(SRPCTL_BOARD_LINKER_SCRIPT "${_srpctl_leon3}/leon3.ld")
set(SRPCTL_BOARD_LINK_OPTIONS -nostdlib)  # no C library, no libgcc: runtime.cpp
# No semihosting here; the instruction only a test image may hold is the `ta` that ends the emulation
# (test_runtime.cpp): a flight image never stops (target.board.leon3.flight_image_has_no_semihosting).
set(SRPCTL_BOARD_SEMIHOSTING_TRAP "\tta[ \t]")
set(SRPCTL_BOARD_SUFFIX ".elf")
# The HIL peer: the image on QEMU directly, the APBUART on stdin/stdout (no runner: the link is the whole stream).
set(SRPCTL_BOARD_PEER_COMMAND qemu-system-sparc -M leon3_generic -display none -monitor none
                              -chardev stdio,id=link,mux=off,signal=off -serial chardev:link -kernel)
set(SRPCTL_BOARD_HIL_STEPS 200)  # each step a round trip through the emulated processor (bench/hil)
# The UART is on from QEMU's boot code, but a HELLO that arrives before the image runs is still lost: retry soon.
set(SRPCTL_BOARD_HELLO_TIMEOUT_MS 2000)
set(SRPCTL_BOARD_EXPECT_CLOCK "fixed 40000000 Hz")
# The board's own test images: the APBUART's receive-error accounting, and call chains deeper than the windows.
set(SRPCTL_BOARD_TESTS "${_srpctl_leon3}/apbuart_rx_test.cpp" "${_srpctl_leon3}/window_test.cpp")
