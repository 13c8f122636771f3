# srpctl/version.hpp, from project(srpctl VERSION ...): configured into the build tree, part of
# srpctl::firmware's interface, installed beside the firmware headers.
configure_file(include/srpctl/version.hpp.in "${CMAKE_BINARY_DIR}/include/srpctl/version.hpp" @ONLY)

# srpctl::firmware — the control-step code that flies: header-only, dependency-free C++17.
add_library(srpctl_firmware INTERFACE)
add_library(srpctl::firmware ALIAS srpctl_firmware)
target_include_directories(srpctl_firmware INTERFACE
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include;${CMAKE_BINARY_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_compile_features(srpctl_firmware INTERFACE cxx_std_17)
set_target_properties(srpctl_firmware PROPERTIES EXPORT_NAME firmware)

# srpctl::link — the HIL link protocol (docs/protocol.md): CRC-32, COBS, frames, messages; header-only,
# dependency-free C++17 shared by the firmware peer and hostsim.
add_library(srpctl_link INTERFACE)
add_library(srpctl::link ALIAS srpctl_link)
target_include_directories(srpctl_link INTERFACE
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_compile_features(srpctl_link INTERFACE cxx_std_17)
set_target_properties(srpctl_link PROPERTIES EXPORT_NAME link)

# srpctl::platform — console and start-up of target programs (tests, replay, HIL peers).
srpctl_add_platform_library("${CMAKE_CURRENT_SOURCE_DIR}/platform")
