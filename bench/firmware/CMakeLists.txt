# Footprint and exact instruction count of the firmware step on the bare-metal targets
# (count-instructions.sh, run by `make bench`); on the host the same programs for callgrind. Images only;
# nothing here is a test.
foreach(arithmetic IN ITEMS float q31 double)
  if(arithmetic STREQUAL "float")
    set(table kFloat)
  elseif(arithmetic STREQUAL "q31")
    set(table kQ31)
  else()
    set(table kDouble)
  endif()
  # The preset's -O3 (fast) and the same program at -Os (small): the two ends of the flash/speed trade.
  foreach(variant IN ITEMS "" "_os")
    foreach(steps IN ITEMS 0 100)
      set(image step_cost_${arithmetic}${variant}_${steps})
      add_executable(${image} step_cost.cpp)
      target_link_libraries(${image} PRIVATE srpctl::firmware)
      srpctl_target_program(${image})
      srpctl_add_gains(TARGET ${image} MISSION "${PROJECT_SOURCE_DIR}/missions/paper.toml" NAME paper)
      target_compile_definitions(${image} PRIVATE SRPCTL_STEPS=${steps} SRPCTL_TABLE=${table})
      # The step's stack frame, for the RAM figure (count-instructions.sh reads the .su file).
      target_compile_options(${image} PRIVATE -fstack-usage)
      if(variant STREQUAL "_os")
        target_compile_options(${image} PRIVATE -Os)  # after the preset's -O3: the last -O wins
      endif()
    endforeach()
  endforeach()
endforeach()

# One reference-arc sample (reference_arc.hpp) in double and float, for count-arc-instructions.sh.
foreach(scalar IN ITEMS double float)
  foreach(samples IN ITEMS 0 100)
    set(image arc_cost_${scalar}_${samples})
    add_executable(${image} arc_cost.cpp)
    target_link_libraries(${image} PRIVATE srpctl::firmware)
    srpctl_target_program(${image})
    target_compile_definitions(${image} PRIVATE SRPCTL_SAMPLES=${samples} SRPCTL_SCALAR=${scalar})
  endforeach()
endforeach()

# One Lambert solve (lambert.hpp) of leo-cubesat's transfer, for count-lambert-instructions.sh.
foreach(solves IN ITEMS 0 100)
  set(image lambert_cost_${solves})
  add_executable(${image} lambert_cost.cpp)
  target_link_libraries(${image} PRIVATE srpctl::firmware)
  srpctl_target_program(${image})
  target_compile_definitions(${image} PRIVATE SRPCTL_SOLVES=${solves})
endforeach()
