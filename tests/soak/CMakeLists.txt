# The soak test (docs/soak.md, tests/soak/soak.py): the leo-cubesat mission in HIL over the host link with the
# random link-fault mix, then in SIL; identical, nothing lost, the counters consistent, memory flat. make test
# flies this short version (half an hour of mission time, 1801 samples, a few seconds); make soak flies 24 h.
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME soak.host.leo_cubesat_short
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/soak.py" --hostsim "$<TARGET_FILE:hostsim>"
            --peer "$<TARGET_FILE:hil_leo_cubesat>" --mission "${PROJECT_SOURCE_DIR}/missions/leo-cubesat.toml"
            --hours 0.5 --interval 0.05 --work "${CMAKE_CURRENT_BINARY_DIR}/out/short")
  # AddressSanitizer's quarantine keeps freed blocks (each sample's frames and replies) out of reuse, up to
  # 256 MiB: hostsim's memory would grow with the samples flown under make test's sanitizer build though it
  # frees them. Without the quarantine ASan reuses them as the ordinary allocator does (no effect on other
  # builds).
  set_tests_properties(soak.host.leo_cubesat_short PROPERTIES TIMEOUT 300
    ENVIRONMENT "ASAN_OPTIONS=quarantine_size_mb=0:thread_local_quarantine_size_kb=0")
  # Bad input exits 2 naming it: a peer of other tables (hostsim's message), a mission time that is not positive.
  set(soak_args --hostsim "$<TARGET_FILE:hostsim>" --mission "${PROJECT_SOURCE_DIR}/missions/leo-cubesat.toml"
                --work "${CMAKE_CURRENT_BINARY_DIR}/out/bad")
  list(JOIN soak_args "|" soak_args)  # expect_status.cmake's ARGS: a|b|...
  add_test(NAME soak.host.peer_of_other_tables_is_bad_input
    COMMAND "${CMAKE_COMMAND}" -DPROGRAM=/usr/bin/python3 -DEXPECTED=2
            "-DARGS=${CMAKE_CURRENT_SOURCE_DIR}/soak.py|--peer|$<TARGET_FILE:hil_paper>|--hours|0.01|${soak_args}"
            "-DOUTPUT_MATCHES=the peer flies other tables than this mission's design"
            -P "${PROJECT_SOURCE_DIR}/tests/target/expect_status.cmake")
  add_test(NAME soak.host.no_mission_time_is_bad_input
    COMMAND "${CMAKE_COMMAND}" -DPROGRAM=/usr/bin/python3 -DEXPECTED=2
            "-DARGS=${CMAKE_CURRENT_SOURCE_DIR}/soak.py|--peer|$<TARGET_FILE:hil_leo_cubesat>|--hours|0|${soak_args}"
            "-DOUTPUT_MATCHES=--hours 0.0: expected a mission time > 0 h" -P "${PROJECT_SOURCE_DIR}/tests/target/expect_status.cmake")
endif()
