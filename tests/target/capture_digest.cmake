# Runs a target program (through the emulator, if any), requires exit status 0 and a
# "<suite> digest <16 hex> ..." line, and writes that line to OUTPUT (atomically: temp file, rename).
# With MUST_DIFFER_FROM, also requires the digest to differ from the one recorded in that file; with
# MUST_EQUAL, to be the one recorded there.
# ARGS ("a|b") are passed after the program.
#   cmake -DEMULATOR="qemu|-M|..." -DPROGRAM=x.elf [-DARGS=...] -DOUTPUT=digest.txt [-DMUST_DIFFER_FROM=f]
#         [-DMUST_EQUAL=f] -P capture_digest.cmake
string(REPLACE "|" ";" emulator "${EMULATOR}")
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND ${emulator} "${PROGRAM}" ${args} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
message("${out}${err}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} exited with status ${status}")
endif()
string(REGEX MATCH "[a-z_]+ digest [0-9a-f]+ values [0-9]+" line "${out}${err}")
if(line STREQUAL "")
  message(FATAL_ERROR "${PROGRAM} printed no digest line")
endif()
get_filename_component(dir "${OUTPUT}" DIRECTORY)
file(MAKE_DIRECTORY "${dir}")
file(WRITE "${OUTPUT}.tmp" "${line}\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
if(DEFINED MUST_DIFFER_FROM)
  file(READ "${MUST_DIFFER_FROM}" reference)
  string(STRIP "${reference}" reference)
  if(reference STREQUAL line)
    message(FATAL_ERROR "digest unchanged by -ffp-contract=fast: ${line}")
  endif()
  message("differs as expected:\n  ffp-contract=off:  ${reference}\n  ffp-contract=fast: ${line}")
endif()
if(DEFINED MUST_EQUAL)
  file(READ "${MUST_EQUAL}" reference)
  string(STRIP "${reference}" reference)
  if(NOT reference STREQUAL line)
    message(FATAL_ERROR "digest differs from ${MUST_EQUAL}:\n  expected: ${reference}\n  got:      ${line}")
  endif()
  message("equal, as required, to ${MUST_EQUAL}")
endif()
