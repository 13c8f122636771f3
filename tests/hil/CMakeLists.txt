# Hardware in the loop (docs/hostsim.md "hostsim hil", docs/protocol.md): the link faults, each detected,
# counted and survived, and the peer's rules. Cross presets use the host build's
# hostsim (srpctl_native_hostsim), as srpctl_add_gains uses its gaingen.
srpctl_native_hostsim(hostsim hostsim_dep)

# The per-mission HIL tests come with each mission's declaration (srpctl_add_mission, cmake/SrpctlMission.cmake);
# here the link faults, bad input and the peer's message rules, on this preset's target.
srpctl_hil_target(target steps)
set(check "${PROJECT_SOURCE_DIR}/cmake/hil_check.cmake")
set(work "${CMAKE_CURRENT_BINARY_DIR}/out")

include("${PROJECT_SOURCE_DIR}/cmake/copy_with.cmake")

# Link faults, both directions, each detected (counted in metrics.json "link"), survived (the trajectory
# stays identical to SIL: every one is recovered by a retry) and not hanging (short timeouts).
set(paper "${PROJECT_SOURCE_DIR}/missions/paper.toml")
set(fault_steps 200)
set(peer_counter "\"peer\": {[^}]*")
set(host_counter "\"host\": {[^}]*")
# name@spec@metrics regexes (the spec has @ too; regexes separated by &&). tx.duplicate: the peer answers
# the repeat from its cache, so the host sees a duplicate reply too.
set(faults
  "corrupt@corrupt@10,rx.corrupt@20@${peer_counter}\"(crc_errors|truncated)\": [1-9]&&${host_counter}\"(crc_errors|truncated)\": [1-9]"
  "truncate@truncate@10,rx.truncate@20@${peer_counter}\"(truncated|crc_errors)\": [1-9]&&${host_counter}\"(truncated|crc_errors)\": [1-9]"
  "oversize@oversize@10,rx.oversize@20@${peer_counter}\"oversized\": 1&&${host_counter}\"oversized\": 1"
  "duplicate@duplicate@10,rx.duplicate@20@${peer_counter}\"duplicates\": 1&&${host_counter}\"duplicates\": 2"
  "reorder@reorder@10,rx.reorder@20@${peer_counter}\"stale\": 1&&${host_counter}\"stale\": 1"
  "drop@drop@10,rx.drop@20@${host_counter}\"timeouts\": 2&&${peer_counter}\"duplicates\": 1"
  "garbage@garbage@10,rx.garbage@20,garbage@30+5@\"tx\": {[^}]*\"garbage\": 6&&${host_counter}\"lost_samples\": 0"
  "mixed@seed=7,corrupt=0.01,truncate=0.01,oversize=0.005,duplicate=0.01,reorder=0.01,drop=0.01,garbage=0.01@${host_counter}\"lost_samples\": 0&&${host_counter}\"retries\": [1-9]")
if(CMAKE_CROSSCOMPILING)
  set(faults "mixed@seed=7,corrupt=0.01,truncate=0.01,duplicate=0.01,reorder=0.01,drop=0.01,garbage=0.01@${host_counter}\"lost_samples\": 0")
  set(fault_steps 100)
endif()
if(NOT CMAKE_CROSSCOMPILING)
  set(timeout 100)
else()
  set(timeout 500)  # above the emulators' p99 round trip (bench/hil); a late reply is only a retry
endif()
foreach(entry IN LISTS faults)
  string(REPLACE "@" ";" parts "${entry}")  # name;spec...;regexes: the spec has '@' too
  list(GET parts 0 fault)
  list(LENGTH parts n)
  math(EXPR last "${n} - 1")
  list(GET parts ${last} regexes)
  list(SUBLIST parts 1 ${last} spec_parts)
  list(REMOVE_AT spec_parts -1)
  list(JOIN spec_parts "@" spec)
  add_test(NAME hil.${target}.fault.${fault}
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=${hostsim}" "-DMISSION=${paper}" -DMETHOD=observer-lqr-dob -DARITH=double
            -DTARGET=${target} "-DIMAGE=$<TARGET_FILE:hil_paper>" "-DWORK=${work}/fault-${fault}"
            "-DSTEPS=${fault_steps}" -DCOMPARE_RUN=ON "-DEXTRA=--timeout-ms|${timeout}|--link-faults|${spec}"
            "-DEXPECT_OUTPUT=identical over [0-9]+ steps" "-DMETRICS_REGEX=${regexes}" -P "${check}")
