# The installed package, end to end (tests/install/CMakeLists.txt):
#   CASE=relocated_prefix     cmake --install BUILD_DIR into WORK/staged; no installed file (text or binary)
#                             contains SOURCE_DIR or BUILD_DIR; the prefix is moved to WORK/moved/srpctl;
#                             there gaingen --version, hostsim --version, gaingen design and hostsim run +
#                             report (the report script found from hostsim's executable) work
#   CASE=example.host         CONSUMER (examples/flight-app) configured and built with Ninja against the moved
#                             prefix with the installed host toolchain file, its programs and PIL tests run: exit 0
#   CASE=example.cortex-m4f   the same with the installed cortex-m4f toolchain file (cross), the images run
#                             under qemu-system-arm -M mps2-an386, its PIL tests under the toolchain's emulator: exit 0
#   cmake -DSOURCE_DIR=... -DBUILD_DIR=... -DWORK=dir -DVERSION=x.y.z -DCONSUMER=... -DMISSION=... -DCASE=...
#         -P install_test.cmake
set(prefix "${WORK}/moved/srpctl")

function(run out_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT status EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "${command}: exit ${status}\n${out}${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

# Regular-expression text matching `path` literally.
function(literal_regex out_var path)
  string(REGEX REPLACE "([][+.*()^$?|\\\\{}])" "\\\\\\1" escaped "${path}")
  set(${out_var} "${escaped}" PARENT_SCOPE)
endfunction()

# Configures, builds and returns the build directory of CONSUMER for a toolchain file of the prefix.
function(build_consumer dir_var toolchain)
  set(dir "${WORK}/consumer-${toolchain}")
  file(REMOVE_RECURSE "${dir}")
  run(out "${CMAKE_COMMAND}" -S "${CONSUMER}" -B "${dir}" -G Ninja -DCMAKE_BUILD_TYPE=Release
      "-DCMAKE_TOOLCHAIN_FILE=${prefix}/share/srpctl/toolchains/${toolchain}.cmake" "-DCMAKE_PREFIX_PATH=${prefix}")
  run(out "${CMAKE_COMMAND}" --build "${dir}" --parallel 2)  # a share of the 2 cores, beside other tests
  # The package found is the moved prefix, the gaingen run is its own, the platform compiled from its sources.
  file(STRINGS "${dir}/CMakeCache.txt" found REGEX "^srpctl_DIR:")
  if(NOT found STREQUAL "srpctl_DIR:PATH=${prefix}/lib/cmake/srpctl")
    message(FATAL_ERROR "the consumer found another srpctl: ${found}")
  endif()
  file(READ "${dir}/build.ninja" ninja)
  foreach(used "${prefix}/bin/gaingen" "${prefix}/share/srpctl/platform/console_format.cpp"
               "${prefix}/share/srpctl/boards/")
    string(FIND "${ninja}" "${used}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "the consumer's build does not use ${used}")
    endif()
  endforeach()
  set(${dir_var} "${dir}" PARENT_SCOPE)
endfunction()

if(CASE STREQUAL "relocated_prefix")
  file(REMOVE_RECURSE "${WORK}")
  set(staged "${WORK}/staged")
  run(out "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${staged}")

  foreach(expected bin/gaingen bin/hostsim include/srpctl/version.hpp include/srpctl/firmware/controller.hpp
                   include/srpctl/link/frame.hpp share/srpctl/report/make_report.py
                   share/srpctl/platform/console_format.cpp share/srpctl/platform/include/srpctl/platform/board.hpp
                   share/srpctl/boards/arm-m/vectors.cpp share/srpctl/boards/arm-m/sections.ld
                   share/srpctl/boards/mps2/board.cmake share/srpctl/boards/mps2/mps2.ld
                   share/srpctl/boards/stm32f405/board.cmake share/srpctl/boards/linux/console.cpp
                   share/srpctl/toolchains/cortex-m4f.cmake share/srpctl/toolchains/stm32f405.cmake
                   lib/cmake/srpctl/srpctlConfig.cmake lib/cmake/srpctl/srpctlConfigVersion.cmake
                   lib/cmake/srpctl/srpctl-targets.cmake lib/cmake/srpctl/SrpctlTargets.cmake)
    if(NOT EXISTS "${staged}/${expected}")
      message(FATAL_ERROR "not installed: ${expected}")
    endif()
  endforeach()

  # No installed file, text or binary, names either tree (the build tree contains the prefix, so a file
  # naming its own install location is caught too).
  literal_regex(source_regex "${SOURCE_DIR}")
  literal_regex(build_regex "${BUILD_DIR}")
  file(GLOB_RECURSE installed LIST_DIRECTORIES false "${staged}/*")
  list(LENGTH installed count)
  set(naming "")
  foreach(f IN LISTS installed)
    file(STRINGS "${f}" hits REGEX "${source_regex}|${build_regex}")
    if(hits)
      list(APPEND naming "${f}: ${hits}")
    endif()
  endforeach()
  if(naming)
    string(REPLACE ";" "\n" naming "${naming}")
    message(FATAL_ERROR "installed files naming ${SOURCE_DIR} or ${BUILD_DIR}:\n${naming}")
  endif()

  # Relocation: the prefix moved, the staged location gone.
  file(MAKE_DIRECTORY "${WORK}/moved")
  file(RENAME "${staged}" "${prefix}")
  foreach(tool gaingen hostsim)
    run(out "${prefix}/bin/${tool}" --version)
    if(NOT out STREQUAL "${tool} ${VERSION}\n")
      message(FATAL_ERROR "${tool} --version printed \"${out}\", expected \"${tool} ${VERSION}\"")
    endif()
  endforeach()
  # hostsim's report script, found from the moved executable, draws a short run's report.
  run(out "${prefix}/bin/gaingen" design "${MISSION}" --out "${WORK}/gains" --quiet)
  run(out "${prefix}/bin/hostsim" run "${MISSION}" --out "${WORK}/run" --method lqr --steps 200)
  run(out "${prefix}/bin/hostsim" report "${WORK}/run" --design "${WORK}/gains/design.json")
  if(NOT EXISTS "${WORK}/run/report.html")
    message(FATAL_ERROR "hostsim report wrote no report.html")
  endif()
  message(STATUS "${count} files installed, none naming the source or build tree; moved prefix works")
elseif(CASE STREQUAL "example.host")
  build_consumer(dir host-gcc)
  foreach(program flight_cpp flight_c)
    run(out "${dir}/${program}")
    message(STATUS "${out}")
  endforeach()
  run(out "${CMAKE_CTEST_COMMAND}" --test-dir "${dir}" -j2 --output-on-failure --no-tests=error)  # the example's PIL tests
  message(STATUS "${out}")
elseif(CASE STREQUAL "example.cortex-m4f")
  build_consumer(dir cortex-m4f)
  # The cortex-m4f preset's emulator (CMakePresets.json); semihosting carries the exit status and the console.
  foreach(program flight_cpp flight_c)
    run(out qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none
        -semihosting-config enable=on,target=native -kernel "${dir}/${program}.elf")
    message(STATUS "${out}")
  endforeach()
  # The example's PIL tests on the emulated Cortex-M4F (the installed toolchain file names the emulator).
  run(out "${CMAKE_CTEST_COMMAND}" --test-dir "${dir}" -j2 --output-on-failure --no-tests=error)
  message(STATUS "${out}")
else()
  message(FATAL_ERROR "unknown CASE ${CASE}")
endif()
