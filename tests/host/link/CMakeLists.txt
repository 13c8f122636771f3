# The HIL link protocol (firmware/include/srpctl/link, docs/protocol.md): published CRC and COBS vectors,
# one test per fault of the frame decoder and the sequence rule.
srpctl_catch_test(link_tests PREFIX "protocol." SOURCES link_test.cpp LIBRARIES srpctl::link)

# Bounded libFuzzer runs (tests/fuzz/run-fuzz.sh, clang from Debian): the frame and message decoders,
# in the optimised host builds (host, host-sanitize; the fuzzer is its own clang build with ASan, build/fuzz).
find_program(SRPCTL_CLANGXX clang++)
if(SRPCTL_CLANGXX AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME protocol.fuzz_frame_decoder_bounded
    COMMAND "${PROJECT_SOURCE_DIR}/tests/fuzz/run-fuzz.sh" 10 "${CMAKE_BINARY_DIR}/fuzz")
  set_tests_properties(protocol.fuzz_frame_decoder_bounded PROPERTIES TIMEOUT 300 ENVIRONMENT "CXX_FUZZ=${SRPCTL_CLANGXX}")
  # The replay program's trace reader (the paper mission's tables, generated in this build): its first build is
  # about 8 s of CPU. The mission loader's and the merge inputs' targets run in `make fuzz` only: their first
  # builds compile srpctl::mission and toml++, and the merge's sources with nlohmann's JSON, with clang (about
  # 100 s and 70 s of CPU), more than make test's time allows (docs/fuzzing.md).
  add_test(NAME protocol.fuzz_replay_trace_bounded
    COMMAND "${PROJECT_SOURCE_DIR}/tests/fuzz/run-fuzz.sh" 10 "${CMAKE_BINARY_DIR}/fuzz" replay)
  set_tests_properties(protocol.fuzz_replay_trace_bounded PROPERTIES TIMEOUT 300
    ENVIRONMENT "CXX_FUZZ=${SRPCTL_CLANGXX};SRPCTL_FUZZ_BUILD=${CMAKE_BINARY_DIR}")
elseif(NOT SRPCTL_CLANGXX)
  message(WARNING "clang++ not found: the bounded fuzz runs are not tests (toolchains/install-debian-packages.sh installs clang)")
endif()
