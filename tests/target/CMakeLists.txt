# The arithmetic digest: the same cases on every target; make test compares the digests across presets.
add_executable(arithmetic_digest arithmetic_digest.cpp)
target_link_libraries(arithmetic_digest PRIVATE srpctl_test_support)
srpctl_target_program(arithmetic_digest)

set(SRPCTL_DIGEST_DIR "${CMAKE_BINARY_DIR}/digests")
set(capture "${CMAKE_CURRENT_SOURCE_DIR}/capture_digest.cmake")
string(REPLACE ";" "|" emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")

add_test(NAME target.arithmetic_digest
  COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:arithmetic_digest>"
          "-DOUTPUT=${SRPCTL_DIGEST_DIR}/arithmetic.txt" -P "${capture}")
# The digests compare-digests.sh compares: label `digest` and target srpctl_digest_programs, so that make demo
# builds and runs only these (ctest -L digest) and not the test suites.
set_tests_properties(target.arithmetic_digest PROPERTIES LABELS digest)
add_custom_target(srpctl_digest_programs)
add_dependencies(srpctl_digest_programs arithmetic_digest)

# The reference arc (reference_arc.hpp): its samples' bits in double and float, compared like the others.
add_executable(reference_arc_digest reference_arc_digest.cpp)
target_link_libraries(reference_arc_digest PRIVATE srpctl_test_support)
srpctl_target_program(reference_arc_digest)
add_test(NAME target.reference_arc_digest
  COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:reference_arc_digest>"
          "-DOUTPUT=${SRPCTL_DIGEST_DIR}/reference_arc.txt" -P "${capture}")
set_tests_properties(target.reference_arc_digest PROPERTIES LABELS digest)
add_dependencies(srpctl_digest_programs reference_arc_digest)

# The Lambert solver onboard (lambert.hpp): its solutions' bits, compared like the others.
add_executable(lambert_digest lambert_digest.cpp)
target_link_libraries(lambert_digest PRIVATE srpctl_test_support)
srpctl_target_program(lambert_digest)
add_test(NAME target.lambert_digest
  COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:lambert_digest>"
          "-DOUTPUT=${SRPCTL_DIGEST_DIR}/lambert.txt" -P "${capture}")
set_tests_properties(target.lambert_digest PROPERTIES LABELS digest)
add_dependencies(srpctl_digest_programs lambert_digest)

# Proof that -ffp-contract=off is what makes the digests agree: the same cases compiled with
# contraction allowed must give a different digest on every target that has a fused multiply-add
# (the Arm and RISC-V cross targets; plain x86-64 has none, so the host is not asked, and neither is the
# LEON3: SPARC V8 has no fused multiply-add instruction, so -ffp-contract=fast changes no bit there).
if(CMAKE_CROSSCOMPILING AND NOT SRPCTL_BOARD STREQUAL "leon3")
  add_executable(arithmetic_digest_fp_contract_fast arithmetic_digest.cpp)
  target_link_libraries(arithmetic_digest_fp_contract_fast PRIVATE srpctl_test_support)
  srpctl_target_program(arithmetic_digest_fp_contract_fast)
  target_compile_options(arithmetic_digest_fp_contract_fast PRIVATE -ffp-contract=fast)
  add_test(NAME target.fp_contract_changes_digest
    COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:arithmetic_digest_fp_contract_fast>"
            "-DOUTPUT=${SRPCTL_DIGEST_DIR}/arithmetic_fp_contract_fast.txt"
            "-DMUST_DIFFER_FROM=${SRPCTL_DIGEST_DIR}/arithmetic.txt" -P "${capture}")
  set_tests_properties(target.fp_contract_changes_digest PROPERTIES DEPENDS target.arithmetic_digest)
endif()

# The bare-metal start-up ends every run with a status: abort() gives 134, a processor fault 135. SPARC traps
# on a misaligned word access, which then ends the run as a fault too: the proof that the trap reaches
# the start-up's handler, so that any misaligned load in the firmware would fail its tests there.
if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
  set(endings abort:134 fault:135)
  if(SRPCTL_BOARD STREQUAL "leon3")
    list(APPEND endings misaligned:135)
  endif()
  foreach(ending IN LISTS endings)
    string(REPLACE ":" ";" ending "${ending}")
    list(GET ending 0 how)
    list(GET ending 1 status)
    string(TOUPPER "${how}" how_upper)
    add_executable(run_ends_by_${how} run_ends_with_failure.cpp)
    target_compile_definitions(run_ends_by_${how} PRIVATE SRPCTL_END_BY_${how_upper})
    srpctl_target_program(run_ends_by_${how})
    set(matches "")
    if(how STREQUAL "misaligned")
      set(matches "-DOUTPUT_MATCHES=processor fault \\(trap type 0x07\\)")  # mem_address_not_aligned
    endif()
    add_test(NAME target.${how}_ends_run_with_status_${status}
      COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:run_ends_by_${how}>"
              "-DEXPECTED=${status}" ${matches} -P "${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake")
  endforeach()
endif()

# The processor-in-the-loop test missions: the paper's plant with thrusters too weak for its gains (its file
# says why), so that saturation and the norm limit act; and a mission of other dimensions (3 states, 1 input,
# 1 output, explicit), flown through the same declaration as the shipped ones.
srpctl_add_mission(NAME pil_saturation MISSION missions/pil-saturation.toml
  PIL_STEPS 300  # the whole 30 s: saturated for 15 s, settled at 17.7 s
  PIL_FAULTS "20:nan@1,30:inf@0,31:-inf@1,40-50:drop,60:set=1e6@0,70:offset=30@1,80:set=-0@0,200:nan,220:offset=30@0,240-250:drop"
  PIL_REQUIRE saturated norm_limited
  PIL_FAULTS_REQUIRE rejection=1 rejection=2 rejection=3 rejection=4 degraded saturated norm_limited)
# Retargeting onboard (guidance.retarget_at): the firmware's own Lambert solve at 60 s, on every target as in SIL.
srpctl_add_mission(NAME leo_retarget MISSION missions/leo-retarget.toml
  PIL_STEPS 120  # the transient, the retargeting at k = 60 and the new arc's first minute
  PIL_FAULTS "20:nan@0,30-33:drop,90:offset=70@1"
  PIL_FAULTS_REQUIRE rejection=1 rejection=2 rejection=4)
srpctl_add_mission(NAME lag_axis MISSION missions/lag-axis.toml
  PIL_STEPS 200
  PIL_FAULTS "30:nan,40:inf,60-75:drop,100:set=1e3,120:offset=5"
  PIL_FAULTS_REQUIRE rejection=1 rejection=2 rejection=3 degraded)

# The step from each declared mission's generated tables, every emitted arithmetic, through faults.
function(srpctl_loop_digest name image)
  add_executable(${image} loop_digest.cpp)
  target_link_libraries(${image} PRIVATE srpctl_${name}_program srpctl_test_support)
  srpctl_target_program(${image})
endfunction()
get_property(missions GLOBAL PROPERTY SRPCTL_MISSIONS)  # every declared mission (srpctl_add_mission)
foreach(name IN LISTS missions)
  srpctl_loop_digest(${name} loop_digest_${name})
  add_test(NAME target.loop_digest.${name}
    COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:loop_digest_${name}>"
            "-DOUTPUT=${SRPCTL_DIGEST_DIR}/loop_${name}.txt" -P "${capture}")
  set_tests_properties(target.loop_digest.${name} PROPERTIES LABELS digest)
  add_dependencies(srpctl_digest_programs loop_digest_${name})
endforeach()
# The paper loop at -Os, the size-optimised build whose footprint bench/firmware reports next to the
# preset's: the same bits as the preset's build (and, through compare-digests.sh, on every target).
srpctl_loop_digest(paper loop_digest_paper_os)
target_compile_options(loop_digest_paper_os PRIVATE -Os)  # after the preset's -O3: the last -O wins
add_test(NAME target.loop_digest.paper.os
  COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:loop_digest_paper_os>"
          "-DOUTPUT=${SRPCTL_DIGEST_DIR}/loop_paper_os.txt" "-DMUST_EQUAL=${SRPCTL_DIGEST_DIR}/loop_paper.txt"
          -P "${capture}")
set_tests_properties(target.loop_digest.paper.os PROPERTIES DEPENDS target.loop_digest.paper LABELS digest)
add_dependencies(srpctl_digest_programs loop_digest_paper_os)

# Replay (docs/trace-format.md): the paper mission's loop driven by the committed fault trace on every
# target (its two measurements per step are the paper's outputs); the digest of every command bit, status
# and counter must agree across targets (compare-digests.sh). Bare metal reads the trace through
# semihosting (QEMU -append PATH).
set(SRPCTL_FAULT_TRACE "${CMAKE_CURRENT_SOURCE_DIR}/traces/faults.trace")
if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
  set(trace_args "-append|${SRPCTL_FAULT_TRACE}")
else()
  set(trace_args "${SRPCTL_FAULT_TRACE}")
endif()
add_test(NAME target.replay.paper
  COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:replay_paper>"
          "-DARGS=${trace_args}" "-DOUTPUT=${SRPCTL_DIGEST_DIR}/replay_paper.txt" -P "${capture}")
set_tests_properties(target.replay.paper PROPERTIES LABELS digest)
add_dependencies(srpctl_digest_programs replay_paper)

set(pil_check "${PROJECT_SOURCE_DIR}/cmake/pil_check.py")
# The comparison sees a change: the q31 closed-loop trace (recorded by its PIL test) replayed through the
# double lane must differ.
set(stem "${CMAKE_BINARY_DIR}/pil/paper-q31-closed-loop/observer-lqr-dob-q31")
if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
  set(trace_args -append "${stem}.trace double")
else()
  set(trace_args "${stem}.trace" double)
endif()
add_test(NAME target.pil.paper.other_lane_differs
  COMMAND /usr/bin/python3 "${pil_check}" --expected "${stem}.expected" --must-differ --
          ${CMAKE_CROSSCOMPILING_EMULATOR} "$<TARGET_FILE:replay_paper>" ${trace_args})
set_tests_properties(target.pil.paper.other_lane_differs PROPERTIES DEPENDS target.pil.paper.q31.closed-loop)

# The replay program run with ARGN, expected to exit EXPECTED with output matching MATCHES (expect_status.cmake):
# on bare metal its arguments are the kernel command line (-append), hosted its argv.
function(srpctl_replay_exit_test name expected matches)
  if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
    list(JOIN ARGN " " line)
    set(args "-append|${line}")
  else()
    list(JOIN ARGN "|" args)
  endif()
  add_test(NAME ${name}
    COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:replay_paper>" "-DARGS=${args}"
            "-DEXPECTED=${expected}" "-DOUTPUT_MATCHES=${matches}" -P "${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake")
endfunction()

# A lane the image does not have is refused (exit 2), before any step.
srpctl_replay_exit_test(target.replay.unknown_arithmetic_exits_2 2
  "replay: error: arithmetic \"half\": expected one this image has: double float q31" "${SRPCTL_FAULT_TRACE}" half)

# A line longer than 511 bytes is malformed (exit 2 at its line), not the end of the trace: the 600-byte
# comment of traces/overlong-line.trace used to end the replay silently before its steps (tests/fuzz).
srpctl_replay_exit_test(target.replay.overlong_line_exits_2 2
  "replay: trace line 2: error: a line is longer than 511 bytes" "${CMAKE_CURRENT_SOURCE_DIR}/traces/overlong-line.trace")

# The board itself (board.hpp): the clock it reports (on QEMU's netduinoplus2, which has no RCC, the fall-back to
# the internal oscillator; SRPCTL_BOARD_EXPECT_CLOCK) and the sample timer's overrun count; then the board's own
# test images (SRPCTL_BOARD_TESTS, in its folder), each exit 0.
add_executable(board_check board_check.cpp)
srpctl_target_program(board_check)
add_test(NAME target.board.${SRPCTL_BOARD}.clock_and_timer
  COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:board_check>" -DEXPECTED=0
          "-DOUTPUT_MATCHES=board_check: clock ${SRPCTL_BOARD_EXPECT_CLOCK}, timer overruns 2"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake")
foreach(source IN LISTS SRPCTL_BOARD_TESTS)
  get_filename_component(stem "${source}" NAME_WE)
  add_executable(board_${stem} "${source}")
  target_include_directories(board_${stem} PRIVATE ${SRPCTL_BOARD_INCLUDE_DIRS})
  srpctl_target_program(board_${stem})
  add_test(NAME target.board.${SRPCTL_BOARD}.${stem}
    COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM=$<TARGET_FILE:board_${stem}>" -DEXPECTED=0
            -P "${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake")
endforeach()

# A flight image never executes a semihosting call (docs/porting.md): the HIL peer, disassembled, holds no
# semihosting trap (the board's SRPCTL_BOARD_SEMIHOSTING_TRAP; Arm: BKPT, on silicon without a debugger a
# HardFault). Its HIL tests run it without semihosting.
if(SRPCTL_BOARD_SEMIHOSTING_TRAP)
  add_test(NAME target.board.${SRPCTL_BOARD}.flight_image_has_no_semihosting
    COMMAND "${CMAKE_COMMAND}" "-DOBJDUMP=${CMAKE_OBJDUMP}" "-DTRAP=${SRPCTL_BOARD_SEMIHOSTING_TRAP}" "-DIMAGE=$<TARGET_FILE:hil_paper>"
            "-DTEST_IMAGE=$<TARGET_FILE:replay_paper>" -P "${CMAKE_CURRENT_SOURCE_DIR}/no_semihosting.cmake")
endif()
