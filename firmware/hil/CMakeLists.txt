# HIL peers (docs/protocol.md): hil_<mission> per shipped mission, the generated tables compiled in,
# every emitted arithmetic, the link on stdin/stdout (Linux) or UART0 (MPS2). Images land in
# build/<preset>/bin, where `hostsim hil --target ...` looks for them.
foreach(mission IN ITEMS paper leo-cubesat explicit-example)
  string(REPLACE "-" "_" name "${mission}")
  string(TOUPPER "${name}" upper)
  set(file "${PROJECT_SOURCE_DIR}/missions/${mission}.toml")
  file(SHA256 "${file}" sha)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
  add_executable(hil_${name} hil.cpp)
  target_link_libraries(hil_${name} PRIVATE srpctl::firmware srpctl::link)
  srpctl_target_program(hil_${name})
  srpctl_add_gains(TARGET hil_${name} MISSION "${file}" NAME ${name})
  target_compile_definitions(hil_${name} PRIVATE
    "SRPCTL_GAINS_HEADER=<srpctl/gains/${name}.hpp>" "SRPCTL_GAINS_NAMESPACE=srpctl::gains::${name}"
    "SRPCTL_GAINS_FLOAT=SRPCTL_GAINS_${upper}_FLOAT" "SRPCTL_GAINS_Q31=SRPCTL_GAINS_${upper}_Q31"
    "SRPCTL_MISSION_NAME=\"${mission}\"" "SRPCTL_MISSION_SHA256=\"${sha}\"")
  set_target_properties(hil_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endforeach()
