# cmake --install of the host build (docs/integration.md): a relocatable prefix,
#   include/srpctl/{firmware,link,version.hpp}      the header-only firmware and link protocol
#   bin/{gaingen,hostsim}                            the host tools (hostsim unless preset gains)
#   share/srpctl/report/make_report.py               hostsim's run-time data (found from its executable)
#   share/srpctl/gravity/GGM03S-degree20.txt         the gravity field coefficients (docs/gravity.md)
#   share/srpctl/platform/                           platform sources, compiled by each consumer for its target
#   share/srpctl/boards/                             the boards' sources and board.cmake (docs/porting.md)
#   share/srpctl/toolchains/                         the toolchain files
#   share/srpctl/programs/                           the replay and HIL peer sources srpctl_add_mission builds
#   lib/cmake/srpctl/                                the package: srpctlConfig.cmake, its version, exported
#                                                    targets and SrpctlTargets.cmake's functions
# Every installed path is relative to the prefix; no file names the source or build tree.
include(CMakePackageConfigHelpers)

set(SRPCTL_INSTALL_PLATFORMDIR "${SRPCTL_INSTALL_DATADIR}/platform")
set(SRPCTL_INSTALL_BOARDSDIR "${SRPCTL_INSTALL_DATADIR}/boards")
set(SRPCTL_INSTALL_TOOLCHAINSDIR "${SRPCTL_INSTALL_DATADIR}/toolchains")
set(SRPCTL_INSTALL_PROGRAMSDIR "${SRPCTL_INSTALL_DATADIR}/programs")

install(TARGETS srpctl_firmware srpctl_link EXPORT srpctl-targets)
set(tools gaingen)
if(SRPCTL_BUILD_HOSTSIM)
  list(APPEND tools hostsim)
  install(FILES "${PROJECT_SOURCE_DIR}/hostsim/report/make_report.py" DESTINATION "${SRPCTL_INSTALL_DATADIR}/report")
endif()
# gaingen's corrected guidance arcs and hostsim's truth read it (docs/gravity.md).
install(FILES "${PROJECT_SOURCE_DIR}/data/gravity/GGM03S-degree20.txt" DESTINATION "${SRPCTL_INSTALL_DATADIR}/gravity")
install(TARGETS ${tools} EXPORT srpctl-targets RUNTIME DESTINATION "${SRPCTL_INSTALL_BINDIR}")
install(EXPORT srpctl-targets NAMESPACE srpctl:: DESTINATION "${SRPCTL_INSTALL_CMAKEDIR}" FILE srpctl-targets.cmake)

install(DIRECTORY "${PROJECT_SOURCE_DIR}/firmware/include/srpctl/" DESTINATION "${SRPCTL_INSTALL_INCLUDEDIR}/srpctl"
        PATTERN "*.in" EXCLUDE)
install(FILES "${CMAKE_BINARY_DIR}/include/srpctl/version.hpp" DESTINATION "${SRPCTL_INSTALL_INCLUDEDIR}/srpctl")

install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" DESTINATION "${SRPCTL_INSTALL_DATADIR}")  # the headers users fly ship with it
# The mission-generic programs srpctl_add_mission builds for each mission (replay, HIL peer).
install(DIRECTORY "${PROJECT_SOURCE_DIR}/firmware/programs/" DESTINATION "${SRPCTL_INSTALL_DATADIR}/programs")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/firmware/platform/" DESTINATION "${SRPCTL_INSTALL_PLATFORMDIR}")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/firmware/boards/" DESTINATION "${SRPCTL_INSTALL_BOARDSDIR}")
file(GLOB toolchains CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/toolchains/*.cmake")
install(FILES ${toolchains} DESTINATION "${SRPCTL_INSTALL_TOOLCHAINSDIR}")

configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/srpctlConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/package/srpctlConfig.cmake"
  INSTALL_DESTINATION "${SRPCTL_INSTALL_CMAKEDIR}"
  PATH_VARS SRPCTL_INSTALL_PLATFORMDIR SRPCTL_INSTALL_BOARDSDIR SRPCTL_INSTALL_TOOLCHAINSDIR SRPCTL_INSTALL_PROGRAMSDIR
  NO_CHECK_REQUIRED_COMPONENTS_MACRO)
# ARCH_INDEPENDENT: the host prefix serves 32-bit targets too (the firmware is header-only, the tools run
# on the build host), so the version check must not compare CMAKE_SIZEOF_VOID_P.
write_basic_package_version_file("${CMAKE_BINARY_DIR}/package/srpctlConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES "${CMAKE_BINARY_DIR}/package/srpctlConfig.cmake" "${CMAKE_BINARY_DIR}/package/srpctlConfigVersion.cmake"
              "${CMAKE_CURRENT_LIST_DIR}/SrpctlTargets.cmake" "${CMAKE_CURRENT_LIST_DIR}/SrpctlMission.cmake"
              "${CMAKE_CURRENT_LIST_DIR}/pil_check.py" "${CMAKE_CURRENT_LIST_DIR}/hil_check.cmake"
        DESTINATION "${SRPCTL_INSTALL_CMAKEDIR}")
