// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "autonav/core/error.h"

// The fuzz targets' shared rules (docs/fuzzing.md). A target hands the input bytes to one
// lib/autonav/io reader through Expect(): the errors the library documents for bad input
// (core::Error with exit status 2: InputError, IoError) are normal outcomes, as long as their
// message names the file as every tool prints it (`file:line: what`; app::OneLine escapes the
// control characters a message may quote from the file). Any other exception escapes the
// target (std::terminate, abort: libFuzzer and the replayer report it), and a crash, a
// sanitizer report, a leak, a timeout or an allocation beyond -malloc_limit_mb is a finding
// too.
namespace autonav::fuzz {

// The input as text.
inline std::string Text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Stops the run with `what` on stderr: a finding.
[[noreturn]] inline void Finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

// Runs `read`, accepting the documented errors when they name `source`.
template <typename F>
void Expect(const std::string& source, F read) {
  try {
    read();
  } catch (const core::Error& e) {
    const std::string what = e.what();
    if (e.code() != core::ExitCode::kBadInput) {
      Finding("exit status " + std::to_string(static_cast<int>(e.code())) +
              " for bad input: " + what);
    }
    if (what.rfind(source, 0) != 0) Finding("the error does not name the file: " + what);
  }
}

}  // namespace autonav::fuzz
