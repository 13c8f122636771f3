# srpctl::firmware — the control-step code that flies: header-only, dependency-free C++17.
add_library(srpctl_firmware INTERFACE)
add_library(srpctl::firmware ALIAS srpctl_firmware)
target_include_directories(srpctl_firmware INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_features(srpctl_firmware INTERFACE cxx_std_17)

# srpctl::platform — console and start-up of target programs (tests, replay, HIL peers).
add_library(srpctl_platform STATIC platform/console_format.cpp)
add_library(srpctl::platform ALIAS srpctl_platform)
target_include_directories(srpctl_platform PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/platform/include")
srpctl_firmware_options(srpctl_platform)
if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
  target_sources(srpctl_platform PRIVATE platform/baremetal/console.cpp)
  # The start-up object defines the vector table, reset handler and abort(); it must be linked
  # whole, not picked from an archive on demand.
  add_library(srpctl_platform_startup OBJECT platform/baremetal/startup.cpp)
  target_include_directories(srpctl_platform_startup PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/platform/include")
  srpctl_firmware_options(srpctl_platform_startup)
  target_link_libraries(srpctl_platform PUBLIC "$<TARGET_OBJECTS:srpctl_platform_startup>")
else()
  target_sources(srpctl_platform PRIVATE platform/posix/console.cpp)
endif()
