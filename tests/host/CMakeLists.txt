find_package(Catch2 2 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
include(Catch)

# The Catch2 main, at -O0: the test framework needs no optimiser, and with the sanitizers GCC 12's -O1
# reports a false -Wmaybe-uninitialized in the std::regex that Catch2 uses.
add_library(srpctl_catch_main OBJECT catch_main.cpp)
target_link_libraries(srpctl_catch_main PUBLIC Catch2::Catch2)
srpctl_host_target(srpctl_catch_main)
target_compile_options(srpctl_catch_main PRIVATE -O0)

# Test code is compiled at -O1: it needs no optimiser, and on the Eigen-heavy test sources -O2 and -O3 cost
# more build time than the tests take to run; the libraries under test keep the build's optimisation.
# Without assertions (the host preset's NDEBUG), GCC 12 at -O1 reports a false -Wmaybe-uninitialized in
# Eigen's DenseStorage copy constructor; host-sanitize (assertions on) keeps the warning for test code.
function(srpctl_test_compile_options target)
  target_compile_options(${target} PRIVATE -O1)
  if(NOT SRPCTL_SANITIZE)
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

# Catch2 and Eigen, parsed once into a precompiled header that every test binary reuses. GCC refuses a
# precompiled header built with other flags, and CMake's -Winvalid-pch makes that a build error (-Werror):
# under the sanitizers, the tests of the design numerics (srpctl_host_target's DESIGN_NUMERICS) have their own.
function(srpctl_test_pch_name out kind)
  if(kind AND SRPCTL_SANITIZE)
    set(${out} srpctl_test_pch_design_numerics PARENT_SCOPE)
  else()
    set(${out} srpctl_test_pch PARENT_SCOPE)
  endif()
endfunction()
set(pch_kinds "")
if(SRPCTL_SANITIZE)
  set(pch_kinds DESIGN_NUMERICS)
endif()
foreach(kind "" ${pch_kinds})
  srpctl_test_pch_name(pch "${kind}")
  add_library(${pch} OBJECT test_pch.cpp)
  target_link_libraries(${pch} PUBLIC Catch2::Catch2 Eigen3::Eigen)
  target_precompile_headers(${pch} PRIVATE <catch2/catch.hpp> <Eigen/Dense>)
  srpctl_host_target(${pch} ${kind})
  srpctl_test_compile_options(${pch})
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # Clang stamps a precompiled header with its build time, and ccache then misses every source that
    # uses it (the ccache manual's "Precompiled headers").
    target_compile_options(${pch} PRIVATE -Xclang -fno-pch-timestamp)
  endif()
endforeach()

# A Catch2 test binary: SOURCES linked with the one Catch2 main and LIBRARIES, every TEST_CASE a CTest named
# PREFIX<case>, so that each failure mode is its own named test. DESIGN_NUMERICS as srpctl_host_target's.
function(srpctl_catch_test target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "DESIGN_NUMERICS" "PREFIX" "SOURCES;LIBRARIES")
  set(kind "")
  if(arg_DESIGN_NUMERICS)
    set(kind DESIGN_NUMERICS)
  endif()
  add_executable(${target} ${arg_SOURCES})
  target_link_libraries(${target} PRIVATE srpctl_catch_main Catch2::Catch2 Eigen3::Eigen ${arg_LIBRARIES})
  srpctl_host_target(${target} ${kind})
  srpctl_test_compile_options(${target})
  srpctl_test_pch_name(pch "${kind}")
  target_precompile_headers(${target} REUSE_FROM ${pch})
  catch_discover_tests(${target} TEST_PREFIX "${arg_PREFIX}")
endfunction()

# Firmware on the host: arithmetic against exact integer and extended-precision references, the
# control step against an Eigen double-precision implementation of the same equations.
srpctl_catch_test(firmware_tests PREFIX "firmware."
  SOURCES fixed_point_test.cpp linalg_test.cpp controller_test.cpp controller_fault_test.cpp controller_replay_test.cpp
          controller_range_test.cpp controller_counter_wrap_test.cpp byte_order_test.cpp
  LIBRARIES srpctl_test_support)
# The committed fault trace that every target replays (docs/trace-format.md).
target_compile_definitions(firmware_tests PRIVATE
  "SRPCTL_FAULT_TRACE=\"${PROJECT_SOURCE_DIR}/tests/target/traces/faults.trace\"")
# The reference arc (reference_arc.hpp) against hostsim's Kepler and the Stumpff reference of
# tests/reference/firmware/make_stumpff_reference.py.
srpctl_catch_test(reference_arc_tests PREFIX "firmware.reference_arc."
  SOURCES reference_arc_test.cpp
  LIBRARIES srpctl_test_support srpctl::astro)
target_include_directories(reference_arc_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/reference/firmware")
# The firmware's Lambert solver (lambert.hpp) against hostsim's solve_lambert, on the shipped missions' arcs
# (read through the mission loader) and random problems.
srpctl_catch_test(firmware_lambert_tests PREFIX "firmware.lambert."
  SOURCES firmware_lambert_test.cpp
  LIBRARIES srpctl_test_support srpctl::astro srpctl::mission)
target_compile_definitions(firmware_lambert_tests PRIVATE "SRPCTL_MISSIONS_DIR=\"${PROJECT_SOURCE_DIR}/missions\"")
# Host tests of gaingen and hostsim parts, one folder each.
foreach(part mission control placement analysis astro gaingen hostsim link)
  add_subdirectory(${part})
endforeach()
# Every citation in code and docs leads to something in this repository: docs/design.md's sections, the files
# and folders named, nothing outside the tree.
add_test(NAME docs.citations
  COMMAND /usr/bin/python3 "${PROJECT_SOURCE_DIR}/tests/docs/check_citations.py" "${PROJECT_SOURCE_DIR}")
# docs/results.md is what bench/results/write_results.py makes of make bench's committed captures
# (bench/results/captured/): no hand edits, no capture without regeneration; and the parser's unit tests.
add_test(NAME docs.results_generated
  COMMAND /usr/bin/python3 "${PROJECT_SOURCE_DIR}/tests/docs/check_results_generated.py" "${PROJECT_SOURCE_DIR}")
add_test(NAME docs.results_parser
  COMMAND /usr/bin/python3 "${PROJECT_SOURCE_DIR}/tests/docs/write_results_test.py" "${PROJECT_SOURCE_DIR}")

# docs/examples/reproduce_design.m (docs/from-matlab.md): Octave's control package (SLICOT) redoes each
# declared mission's zero-order hold, LQR gains and closed-loop and observer eigenvalues from its design.json.
# make test installs Octave (toolchains/install-debian-packages.sh), so a missing octave-cli fails these tests
# rather than skipping them.
find_program(OCTAVE_CLI octave-cli)
if(NOT OCTAVE_CLI)
  message(WARNING "octave-cli not found: the tests docs.example.reproduce_design.* will fail "
                  "(toolchains/install-debian-packages.sh installs octave and octave-control)")
endif()
get_property(srpctl_missions GLOBAL PROPERTY SRPCTL_MISSIONS)
# Every declared mission's [firmware] q31 ranges hold: neither hostsim ranges (the truth's nominal run) nor
# gaingen check (the design model's) nor the q31 firmware flown by hostsim run warns that a declared range is
# exceeded (mission/ranges_hold_test.cmake).
foreach(mission IN LISTS srpctl_missions)
  get_property(mission_file TARGET srpctl_${mission}_generate PROPERTY SRPCTL_MISSION_FILE)
  file(STRINGS "${mission_file}" forces REGEX "^\\[forces\\]")  # a campaign of 50 runs then (ranges_hold_test.cmake)
  set(runs 200)
  if(forces)
    set(runs 50)
  endif()
  add_test(NAME mission.ranges_hold.${mission}
    COMMAND "${CMAKE_COMMAND}" "-DHOSTSIM=$<TARGET_FILE:hostsim>" "-DGAINGEN=$<TARGET_FILE:gaingen>" "-DRUNS=${runs}"
            "-DMISSION=${mission_file}" "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/ranges_hold/${mission}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/mission/ranges_hold_test.cmake")
endforeach()
foreach(mission IN LISTS srpctl_missions)
  set(name docs.example.reproduce_design.${mission})
  get_property(mission_file TARGET srpctl_${mission}_generate PROPERTY SRPCTL_MISSION_FILE)
  set(design_json "${CMAKE_BINARY_DIR}/srpctl-missions/${mission}/include/srpctl/gains/design.json")
  if(OCTAVE_CLI)
    add_test(NAME ${name}
      COMMAND "${OCTAVE_CLI}" --no-gui --norc "${PROJECT_SOURCE_DIR}/docs/examples/reproduce_design.m" "${design_json}"
              "${mission_file}")
  else()
    add_test(NAME ${name}
      COMMAND /bin/sh -c "echo 'octave-cli was not found when this build was configured: run toolchains/install-debian-packages.sh (octave, octave-control) and configure again' >&2; exit 1")
  endif()
endforeach()
