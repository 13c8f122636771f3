# One mission, one declaration: everything the verification chain needs from a mission file.
#
#   srpctl_add_mission(NAME name MISSION file.toml
#                      [NO_PROGRAMS] [HIL_STEPS n]
#                      [PIL_STEPS n [PIL_FAULTS spec] [PIL_REQUIRE cond...] [PIL_FAULTS_REQUIRE cond...]])
#
# NAME is a C identifier: the C++ namespace srpctl::gains::NAME and the C prefix srpctl_NAME_. It gives
#   srpctl_NAME_gains  INTERFACE  the generated tables, #include <srpctl/gains/NAME.hpp> (C++)
#   srpctl_NAME_c      STATIC     the C entry point, #include <srpctl/gains/NAME.h> (C99; c_api.h)
#   srpctl_NAME_program INTERFACE what the mission-generic programs include: "srpctl/mission.hpp", the
#                                 generated header as namespace srpctl::mission
#   replay_NAME, hil_NAME         the replay program (docs/trace-format.md) and the HIL peer (docs/protocol.md)
#                                 of this build's target, in ${CMAKE_BINARY_DIR}/bin (not with NO_PROGRAMS)
#   srpctl_NAME_sil    MODULE     (native builds) the C entry point as a shared object, for hostsim --firmware
# and, with PIL_STEPS and tests enabled, the processor-in-the-loop tests of every emitted arithmetic (golden
# traces recorded by hostsim on the host, replayed on this build's target; docs/trace-format.md). gaingen
# and hostsim are this build's own targets in a native srpctl build, otherwise the host tools named by
# SRPCTL_GAINGEN and SRPCTL_HOSTSIM (a cross build of srpctl: the host preset's; a consumer: the package's).
# HIL_STEPS: the mission's samples (its horizon), the most a HIL test may ask of it (tests/hil).
# Editing the mission file reruns gaingen and rebuilds what depends on it, nothing more.

set(SRPCTL_MISSION_MODULE_DIR "${CMAKE_CURRENT_LIST_DIR}")

# Sets `command_var` to the host tool `tool` (gaingen or hostsim) to run at build time, `depends_var` to
# what a custom command running it depends on.
function(srpctl_host_tool tool command_var depends_var)
  string(TOUPPER "${tool}" upper)
  if(TARGET ${tool} AND NOT CMAKE_CROSSCOMPILING)
    set(${command_var} "$<TARGET_FILE:${tool}>" PARENT_SCOPE)
    set(${depends_var} ${tool} PARENT_SCOPE)
  elseif(SRPCTL_${upper} AND EXISTS "${SRPCTL_${upper}}")
    set(${command_var} "${SRPCTL_${upper}}" PARENT_SCOPE)
    set(${depends_var} "${SRPCTL_${upper}}" PARENT_SCOPE)
  else()
    message(FATAL_ERROR "srpctl: no host ${tool} (SRPCTL_${upper} is \"${SRPCTL_${upper}}\"); build srpctl's host "
                        "preset first or point SRPCTL_${upper} at a native ${tool}")
  endif()
endfunction()

