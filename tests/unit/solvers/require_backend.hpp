// A test that needs a nonlinear backend skips, not fails, in a build configured without it
// (SHAKER_WITH_SUNDIALS / SHAKER_WITH_PETSC off).
#pragma once
#include <gtest/gtest.h>

#include <initializer_list>

#include "solvers/nonlinear_system.hpp"

#define SHAKER_REQUIRE_BACKENDS(...)                                                      \
  for (const ::shaker::hydro::BackendKind required_ : {__VA_ARGS__})                      \
    if (!::shaker::hydro::backend_available(required_))                                   \
    GTEST_SKIP() << ::shaker::hydro::to_string(required_) << " is not part of this build"