endforeach()

if(NOT CMAKE_CROSSCOMPILING)
  # A silent stretch longer than the retries: samples lost, the thrusters hold the last command, the
  # peer steps over the lost samples without measurements; HIL then differs from SIL from that sample on.
  add_test(NAME hil.host.fault.silence_loses_samples
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=${hostsim}" "-DMISSION=${paper}" -DMETHOD=observer-lqr-dob -DARITH=double
            -DTARGET=host "-DIMAGE=$<TARGET_FILE:hil_paper>" "-DWORK=${work}/fault-silence" -DSTEPS=${fault_steps}
            "-DEXTRA=--timeout-ms|100|--attempts|2|--link-faults|silence@50+3" -DEXPECT_STATUS=1
            "-DEXPECT_OUTPUT=differ: step 50 " "-DMETRICS_REGEX=${host_counter}\"lost_samples\": 3&&${peer_counter}\"gap_steps\": 3"
            -P "${check}")
  # Silent for longer than --max-lost: the run ends with the error, nothing written.
  add_test(NAME hil.host.fault.silent_peer_after_hello_ends_run
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=${hostsim}" "-DMISSION=${paper}" -DMETHOD=observer-lqr-dob -DARITH=double
            -DTARGET=host "-DIMAGE=$<TARGET_FILE:hil_paper>" "-DWORK=${work}/silent-after-hello" -DSTEPS=${fault_steps}
            "-DEXTRA=--timeout-ms|100|--attempts|2|--max-lost|5|--link-faults|silence@20+1000" -DEXPECT_STATUS=1
            "-DEXPECT_OUTPUT=the peer is silent: no COMMAND for 5 samples in a row" -P "${check}")
  # A peer that never answers HELLO.
  add_test(NAME hil.host.fault.silent_peer_never_answers
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=${hostsim}" "-DMISSION=${paper}" -DMETHOD=observer-lqr-dob -DARITH=double
            -DTARGET=host "-DIMAGE=${CMAKE_CURRENT_SOURCE_DIR}/silent-peer.sh" "-DWORK=${work}/silent-peer"
            "-DEXTRA=--hello-timeout-ms|100|--attempts|3" -DEXPECT_STATUS=1
            "-DEXPECT_OUTPUT=the peer is silent: no HELLO_ACK to 3 HELLOs of 100 ms each" -P "${check}")
  # A peer that exits.
  add_test(NAME hil.host.fault.peer_exits
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=${hostsim}" "-DMISSION=${paper}" -DMETHOD=observer-lqr-dob -DARITH=double
            -DTARGET=host "-DIMAGE=/bin/false" "-DWORK=${work}/peer-exits" -DEXPECT_STATUS=1
            "-DEXPECT_OUTPUT=the peer \\(/bin/false\\) exited with status 1" -P "${check}")
  # Bad input: another method than the tables', an image of another mission file.
  add_test(NAME hil.host.other_method_is_bad_input
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=${hostsim}" "-DMISSION=${paper}" -DMETHOD=observer-lqr-dob -DARITH=double
            -DTARGET=host "-DIMAGE=$<TARGET_FILE:hil_paper>" "-DWORK=${work}/other-method" "-DEXTRA=--method|lqr"
            -DEXPECT_STATUS=2 "-DEXPECT_OUTPUT=error: --method lqr: the peer's tables implement the mission's own design, observer-lqr-dob"
            -P "${check}")
  add_test(NAME hil.host.image_of_another_mission_is_bad_input
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=${hostsim}" "-DMISSION=${PROJECT_SOURCE_DIR}/missions/leo-cubesat.toml"
            -DMETHOD=observer-lqr-dob -DARITH=double -DTARGET=host "-DIMAGE=$<TARGET_FILE:hil_paper>"
            "-DWORK=${work}/other-mission" -DEXPECT_STATUS=2
            "-DEXPECT_OUTPUT=the peer flies other tables than this mission's design: the peer's are of mission .paper. \\(4\\+2 states, 2 inputs, 2 outputs, tables sha256 [0-9a-f]+\\), this mission's .leo-cubesat. .*: the dimensions differ"
            -P "${check}")
  # Firmware is identified by its tables: the paper mission with another sensor seed, Monte Carlo sigma and a
  # comment flies with the paper's peer; with another weight (other gains, same dimensions) it is refused.
  file(READ "${paper}" text)
  string(REPLACE "seed = 1\n" "seed = 99  # another sensor noise draw\n" same_tables "${text}")
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/paper-other-seed.toml" "# the paper mission, another sensor seed\n${same_tables}")
  add_test(NAME hil.host.same_tables_other_seed_flies
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=${hostsim}" "-DMISSION=${CMAKE_CURRENT_BINARY_DIR}/paper-other-seed.toml"
            -DMETHOD=observer-lqr-dob -DARITH=q31 -DTARGET=host "-DIMAGE=$<TARGET_FILE:hil_paper>"
            "-DWORK=${work}/other-seed" -DSTEPS=500 "-DEXPECT_OUTPUT=identical over 500 steps" -P "${check}")
  copy_with("${paper}" R "[2.0, 2.0]" "${CMAKE_CURRENT_BINARY_DIR}/paper-other-gains.toml")
  add_test(NAME hil.host.other_gains_are_bad_input
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=${hostsim}" "-DMISSION=${CMAKE_CURRENT_BINARY_DIR}/paper-other-gains.toml"
            -DMETHOD=observer-lqr-dob -DARITH=double -DTARGET=host "-DIMAGE=$<TARGET_FILE:hil_paper>"
            "-DWORK=${work}/other-gains" -DEXPECT_STATUS=2
            "-DEXPECT_OUTPUT=the peer flies other tables than this mission's design: .*: the gains, limits or Q formats differ"
            -P "${check}")