function(srpctl_add_mission)
  cmake_parse_arguments(ARG "NO_PROGRAMS" "NAME;MISSION;PIL_STEPS;PIL_FAULTS;HIL_STEPS" "PIL_REQUIRE;PIL_FAULTS_REQUIRE" ${ARGN})
  set(name "${ARG_NAME}")
  if(NOT name MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
    message(FATAL_ERROR "srpctl_add_mission: NAME \"${name}\" must be a C identifier (letters, digits, '_')")
  endif()
  get_filename_component(mission "${ARG_MISSION}" ABSOLUTE)
  if(NOT EXISTS "${mission}")
    message(FATAL_ERROR "srpctl_add_mission(${name}): no mission file ${mission}")
  endif()
  if(TARGET srpctl_${name}_gains)
    message(FATAL_ERROR "srpctl_add_mission: mission ${name} is declared twice")
  endif()
  set(dir "${CMAKE_BINARY_DIR}/srpctl-missions/${name}")
  set(gen "${dir}/include/srpctl/gains")
  # Relative to the top source dir, so the banner (which names the file) is the same in every checkout.
  file(RELATIVE_PATH mission_rel "${CMAKE_SOURCE_DIR}" "${mission}")
  srpctl_host_tool(gaingen gaingen gaingen_dep)
  add_custom_command(OUTPUT "${gen}/${name}.hpp" "${gen}/${name}.h" "${gen}/${name}.cpp" "${gen}/design.json"
    COMMAND "${gaingen}" design "${mission_rel}" --out "${gen}" --stem ${name} --identifier ${name} --quiet
    DEPENDS "${mission}" ${gaingen_dep}
    WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}"
    COMMENT "gaingen design ${mission_rel}"
    VERBATIM)
  add_custom_target(srpctl_${name}_generate DEPENDS "${gen}/${name}.hpp" "${gen}/${name}.h" "${gen}/${name}.cpp")
  set_property(TARGET srpctl_${name}_generate PROPERTY SRPCTL_MISSION_FILE "${mission}")

  add_library(srpctl_${name}_gains INTERFACE)
  target_include_directories(srpctl_${name}_gains INTERFACE "${dir}/include")
  target_link_libraries(srpctl_${name}_gains INTERFACE srpctl::firmware)
  add_dependencies(srpctl_${name}_gains srpctl_${name}_generate)

  add_library(srpctl_${name}_c STATIC "${gen}/${name}.cpp")
  target_link_libraries(srpctl_${name}_c PUBLIC srpctl_${name}_gains)
  srpctl_firmware_options(srpctl_${name}_c)

  if(NOT CMAKE_CROSSCOMPILING)
    add_library(srpctl_${name}_sil MODULE "${gen}/${name}.cpp")
    target_link_libraries(srpctl_${name}_sil PRIVATE srpctl_${name}_gains)
    srpctl_firmware_options(srpctl_${name}_sil)
    # Hidden: only the C entry points leave the module (firmware_module.cpp says why).
    set_target_properties(srpctl_${name}_sil PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib" PREFIX "lib"
                          CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  endif()

  file(GENERATE OUTPUT "${dir}/program/srpctl/mission.hpp" CONTENT
"// DO NOT EDIT: generated by srpctl_add_mission(${name}): the mission of a mission-generic program.
#pragma once
#include <srpctl/gains/${name}.hpp>
namespace srpctl {
namespace mission = gains::${name};
}  // namespace srpctl
")
  add_library(srpctl_${name}_program INTERFACE)
  target_include_directories(srpctl_${name}_program INTERFACE "${dir}/program")
  target_link_libraries(srpctl_${name}_program INTERFACE srpctl_${name}_gains)

  if(ARG_NO_PROGRAMS)
    return()
  endif()
  foreach(program IN ITEMS replay hil)
    add_executable(${program}_${name} "${SRPCTL_PROGRAMS_DIR}/${program}.cpp")
    target_link_libraries(${program}_${name} PRIVATE srpctl_${name}_program srpctl::link)
    srpctl_target_program(${program}_${name})
    set_target_properties(${program}_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  endforeach()
  target_compile_definitions(replay_${name} PRIVATE "SRPCTL_REPLAY_BAREMETAL=$<STREQUAL:${SRPCTL_PLATFORM_KIND},baremetal>")

  # The declared missions, for tests that run over all of them (srpctl's HIL tests).
  set_property(GLOBAL APPEND PROPERTY SRPCTL_MISSIONS ${name})
  set_property(GLOBAL PROPERTY SRPCTL_MISSION_FILE_${name} "${mission}")
  set_property(GLOBAL PROPERTY SRPCTL_MISSION_HIL_STEPS_${name} "${ARG_HIL_STEPS}")

  if(ARG_PIL_STEPS AND (SRPCTL_BUILD_TESTS OR BUILD_TESTING))
    srpctl_add_pil_tests(${name} "${mission}" "${ARG_PIL_STEPS}" "${ARG_PIL_FAULTS}" "${ARG_PIL_REQUIRE}"
                         "${ARG_PIL_FAULTS_REQUIRE}")
  endif()
endfunction()

# Processor in the loop (docs/trace-format.md "Golden traces"): hostsim flies the mission's own design
# closed loop in each arithmetic, with and without the injected sensor faults `faults`, and records every
# measurement it delivered and every command, status and counter the firmware returned (`hostsim run
# --golden`, at build time, on the host). The replay program of this build's target replays each trace
# through that arithmetic's lane and must print the recorded output byte for byte (pil_check.py); the
# required statuses prove that the trace reaches the paths it is meant to (rejections, degradation,
# saturation, norm limit).
function(srpctl_add_pil_tests name mission steps faults require faults_require)
  srpctl_host_tool(hostsim hostsim hostsim_dep)
  foreach(arith IN ITEMS double float q31)
    foreach(variant IN ITEMS closed-loop faults)
      set(out "${CMAKE_BINARY_DIR}/pil/${name}-${arith}-${variant}")
      set(trace "${out}/observer-lqr-dob-${arith}")
      set(fault_args)
      set(conditions "${require}")
      if(variant STREQUAL "faults")
        if(faults STREQUAL "")
          continue()
        endif()
        set(fault_args --sensor-faults "${faults}")
        set(conditions "${faults_require}")
      endif()
      add_custom_command(OUTPUT "${trace}.trace" "${trace}.expected"
        COMMAND "${CMAKE_COMMAND}" -E make_directory "${CMAKE_BINARY_DIR}/pil"
        COMMAND "${hostsim}" run "${mission}" --method observer-lqr-dob --arith ${arith} --steps ${steps}
                ${fault_args} --golden --out "${out}" > "${out}.log"
        DEPENDS "${mission}" ${hostsim_dep}
        COMMENT "hostsim run --golden: ${name} ${arith} ${variant}"
        VERBATIM)
      add_custom_target(pil_golden_${name}_${arith}_${variant} ALL DEPENDS "${trace}.trace" "${trace}.expected")
      if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
        set(trace_args -append "${trace}.trace ${arith}")
      else()
        set(trace_args "${trace}.trace" ${arith})
      endif()
      set(require_args)
      foreach(condition IN LISTS conditions)
        list(APPEND require_args --require ${condition})
      endforeach()
      add_test(NAME target.pil.${name}.${arith}.${variant}
        COMMAND /usr/bin/python3 "${SRPCTL_MISSION_MODULE_DIR}/pil_check.py" --expected "${trace}.expected" ${require_args}
                -- ${CMAKE_CROSSCOMPILING_EMULATOR} "$<TARGET_FILE:replay_${name}>" ${trace_args})
    endforeach()
  endforeach()
endfunction()
