# Per-target build settings. Nothing here is global: each target opts in by calling one function.
# The same file serves srpctl's own build (include(SrpctlTargets)) and, installed under lib/cmake/srpctl,
# every consumer of an installed srpctl (srpctlConfig.cmake includes it); it names no path of either tree.
# An installed srpctl sets the global property SRPCTL_PACKAGE before including it.
get_property(_srpctl_package GLOBAL PROPERTY SRPCTL_PACKAGE)

# The board the programs of this build run on (docs/porting.md): the folder BOARDS_DIR/<SRPCTL_BOARD> holds its
# sources and its board.cmake, which sets
#   SRPCTL_PLATFORM_KIND          baremetal (test images use semihosting: console, files, -append, exit status)
#                                 or posix (a Linux process: argv, stdout, exit status)
#   SRPCTL_BOARD_SOURCES          compiled into srpctl::platform: link transport, clocks, tick clock (board.hpp)
#   SRPCTL_BOARD_TEST_RUNTIME     linked whole into test images (start-up, console, how a run ends)
#   SRPCTL_BOARD_FLIGHT_RUNTIME   linked whole into flight images (the HIL peer: never a semihosting call)
#   SRPCTL_BOARD_INCLUDE_DIRS, SRPCTL_BOARD_LINKER_SCRIPT, SRPCTL_BOARD_LINK_DIRS (its INCLUDEs), SRPCTL_BOARD_SUFFIX
#   SRPCTL_BOARD_PEER_COMMAND     the argv before the image that runs a HIL peer with its link on stdin/stdout
#   SRPCTL_BOARD_HIL_STEPS        the samples a HIL test flies by default
#   SRPCTL_BOARD_HELLO_TIMEOUT_MS hostsim's wait per HELLO attempt (optional; default 10000: an emulator boots)
#   SRPCTL_BOARD_EMULATOR_CLOCK_SCALE how much faster than the board believes its emulator runs the tick clock
#                                 (optional; default 1; tests/hil's board-clock tests expect the releases so far apart)
#   SRPCTL_BOARD_EXPECT_CLOCK     what tests/target's board_check must report ("SOURCE HZ Hz")
#   SRPCTL_BOARD_TESTS            the board's own test images (optional)
#   SRPCTL_BOARD_LINK_OPTIONS     more link options of every program (optional; e.g. -nostdlib)
#   SRPCTL_BOARD_SEMIHOSTING_TRAP a regex of the disassembled semihosting trap, which no flight image may hold
#                                 (optional; the Arm boards' BKPT)
# and may define srpctl_board_platform(platform test_objects flight_objects), called with the platform's targets
# where they are created (source file properties, compile options of its own).
# SRPCTL_TARGET is hostsim hil's --target name of this build (bin/hil-peer.json). The presets set both; without
# them a bare-metal toolchain is the mps2 board and any other the linux one, the target named after
# CMAKE_SYSTEM_PROCESSOR (host when native). BOARDS_DIR is firmware/boards, installed as share/srpctl/boards.
if(_srpctl_package)
  get_property(SRPCTL_BOARDS_DIR GLOBAL PROPERTY SRPCTL_PACKAGE_BOARDS_DIR)
else()
  get_filename_component(SRPCTL_BOARDS_DIR "${CMAKE_CURRENT_LIST_DIR}/../firmware/boards" ABSOLUTE)
endif()
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(_srpctl_default_board mps2)
else()
  set(_srpctl_default_board linux)
endif()
set(SRPCTL_BOARD "${_srpctl_default_board}" CACHE STRING "the board of the target programs (firmware/boards/<board>)")
if(CMAKE_CROSSCOMPILING)
  set(_srpctl_default_target "${CMAKE_SYSTEM_PROCESSOR}")
else()
  set(_srpctl_default_target host)
