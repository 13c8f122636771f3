# An example flight application outside srpctl's tree (docs/integration.md): its own CMake project and its
# own mission file (my-sat.toml, a deputy station-keeping behind a chief), built against an installed
# srpctl for whatever target the toolchain file names, natively or cross, from the same file:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX [-DCMAKE_TOOLCHAIN_FILE=PREFIX/share/srpctl/toolchains/T.cmake]
#   cmake --build build
# flight_cpp flies the generated C++ tables, flight_c the C entry point; srpctl's tests build and run both
# against a relocated install, on the host and on the emulated Cortex-M4F (tests/install).
cmake_minimum_required(VERSION 3.20)
project(srpctl_flight_app LANGUAGES C CXX)

find_package(srpctl 0.2 REQUIRED)

enable_testing()
# The mission, once: its tables (srpctl_my_sat_gains), C entry point (srpctl_my_sat_c), replay and HIL
# peer programs (replay_my_sat, hil_my_sat) for this build's target, and its processor-in-the-loop tests
# (ctest; golden traces recorded by the package's hostsim, replayed under the toolchain's emulator).
srpctl_add_mission(NAME my_sat MISSION my-sat.toml
  PIL_STEPS 300 PIL_FAULTS "40:nan@0,60:inf@2,100-112:drop,150:set=1e3@1"
  PIL_FAULTS_REQUIRE rejection=1 rejection=2 rejection=3 degraded)

add_executable(flight_cpp flight.cpp)
target_link_libraries(flight_cpp PRIVATE srpctl_my_sat_gains)
srpctl_target_program(flight_cpp)

add_executable(flight_c flight.c)
set_target_properties(flight_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(flight_c PRIVATE srpctl_my_sat_c)
srpctl_target_program(flight_c)
target_compile_options(flight_c PRIVATE -pedantic)
