// SPDX-License-Identifier: MIT
// lra-faces: each segment lies beyond one face of every inflated obstacle (QF_LRA).
#include <string>
#include <utility>

#include "autonav/smt/encoder.h"
#include "autonav/smt/path_sections.h"

namespace autonav::smt {
namespace {

// Segment t stays beyond one face of box r: both end points left of it, or right, below, above.
// Sound because the box contains the disc-inflated obstacle and a segment whose end points are
// both beyond one face never enters the half-plane's complement.
Term BeyondOneFace(int t, const core::Rect& r) {
  return Or({And({Le(X(t), Num(r.xmin)), Le(X(t + 1), Num(r.xmin))}),
             And({Ge(X(t), Num(r.xmax)), Ge(X(t + 1), Num(r.xmax))}),
             And({Le(Y(t), Num(r.ymin)), Le(Y(t + 1), Num(r.ymin))}),
             And({Ge(Y(t), Num(r.ymax)), Ge(Y(t + 1), Num(r.ymax))})});
}

class LraFacesEncoder : public Encoder {
 public:
  std::string name() const override { return "lra-faces"; }
  std::string logic() const override { return "QF_LRA"; }
  std::string description() const override {
    return "linear: every segment beyond one face of each inflated obstacle (fast, incomplete)";
  }
  bool prunes_by_default() const override { return true; }

  Formula Encode(const Problem& p) const override {
    Formula f;
    f.logic = logic();
    AddPathSections(p, &f);
    Section s;
    s.title = "Obstacles";
    s.comment = {
        "free_t_k: segment t, from way-point t to t+1, lies beyond one face of obstacle k",
        "inflated by inflate + margin: both end points left of it, right, below or above."};
    AddObstacleList(p, &s.comment);
    for (const SegmentObstacle& pair : p.pairs) {
      s.assertions.push_back({"free_" + std::to_string(pair.t) + "_" + std::to_string(pair.k),
                              BeyondOneFace(pair.t, p.inflated[pair.k])});
    }
    f.sections.push_back(std::move(s));
    return f;
  }
};

}  // namespace

std::unique_ptr<Encoder> MakeLraFacesEncoder() { return std::make_unique<LraFacesEncoder>(); }

}  // namespace autonav::smt
