find_package(nlohmann_json 3 REQUIRED)

add_executable(gaingen_tests sha256_test.cpp emitted_tables_test.cpp)
target_link_libraries(gaingen_tests PRIVATE srpctl_catch_main srpctl::gaingen srpctl::firmware Catch2::Catch2
                      nlohmann_json::nlohmann_json)
srpctl_host_target(gaingen_tests)
srpctl_add_gains(TARGET gaingen_tests MISSION "${PROJECT_SOURCE_DIR}/missions/paper.toml" NAME paper)
target_compile_definitions(gaingen_tests PRIVATE "SRPCTL_PAPER_DESIGN_JSON=\"${CMAKE_BINARY_DIR}/generated/paper/design.json\"")
catch_discover_tests(gaingen_tests TEST_PREFIX "gaingen.")

add_executable(loop_report_tests loop_report_test.cpp)
target_link_libraries(loop_report_tests PRIVATE srpctl_catch_main srpctl::gaingen Catch2::Catch2)
target_compile_definitions(loop_report_tests PRIVATE "SRPCTL_PAPER_MISSION=\"${PROJECT_SOURCE_DIR}/missions/paper.toml\"")
srpctl_host_target(loop_report_tests)
catch_discover_tests(loop_report_tests TEST_PREFIX "gaingen.loops.")

foreach(case reproducible bad-input infeasible missing)
  add_test(NAME gaingen.cli.${case}
    COMMAND "${CMAKE_COMMAND}" "-DGAINGEN=$<TARGET_FILE:gaingen>" "-DMISSION=${PROJECT_SOURCE_DIR}/missions/paper.toml"
            "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-${case}" -DCASE=${case} -P "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake")
endforeach()
