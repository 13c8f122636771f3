# Footprint and exact instruction count of the firmware step on the bare-metal targets (count-instructions.sh and
# count-step-paths.sh, run by `make bench`); on the host the same programs for callgrind. Images only; nothing here
# is a test, and none is built by default: `make bench` builds srpctl_bench_firmware.
add_custom_target(srpctl_bench_firmware)

# SRPCTL_STEPS (0 and 100) steps of MISSION's tables in ARITHMETIC down PATH (step_paths.cpp), as the image pair
# NAME_0, NAME_100; extra compile options after OPTIONS.
function(srpctl_step_image_pair name mission arithmetic path)
  set(table kDouble)
  if(arithmetic STREQUAL "float")
    set(table kFloat)
  elseif(arithmetic STREQUAL "q31")
    set(table kQ31)
  endif()
  string(REPLACE "_" "-" mission_file "${mission}")
  foreach(steps IN ITEMS 0 100)
    set(image ${name}_${steps})
    add_executable(${image} EXCLUDE_FROM_ALL step_paths.cpp)
    target_link_libraries(${image} PRIVATE srpctl::firmware)
    srpctl_target_program(${image})
    srpctl_add_gains(TARGET ${image} MISSION "${PROJECT_SOURCE_DIR}/missions/${mission_file}.toml" NAME ${mission})
    target_compile_definitions(${image} PRIVATE SRPCTL_STEPS=${steps} SRPCTL_TABLE=${table} SRPCTL_MISSION=${mission}
                                                "SRPCTL_GAINS_HEADER=\"srpctl/gains/${mission}.hpp\"" SRPCTL_PATH=${path})
    # The step's stack frame, for the RAM figure (step_footprint.py reads the .su file).
    target_compile_options(${image} PRIVATE -fstack-usage ${ARGN})
    add_dependencies(srpctl_bench_firmware ${image})
  endforeach()
endfunction()

foreach(arithmetic IN ITEMS float q31 double)
  # The paper loop's nominal step at the preset's -O3 (fast) and at -Os (small): the two ends of the flash/speed
  # trade (count-instructions.sh).
  srpctl_step_image_pair(step_cost_${arithmetic} paper ${arithmetic} nominal)
  srpctl_step_image_pair(step_cost_${arithmetic}_os paper ${arithmetic} nominal -Os)  # the last -O wins
  # Every path of the step (count-step-paths.sh): the paper's tables have neither limits nor a gate, so only its
  # rejection is another path; leo-cubesat's have both.
  srpctl_step_image_pair(step_path_paper_${arithmetic}_rejected paper ${arithmetic} rejected)
  foreach(path IN ITEMS nominal rejected gate limits)
    srpctl_step_image_pair(step_path_leo_cubesat_${arithmetic}_${path} leo_cubesat ${arithmetic} ${path})
  endforeach()
endforeach()

# One reference-arc sample (reference_arc.hpp) in double and float, for count-arc-instructions.sh.
foreach(scalar IN ITEMS double float)
  foreach(samples IN ITEMS 0 100)
    set(image arc_cost_${scalar}_${samples})
    add_executable(${image} EXCLUDE_FROM_ALL arc_cost.cpp)
    target_link_libraries(${image} PRIVATE srpctl::firmware)
    srpctl_target_program(${image})
    target_compile_definitions(${image} PRIVATE SRPCTL_SAMPLES=${samples} SRPCTL_SCALAR=${scalar})
    add_dependencies(srpctl_bench_firmware ${image})
  endforeach()
endforeach()

# One Lambert solve (lambert.hpp) of leo-cubesat's transfer, for count-lambert-instructions.sh.
foreach(solves IN ITEMS 0 100)
  set(image lambert_cost_${solves})
  add_executable(${image} EXCLUDE_FROM_ALL lambert_cost.cpp)
  target_link_libraries(${image} PRIVATE srpctl::firmware)
  srpctl_target_program(${image})
  target_compile_definitions(${image} PRIVATE SRPCTL_SOLVES=${solves})
  add_dependencies(srpctl_bench_firmware ${image})
endforeach()
