// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "autonav/core/obstacles.h"
#include "autonav/core/stats.h"
#include "autonav/smt/formula.h"
#include "autonav/smt/problem.h"

namespace autonav::smt {

// A formula ready to write, with what an-encode reports about it.
struct EncodeResult {
  Formula formula;
  FormulaCounts counts;
  Problem problem;
  std::vector<std::string> warnings;  // e.g. the query is trivially unsatisfiable
};

// The smt stage's encoding entry point: checks the query, picks the encoder by name, builds the
// formula and its header and comment lines. Throws core::UsageError / core::InputError on bad
// values (see MakeProblem) or an unknown encoding.
EncodeResult Encode(const EncodeOptions& options, const core::Obstacles& obstacles,
                    const std::string& source);

// The counts and problem size as --stats entries.
void AddEncodeStats(const EncodeResult& result, core::Stats* stats);

}  // namespace autonav::smt
