# The arithmetic digest: the same cases on every target; make test compares the digests across presets.
add_executable(arithmetic_digest arithmetic_digest.cpp)
target_link_libraries(arithmetic_digest PRIVATE srpctl::firmware)
srpctl_target_program(arithmetic_digest)

set(SRPCTL_DIGEST_DIR "${CMAKE_BINARY_DIR}/digests")
set(capture "${CMAKE_CURRENT_SOURCE_DIR}/capture_digest.cmake")
string(REPLACE ";" "|" emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")

add_test(NAME target.arithmetic_digest
  COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:arithmetic_digest>"
          "-DOUTPUT=${SRPCTL_DIGEST_DIR}/arithmetic.txt" -P "${capture}")

# Proof that -ffp-contract=off is what makes the digests agree: the same cases compiled with
# contraction allowed must give a different digest on every target that has a fused multiply-add
# (all four cross targets; plain x86-64 has none, so the host is not asked).
if(CMAKE_CROSSCOMPILING)
  add_executable(arithmetic_digest_fp_contract_fast arithmetic_digest.cpp)
  target_link_libraries(arithmetic_digest_fp_contract_fast PRIVATE srpctl::firmware)
  srpctl_target_program(arithmetic_digest_fp_contract_fast)
  target_compile_options(arithmetic_digest_fp_contract_fast PRIVATE -ffp-contract=fast)
  add_test(NAME target.fp_contract_changes_digest
    COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:arithmetic_digest_fp_contract_fast>"
            "-DOUTPUT=${SRPCTL_DIGEST_DIR}/arithmetic_fp_contract_fast.txt"
            "-DMUST_DIFFER_FROM=${SRPCTL_DIGEST_DIR}/arithmetic.txt" -P "${capture}")
  set_tests_properties(target.fp_contract_changes_digest PROPERTIES DEPENDS target.arithmetic_digest)
endif()

# The bare-metal start-up ends every run with a status: abort() gives 134, a processor fault 135.
if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
  foreach(ending IN ITEMS abort:134 fault:135)
    string(REPLACE ":" ";" ending "${ending}")
    list(GET ending 0 how)
    list(GET ending 1 status)
    string(TOUPPER "${how}" how_upper)
    add_executable(run_ends_by_${how} run_ends_with_failure.cpp)
    target_compile_definitions(run_ends_by_${how} PRIVATE SRPCTL_END_BY_${how_upper})
    srpctl_target_program(run_ends_by_${how})
    add_test(NAME target.${how}_ends_run_with_status_${status}
      COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:run_ends_by_${how}>"
              "-DEXPECTED=${status}" -P "${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake")
  endforeach()
endif()

# The step from each shipped mission's generated tables, every emitted arithmetic, through faults.
function(srpctl_loop_digest mission image)
  string(REPLACE "-" "_" name "${mission}")
  string(TOUPPER "${name}" upper)
  add_executable(${image} loop_digest.cpp)
  target_link_libraries(${image} PRIVATE srpctl::firmware)
  srpctl_target_program(${image})
  srpctl_add_gains(TARGET ${image} MISSION "${PROJECT_SOURCE_DIR}/missions/${mission}.toml" NAME ${name})
  target_compile_definitions(${image} PRIVATE
    "SRPCTL_GAINS_HEADER=<srpctl/gains/${name}.hpp>" "SRPCTL_GAINS_NAMESPACE=srpctl::gains::${name}"
    "SRPCTL_GAINS_FLOAT=SRPCTL_GAINS_${upper}_FLOAT" "SRPCTL_GAINS_Q31=SRPCTL_GAINS_${upper}_Q31")
endfunction()
foreach(mission IN ITEMS paper leo-cubesat explicit-example)
  string(REPLACE "-" "_" name "${mission}")
  srpctl_loop_digest(${mission} loop_digest_${name})
  add_test(NAME target.loop_digest.${mission}
    COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:loop_digest_${name}>"
            "-DOUTPUT=${SRPCTL_DIGEST_DIR}/loop_${name}.txt" -P "${capture}")
endforeach()
# The paper loop at -Os, the size-optimised build whose footprint bench/firmware reports next to the
# preset's: the same bits as the preset's build (and, through compare-digests.sh, on every target).
srpctl_loop_digest(paper loop_digest_paper_os)
target_compile_options(loop_digest_paper_os PRIVATE -Os)  # after the preset's -O3: the last -O wins
add_test(NAME target.loop_digest.paper.os
  COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:loop_digest_paper_os>"
          "-DOUTPUT=${SRPCTL_DIGEST_DIR}/loop_paper_os.txt" "-DMUST_EQUAL=${SRPCTL_DIGEST_DIR}/loop_paper.txt"
          -P "${capture}")
set_tests_properties(target.loop_digest.paper.os PROPERTIES DEPENDS target.loop_digest.paper)

# Replay (docs/trace-format.md): each shipped mission's loop driven by the committed fault trace on
# every target; the digest of every command bit, status and counter must agree across targets
# (compare-digests.sh). Bare metal reads the trace through semihosting (QEMU -append PATH).
set(SRPCTL_FAULT_TRACE "${CMAKE_CURRENT_SOURCE_DIR}/traces/faults.trace")
# The PIL test mission (pil-saturation) gets a replay image too (its golden traces below).
foreach(path IN ITEMS missions/paper.toml missions/leo-cubesat.toml missions/explicit-example.toml
                      tests/target/missions/pil-saturation.toml)
  get_filename_component(mission "${path}" NAME_WE)
  string(REPLACE "-" "_" name "${mission}")
  string(TOUPPER "${name}" upper)
  add_executable(replay_${name} "${PROJECT_SOURCE_DIR}/firmware/replay/replay.cpp")
  target_link_libraries(replay_${name} PRIVATE srpctl::firmware)
  srpctl_target_program(replay_${name})
  srpctl_add_gains(TARGET replay_${name} MISSION "${PROJECT_SOURCE_DIR}/${path}" NAME ${name})
  target_compile_definitions(replay_${name} PRIVATE
    "SRPCTL_GAINS_HEADER=<srpctl/gains/${name}.hpp>" "SRPCTL_GAINS_NAMESPACE=srpctl::gains::${name}"
    "SRPCTL_GAINS_FLOAT=SRPCTL_GAINS_${upper}_FLOAT" "SRPCTL_GAINS_Q31=SRPCTL_GAINS_${upper}_Q31"
    "SRPCTL_REPLAY_BAREMETAL=$<STREQUAL:${SRPCTL_PLATFORM_KIND},baremetal>")
  if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
    set(trace_args "-append|${SRPCTL_FAULT_TRACE}")
  else()
    set(trace_args "${SRPCTL_FAULT_TRACE}")
  endif()
  if(NOT mission STREQUAL "paper")
    continue()  # the committed trace has two measurements per step: the paper mission's outputs
  endif()
  add_test(NAME target.replay.${mission}
    COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:replay_${name}>"
            "-DARGS=${trace_args}" "-DOUTPUT=${SRPCTL_DIGEST_DIR}/replay_${name}.txt" -P "${capture}")
endforeach()

# Processor in the loop (docs/trace-format.md "Golden traces"): hostsim flies each mission's own design
# (the only tables its replay image carries) closed loop in one arithmetic, with and without injected sensor
# faults, and records every measurement it delivered and every command, status and counter the firmware
# returned (`hostsim run --golden`, at build time, on the host). Each target's replay image replays the trace
# through that arithmetic's lane and must print the recorded output byte for byte (pil_check.py); the
# asserted statuses prove that the trace reaches the paths it is meant to (rejections, degradation,
# saturation, norm limit). Lengths: enough steps for the transient and the steady state, few enough for QEMU.
#   mission | steps | faults (steps k; @i: component i only)            | statuses asserted
srpctl_native_hostsim(hostsim hostsim_dep)
set(pil_paper_path missions/paper.toml)
set(pil_paper_steps 300)     # 30 s at 0.1 s: settles in 7.7 s
set(pil_paper_faults "40:nan@0,41:nan@1,50:inf@0,51:-inf@1,60-74:drop,90:set=1e12@0,91:set=-1e300@1,110:offset=300,130:set=4.9e-324@0,131:set=-0@1")
set(pil_paper_faults_require "rejection=1;rejection=2;rejection=3;degraded")
set(pil_leo_cubesat_path missions/leo-cubesat.toml)
set(pil_leo_cubesat_steps 400)   # 400 s at 1 s: the saturated transient and the noise-driven steady state
set(pil_leo_cubesat_faults "100:nan@2,120:inf@0,121:-inf@1,150-162:drop,200:set=1e12@0,230:offset=70@1,260:set=4.9e-324@2")
set(pil_leo_cubesat_require "saturated;norm_limited")
set(pil_leo_cubesat_faults_require "rejection=1;rejection=2;rejection=3;rejection=4;degraded;saturated")
set(pil_explicit_example_path missions/explicit-example.toml)
set(pil_explicit_example_steps 300)   # 15 s at 0.05 s
set(pil_explicit_example_faults "40:nan,60:inf,61:-inf,80-95:drop,120:set=100,140:offset=1.5,160:set=-0")
set(pil_explicit_example_faults_require "rejection=1;rejection=2;rejection=3;degraded")
set(pil_pil_saturation_path tests/target/missions/pil-saturation.toml)
set(pil_pil_saturation_steps 300)     # the whole 30 s: saturated for 15 s, settled at 17.7 s
set(pil_pil_saturation_faults "20:nan@1,30:inf@0,31:-inf@1,40-50:drop,60:set=1e6@0,70:offset=30@1,80:set=-0@0,200:nan,220:offset=30@0,240-250:drop")
set(pil_pil_saturation_require "saturated;norm_limited")
set(pil_pil_saturation_faults_require "rejection=1;rejection=2;rejection=3;rejection=4;degraded;saturated;norm_limited")
set(pil_check "${CMAKE_CURRENT_SOURCE_DIR}/pil_check.py")
foreach(mission IN ITEMS paper leo-cubesat explicit-example pil-saturation)
  string(REPLACE "-" "_" name "${mission}")
  set(mission_file "${PROJECT_SOURCE_DIR}/${pil_${name}_path}")
  foreach(arith IN ITEMS double float q31)
    foreach(variant IN ITEMS closed-loop faults)
      set(dir "${CMAKE_BINARY_DIR}/pil/${mission}-${arith}-${variant}")
      set(stem "${dir}/${mission}-observer-lqr-dob-${arith}")
      set(fault_args)
      set(require "${pil_${name}_require}")
      if(variant STREQUAL "faults")
        set(fault_args --sensor-faults "${pil_${name}_faults}")
        set(require "${pil_${name}_faults_require}")
      endif()
      add_custom_command(OUTPUT "${stem}.trace" "${stem}.expected"
        COMMAND "${CMAKE_COMMAND}" -E make_directory "${CMAKE_BINARY_DIR}/pil"
        COMMAND "${hostsim}" run "${mission_file}" --method observer-lqr-dob --arith ${arith}
                --steps ${pil_${name}_steps} ${fault_args} --golden --out "${dir}" > "${dir}.log"
        DEPENDS "${mission_file}" ${hostsim_dep}
        COMMENT "hostsim run --golden: ${mission} ${arith} ${variant}"
        VERBATIM)
      add_custom_target(pil_golden_${name}_${arith}_${variant} ALL DEPENDS "${stem}.trace" "${stem}.expected")
      if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
        set(trace_args -append "${stem}.trace ${arith}")
      else()
        set(trace_args "${stem}.trace" ${arith})
      endif()
      set(require_args)
      foreach(condition IN LISTS require)
        list(APPEND require_args --require ${condition})
      endforeach()
      add_test(NAME target.pil.${mission}.${arith}.${variant}
        COMMAND /usr/bin/python3 "${pil_check}" --expected "${stem}.expected" ${require_args} --
                ${CMAKE_CROSSCOMPILING_EMULATOR} "$<TARGET_FILE:replay_${name}>" ${trace_args})
    endforeach()
  endforeach()
endforeach()

# The comparison sees a change: the q31 closed-loop trace replayed through the double lane must differ.
set(stem "${CMAKE_BINARY_DIR}/pil/paper-q31-closed-loop/paper-observer-lqr-dob-q31")
if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
  set(trace_args -append "${stem}.trace double")
else()
  set(trace_args "${stem}.trace" double)
endif()
add_test(NAME target.pil.paper.other_lane_differs
  COMMAND /usr/bin/python3 "${pil_check}" --expected "${stem}.expected" --must-differ --
          ${CMAKE_CROSSCOMPILING_EMULATOR} "$<TARGET_FILE:replay_paper>" ${trace_args})

# A lane the image does not have is refused (exit 2), before any step.
if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
  set(lane_args "-append|${SRPCTL_FAULT_TRACE} half")
else()
  set(lane_args "${SRPCTL_FAULT_TRACE}|half")
endif()
add_test(NAME target.replay.unknown_arithmetic_exits_2
  COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:replay_paper>" "-DARGS=${lane_args}"
          "-DEXPECTED=2" "-DOUTPUT_MATCHES=replay: error: arithmetic \"half\": expected one this image has: double float q31"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake")
