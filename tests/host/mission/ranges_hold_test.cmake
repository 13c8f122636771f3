# A shipped mission's declared [firmware] q31 ranges hold (docs/mission-format.md, [firmware]): both
#   `hostsim ranges MISSION --runs 0`  the truth's nominal double run (docs/hostsim.md, "Proposing fixed-point
#                                      ranges"), which warns `hostsim ranges: warning: firmware.KEY: ...` for each
#                                      declared range it exceeds, and
#   `gaingen check MISSION`            the design model's nominal run (srpctl/gaingen/design_model_run.hpp), which
#                                      warns `gaingen check: warning: firmware.KEY ...`
# must exit 0 without such a warning. Registered per declared mission (SRPCTL_MISSIONS) in tests/host/CMakeLists.txt.
#   cmake -DHOSTSIM=... -DGAINGEN=... -DMISSION=file.toml -P ranges_hold_test.cmake
foreach(tool hostsim gaingen)
  if(tool STREQUAL "hostsim")
    set(command "${HOSTSIM}" ranges "${MISSION}" --runs 0 --jobs 1)
  else()
    set(command "${GAINGEN}" check "${MISSION}")
  endif()
  execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${tool} on ${MISSION}: exit ${status}:\n${out}${err}")
  endif()
  string(REGEX MATCHALL "[^\n]*warning: firmware\\.[^\n]*" exceeded "${err}")
  if(exceeded)
    string(REPLACE ";" "\n" exceeded "${exceeded}")
    message(FATAL_ERROR "${MISSION}: a declared [firmware] range is exceeded (${tool}):\n${exceeded}\n"
                        "(`hostsim ranges ${MISSION}` proposes ranges)")
  endif()
  message(STATUS "${tool}: no declared range exceeded")
endforeach()
