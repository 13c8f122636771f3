# One HIL test (tests/hil/CMakeLists.txt): optionally `hostsim run` of the same mission, method,
# arithmetic and horizon, then `hostsim hil`; checks the exit status, the output against a regex, the
# CSVs byte for byte (cmp) and metrics.json against regexes.
#   -DHOSTSIM= -DMISSION= -DMETHOD= -DARITH= -DTARGET= -DIMAGE= -DWORK= -DSTEPS=
#   [-DEXTRA=a|b|...] [-DEXPECT_STATUS=0] [-DEXPECT_OUTPUT=regex] [-DCOMPARE_RUN=ON]
#   [-DMETRICS_REGEX=r1&&r2&&...]
if(NOT DEFINED EXPECT_STATUS)
  set(EXPECT_STATUS 0)
endif()
string(REPLACE "|" ";" extra "${EXTRA}")
string(REPLACE "&&" ";" metrics_regex "${METRICS_REGEX}")
set(steps_args)
if(DEFINED STEPS AND NOT STEPS STREQUAL "")
  set(steps_args --steps ${STEPS})
endif()
file(REMOVE_RECURSE "${WORK}")
if(COMPARE_RUN)
  execute_process(COMMAND "${HOSTSIM}" run "${MISSION}" --method ${METHOD} --arith ${ARITH} ${steps_args} --out "${WORK}/run"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "hostsim run exited ${rc}:\n${out}${err}")
  endif()
endif()
string(TIMESTAMP t0 "%s")
execute_process(COMMAND "${HOSTSIM}" hil "${MISSION}" --target ${TARGET} --image "${IMAGE}" --arith ${ARITH} ${steps_args}
                        ${extra} --out "${WORK}/hil"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
message("${out}${err}")
if(NOT rc STREQUAL "${EXPECT_STATUS}")
  message(FATAL_ERROR "hostsim hil exited ${rc}, expected ${EXPECT_STATUS}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT "${out}${err}" MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "the output does not match: ${EXPECT_OUTPUT}")
endif()
if(COMPARE_RUN)
  execute_process(COMMAND cmp "${WORK}/run/${METHOD}.csv" "${WORK}/hil/${METHOD}.csv" RESULT_VARIABLE same OUTPUT_VARIABLE cmp_out)
  if(NOT same EQUAL 0)
    message(FATAL_ERROR "the CSVs of hostsim run and hostsim hil differ: ${cmp_out}")
  endif()
  message("cmp: ${WORK}/run/${METHOD}.csv and ${WORK}/hil/${METHOD}.csv are byte-identical")
endif()
if(metrics_regex)
  file(READ "${WORK}/hil/metrics.json" metrics)
  foreach(r IN LISTS metrics_regex)
    if(NOT metrics MATCHES "${r}")
      message(FATAL_ERROR "metrics.json does not match ${r}:\n${metrics}")
    endif()
  endforeach()
endif()
