# Per-target build settings. Nothing here is global: each target opts in by calling one function.
# The same file serves srpctl's own build (include(SrpctlTargets)) and, installed under lib/cmake/srpctl,
# every consumer of an installed srpctl (srpctlConfig.cmake includes it); it names no path of either tree.
# An installed srpctl sets the global property SRPCTL_PACKAGE before including it.
get_property(_srpctl_package GLOBAL PROPERTY SRPCTL_PACKAGE)

# The platform of the program being built: "baremetal" (Arm M-profile, semihosting) or "posix" (Linux).
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(SRPCTL_PLATFORM_KIND baremetal)
else()
  set(SRPCTL_PLATFORM_KIND posix)
endif()

# Warnings every srpctl target is held to.
function(srpctl_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wconversion -Wshadow -Wpedantic -Wcast-align $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor> -Werror)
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
    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics> -ffunction-sections -fdata-sections)
endfunction()

# Makes the link of `target` fail if any object in it references a forbidden symbol: each reference
# to SYM is redirected to __wrap_SYM, which nothing defines, so the linker reports
# "undefined reference to `__wrap_SYM'" and names the object that asked for it.
function(srpctl_forbid_heap target)
  foreach(sym IN LISTS SRPCTL_FORBIDDEN_FIRMWARE_SYMBOLS)
    target_link_options(${target} PRIVATE "LINKER:--wrap=${sym}")
  endforeach()
endfunction()

# srpctl::platform, console and start-up of target programs, compiled for the current target from the
# platform sources in `dir`: firmware/platform in srpctl's own build (firmware/CMakeLists.txt), the
# installed share/srpctl/platform in a consumer's, on its first srpctl_target_program. Sources, not a
# library, are installed so that one host install serves every target and every consumer's toolchain.
function(srpctl_add_platform_library dir)
  add_library(srpctl_platform STATIC "${dir}/console_format.cpp")
  add_library(srpctl::platform ALIAS srpctl_platform)
  target_include_directories(srpctl_platform PUBLIC "${dir}/include")
  target_compile_features(srpctl_platform PUBLIC cxx_std_17)
  srpctl_firmware_options(srpctl_platform)
  # Where srpctl_target_program finds the linker script of the same platform.
  set_target_properties(srpctl_platform PROPERTIES SRPCTL_PLATFORM_DIR "${dir}")
  if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
    target_sources(srpctl_platform PRIVATE "${dir}/baremetal/console.cpp" "${dir}/baremetal/link_transport.cpp")
    # The start-up object defines the vector table, reset handler and abort(); it must be linked
    # whole, not picked from an archive on demand.
    add_library(srpctl_platform_startup OBJECT "${dir}/baremetal/startup.cpp")
    target_include_directories(srpctl_platform_startup PRIVATE "${dir}/include")
    target_compile_features(srpctl_platform_startup PRIVATE cxx_std_17)
    srpctl_firmware_options(srpctl_platform_startup)
    target_link_libraries(srpctl_platform PUBLIC "$<TARGET_OBJECTS:srpctl_platform_startup>")
  else()
    target_sources(srpctl_platform PRIVATE "${dir}/posix/console.cpp" "${dir}/posix/link_transport.cpp")
  endif()
endfunction()

# A program that runs on the target: bare-metal image (startup, semihosting, MPS2 memory map, heap
# forbidden) or Linux program (stdout), both with the firmware compile options.
function(srpctl_target_program target)
  if(NOT TARGET srpctl::platform)
    get_property(dir GLOBAL PROPERTY SRPCTL_PACKAGE_PLATFORM_DIR)
    if(NOT dir)
      message(FATAL_ERROR "srpctl_target_program: no srpctl::platform and no installed platform sources")
    endif()
    srpctl_add_platform_library("${dir}")
  endif()
  get_target_property(platform_dir srpctl_platform SRPCTL_PLATFORM_DIR)
  srpctl_firmware_options(${target})
  target_link_libraries(${target} PRIVATE srpctl::platform)
  if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
    target_link_options(${target} PRIVATE
      -nostartfiles "-T${platform_dir}/baremetal/mps2.ld"
      "LINKER:--gc-sections" "LINKER:-Map=$<TARGET_FILE:${target}>.map")
    set_target_properties(${target} PROPERTIES SUFFIX ".elf"
      LINK_DEPENDS "${platform_dir}/baremetal/mps2.ld")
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

