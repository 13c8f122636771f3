cmake_minimum_required(VERSION 3.25)
project(srpctl VERSION 0.2.0 DESCRIPTION "Observer-based orbit-correction control under solar radiation pressure" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SRPCTL_BUILD_TESTS "Build the tests" ON)
option(SRPCTL_SANITIZE "Build host targets with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SRPCTL_BUILD_BENCH "Build the host benchmarks (make bench; make test's sanitized build leaves them out)" ON)
option(SRPCTL_BUILD_HOSTSIM "Build hostsim, the truth model (off: gaingen and the firmware only, preset gains)" ON)
option(SRPCTL_REQUIRE_FP_CONTRACT_OFF "Refuse to configure without -ffp-contract=off (bit-exactness across targets)" ON)

# ccache when installed (toolchains/install-debian-packages.sh installs it), for host and cross compilers
# alike. Its cache is ccache's own (~/.cache/ccache, outside the clone); base_dir is the source tree, so
# that clones in other folders of one machine hit each other's entries. Without sloppiness pch_defines and
# time_macros, ccache refuses every source compiled with a precompiled header (the tests' shared one) as
# uncacheable. SRPCTL_CCACHE=OFF turns it off.
find_program(SRPCTL_CCACHE ccache)
if(SRPCTL_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  foreach(lang C CXX)
    set(CMAKE_${lang}_COMPILER_LAUNCHER "${CMAKE_COMMAND}" -E env "CCACHE_BASEDIR=${CMAKE_CURRENT_SOURCE_DIR}"
                                        "CCACHE_SLOPPINESS=pch_defines,time_macros" "${SRPCTL_CCACHE}")
  endforeach()
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(SrpctlTargets)
include(SrpctlMission)
# The mission-generic programs every srpctl_add_mission builds (replay, HIL peer).
set(SRPCTL_PROGRAMS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/firmware/programs")

# Host and every target must round a*b+c the same way; a toolchain that forgets the flag would
# silently break the bit-exact SIL/PIL/HIL comparison, so refuse it here.
if(SRPCTL_REQUIRE_FP_CONTRACT_OFF AND NOT CMAKE_CXX_FLAGS MATCHES "-ffp-contract=off")
  message(FATAL_ERROR "CMAKE_CXX_FLAGS lacks -ffp-contract=off; use a toolchain file from toolchains/")
endif()

# The installed layout, relative to the prefix (docs/integration.md). The host build tree has the same
# bin/ and share/srpctl/ (hostsim's run-time data, staged at build time), so its tools run as installed.
set(SRPCTL_INSTALL_BINDIR bin)
set(SRPCTL_INSTALL_INCLUDEDIR include)
set(SRPCTL_INSTALL_DATADIR share/srpctl)
set(SRPCTL_INSTALL_CMAKEDIR lib/cmake/srpctl)

if(NOT SRPCTL_BUILD_HOSTSIM AND (SRPCTL_BUILD_TESTS OR SRPCTL_BUILD_BENCH))
  message(FATAL_ERROR "SRPCTL_BUILD_HOSTSIM=OFF needs SRPCTL_BUILD_TESTS=OFF and SRPCTL_BUILD_BENCH=OFF: "
                      "the tests and benchmarks fly the firmware against hostsim (preset gains sets all three)")
endif()

# Host tools (gaingen, hostsim) run natively only.
if(NOT CMAKE_CROSSCOMPILING)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${SRPCTL_INSTALL_BINDIR}")
endif()

add_subdirectory(firmware)
if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(hostsim/astro)  # orbital mechanics and time: the mission loader checks epochs with it
  add_subdirectory(gaingen)
  if(SRPCTL_BUILD_HOSTSIM)
    add_subdirectory(hostsim)
  endif()
endif()
if(SRPCTL_BUILD_TESTS)
  enable_testing()  # before the missions: their PIL tests
endif()
add_subdirectory(missions)  # after gaingen and hostsim: their tables are generated, their PIL traces recorded
if(NOT CMAKE_CROSSCOMPILING AND SRPCTL_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The step's footprint and instruction count on the emulated targets (make bench; the host's from bench/).
if(CMAKE_CROSSCOMPILING)
  add_subdirectory(bench/firmware)
endif()

# cmake --install of the host build: headers, host tools, platform sources, toolchains and the CMake
# package. One host install serves every target (the firmware is header-only), so cross builds install nothing.
if(NOT CMAKE_CROSSCOMPILING)
  include(SrpctlInstall)
endif()

if(SRPCTL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
