# Board linux: a Linux process, natively (preset host) or under qemu-user (aarch64-linux, riscv64-linux, ...).
# The console is stdout, the link stdin/stdout (link_transport.cpp), the sample timer CLOCK_MONOTONIC
# (board.cpp). Test and flight images are the same program: Linux starts and ends it.
set(SRPCTL_PLATFORM_KIND posix)
list(APPEND SRPCTL_BOARD_SOURCES "${CMAKE_CURRENT_LIST_DIR}/board.cpp" "${CMAKE_CURRENT_LIST_DIR}/link_transport.cpp"
     "${CMAKE_CURRENT_LIST_DIR}/console.cpp")
set(SRPCTL_BOARD_SUFFIX "")
# The HIL peer is the program itself, under the toolchain's emulator if any (qemu-user passes stdin/stdout).
set(SRPCTL_BOARD_PEER_COMMAND ${CMAKE_CROSSCOMPILING_EMULATOR})
if(NOT CMAKE_CROSSCOMPILING)
  set(SRPCTL_BOARD_HIL_STEPS 10000)
  if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")
    set(SRPCTL_BOARD_HIL_STEPS 2000)
  endif()
else()
  set(SRPCTL_BOARD_HIL_STEPS 600)  # each step a round trip through qemu-user (bench/hil)
endif()
set(SRPCTL_BOARD_EXPECT_CLOCK "fixed 0 Hz")
