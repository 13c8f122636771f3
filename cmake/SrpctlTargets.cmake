# Per-target build settings. Nothing here is global: each target opts in by calling one function.

# Warnings every srpctl target is held to.
function(srpctl_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wconversion -Wshadow -Wpedantic -Wcast-align -Wnon-virtual-dtor -Werror)
endfunction()

# AddressSanitizer and UndefinedBehaviorSanitizer on a host target when SRPCTL_SANITIZE is on;
# any finding aborts the test that hit it.
function(srpctl_sanitize target)
  if(SRPCTL_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Host code (gaingen, hostsim, host tests): warnings and sanitizers.
function(srpctl_host_target target)
  srpctl_warnings(${target})
  srpctl_sanitize(${target})
endfunction()

# Symbols whose presence in a firmware image means heap or exception support was pulled in:
# the C allocator, operator new/delete (32- and 64-bit size_t manglings, aligned and nothrow forms)
# and the C++ exception runtime.
set(SRPCTL_FORBIDDEN_FIRMWARE_SYMBOLS
  malloc calloc realloc free aligned_alloc posix_memalign memalign _sbrk sbrk
  _Znwj _Znwm _Znaj _Znam _ZnwjSt11align_val_t _ZnwmSt11align_val_t _ZnajSt11align_val_t _ZnamSt11align_val_t
  _ZnwjRKSt9nothrow_t _ZnwmRKSt9nothrow_t _ZnajRKSt9nothrow_t _ZnamRKSt9nothrow_t
  _ZdlPv _ZdaPv _ZdlPvj _ZdlPvm _ZdaPvj _ZdaPvm
  __cxa_allocate_exception __cxa_throw __cxa_rethrow __cxa_begin_catch __cxa_end_catch __gxx_personality_v0)

# Compile options of code that runs on a flight processor.
function(srpctl_firmware_options target)
  srpctl_warnings(${target})
  target_compile_options(${target} PRIVATE
    -fno-exceptions -fno-rtti -fno-threadsafe-statics -ffunction-sections -fdata-sections)
endfunction()

# Makes the link of `target` fail if any object in it references a forbidden symbol: each reference
# to SYM is redirected to __wrap_SYM, which nothing defines, so the linker reports
# "undefined reference to `__wrap_SYM'" and names the object that asked for it.
function(srpctl_forbid_heap target)
  foreach(sym IN LISTS SRPCTL_FORBIDDEN_FIRMWARE_SYMBOLS)
    target_link_options(${target} PRIVATE "LINKER:--wrap=${sym}")
  endforeach()
endfunction()

# A program that runs on the target: bare-metal image (startup, semihosting, MPS2 memory map, heap
# forbidden) or Linux program (stdout), both with the firmware compile options.
function(srpctl_target_program target)
  srpctl_firmware_options(${target})
  target_link_libraries(${target} PRIVATE srpctl::platform)
  if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
    target_link_options(${target} PRIVATE
      -nostartfiles "-T${PROJECT_SOURCE_DIR}/firmware/platform/baremetal/mps2.ld"
      "LINKER:--gc-sections" "LINKER:-Map=$<TARGET_FILE:${target}>.map")
    set_target_properties(${target} PROPERTIES SUFFIX ".elf"
      LINK_DEPENDS "${PROJECT_SOURCE_DIR}/firmware/platform/baremetal/mps2.ld")
    srpctl_forbid_heap(${target})
  else()
    target_link_options(${target} PRIVATE "LINKER:--gc-sections")
    srpctl_sanitize(${target})  # the firmware's host runs are checked for undefined behaviour too
  endif()
endfunction()

# The closure of firmware code alone, linked without any C runtime start-up so that on every target
# (Linux too, whose libc start-up uses malloc itself) only what the firmware references is pulled
# from libc/libgcc. Heap or exception support in that closure is a link error.
function(srpctl_heap_free_link_check target)
  srpctl_firmware_options(${target})
  target_link_libraries(${target} PRIVATE srpctl::firmware)
  target_link_options(${target} PRIVATE -nostdlib -nostartfiles -static "LINKER:-e,srpctl_link_check_entry" "LINKER:--gc-sections")
  target_link_libraries(${target} PRIVATE c m gcc)
  srpctl_forbid_heap(${target})
endfunction()

# Generated gain tables: runs gaingen (always the native host build) on MISSION and makes the
# generated header available to TARGET as <srpctl/gains/NAME.hpp>. Editing the mission file reruns
# gaingen and rebuilds what includes the header, nothing more.
#   srpctl_add_gains(TARGET tgt MISSION path/to/mission.toml NAME paper)
# In host builds gaingen is this build's own target; cross builds take the host build's binary,
# SRPCTL_GAINGEN (default build/host/bin/gaingen: build the host preset first).
set(SRPCTL_GAINGEN "${PROJECT_SOURCE_DIR}/build/host/bin/gaingen" CACHE FILEPATH "native gaingen used by cross builds")
function(srpctl_add_gains)
  cmake_parse_arguments(ARG "" "TARGET;MISSION;NAME" "" ${ARGN})
  set(dir "${CMAKE_BINARY_DIR}/generated/${ARG_NAME}")
  set(header "${dir}/srpctl/gains/${ARG_NAME}.hpp")
  if(CMAKE_CROSSCOMPILING)
    if(NOT EXISTS "${SRPCTL_GAINGEN}")
      message(FATAL_ERROR "srpctl_add_gains: no native gaingen at ${SRPCTL_GAINGEN}; build the host preset first")
    endif()
    set(gaingen "${SRPCTL_GAINGEN}")
    set(gaingen_dep "${SRPCTL_GAINGEN}")
  else()
    set(gaingen "$<TARGET_FILE:gaingen>")
    set(gaingen_dep gaingen)
  endif()
  # Relative to the source tree, so the banner (which names the file) is the same in every checkout.
  file(RELATIVE_PATH mission_rel "${PROJECT_SOURCE_DIR}" "${ARG_MISSION}")
  if(NOT TARGET srpctl_gains_${ARG_NAME})
    add_custom_command(OUTPUT "${header}" "${dir}/design.json"
      COMMAND "${gaingen}" design "${mission_rel}" --out "${dir}/work" --quiet
      COMMAND "${CMAKE_COMMAND}" -E make_directory "${dir}/srpctl/gains"
      COMMAND "${CMAKE_COMMAND}" -E copy "${dir}/work/gains.hpp" "${header}"
      COMMAND "${CMAKE_COMMAND}" -E copy "${dir}/work/design.json" "${dir}/design.json"
      DEPENDS "${ARG_MISSION}" ${gaingen_dep}
      WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
      COMMENT "gaingen design ${mission_rel}"
      VERBATIM)
    add_custom_target(srpctl_gains_${ARG_NAME} DEPENDS "${header}")
  endif()
  add_dependencies(${ARG_TARGET} srpctl_gains_${ARG_NAME})
  target_include_directories(${ARG_TARGET} PRIVATE "${dir}")
  target_sources(${ARG_TARGET} PRIVATE "${header}")
endfunction()

# Golden traces (docs/trace-format.md) are recorded by hostsim at build time, on the host: in host builds
# this build's own target, cross builds take the host build's binary, SRPCTL_HOSTSIM (default
# build/host/bin/hostsim: build the host preset first), as they take its gaingen.
set(SRPCTL_HOSTSIM "${PROJECT_SOURCE_DIR}/build/host/bin/hostsim" CACHE FILEPATH "native hostsim used by cross builds")

# Sets `command_var` to the hostsim to run at build time and `depends_var` to what a custom command
# running it depends on.
function(srpctl_native_hostsim command_var depends_var)
  if(CMAKE_CROSSCOMPILING)
    if(NOT EXISTS "${SRPCTL_HOSTSIM}")
      message(FATAL_ERROR "no native hostsim at ${SRPCTL_HOSTSIM}; build the host preset first (its golden traces "
                          "are recorded on the host)")
    endif()
    set(${command_var} "${SRPCTL_HOSTSIM}" PARENT_SCOPE)
    set(${depends_var} "${SRPCTL_HOSTSIM}" PARENT_SCOPE)
  else()
    set(${command_var} "$<TARGET_FILE:hostsim>" PARENT_SCOPE)
    set(${depends_var} hostsim PARENT_SCOPE)
  endif()
endfunction()
