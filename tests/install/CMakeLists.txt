# The installed package (docs/integration.md): cmake --install of this build into a temporary prefix, no
# installed file naming the source or build tree, the prefix moved elsewhere and still working (tools,
# report data), and the example flight application (examples/flight-app: its own project and mission, a C++
# and a C program) built against it natively and cross for Cortex-M4F, run under QEMU.

set(work "${CMAKE_CURRENT_BINARY_DIR}/work")
set(common "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DBUILD_DIR=${CMAKE_BINARY_DIR}" "-DWORK=${work}"
           "-DVERSION=${PROJECT_VERSION}" "-DCONSUMER=${PROJECT_SOURCE_DIR}/examples/flight-app"
           "-DMISSION=${PROJECT_SOURCE_DIR}/missions/paper.toml")

add_test(NAME install.relocated_prefix
  COMMAND "${CMAKE_COMMAND}" ${common} -DCASE=relocated_prefix -P "${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake")
set_tests_properties(install.relocated_prefix PROPERTIES FIXTURES_SETUP srpctl_installed LABELS install)

foreach(case example.host example.cortex-m4f)
  add_test(NAME install.${case}
    COMMAND "${CMAKE_COMMAND}" ${common} -DCASE=${case} -P "${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake")
  set_tests_properties(install.${case} PROPERTIES FIXTURES_REQUIRED srpctl_installed LABELS install)
endforeach()
# The cross example needs the Arm toolchain and QEMU (toolchains/install-debian-packages.sh); without
# them the test is reported as disabled, not passed.
find_program(SRPCTL_ARM_NONE_EABI_GXX arm-none-eabi-g++)
find_program(SRPCTL_QEMU_SYSTEM_ARM qemu-system-arm)
if(NOT SRPCTL_ARM_NONE_EABI_GXX OR NOT SRPCTL_QEMU_SYSTEM_ARM)
  set_tests_properties(install.example.cortex-m4f PROPERTIES DISABLED TRUE)
endif()
