# gaingen's command line, end to end (design.md 2.4):
#   CASE=reproducible  two runs on the same mission give byte-identical gains.hpp and design.json
#   CASE=bad-input     a mission with an unknown key: exit 2, FILE:LINE:COL: error: KEY message, nothing written
#   CASE=infeasible    an uncontrollable explicit plant: exit 3 with the reason, nothing written
#   CASE=missing       a missing file: exit 2
#   cmake -DGAINGEN=... -DMISSION=... -DWORK=dir -DCASE=... -P cli_test.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
function(run_gaingen out_var status_var)
  execute_process(COMMAND "${GAINGEN}" ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${out_var} "${out}${err}" PARENT_SCOPE)
  set(${status_var} "${status}" PARENT_SCOPE)
endfunction()
function(require_nothing_written dir)
  if(EXISTS "${dir}")
    file(GLOB left "${dir}/*")
    if(left)
      message(FATAL_ERROR "files left behind after a failure: ${left}")
    endif()
  endif()
endfunction()

if(CASE STREQUAL "reproducible")
  run_gaingen(out1 s1 design "${MISSION}" --out "${WORK}/a")
  run_gaingen(out2 s2 design "${MISSION}" --out "${WORK}/b")
  if(NOT s1 EQUAL 0 OR NOT s2 EQUAL 0)
    message(FATAL_ERROR "gaingen design failed: ${out1}")
  endif()
  foreach(f gains.hpp design.json)
    file(SHA256 "${WORK}/a/${f}" h1)
    file(SHA256 "${WORK}/b/${f}" h2)
    if(NOT h1 STREQUAL h2)
      message(FATAL_ERROR "${f} differs between two runs")
    endif()
  endforeach()
  file(GLOB tmp "${WORK}/a/*.tmp*" "${WORK}/a/.*")
  if(tmp)
    message(FATAL_ERROR "temporary files left: ${tmp}")
  endif()
elseif(CASE STREQUAL "bad-input")
  file(READ "${MISSION}" text)
  string(REPLACE "[controller]\n" "[controller]\nsampel_time = 0.1\n" text "${text}")
  file(WRITE "${WORK}/typo.toml" "${text}")
  run_gaingen(out status design "${WORK}/typo.toml" --out "${WORK}/out")
  if(NOT status EQUAL 2)
    message(FATAL_ERROR "exit status ${status}, expected 2: ${out}")
  endif()
  if(NOT out MATCHES "typo.toml:[0-9]+:[0-9]+: error: controller.sampel_time: ")
    message(FATAL_ERROR "message lacks FILE:LINE:COL: error: KEY: ${out}")
  endif()
  require_nothing_written("${WORK}/out")
elseif(CASE STREQUAL "infeasible")
  file(WRITE "${WORK}/uncontrollable.toml" [=[
[mission]
name = "uncontrollable"
[plant]
model = "explicit"
A = [[0.0, 1.0], [0.0, 0.5]]
B = [[1.0], [0.0]]
C = [[1.0, 0.0]]
[controller]
sample_time = 0.1
design = "lqr"
Q = [1.0, 1.0]
R = [1.0]
[observer]
design = "place"
poles = [-2.0, -2.1, -2.2]
disturbance = true
[scenario]
horizon = 10.0
]=])
  run_gaingen(out status design "${WORK}/uncontrollable.toml" --out "${WORK}/out")
  if(NOT status EQUAL 3)
    message(FATAL_ERROR "exit status ${status}, expected 3: ${out}")
  endif()
  if(NOT out MATCHES "uncontrollable.toml: error: design infeasible: .*stabiliz")
    message(FATAL_ERROR "message lacks the reason: ${out}")
  endif()
  require_nothing_written("${WORK}/out")
elseif(CASE STREQUAL "missing")
  run_gaingen(out status check "${WORK}/no-such-mission.toml")
  if(NOT status EQUAL 2)
    message(FATAL_ERROR "exit status ${status}, expected 2: ${out}")
  endif()
else()
  message(FATAL_ERROR "unknown CASE ${CASE}")
endif()
message("${CASE}: ok")
