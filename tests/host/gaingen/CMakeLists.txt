find_package(nlohmann_json 3 REQUIRED)

srpctl_catch_test(gaingen_tests PREFIX "gaingen."
  SOURCES sha256_test.cpp emitted_tables_test.cpp hinf_design_test.cpp table_layout_test.cpp to_gains_test.cpp
          json_writer_test.cpp design_model_run_test.cpp
  LIBRARIES srpctl::gaingen srpctl::firmware nlohmann_json::nlohmann_json srpctl_paper_gains srpctl_leo_cubesat_gains
            srpctl_explicit_example_gains)
target_compile_definitions(gaingen_tests PRIVATE "SRPCTL_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"" "SRPCTL_MISSIONS_DIR=\"${PROJECT_SOURCE_DIR}/missions\""
                           "SRPCTL_PAPER_DESIGN_JSON=\"${CMAKE_BINARY_DIR}/srpctl-missions/paper/include/srpctl/gains/design.json\"")
target_include_directories(gaingen_tests PRIVATE "${PROJECT_SOURCE_DIR}/gaingen/design/src")  # json_writer.hpp

srpctl_catch_test(loop_report_tests DESIGN_NUMERICS PREFIX "gaingen.loops." SOURCES loop_report_test.cpp LIBRARIES srpctl::gaingen)
target_compile_definitions(loop_report_tests PRIVATE "SRPCTL_PAPER_MISSION=\"${PROJECT_SOURCE_DIR}/missions/paper.toml\"")

foreach(case reproducible hinf version)
  add_test(NAME gaingen.cli.${case}
    COMMAND "${CMAKE_COMMAND}" "-DGAINGEN=$<TARGET_FILE:gaingen>" "-DMISSION=${PROJECT_SOURCE_DIR}/missions/paper.toml"
            "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-${case}" "-DVERSION=${PROJECT_VERSION}" -DCASE=${case}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake")
endforeach()

# gaingen --set KEY=VALUE: the same as editing the file, in order, bad and rejected overrides (set_test.cmake).
foreach(case same-as-edit last-wins bad-value rejected)
  add_test(NAME gaingen.cli.set.${case}
    COMMAND "${CMAKE_COMMAND}" "-DGAINGEN=$<TARGET_FILE:gaingen>" "-DMISSION=${PROJECT_SOURCE_DIR}/missions/paper.toml"
            "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-set-${case}" -DCASE=${case}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/set_test.cmake")
endforeach()

# gaingen init: each template checked and designed, the header and the name, refusals (init_test.cmake).
foreach(case template-paper template-leo template-geo template-explicit default paper-diff names exists force
             unknown-template)
  add_test(NAME gaingen.cli.init.${case}
    COMMAND "${CMAKE_COMMAND}" "-DGAINGEN=$<TARGET_FILE:gaingen>" "-DMISSIONS=${PROJECT_SOURCE_DIR}/missions"
            "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-init-${case}" "-DVERSION=${PROJECT_VERSION}" -DCASE=${case}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/init_test.cmake")
endforeach()

# issue 3's "Bad input (a test for each)", one process run each (cli_errors_test.cmake).
foreach(case missing-file unreadable-file file-of-100-MB not-toml unknown-key wrong-type zero-sample-time
             negative-sample-time zero-mass negative-mass zero-area negative-area non-square-A mismatched-dimensions
             more-inputs-than-the-firmware-takes q31-with-four-inputs
             Q-not-positive-semidefinite R-not-positive-definite nan inf-in-matrix minus-inf-in-vector unstable-pole
             poles-not-in-conjugate-pairs pole-repeated-beyond-rank-B uncontrollable-plant undetectable-plant
             gamma-not-attainable)
  add_test(NAME gaingen.cli.error.${case}
    COMMAND "${CMAKE_COMMAND}" "-DGAINGEN=$<TARGET_FILE:gaingen>" "-DMISSIONS=${PROJECT_SOURCE_DIR}/missions"
            "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-error-${case}" -DCASE=${case}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/cli_errors_test.cmake")
endforeach()

# gaingen check's design-model run against the [firmware] ranges: a range made too small is flagged (range_check_test.cmake).
foreach(case leo-disturbance explicit-state)
  add_test(NAME gaingen.cli.range_check.${case}
    COMMAND "${CMAKE_COMMAND}" "-DGAINGEN=$<TARGET_FILE:gaingen>" "-DMISSIONS=${PROJECT_SOURCE_DIR}/missions"
            "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-range-check-${case}" -DCASE=${case}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/range_check_test.cmake")
endforeach()

# The generated header refuses another major version of srpctl.
add_test(NAME gaingen.header_refuses_another_major_version
  COMMAND "${CMAKE_COMMAND}" "-DCXX=${CMAKE_CXX_COMPILER}"
          "-DHEADER=${CMAKE_BINARY_DIR}/srpctl-missions/paper/include/srpctl/gains/paper.hpp"
          "-DINCLUDES=${PROJECT_SOURCE_DIR}/firmware/include|${CMAKE_BINARY_DIR}/include" "-DMAJOR=${PROJECT_VERSION_MAJOR}"
          "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/major-version" -P "${CMAKE_CURRENT_SOURCE_DIR}/major_version_test.cmake")
