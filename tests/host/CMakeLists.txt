find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(srpctl_catch_main OBJECT catch_main.cpp)
target_link_libraries(srpctl_catch_main PUBLIC Catch2::Catch2)
srpctl_host_target(srpctl_catch_main)

# Firmware arithmetic on the host, against exact integer and extended-precision references.
add_executable(firmware_arithmetic_tests fixed_point_test.cpp linalg_test.cpp)
target_link_libraries(firmware_arithmetic_tests PRIVATE srpctl_catch_main srpctl::firmware Catch2::Catch2)
srpctl_host_target(firmware_arithmetic_tests)
catch_discover_tests(firmware_arithmetic_tests TEST_PREFIX "firmware.")

# Host tests of gaingen and hostsim parts, one folder each.
foreach(part mission control placement astro)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()
