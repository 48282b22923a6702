// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "autonav/core/error.h"

namespace autonav::testing {

// Runs `f` and returns the message of the core::Error it throws ("" if none).
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace autonav::testing
