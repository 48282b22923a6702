// SPDX-License-Identifier: MIT
#pragma once

#include "autonav/core/pose2.h"
#include "autonav/core/stats.h"
#include "autonav/eval/trajectory_eval.h"
#include "autonav/grid/map.h"

namespace autonav::eval {

// The parameters of EvaluateMap, set by `an-eval map` flags of the same names.
struct MapEvalOptions {
  int tolerance = 1;      // cells (Chebyshev distance on the estimate's grid)
  core::Pose2 transform;  // maps estimate-frame points into the truth frame
};

// The truth resampled onto the estimate's grid.
struct ResampledTruth {
  grid::Map labels;       // the estimate's geometry; each cell free, occupied or unknown
  long long covered = 0;  // estimate cells that got a label from at least one truth cell
};

// Labels each cell c of `estimate`'s grid from the truth cells whose centres, moved by
// transform^-1 into the estimate frame, lie in c: occupied when any of them is occupied, free
// when all are free, unknown otherwise (some unknown, none occupied). A cell holding no truth
// centre (the truth is coarser there, or c lies off the truth map) takes the truth cell under
// its own centre, or unknown off the truth map.
ResampledTruth ResampleTruth(const grid::Map& estimate, const grid::Map& truth,
                             const core::Pose2& transform);

// Cell counts and scores of EvaluateMap (docs/eval.md).
struct MapEval {
  long long est_occupied = 0;         // estimated occupied cells
  long long est_matched = 0;          // ... with a truly occupied cell within tolerance
  long long truth_surface_seen = 0;   // truly occupied cells with a truly free 4-neighbour
                                      // that the estimate knows (free or occupied)
  long long truth_surface_found = 0;  // ... with an estimated occupied cell within tolerance
  double precision = 0;               // est_matched / est_occupied (0 when none)
  double recall = 0;                  // truth_surface_found / truth_surface_seen (0 when none)
  double f1 = 0;                      // 2 p r / (p + r) (0 when both are 0)
  int tolerance = 1;
};

// Occupied-cell precision, recall and F1 of `estimate` against `truth`, on the estimate's grid.
// Throws core::InputError naming both maps when they do not overlap at all.
MapEval EvaluateMap(const grid::Map& estimate, const grid::Map& truth,
                    const MapEvalOptions& options, const SourceNames& names = {});

// The summary of `e` in its documented key order (docs/eval.md).
core::Stats MapStats(const MapEval& e);

}  // namespace autonav::eval