endif()

if(NOT CMAKE_CROSSCOMPILING)
  # The peer's message rules, driven directly with independently built frames (tests/hil/peer_protocol_test.py).
  add_test(NAME hil.host.peer_message_rules
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/peer_protocol_test.py" "$<TARGET_FILE:hil_paper>"
            "${CMAKE_BINARY_DIR}/srpctl-missions/paper/include/srpctl/gains/paper.hpp")
  # hostsim killed while it waits: the peer dies with it (PR_SET_PDEATHSIG), even one that ignores its
  # input as an emulator does; no QEMU is left behind.
  add_test(NAME hil.host.peer_dies_with_hostsim
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/peer_dies_with_hostsim.py" "${hostsim}" "${paper}"
            "${CMAKE_CURRENT_SOURCE_DIR}/silent-peer.sh" "${work}/killed")
  # More samples than the 32-bit sequence numbers carry (they do not wrap, docs/protocol.md): refused before the
  # peer starts. The leo-cubesat mission over 2^32 - 1 s at 1 s samples: 2^32 samples, k = 0 ... 2^32 - 1.
  copy_with("${PROJECT_SOURCE_DIR}/missions/leo-cubesat.toml" horizon 4294967295.0
            "${CMAKE_CURRENT_BINARY_DIR}/leo-cubesat-2p32-samples.toml")
  add_test(NAME hil.host.more_samples_than_sequence_numbers_is_bad_input
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=${hostsim}" "-DMISSION=${CMAKE_CURRENT_BINARY_DIR}/leo-cubesat-2p32-samples.toml"
            -DMETHOD=observer-lqr-dob -DARITH=double -DTARGET=host "-DIMAGE=$<TARGET_FILE:hil_leo_cubesat>"
            "-DWORK=${work}/2p32-samples" -DEXPECT_STATUS=2
            "-DEXPECT_OUTPUT=the horizon has 4294967296 samples; a HIL session carries at most 4294967294 \\(32-bit sequence numbers"
            -P "${check}")
  # A bad --link-faults is bad input.
  add_test(NAME hil.host.bad_link_fault_spec_is_bad_input
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=${hostsim}" "-DMISSION=${paper}" -DMETHOD=observer-lqr-dob -DARITH=double
            -DTARGET=host "-DIMAGE=$<TARGET_FILE:hil_paper>" "-DWORK=${work}/bad-spec" "-DEXTRA=--link-faults|flip@3"
            -DEXPECT_STATUS=2 "-DEXPECT_OUTPUT=--link-faults: \"flip@3\": unknown fault \"flip\"" -P "${check}")
  # The targets are the builds' (bin/hil-peer.json, docs/porting.md): an image is flown as the target its build
  # names, and a name no build has is refused with the names found.
  add_test(NAME hil.host.image_of_another_target_is_bad_input
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=${hostsim}" "-DMISSION=${paper}" -DMETHOD=observer-lqr-dob -DARITH=double
            -DTARGET=cortex-m4f "-DIMAGE=$<TARGET_FILE:hil_paper>" "-DWORK=${work}/other-target" -DEXPECT_STATUS=2
            "-DEXPECT_OUTPUT=--target: the image [^ ]+ is a peer of target \"host\" \\(its hil-peer.json\\), not \"cortex-m4f\""
            -P "${check}")
  add_test(NAME hil.host.unknown_target_lists_the_builds
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=${hostsim}" "-DMISSION=${paper}" -DMETHOD=observer-lqr-dob -DARITH=double
            -DTARGET=pdp11 -DIMAGE= "-DWORK=${work}/unknown-target" -DEXPECT_STATUS=2
            "-DEXPECT_OUTPUT=--target: unknown target \"pdp11\"; the builds beside this hostsim's have: host[,)a-z0-9 -]*"
            -P "${check}")
