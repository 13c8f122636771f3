# hostsim: the Lambert and run command lines end to end, and the library tests of hostsim/sim.
foreach(case vallado-7-5 curtis-5-2 retrograde-quarter multi-revolution bad-input infeasible-revolutions)
  add_test(NAME hostsim.lambert_cli.${case}
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/lambert_cli_test.py" "$<TARGET_FILE:hostsim>" ${case})
endforeach()

# hostsim ephemeris: the Sun and the Moon against Meeus's published values, bad epochs exit 2 with the message.
foreach(case meeus-sun meeus-moon bad-epoch)
  add_test(NAME hostsim.ephemeris_cli.${case}
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/ephemeris_cli_test.py" "$<TARGET_FILE:hostsim>" ${case})
endforeach()

add_test(NAME hostsim.version_cli
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/version_cli_test.py" "$<TARGET_FILE:hostsim>" "${PROJECT_VERSION}")

foreach(case bad-input infeasible outputs deterministic every q31 golden cache firmware set fixed-point)
  add_test(NAME hostsim.run_cli.${case}
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/run_cli_test.py" "$<TARGET_FILE:hostsim>" "${PROJECT_SOURCE_DIR}"
            "${CMAKE_CURRENT_BINARY_DIR}/run-${case}" ${case} "$<TARGET_FILE:srpctl_paper_sil>"
            "$<TARGET_FILE:srpctl_leo_cubesat_sil>" "$<TARGET_FILE:replay_paper>" "$<TARGET_FILE:replay_leo_cubesat>")
endforeach()

srpctl_catch_test(hostsim_tests PREFIX "hostsim."
  SOURCES random_test.cpp sample_span_test.cpp simulate_test.cpp montecarlo_test.cpp clohessy_wiltshire_test.cpp
  range_proposal_test.cpp forces_truth_test.cpp onboard_guidance_test.cpp LIBRARIES srpctl::hostsim_sim)
target_include_directories(hostsim_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/reference/hostsim")
target_compile_definitions(hostsim_tests PRIVATE "SRPCTL_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")

# The report: every figure renders in headless Chromium (Debian's chromium), nothing is fetched.
add_test(NAME hostsim.report.renders_in_chromium
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/report_test.py" "$<TARGET_FILE:gaingen>" "$<TARGET_FILE:hostsim>"
          "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/report")

# hostsim montecarlo / merge: split-independence (shards, jobs, GNU parallel, single re-runs), statistics
# against numpy, failed runs listed, bad input; at the limits: out of space, interrupted, killed and restarted, an
# output directory holding another campaign.
foreach(case sharded jobs rerun parallel statistics failed-listed bad-input hil link-lost disk-full interrupted killed
        out-refused)
  add_test(NAME hostsim.montecarlo_cli.${case}
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/montecarlo_cli_test.py" "$<TARGET_FILE:hostsim>"
            "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/montecarlo-${case}" ${case} "$<TARGET_FILE:hil_paper>")
endforeach()

# hostsim ranges: the evidence equals the maxima of hostsim run's CSV, the proposal flies q31 without saturating,
# declared ranges that are too small are flagged, bad input, Monte Carlo maxima independent of --jobs.
foreach(case maxima covers flagged bad-input montecarlo)
  add_test(NAME hostsim.ranges_cli.${case}
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/ranges_cli_test.py" "$<TARGET_FILE:hostsim>"
            "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/ranges-${case}" ${case})
endforeach()

# hostsim atmosphere / shadow: the library's published-value cases through the command line, and bad input.
foreach(case vallado-8-4 harris-priester-table bad-input)
  add_test(NAME hostsim.atmosphere_cli.${case}
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/atmosphere_cli_test.py" "$<TARGET_FILE:hostsim>" ${case})
endforeach()
foreach(case states umbra-length bad-input)
  add_test(NAME hostsim.shadow_cli.${case}
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/shadow_cli_test.py" "$<TARGET_FILE:hostsim>" ${case})
endforeach()

# hostsim propagate: no force is Kepler's solution, j2 is deterministic and turns the node at its rate, bad input
# exits 2, a re-entry during the run exits 1 (docs/force-models.md).
foreach(case kepler j2 bad-input reentry)
  add_test(NAME hostsim.propagate_cli.${case}
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/propagate_cli_test.py" "$<TARGET_FILE:hostsim>" ${case})
endforeach()

# hostsim run under [forces]: the full-force mission by every method, and its bad input (forces_cli_test.py).
foreach(case every-method bad-input campaign-reentry user-mission)
  add_test(NAME hostsim.forces_cli.${case}
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/forces_cli_test.py" "$<TARGET_FILE:hostsim>"
            "$<TARGET_FILE:gaingen>" "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/forces-${case}" ${case})
endforeach()
