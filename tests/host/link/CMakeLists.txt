# The HIL link protocol (firmware/include/srpctl/link, docs/protocol.md): published CRC and COBS vectors,
# one test per fault of the frame decoder and the sequence rule.
add_executable(link_tests link_test.cpp)
target_link_libraries(link_tests PRIVATE srpctl_catch_main srpctl::link Catch2::Catch2)
srpctl_host_target(link_tests)
srpctl_catch_tests(link_tests "protocol.")

# A bounded libFuzzer run of the frame and message decoders (tests/fuzz/run-fuzz.sh, clang from Debian),
# in the Release host preset only (the sanitizer preset would run the same fuzzer twice).
find_program(SRPCTL_CLANGXX clang++)
if(SRPCTL_CLANGXX AND NOT SRPCTL_SANITIZE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME protocol.fuzz_frame_decoder_bounded
    COMMAND "${PROJECT_SOURCE_DIR}/tests/fuzz/run-fuzz.sh" 20 "${CMAKE_BINARY_DIR}/fuzz")
  set_tests_properties(protocol.fuzz_frame_decoder_bounded PROPERTIES TIMEOUT 300 ENVIRONMENT "CXX_FUZZ=${SRPCTL_CLANGXX}")
elseif(NOT SRPCTL_CLANGXX)
  message(WARNING "clang++ not found: the bounded fuzz run of the link decoder is not a test (toolchains/install-debian-packages.sh installs clang)")
endif()
