# The HIL link protocol (firmware/include/srpctl/link, docs/protocol.md): published CRC and COBS vectors,
# one test per fault of the frame decoder and the sequence rule.
srpctl_catch_test(link_tests PREFIX "protocol." SOURCES link_test.cpp LIBRARIES srpctl::link)

# A bounded libFuzzer run of the frame and message decoders (tests/fuzz/run-fuzz.sh, clang from Debian),
# in the optimised host builds (host, host-sanitize; the fuzzer is its own clang build with ASan, build/fuzz).
find_program(SRPCTL_CLANGXX clang++)
if(SRPCTL_CLANGXX AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME protocol.fuzz_frame_decoder_bounded
    COMMAND "${PROJECT_SOURCE_DIR}/tests/fuzz/run-fuzz.sh" 20 "${CMAKE_BINARY_DIR}/fuzz")
  set_tests_properties(protocol.fuzz_frame_decoder_bounded PROPERTIES TIMEOUT 300 ENVIRONMENT "CXX_FUZZ=${SRPCTL_CLANGXX}")
elseif(NOT SRPCTL_CLANGXX)
  message(WARNING "clang++ not found: the bounded fuzz run of the link decoder is not a test (toolchains/install-debian-packages.sh installs clang)")
endif()
