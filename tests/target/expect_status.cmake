# Runs a target program (through the emulator, if any) and requires exactly exit status EXPECTED.
#   cmake -DEMULATOR="qemu|-M|..." -DPROGRAM=x.elf -DEXPECTED=134 -P expect_status.cmake
string(REPLACE "|" ";" emulator "${EMULATOR}")
execute_process(COMMAND ${emulator} "${PROGRAM}" RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
message("${out}${err}")
if(NOT status STREQUAL "${EXPECTED}")
  message(FATAL_ERROR "${PROGRAM}: exit status '${status}', expected ${EXPECTED}")
endif()
