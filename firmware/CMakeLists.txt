# srpctl::firmware — the control-step code that flies: header-only, dependency-free C++17.
add_library(srpctl_firmware INTERFACE)
add_library(srpctl::firmware ALIAS srpctl_firmware)
target_include_directories(srpctl_firmware INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_features(srpctl_firmware INTERFACE cxx_std_17)

# srpctl::link — the HIL link protocol (docs/protocol.md): CRC-32, COBS, frames, messages; header-only,
# dependency-free C++17 shared by the firmware peer and hostsim.
add_library(srpctl_link INTERFACE)
add_library(srpctl::link ALIAS srpctl_link)
target_include_directories(srpctl_link INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_features(srpctl_link INTERFACE cxx_std_17)

# srpctl::platform — console and start-up of target programs (tests, replay, HIL peers).
add_library(srpctl_platform STATIC platform/console_format.cpp)
add_library(srpctl::platform ALIAS srpctl_platform)
target_include_directories(srpctl_platform PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/platform/include")
srpctl_firmware_options(srpctl_platform)
if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
  target_sources(srpctl_platform PRIVATE platform/baremetal/console.cpp platform/baremetal/link_transport.cpp)
  # The start-up object defines the vector table, reset handler and abort(); it must be linked
  # whole, not picked from an archive on demand.
  add_library(srpctl_platform_startup OBJECT platform/baremetal/startup.cpp)
  target_include_directories(srpctl_platform_startup PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/platform/include")
  srpctl_firmware_options(srpctl_platform_startup)
  target_link_libraries(srpctl_platform PUBLIC "$<TARGET_OBJECTS:srpctl_platform_startup>")
else()
  target_sources(srpctl_platform PRIVATE platform/posix/console.cpp platform/posix/link_transport.cpp)
endif()
