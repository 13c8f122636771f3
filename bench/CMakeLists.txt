# Benchmarks (Google Benchmark from Debian); run by `make bench`, never by the tests.
find_package(benchmark REQUIRED)
foreach(part riccati lambert)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()
