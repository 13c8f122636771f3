# A shipped mission's declared [firmware] q31 ranges hold (docs/mission-format.md, [firmware]): each of
#   `hostsim ranges MISSION --runs 0`  the truth's nominal double run (docs/hostsim.md, "Proposing fixed-point
#                                      ranges"), which warns `hostsim ranges: warning: firmware.KEY: ...` for each
#                                      declared range it exceeds,
#   `gaingen check MISSION`            the design model's nominal run (srpctl/gaingen/design_model_run.hpp), which
#                                      warns `gaingen check: warning: firmware.KEY ...`, and
#   `hostsim run MISSION --arith q31`  the q31 firmware flown (docs/hostsim.md, "Fixed point against its design"),
#                                      which warns `hostsim run: warning: METHOD q31: firmware.KEY ...` for each
#                                      signal beyond its declared range and `... the firmware reported
#                                      range_exceeded ...` for the firmware's own report (a mission without q31
#                                      tables skips it), and
#   `hostsim montecarlo MISSION --arith q31 --runs RUNS --seed 1`  the same per run of a campaign of the mission's
#                                      [montecarlo] dispersions, which warns `hostsim montecarlo: warning: N rows
#                                      whose q31 signals left a declared [firmware] range`,
# must exit 0 without such a warning. Registered per declared mission (SRPCTL_MISSIONS) in tests/host/CMakeLists.txt.
# RUNS is 200, or 50 for a mission whose truth has [forces] (tests/host/CMakeLists.txt: under the sanitizers a run
# of leo-orbit-raise's 20x20 field, drag and third bodies costs 30 times a two-body run; 200 took 82 s of make test).
#   cmake -DHOSTSIM=... -DGAINGEN=... -DMISSION=file.toml -DWORK=dir [-DRUNS=n] -P ranges_hold_test.cmake
if(NOT DEFINED RUNS)
  set(RUNS 200)
endif()
foreach(tool hostsim gaingen q31 montecarlo)
  if(tool STREQUAL "hostsim")
    set(command "${HOSTSIM}" ranges "${MISSION}" --runs 0 --jobs 1)
  elseif(tool STREQUAL "gaingen")
    set(command "${GAINGEN}" check "${MISSION}")
  elseif(tool STREQUAL "q31")
    file(REMOVE_RECURSE "${WORK}")
    set(command "${HOSTSIM}" run "${MISSION}" --arith q31 --method own --out "${WORK}")
  else()
    file(REMOVE_RECURSE "${WORK}")
    set(command "${HOSTSIM}" montecarlo "${MISSION}" --arith q31 --method own --runs ${RUNS} --seed 1 --jobs 2
                --out "${WORK}")
  endif()
  execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(tool MATCHES "q31|montecarlo" AND status EQUAL 2 AND err MATCHES "the mission emits no q31 tables")
    message(STATUS "${tool}: the mission emits no q31 tables")
    continue()
  endif()
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${tool} on ${MISSION}: exit ${status}:\n${out}${err}")
  endif()
  string(REGEX MATCHALL "[^\n]*warning: (([^\n]* q31: )?(firmware\\.|the firmware reported)|[0-9]+ rows whose q31)[^\n]*"
         exceeded "${err}")
  if(exceeded)
    string(REPLACE ";" "\n" exceeded "${exceeded}")
    message(FATAL_ERROR "${MISSION}: a declared [firmware] range is exceeded (${tool}):\n${exceeded}\n"
                        "(`hostsim ranges ${MISSION}` proposes ranges)")
  endif()
  message(STATUS "${tool}: no declared range exceeded")
endforeach()