endif()
set(SRPCTL_TARGET "${_srpctl_default_target}" CACHE STRING "hostsim hil --target's name for this build")
if(NOT EXISTS "${SRPCTL_BOARDS_DIR}/${SRPCTL_BOARD}/board.cmake")
  file(GLOB _srpctl_boards RELATIVE "${SRPCTL_BOARDS_DIR}" "${SRPCTL_BOARDS_DIR}/*/board.cmake")
  string(REPLACE "/board.cmake" "" _srpctl_boards "${_srpctl_boards}")
  message(FATAL_ERROR "SRPCTL_BOARD=${SRPCTL_BOARD}: no ${SRPCTL_BOARDS_DIR}/${SRPCTL_BOARD}/board.cmake; boards: "
                      "${_srpctl_boards}")
endif()

# The argv that runs a qemu-system image with its first serial port on stdin/stdout (a raw stdio character
# device: no multiplexer, so no escape character and no signals), no display, no monitor and no semihosting:
# the machine is the one the toolchain's emulator names (-M), which must match `machine_regex` (a board's image
# on another board's machine would run into unmapped peripherals). For the bare-metal boards' board.cmake.
function(srpctl_qemu_system_peer_command out_var machine_regex)
  set(emulator ${CMAKE_CROSSCOMPILING_EMULATOR})
  list(FIND emulator "-M" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "srpctl_qemu_system_peer_command: the emulator \"${emulator}\" names no machine (-M)")
  endif()
  math(EXPR at "${at} + 1")
  list(GET emulator 0 qemu)
  list(GET emulator ${at} machine)
  if(NOT machine MATCHES "^(${machine_regex})$")
    message(FATAL_ERROR "SRPCTL_BOARD=${SRPCTL_BOARD} runs on QEMU -M ${machine_regex}, the toolchain's emulator on "
                        "-M ${machine}: select the board of that machine (docs/porting.md)")
  endif()
  set(${out_var} "${qemu}" -M "${machine}" -display none -monitor none -chardev "stdio,id=link,mux=off,signal=off"
      -serial chardev:link -kernel PARENT_SCOPE)
endfunction()

foreach(_srpctl_var SOURCES TEST_RUNTIME FLIGHT_RUNTIME INCLUDE_DIRS LINKER_SCRIPT LINK_DIRS SUFFIX PEER_COMMAND
                    HIL_STEPS HELLO_TIMEOUT_MS EMULATOR_CLOCK_SCALE EXPECT_CLOCK TESTS LINK_OPTIONS
                    SEMIHOSTING_TRAP)
  unset(SRPCTL_BOARD_${_srpctl_var})
endforeach()
include("${SRPCTL_BOARDS_DIR}/${SRPCTL_BOARD}/board.cmake")

# bin/hil-peer.json: how hostsim hil runs this build's HIL peers (docs/porting.md). hostsim finds the build of a
# --target by this file, in the image's directory or in a sibling build directory's bin/.
set(_srpctl_peer_json "")
foreach(_srpctl_arg IN LISTS SRPCTL_BOARD_PEER_COMMAND)
  string(APPEND _srpctl_peer_json "\"${_srpctl_arg}\", ")
endforeach()
string(REGEX REPLACE ", $" "" _srpctl_peer_json "${_srpctl_peer_json}")
if(NOT SRPCTL_BOARD_HELLO_TIMEOUT_MS)
  set(SRPCTL_BOARD_HELLO_TIMEOUT_MS 10000)
endif()
if(NOT SRPCTL_BOARD_EMULATOR_CLOCK_SCALE)
  set(SRPCTL_BOARD_EMULATOR_CLOCK_SCALE 1)
