# hostsim — the double-precision truth model and every way to run the firmware against it (host only).
foreach(part astro app)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()
