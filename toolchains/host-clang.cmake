# Host (x86-64 Linux), Clang. make test's sanitized host build: Clang compiles the Eigen-heavy design
# code with AddressSanitizer in about half GCC's time. -ffp-contract=off as on every target.
set(CMAKE_C_COMPILER clang)
set(CMAKE_CXX_COMPILER clang++)
set(CMAKE_CXX_FLAGS_INIT "-ffp-contract=off")
set(CMAKE_C_FLAGS_INIT "-ffp-contract=off")
