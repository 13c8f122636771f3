# Runs a target program (through the emulator, if any) and requires exactly exit status EXPECTED, and with
# OUTPUT_MATCHES, output matching that regular expression. ARGS ("a|b") are passed after the program.
#   cmake -DEMULATOR="qemu|-M|..." -DPROGRAM=x.elf [-DARGS=...] -DEXPECTED=134 [-DOUTPUT_MATCHES=re] -P expect_status.cmake
string(REPLACE "|" ";" emulator "${EMULATOR}")
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND ${emulator} "${PROGRAM}" ${args} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
message("${out}${err}")
if(NOT status STREQUAL "${EXPECTED}")
  message(FATAL_ERROR "${PROGRAM}: exit status '${status}', expected ${EXPECTED}")
endif()
if(DEFINED OUTPUT_MATCHES AND NOT "${out}${err}" MATCHES "${OUTPUT_MATCHES}")
  message(FATAL_ERROR "${PROGRAM}: the output does not match '${OUTPUT_MATCHES}'")
endif()
