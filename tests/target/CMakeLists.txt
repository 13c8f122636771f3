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
foreach(mission IN ITEMS paper leo-cubesat explicit-example)
  string(REPLACE "-" "_" name "${mission}")
  string(TOUPPER "${name}" upper)
  add_executable(loop_digest_${name} loop_digest.cpp)
  target_link_libraries(loop_digest_${name} PRIVATE srpctl::firmware)
  srpctl_target_program(loop_digest_${name})
  srpctl_add_gains(TARGET loop_digest_${name} MISSION "${PROJECT_SOURCE_DIR}/missions/${mission}.toml" NAME ${name})
  target_compile_definitions(loop_digest_${name} PRIVATE
    "SRPCTL_GAINS_HEADER=<srpctl/gains/${name}.hpp>" "SRPCTL_GAINS_NAMESPACE=srpctl::gains::${name}"
    "SRPCTL_GAINS_FLOAT=SRPCTL_GAINS_${upper}_FLOAT" "SRPCTL_GAINS_Q31=SRPCTL_GAINS_${upper}_Q31")
  add_test(NAME target.loop_digest.${mission}
    COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:loop_digest_${name}>"
            "-DOUTPUT=${SRPCTL_DIGEST_DIR}/loop_${name}.txt" -P "${capture}")
endforeach()

# Replay (docs/trace-format.md): each shipped mission's loop driven by the committed fault trace on
# every target; the digest of every command bit, status and counter must agree across targets
# (compare-digests.sh). Bare metal reads the trace through semihosting (QEMU -append PATH).
set(SRPCTL_FAULT_TRACE "${CMAKE_CURRENT_SOURCE_DIR}/traces/faults.trace")
foreach(mission IN ITEMS paper leo-cubesat explicit-example)
  string(REPLACE "-" "_" name "${mission}")
  string(TOUPPER "${name}" upper)
  add_executable(replay_${name} "${PROJECT_SOURCE_DIR}/firmware/replay/replay.cpp")
  target_include_directories(replay_${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(replay_${name} PRIVATE srpctl::firmware)
  srpctl_target_program(replay_${name})
  srpctl_add_gains(TARGET replay_${name} MISSION "${PROJECT_SOURCE_DIR}/missions/${mission}.toml" NAME ${name})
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
