// Test helper: run code that must throw a given error type and return the error for inspection.
#pragma once

#include <gtest/gtest.h>

#include <functional>

#include "groundcell/error.hpp"

namespace groundcell::testing {

/** Runs `f`, which must throw ConfigError; returns it (an empty one after a test failure). */
inline ConfigError ExpectConfigError(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigError";
  return ConfigError("", 0, "", "none thrown");
}

}  // namespace groundcell::testing
