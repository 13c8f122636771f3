# The C entry point (gaingen's <srpctl/gains/NAME.h>) from a C99 program, compiled with -pedantic -Werror,
# against the C++ step of the same tables: every command, estimate, status and counter bit identical, on
# every target. Missions: the paper's (4 + 2 states, 2 inputs, 2 outputs) and lag-axis (3 + 1, 1, 1).
set(compare "${CMAKE_CURRENT_SOURCE_DIR}/compare_outputs.cmake")
string(REPLACE ";" "|" emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
foreach(entry IN ITEMS paper:50.0 lag_axis:3.0)  # NAME:amplitude of the readings (within the declared ranges)
  string(REPLACE ":" ";" entry "${entry}")
  list(GET entry 0 name)
  list(GET entry 1 amplitude)
  string(TOUPPER "${name}" upper)
  add_executable(c_entry_c_${name} c_program.c)
  set_target_properties(c_entry_c_${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_include_directories(c_entry_c_${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(c_entry_c_${name} PRIVATE srpctl_${name}_c)
  target_compile_definitions(c_entry_c_${name} PRIVATE "SRPCTL_TEST_HEADER=<srpctl/gains/${name}.h>"
                             "SRPCTL_TEST_PREFIX=srpctl_${name}_" "SRPCTL_TEST_MACRO=SRPCTL_${upper}"
                             "SRPCTL_TEST_AMPLITUDE=${amplitude}")
  srpctl_target_program(c_entry_c_${name})
  target_compile_options(c_entry_c_${name} PRIVATE -pedantic)

  add_executable(c_entry_cpp_${name} cpp_reference.cpp)
  target_include_directories(c_entry_cpp_${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(c_entry_cpp_${name} PRIVATE srpctl_${name}_program)
  target_compile_definitions(c_entry_cpp_${name} PRIVATE "SRPCTL_TEST_AMPLITUDE=${amplitude}")
  srpctl_target_program(c_entry_cpp_${name})

  add_test(NAME target.c_entry.${name}
    COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${emulator}" "-DPROGRAM_A=$<TARGET_FILE:c_entry_c_${name}>"
            "-DPROGRAM_B=$<TARGET_FILE:c_entry_cpp_${name}>" -P "${compare}")
endforeach()
