// The one Catch2 main of the host tests (compiled once; every test binary links it).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
