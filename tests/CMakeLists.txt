# Host unit tests (Catch2 v2 from Debian) run on the host presets; target tests run on every preset,
# through CMAKE_CROSSCOMPILING_EMULATOR when cross-compiling.
if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(host)
  add_subdirectory(install)  # the installed package, built against natively and cross
endif()
add_subdirectory(target)
add_subdirectory(link)
add_subdirectory(c_entry)
add_subdirectory(hil)
