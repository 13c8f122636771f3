# make test's bounded fuzzing of the mission loader and of the files hostsim merge reads (docs/fuzzing.md): in the
# sanitized clang build (preset host-sanitize) the two harnesses are linked against that build's own libraries, so
# nothing is compiled a second time; srpctl_mission is compiled there with -fsanitize=fuzzer-no-link (its coverage
# guides the mission fuzzer, gaingen/mission/CMakeLists.txt); the merge fuzzer compiles the five files it needs
# itself, instrumented. `make fuzz` builds all four targets fully instrumented
# (tests/fuzz/run-fuzz.sh) and runs them longer.
if(CMAKE_CROSSCOMPILING OR NOT SRPCTL_SANITIZE OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)
add_executable(fuzz_mission mission_fuzz.cpp)
target_link_libraries(fuzz_mission PRIVATE srpctl::mission)
# merge_shards.cpp and what it reads with, without the simulator (merge_fuzz.cpp's link seams; as run-fuzz.sh).
set(merge_sources merge_shards runs_csv campaign_json method_names number_format)
list(TRANSFORM merge_sources PREPEND "${PROJECT_SOURCE_DIR}/hostsim/sim/src/")
list(TRANSFORM merge_sources APPEND ".cpp")
add_executable(fuzz_merge merge_fuzz.cpp ${merge_sources})
target_link_libraries(fuzz_merge PRIVATE srpctl::gaingen srpctl::control srpctl::astro srpctl::firmware srpctl::link
                                         nlohmann_json::nlohmann_json)
target_include_directories(fuzz_merge PRIVATE "${PROJECT_SOURCE_DIR}/hostsim/sim/include"
                                              "${PROJECT_SOURCE_DIR}/hostsim/sim/src")
foreach(target mission merge)
  srpctl_warnings(fuzz_${target})
  srpctl_sanitize(fuzz_${target})
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.${target}_bounded
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run-fuzz.sh" 10 "${CMAKE_CURRENT_BINARY_DIR}/work" ${target})
  set_tests_properties(fuzz.${target}_bounded PROPERTIES TIMEOUT 120
    ENVIRONMENT "SRPCTL_FUZZ_BINARY=$<TARGET_FILE:fuzz_${target}>")
endforeach()
