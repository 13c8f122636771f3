# Requires that IMAGE (a flight image) contains no BKPT instruction, the Arm semihosting trap, and that TEST_IMAGE
# (a test image of the same build) does: the check sees the trap where it is. INSTRUCTION names another
# instruction that only a test image may hold (the LEON3's `ta`, which ends the emulation; no semihosting there).
#   cmake -DOBJDUMP=arm-none-eabi-objdump -DIMAGE=hil.elf -DTEST_IMAGE=replay.elf [-DINSTRUCTION=ta] -P no_semihosting.cmake
if(NOT DEFINED INSTRUCTION)
  set(INSTRUCTION bkpt)
endif()
foreach(which IMAGE TEST_IMAGE)
  execute_process(COMMAND "${OBJDUMP}" -d "${${which}}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${OBJDUMP} -d ${${which}}: exit ${rc}\n${err}")
  endif()
  string(REGEX MATCHALL "[^\n]*\t${INSTRUCTION}[ \t][^\n]*" hits "${out}")
  list(LENGTH hits count)
  message("${${which}}: ${count} ${INSTRUCTION} instructions")
  if(which STREQUAL "IMAGE" AND count GREATER 0)
    message(FATAL_ERROR "the flight image ${IMAGE} executes semihosting calls:\n${hits}")
  elseif(which STREQUAL "TEST_IMAGE" AND count EQUAL 0)
    message(FATAL_ERROR "no ${INSTRUCTION} found in the test image ${TEST_IMAGE}: the check would not see one")
  endif()
endforeach()