endif()

# The peer by address (--peer serial:DEVICE / tcp:HOST:PORT, docs/hil.md), tested without hardware
# (tests/hil/peer_link_test.py): pseudo-terminal pairs and TCP servers made by socat with the host peers,
# QEMU's -serial pty and -chardev socket with the Cortex-M4F image. Label hil-link.
find_program(SRPCTL_SOCAT socat)
set(link_test "${CMAKE_CURRENT_SOURCE_DIR}/peer_link_test.py")
if(NOT CMAKE_CROSSCOMPILING AND SRPCTL_SOCAT)
  # Every shipped mission over a serial line and over TCP, lock-step, identical to SIL (cmp), through one
  # fault of each kind that a retry recovers (100 ms timeouts: the drops cost 2 x 100 ms).
  set(link_faults "corrupt@10,rx.drop@20,garbage@30,rx.truncate@40,duplicate@50,rx.reorder@60,oversize@70,drop@80")
  foreach(entry IN ITEMS paper=paper leo_cubesat=leo-cubesat leo_orbit_raise=leo-orbit-raise
                         explicit_example=explicit-example)
    string(REPLACE "=" ";" entry "${entry}")
    list(GET entry 0 name)
    list(GET entry 1 file)
    foreach(via IN ITEMS pty tcp)
      add_test(NAME hil.host.link.${via}.${name}
        COMMAND /usr/bin/python3 "${link_test}" fly-${via} --hostsim "${hostsim}"
                --mission "${PROJECT_SOURCE_DIR}/missions/${file}.toml" --peer-image "$<TARGET_FILE:hil_${name}>"
                --steps 2000 --faults "${link_faults}" --work "${work}/link-${via}-${name}")
    endforeach()
  endforeach()
  # The link's failures: exit 1 within a bounded time, a clear message, the outputs complete files (the
  # samples flown, a prefix of SIL's CSV, when the link failed mid-run).
  foreach(case IN ITEMS no-device busy refused peer-killed unplugged)
    string(REPLACE "-" "_" test_name "${case}")
    add_test(NAME hil.host.link.${test_name}
      COMMAND /usr/bin/python3 "${link_test}" ${case} --hostsim "${hostsim}" --mission "${paper}"
              --peer-image "$<TARGET_FILE:hil_paper>" --steps 200 --work "${work}/link-${case}")
  endforeach()
  # Real time at the mission's rate (20 samples of 0.1 s): no deadline miss, the latency statistics sane;
  # a deadline the peer cannot meet (1 us): 3 misses in the grace period, then the halt after 5 overruns.
  add_test(NAME hil.host.link.realtime
    COMMAND /usr/bin/python3 "${link_test}" realtime --hostsim "${hostsim}" --mission "${paper}"
            --peer-image "$<TARGET_FILE:hil_paper>" --steps 20 --work "${work}/link-realtime")
  add_test(NAME hil.host.link.realtime_overruns_halt
    COMMAND /usr/bin/python3 "${link_test}" overruns --hostsim "${hostsim}" --mission "${paper}"
            --peer-image "$<TARGET_FILE:hil_paper>" --steps 40 --work "${work}/link-overruns")
