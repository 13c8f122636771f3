# Per-target build settings. Nothing here is global: each target opts in by calling one function.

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

# Generated gain tables for one target: the mission's generated header as <srpctl/gains/NAME.hpp>
# (srpctl_add_mission without its programs, declared on first use).
#   srpctl_add_gains(TARGET tgt MISSION path/to/mission.toml NAME paper)
function(srpctl_add_gains)
  cmake_parse_arguments(ARG "" "TARGET;MISSION;NAME" "" ${ARGN})
  if(NOT TARGET srpctl_${ARG_NAME}_gains)
    srpctl_add_mission(NAME ${ARG_NAME} MISSION "${ARG_MISSION}" NO_PROGRAMS)
  endif()
  target_link_libraries(${ARG_TARGET} PRIVATE srpctl_${ARG_NAME}_gains)
endfunction()

# Sets `command_var` to the hostsim to run at build time and `depends_var` to what a custom command
# running it depends on (srpctl_host_tool, cmake/SrpctlMission.cmake).
function(srpctl_native_hostsim command_var depends_var)
  srpctl_host_tool(hostsim command depends)
  set(${command_var} "${command}" PARENT_SCOPE)
  set(${depends_var} "${depends}" PARENT_SCOPE)
endfunction()
