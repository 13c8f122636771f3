// The translation unit of srpctl_test_pch (tests/host/CMakeLists.txt): CMake builds the precompiled header
// (Catch2, Eigen) that every host test binary reuses from this target; the object itself is empty.
