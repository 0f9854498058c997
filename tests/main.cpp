// One Catch2 executable for every *.test.cpp (tests/ mirrors include/slidebeam/).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
