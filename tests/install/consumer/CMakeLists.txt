# A consumer of an installed srpctl (tests/install/install_test.cmake; docs/integration.md): finds the
# package, generates a mission's tables with the package's gaingen and builds a program flying them with
# srpctl_target_program, for whatever target the toolchain file names: natively or cross, the same file.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX -DCMAKE_TOOLCHAIN_FILE=PREFIX/share/srpctl/toolchains/T.cmake
#         -DSRPCTL_CONSUMER_MISSION=path/to/paper.toml
cmake_minimum_required(VERSION 3.20)
project(srpctl_consumer LANGUAGES C CXX)

set(SRPCTL_CONSUMER_MISSION "" CACHE FILEPATH "mission file whose gains the program flies")
find_package(srpctl 0.2 REQUIRED)

# The version header is plain C: a C99 translation unit includes it.
add_library(consumer_version STATIC version.c)
set_target_properties(consumer_version PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(consumer_version PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(consumer_version PRIVATE srpctl::firmware)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE srpctl::firmware consumer_version)
srpctl_target_program(consumer)
srpctl_add_gains(TARGET consumer MISSION "${SRPCTL_CONSUMER_MISSION}" NAME paper)
