# gaingen — from a mission file to verified gains and generated constexpr tables (host only).
# Parts, each its own library: mission files, control-design numerics, pole placement.
foreach(part mission control placement design cli)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()