# The native srpctl tools (gaingen, hostsim) run at build time, also when the build cross-compiles.
# srpctl's own cross builds take the host build's binaries from these cache variables; the cross presets
# (CMakePresets.json) set them to build/host/bin/{gaingen,hostsim}: build the host preset first.
if(CMAKE_CROSSCOMPILING AND NOT _srpctl_package)
  set(SRPCTL_GAINGEN "" CACHE FILEPATH "native gaingen run by cross builds (the cross presets: build/host/bin/gaingen)")
  set(SRPCTL_HOSTSIM "" CACHE FILEPATH "native hostsim run by cross builds (the cross presets: build/host/bin/hostsim)")
endif()

# Sets `command_var` to the native `tool` (gaingen or hostsim) to run at build time and `depends_var` to
# what a custom command running it depends on: with an installed srpctl its imported srpctl::<tool> (a host
# binary of the prefix, also for a cross-compiling consumer, as protoc is for protobuf); in srpctl's own host
# build this build's target; in its cross builds SRPCTL_GAINGEN or SRPCTL_HOSTSIM. $<TARGET_FILE:...>, not
# the target name, so that no CMAKE_CROSSCOMPILING_EMULATOR is put in front of a host binary.
function(srpctl_native_tool tool command_var depends_var)
  get_property(package GLOBAL PROPERTY SRPCTL_PACKAGE)
  if(package)
    if(NOT TARGET srpctl::${tool})
      message(FATAL_ERROR "srpctl: no srpctl::${tool} here; call find_package(srpctl) in this directory or a parent")
    endif()
    set(${command_var} "$<TARGET_FILE:srpctl::${tool}>" PARENT_SCOPE)
    set(${depends_var} "$<TARGET_FILE:srpctl::${tool}>" PARENT_SCOPE)
  elseif(NOT CMAKE_CROSSCOMPILING)
    set(${command_var} "$<TARGET_FILE:${tool}>" PARENT_SCOPE)
    set(${depends_var} ${tool} PARENT_SCOPE)
  else()
    string(TOUPPER "SRPCTL_${tool}" var)
    if(NOT EXISTS "${${var}}")
      message(FATAL_ERROR "no native ${tool} at ${var}=\"${${var}}\"; build the host preset first (the cross "
                          "presets set ${var} to its build/host/bin/${tool})")
    endif()
    set(${command_var} "${${var}}" PARENT_SCOPE)
    set(${depends_var} "${${var}}" PARENT_SCOPE)
  endif()
endfunction()

# Generated gain tables for one target: the mission's generated header as <srpctl/gains/NAME.hpp>
# (srpctl_add_mission without its programs, declared on first use; cmake/SrpctlMission.cmake).
#   srpctl_add_gains(TARGET tgt MISSION path/to/mission.toml NAME paper)
function(srpctl_add_gains)
  cmake_parse_arguments(ARG "" "TARGET;MISSION;NAME" "" ${ARGN})
  if(NOT TARGET srpctl_${ARG_NAME}_gains)
    get_filename_component(mission "${ARG_MISSION}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    srpctl_add_mission(NAME ${ARG_NAME} MISSION "${mission}" NO_PROGRAMS)
  endif()
  target_link_libraries(${ARG_TARGET} PRIVATE srpctl_${ARG_NAME}_gains)
endfunction()

# Golden traces (docs/trace-format.md) are recorded by hostsim at build time, on the host: sets
# `command_var` to the hostsim to run and `depends_var` to what a custom command running it depends on.
function(srpctl_native_hostsim command_var depends_var)
  srpctl_native_tool(hostsim command depends)
  set(${command_var} "${command}" PARENT_SCOPE)
  set(${depends_var} "${depends}" PARENT_SCOPE)
endfunction()
