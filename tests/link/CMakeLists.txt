# No heap, no exceptions in the firmware: a link that must succeed, and one that must fail.
add_executable(heap_free_closure heap_free_closure.cpp)
srpctl_heap_free_link_check(heap_free_closure)
srpctl_add_gains(TARGET heap_free_closure MISSION "${PROJECT_SOURCE_DIR}/missions/paper.toml" NAME paper)

add_executable(heap_user EXCLUDE_FROM_ALL heap_user.cpp)
srpctl_heap_free_link_check(heap_user)

# heap_free_closure is part of the default build, so a heap reference breaks the build itself;
# this test shows that the mechanism indeed rejects an allocation.
add_test(NAME link.heap_use_is_a_link_error
  COMMAND "${CMAKE_COMMAND}" --build "${CMAKE_BINARY_DIR}" --target heap_user)
set_tests_properties(link.heap_use_is_a_link_error PROPERTIES
  PASS_REGULAR_EXPRESSION "undefined reference to .__wrap__Znw")

# Tables whose dimensions disagree with the controller's must not compile.
add_executable(dimension_mismatch EXCLUDE_FROM_ALL dimension_mismatch.cpp)
srpctl_heap_free_link_check(dimension_mismatch)
add_test(NAME link.dimension_mismatch_is_a_compile_error
  COMMAND "${CMAKE_COMMAND}" --build "${CMAKE_BINARY_DIR}" --target dimension_mismatch)
set_tests_properties(link.dimension_mismatch_is_a_compile_error PROPERTIES
  PASS_REGULAR_EXPRESSION "the gain tables' dimensions or arithmetic differ")