endif()
file(CONFIGURE OUTPUT "${CMAKE_BINARY_DIR}/bin/hil-peer.json" CONTENT
"{\"target\": \"${SRPCTL_TARGET}\", \"board\": \"${SRPCTL_BOARD}\", \"suffix\": \"${SRPCTL_BOARD_SUFFIX}\", \"steps\": ${SRPCTL_BOARD_HIL_STEPS},
 \"hello_timeout_ms\": ${SRPCTL_BOARD_HELLO_TIMEOUT_MS}, \"emulator_clock_scale\": ${SRPCTL_BOARD_EMULATOR_CLOCK_SCALE},
 \"command\": [${_srpctl_peer_json}]}
" @ONLY)

# Warnings every srpctl target is held to.
function(srpctl_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wconversion -Wshadow -Wpedantic -Wcast-align $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor> -Werror)
endfunction()

# AddressSanitizer and UndefinedBehaviorSanitizer on a host target when SRPCTL_SANITIZE is on;
# any finding aborts the test that hit it. DESIGN_NUMERICS (the Eigen-heavy design libraries and their
# tests, which handle no bytes) leaves out UBSan's null and alignment checks: they instrument every access
# inside Eigen's expression templates and cost about 40% of those files' compile time, while a real null
# dereference still stops the test (ASan reports the SEGV) and x86-64 does misaligned loads. Everything
# that handles bytes or flies (firmware, link, hostsim, platform) keeps every check.
function(srpctl_sanitize target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "DESIGN_NUMERICS" "" "")
  if(SRPCTL_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    if(arg_DESIGN_NUMERICS)
      target_compile_options(${target} PRIVATE -fno-sanitize=null,alignment)
    endif()
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# With SRPCTL_UNITY_BUILD (make test's host-sanitize preset), a target's own .cpp files are compiled in
# batches of up to 8, each batch one translation unit: the Eigen templates the files share are then
# instantiated and optimised once per batch instead of once per file. CMake's UNITY_BUILD would include the
# files by absolute path, and the sanitizers' diagnostics would carry those paths into the installed tools
# (tests/install checks that none does); these batches include them relative to the target's directory.
# A source with SKIP_UNITY_BUILD_INCLUSION (set before srpctl_host_target) stays a unit of its own.
function(srpctl_unity target)
  if(NOT SRPCTL_UNITY_BUILD)
    return()
  endif()
  get_target_property(sources ${target} SOURCES)
  get_target_property(dir ${target} SOURCE_DIR)
  set(members "")
  set(others "")
  foreach(source IN LISTS sources)
    set(path "${source}")
    if(IS_ABSOLUTE "${path}")
      file(RELATIVE_PATH path "${dir}" "${path}")
    endif()
    get_source_file_property(skip "${dir}/${path}" SKIP_UNITY_BUILD_INCLUSION)
    if(path MATCHES "\\.cpp$" AND NOT path MATCHES "^\\.\\./" AND EXISTS "${dir}/${path}" AND NOT skip)
      list(APPEND members "${path}")
    else()
      list(APPEND others "${source}")
    endif()
  endforeach()
  list(LENGTH members count)
  if(count LESS 2)
    return()
  endif()
  set(batches "")
  foreach(first RANGE 0 "${count}" 8)
    if(first EQUAL count)
      break()
    endif()
    math(EXPR index "${first} / 8")
    list(SUBLIST members ${first} 8 batch)
    set(text "// DO NOT EDIT: generated by srpctl_unity (SrpctlTargets.cmake), ${target}'s sources as one unit.\n")
    foreach(member IN LISTS batch)
      string(APPEND text "#include \"${member}\"\n")
    endforeach()
    set(batch_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_unity_${index}.cpp")
    file(CONFIGURE OUTPUT "${batch_file}" CONTENT "${text}" @ONLY)
    list(APPEND batches "${batch_file}")
  endforeach()
  set_property(TARGET ${target} PROPERTY SOURCES ${others} ${batches})
  target_compile_options(${target} PRIVATE "SHELL:-iquote ${dir}")
endfunction()

# Host code (gaingen, hostsim, host tests): warnings, sanitizers (srpctl_host_target(T [DESIGN_NUMERICS])),
# and the batches above.
function(srpctl_host_target target)
  srpctl_warnings(${target})
  srpctl_sanitize(${target} ${ARGN})
  srpctl_unity(${target})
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

# srpctl::platform, the board under the target programs (console, link, clocks, sample timer), compiled for the
# current target from the platform sources in `dir` and the board's (SRPCTL_BOARD above): firmware/platform in
# srpctl's own build (firmware/CMakeLists.txt), the installed share/srpctl/platform in a consumer's, on its first
# srpctl_target_program. Sources, not a library, are installed so that one host install serves every target and
# every consumer's toolchain. The two runtimes are object libraries: linked whole, not picked from an archive.
function(srpctl_add_platform_library dir)
  add_library(srpctl_platform STATIC "${dir}/console_format.cpp" "${dir}/board_common.cpp" ${SRPCTL_BOARD_SOURCES})
  add_library(srpctl::platform ALIAS srpctl_platform)
  target_include_directories(srpctl_platform PUBLIC "${dir}/include")
  target_include_directories(srpctl_platform PRIVATE ${SRPCTL_BOARD_INCLUDE_DIRS})
  target_compile_features(srpctl_platform PUBLIC cxx_std_17)
  srpctl_firmware_options(srpctl_platform)
  foreach(kind IN ITEMS test flight)
    string(TOUPPER "${kind}" upper)
    add_library(srpctl_platform_${kind} INTERFACE)
    if(SRPCTL_BOARD_${upper}_RUNTIME)
      add_library(srpctl_platform_${kind}_objects OBJECT ${SRPCTL_BOARD_${upper}_RUNTIME})
      target_include_directories(srpctl_platform_${kind}_objects PRIVATE "${dir}/include" ${SRPCTL_BOARD_INCLUDE_DIRS})
      target_compile_features(srpctl_platform_${kind}_objects PRIVATE cxx_std_17)
      srpctl_firmware_options(srpctl_platform_${kind}_objects)
      target_link_libraries(srpctl_platform_${kind} INTERFACE "$<TARGET_OBJECTS:srpctl_platform_${kind}_objects>")
    endif()
  endforeach()
  if(COMMAND srpctl_board_platform)
    set(objects)
    foreach(kind IN ITEMS test flight)
      if(TARGET srpctl_platform_${kind}_objects)
        list(APPEND objects srpctl_platform_${kind}_objects)
      else()
        list(APPEND objects "")
      endif()
    endforeach()
    srpctl_board_platform(srpctl_platform ${objects})
  endif()
endfunction()

# A program that runs on the target, for SRPCTL_BOARD: a test image (default: digests, replay, PIL; on bare metal
# semihosting carries its console, files and exit status) or with FLIGHT a flight image (the HIL peer: runs for
# ever, never a semihosting call), both with the firmware compile options; bare metal with the board's linker
# script and heap forbidden, Linux checked by the sanitizers in a sanitizing build.
function(srpctl_target_program target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "FLIGHT" "" "")
  if(NOT TARGET srpctl::platform)
    get_property(dir GLOBAL PROPERTY SRPCTL_PACKAGE_PLATFORM_DIR)
    if(NOT dir)
      message(FATAL_ERROR "srpctl_target_program: no srpctl::platform and no installed platform sources")
    endif()
    srpctl_add_platform_library("${dir}")
  endif()
  srpctl_firmware_options(${target})
  set(runtime test)
  if(arg_FLIGHT)
    set(runtime flight)
  endif()
  target_link_libraries(${target} PRIVATE srpctl::platform srpctl_platform_${runtime})
  set_target_properties(${target} PROPERTIES SUFFIX "${SRPCTL_BOARD_SUFFIX}")
  if(SRPCTL_BOARD_LINKER_SCRIPT)
    foreach(link_dir IN LISTS SRPCTL_BOARD_LINK_DIRS)
      target_link_options(${target} PRIVATE "-L${link_dir}")
    endforeach()
    target_link_options(${target} PRIVATE -nostartfiles "-T${SRPCTL_BOARD_LINKER_SCRIPT}" ${SRPCTL_BOARD_LINK_OPTIONS})
    set_target_properties(${target} PROPERTIES LINK_DEPENDS "${SRPCTL_BOARD_LINKER_SCRIPT}")
  endif()
  if(SRPCTL_PLATFORM_KIND STREQUAL "baremetal")
    target_link_options(${target} PRIVATE "LINKER:--gc-sections" "LINKER:-Map=$<TARGET_FILE:${target}>.map")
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
  if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND CMAKE_SYSTEM_PROCESSOR MATCHES "powerpc")
    # glibc's PowerPC memset reads the data cache line size that the C start-up stores, _dl_cache_line_size,
    # defined in dl-support.o, which brings the dynamic loader's support (assert, gettext, malloc): without
    # the start-up, that one datum is defined here, so that only the firmware's own references are checked
    # (the program is linked, never run).
    target_link_options(${target} PRIVATE "LINKER:--defsym=_dl_cache_line_size=0")
  endif()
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
