# Host (x86-64 Linux), GCC. -ffp-contract=off keeps a*b+c as two rounded operations, as on every target.
set(CMAKE_C_COMPILER gcc)
set(CMAKE_CXX_COMPILER g++)
set(CMAKE_CXX_FLAGS_INIT "-ffp-contract=off")
set(CMAKE_C_FLAGS_INIT "-ffp-contract=off")
