# `gaingen check`'s report of the design model's nominal run against the [firmware] ranges
# (srpctl/gaingen/design_model_run.hpp; docs/mission-format.md, [firmware]):
#   CASE=leo-disturbance  a copy of missions/leo-cubesat.toml with disturbance_range = 1e-5 (its old value): each
#                         axis EXCEEDED on stdout and warned on stderr, naming hostsim ranges; exit 0; the other
#                         ranges hold. The mission as shipped: every range holds, nothing on stderr.
#   CASE=explicit-state   a copy of missions/explicit-example.toml with state_error_range = [0.5, 5.0]: axis 1 is
#                         flagged (the run starts at x = 1), axis 2 holds.
#   cmake -DGAINGEN=... -DMISSIONS=dir -DWORK=dir -DCASE=... -P range_check_test.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(check_mission file out_var err_var)
  execute_process(COMMAND "${GAINGEN}" check "${file}" RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "gaingen check ${file}: exit ${status} (expected 0): ${out}${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
  set(${err_var} "${err}" PARENT_SCOPE)
endfunction()

function(require_in text what)
  string(FIND "${text}" "${what}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected \"${what}\" in:\n${text}")
  endif()
endfunction()

include("${CMAKE_CURRENT_LIST_DIR}/../../../cmake/copy_with.cmake")

if(CASE STREQUAL "leo-disturbance")
  check_mission("${MISSIONS}/leo-cubesat.toml" out err)
  if(NOT err STREQUAL "")
    message(FATAL_ERROR "gaingen check missions/leo-cubesat.toml: stderr not empty:\n${err}")
  endif()
  string(REGEX MATCHALL "firmware\\.[a-z_]+ \\(axis [a-z0-9]+\\): declared [^\n]*: holds\n" holding "${out}")
  list(LENGTH holding count)
  if(NOT count EQUAL 12)
    message(FATAL_ERROR "expected 12 ranges that hold, found ${count}:\n${out}")
  endif()
  copy_with("${MISSIONS}/leo-cubesat.toml" disturbance_range 1.0e-5 "${WORK}/small.toml")
  check_mission("${WORK}/small.toml" out err)
  foreach(axis x y z)
    require_in("${out}" "firmware.disturbance_range (axis ${axis}): declared 1e-05 m/s^2, reached ")
    string(REGEX MATCH "firmware\\.disturbance_range \\(axis ${axis}\\)[^\n]*: EXCEEDED\n" line "${out}")
    if(NOT line)
      message(FATAL_ERROR "axis ${axis} of disturbance_range not EXCEEDED:\n${out}")
    endif()
    require_in("${err}" "gaingen check: warning: firmware.disturbance_range (axis ${axis}): declared 1e-05 m/s^2, "
                        "the design model's nominal run reaches ")
  endforeach()
  require_in("${err}" "; hostsim ranges ${WORK}/small.toml proposes ranges from the truth\n")
  string(REGEX MATCHALL "gaingen check: warning: " warnings "${err}")
  list(LENGTH warnings count)
  if(NOT count EQUAL 3)
    message(FATAL_ERROR "expected 3 warnings (disturbance_range x, y, z), found ${count}:\n${err}")
  endif()
elseif(CASE STREQUAL "explicit-state")
  copy_with("${MISSIONS}/explicit-example.toml" state_error_range "[0.5, 5.0]" "${WORK}/small.toml")
  check_mission("${WORK}/small.toml" out err)
  string(REGEX MATCH "firmware\\.state_error_range \\(axis 1\\): declared 0\\.5, reached 1\\.000e\\+00 \\(estimate at t = 0 s\\): EXCEEDED\n"
         line "${out}")
  if(NOT line)
    message(FATAL_ERROR "state_error_range axis 1 not flagged as expected:\n${out}")
  endif()
  string(REGEX MATCH "firmware\\.state_error_range \\(axis 2\\): declared 5, reached [^\n]*: holds\n" line "${out}")
  if(NOT line)
    message(FATAL_ERROR "state_error_range axis 2 does not hold:\n${out}")
  endif()
  if(NOT err MATCHES "^gaingen check: warning: firmware\\.state_error_range \\(axis 1\\): declared 0\\.5, the design model's nominal run reaches 1\\.000e\\+00 at t = 0 s; hostsim ranges [^\n]* proposes ranges from the truth\n$")
    message(FATAL_ERROR "expected one warning, on state_error_range axis 1; stderr:\n${err}")
  endif()
else()
  message(FATAL_ERROR "unknown CASE ${CASE}")
endif()
