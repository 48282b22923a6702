// SPDX-License-Identifier: MIT
// nra-paper: the paper's Obs_freepath, a separating line per segment and obstacle (QF_NRA).
#include <string>
#include <utility>
#include <vector>

#include "autonav/smt/encoder.h"
#include "autonav/smt/path_sections.h"

namespace autonav::smt {
namespace {

// a*x + b*y + c for the line of pair (t, k) at point (x, y).
Term Side(const std::string& suffix, Term x, Term y) {
  return Add({Mul(Var("a" + suffix), std::move(x)), Mul(Var("b" + suffix), std::move(y)),
              Var("c" + suffix)});
}

// Both end points of segment t strictly on the positive side, all four corners of r strictly on
// the negative side. Exact for convex obstacles: a segment misses a convex polygon if and only if
// some line strictly separates them.
Term Separated(int t, const std::string& suffix, const core::Rect& r) {
  std::vector<Term> atoms;
  atoms.push_back(Gt(Side(suffix, X(t), Y(t)), Num(0)));
  atoms.push_back(Gt(Side(suffix, X(t + 1), Y(t + 1)), Num(0)));
  for (double cx : {r.xmin, r.xmax}) {
    for (double cy : {r.ymin, r.ymax}) atoms.push_back(Lt(Side(suffix, Num(cx), Num(cy)), Num(0)));
  }
  return And(std::move(atoms));
}

class NraPaperEncoder : public Encoder {
 public:
  std::string name() const override { return "nra-paper"; }
  std::string logic() const override { return "QF_NRA"; }
  std::string description() const override {
    return "the paper's separating lines, nonlinear (exact, slow beyond ~10 obstacles)";
  }
  // Off so that the default formula is the paper's, constraint for constraint.
  bool prunes_by_default() const override { return false; }

  Formula Encode(const Problem& p) const override {
    Formula f;
    f.logic = logic();
    AddPathSections(p, &f);
    Section s;
    s.title = "Obs_freepath";
    s.comment = {
        "free_t_k: the line a_t_k*x + b_t_k*y + c_t_k = 0 has both end points of segment t",
        "strictly on its positive side and the four corners of obstacle k, inflated by",
        "inflate + margin, strictly on its negative side."};
    AddObstacleList(p, &s.comment);
    for (const SegmentObstacle& pair : p.pairs) {
      std::string suffix = "_" + std::to_string(pair.t) + "_" + std::to_string(pair.k);
      for (const char* v : {"a", "b", "c"}) s.declarations.push_back(v + suffix);
      s.assertions.push_back({"free" + suffix, Separated(pair.t, suffix, p.inflated[pair.k])});
    }
    f.sections.push_back(std::move(s));
    return f;
  }
};

}  // namespace

std::unique_ptr<Encoder> MakeNraPaperEncoder() { return std::make_unique<NraPaperEncoder>(); }

}  // namespace autonav::smt
