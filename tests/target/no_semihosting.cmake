# Requires that IMAGE (a flight image) contains no instruction matching TRAP, the board's semihosting trap (Arm:
# BKPT), and that TEST_IMAGE (a test image of the same build) does: the check sees the trap where it is.
#   cmake -DOBJDUMP=arm-none-eabi-objdump -DTRAP=regex -DIMAGE=hil.elf -DTEST_IMAGE=replay.elf -P no_semihosting.cmake
cmake_minimum_required(VERSION 3.20)  # CMP0054: a quoted "IMAGE" is the string, not the variable
foreach(which IMAGE TEST_IMAGE)
  execute_process(COMMAND "${OBJDUMP}" -d "${${which}}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${OBJDUMP} -d ${${which}}: exit ${rc}\n${err}")
  endif()
  string(REGEX MATCHALL "[^\n]*${TRAP}[^\n]*" hits "${out}")
  list(LENGTH hits count)
  message("${${which}}: ${count} semihosting traps")
  if(which STREQUAL "IMAGE" AND count GREATER 0)
    message(FATAL_ERROR "the flight image ${IMAGE} executes semihosting calls:\n${hits}")
  elseif(which STREQUAL "TEST_IMAGE" AND count EQUAL 0)
    message(FATAL_ERROR "no semihosting trap found in the test image ${TEST_IMAGE}: the check would not see one")
  endif()
endforeach()