elseif(SRPCTL_PLATFORM_KIND STREQUAL "baremetal" AND SRPCTL_SOCAT)
  # Every emulated board (its QEMU machine from bin/hil-peer.json): the UART on QEMU's pty and socket chardevs.
  foreach(via IN ITEMS pty socket)
    add_test(NAME hil.${target}.link.qemu_${via}
      COMMAND /usr/bin/python3 "${link_test}" qemu-${via} --hostsim "${hostsim}" --mission "${paper}"
              --qemu-image "$<TARGET_FILE:hil_paper>" --steps 100 --faults "corrupt@10,rx.drop@20"
              --work "${work}/link-qemu-${via}")
  endforeach()
endif()
# The board's clock (--board-clock, docs/hil.md): the board's timer releases the samples and the host answers each
# command with the next measurement. On every target the paper mission and a mission srpctl does not ship
# (tests/target's lag-axis: 3 states, 1 input, 1 output) at their own rate (20 samples of 0.1 s), identical to SIL
# with the releases a period apart; then a period no step meets (1 us): late measurements and overruns counted and
# reported, and the halt after 5. On the host also the other shipped missions at a 20 ms period (their sample
# times are 1 s and 0.05 s) and lag-axis at 20 ms.
set(lag_axis "${PROJECT_SOURCE_DIR}/tests/target/missions/lag-axis.toml")
set(board_clock_missions "paper=${paper}=0" "lag_axis=${lag_axis}=0")
if(NOT CMAKE_CROSSCOMPILING)
  list(APPEND board_clock_missions "leo_cubesat=${PROJECT_SOURCE_DIR}/missions/leo-cubesat.toml=20"
       "leo_orbit_raise=${PROJECT_SOURCE_DIR}/missions/leo-orbit-raise.toml=20"
       "explicit_example=${PROJECT_SOURCE_DIR}/missions/explicit-example.toml=20" "lag_axis_20ms=${lag_axis}=20")
endif()
foreach(entry IN LISTS board_clock_missions)
  string(REPLACE "=" ";" entry "${entry}")
  list(GET entry 0 name)
  list(GET entry 1 file)
  list(GET entry 2 period_ms)
  string(REGEX REPLACE "_20ms$" "" image "${name}")
  add_test(NAME hil.${target}.link.board_clock.${name}
    COMMAND /usr/bin/python3 "${link_test}" board-clock --hostsim "${hostsim}" --mission "${file}"
            --peer-image "$<TARGET_FILE:hil_${image}>" --steps 20 --period-ms ${period_ms}
            --work "${work}/board-clock-${name}")
endforeach()
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME hil.host.link.board_clock_faults
    COMMAND /usr/bin/python3 "${link_test}" board-faults --hostsim "${hostsim}" --mission "${paper}"
            --peer-image "$<TARGET_FILE:hil_paper>" --steps 20 --work "${work}/board-faults")
  # One clock at a time; the deadline of a board-clocked flight is the board's.
  add_test(NAME hil.host.realtime_and_board_clock_is_bad_input
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=${hostsim}" "-DMISSION=${paper}" -DMETHOD=observer-lqr-dob -DARITH=double
            -DTARGET=host "-DIMAGE=$<TARGET_FILE:hil_paper>" "-DWORK=${work}/two-clocks" "-DEXTRA=--realtime|--board-clock"
            -DEXPECT_STATUS=2 "-DEXPECT_OUTPUT=--realtime and --board-clock: expected one clock" -P "${check}")
  add_test(NAME hil.host.board_clock_deadline_is_bad_input
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=${hostsim}" "-DMISSION=${paper}" -DMETHOD=observer-lqr-dob -DARITH=double
            -DTARGET=host "-DIMAGE=$<TARGET_FILE:hil_paper>" "-DWORK=${work}/board-deadline"
            "-DEXTRA=--board-clock|--deadline-ms|5" -DEXPECT_STATUS=2
            "-DEXPECT_OUTPUT=--deadline-ms needs --realtime \\(with --board-clock the deadline is the board's" -P "${check}")
endif()
add_test(NAME hil.${target}.link.board_clock_overruns
  COMMAND /usr/bin/python3 "${link_test}" board-overruns --hostsim "${hostsim}" --mission "${paper}"
          --peer-image "$<TARGET_FILE:hil_paper>" --steps 30 --work "${work}/board-overruns")
get_property(link_tests DIRECTORY PROPERTY TESTS)
list(FILTER link_tests INCLUDE REGEX "\\.link\\.")
if(link_tests)
  set_tests_properties(${link_tests} PROPERTIES LABELS hil-link TIMEOUT 120)
endif()
