// SPDX-License-Identifier: MIT
#include "autonav/smt/objective.h"

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "autonav/core/format.h"
#include "autonav/smt/path_sections.h"
#include "autonav/smt/solver.h"

namespace autonav::smt {
namespace {

struct Direction {
  double wx = 0;
  double wy = 0;
};

// cos and sin of multiples of pi/2 come out as 6e-17; such values are written as exact 0 and 1.
double Clean(double v) {
  if (std::fabs(v) < 1e-12) return 0;
  if (std::fabs(std::fabs(v) - 1) < 1e-12) return v > 0 ? 1 : -1;
  return v;
}

std::vector<Direction> Directions(const EncodeOptions& o) {
  if (o.metric == "l1") return {{1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
  if (o.metric == "linf") return {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  std::vector<Direction> d;
  for (int j = 0; j < o.polygon; ++j) {
    double a = 2 * std::numbers::pi * j / o.polygon;
    d.push_back({Clean(std::cos(a)), Clean(std::sin(a))});
  }
  return d;
}

// w * (b - a) for one coordinate; nullopt-like empty when w is 0.
void AddComponent(double w, Term b, Term a, std::vector<Term>* terms) {
  if (w == 0) return;
  Term diff = w > 0 ? Sub(std::move(b), std::move(a)) : Sub(std::move(a), std::move(b));
  terms->push_back(std::fabs(w) == 1 ? std::move(diff) : Mul(Num(std::fabs(w)), std::move(diff)));
}

std::string LName(int t) { return "l_" + std::to_string(t); }

}  // namespace

double LengthObjectiveError(const EncodeOptions& o) {
  if (o.metric != "euclid") return 0;
  return 1 / std::cos(std::numbers::pi / o.polygon) - 1;
}

void AddLengthObjective(const Problem& p, Formula* f) {
  const EncodeOptions& o = p.options;
  if (o.objective != "length") return;
  int m = o.steps;
  std::vector<Direction> dirs = Directions(o);
  Section s;
  s.title = "Length";
  if (o.metric == "euclid") {
    s.comment = {"l_t >= (x_{t+1} - x_t) cos a + (y_{t+1} - y_t) sin a for a = 2 pi j / " +
                     std::to_string(o.polygon) + ", j < " + std::to_string(o.polygon) +
                     ": at the optimum l_t is the",
                 "segment's norm in the " + std::to_string(o.polygon) +
                     "-gon gauge, between cos(pi/K) |d| and |d|; the plan's Euclidean",
                 "length is within a factor 1/cos(pi/K) = 1 + " +
                     core::FormatFixed(LengthObjectiveError(o), 6) +
                     " of the shortest plan of this formula."};
  } else {
    s.comment = {std::string("l_t >= the ") +
                 (o.metric == "l1" ? "L1 (|dx| + |dy|)" : "Linf (max |dx|, |dy|)") +
                 " length of segment t, one linear bound per sign pattern: exact at the optimum."};
  }
  s.comment.push_back("The objective minimises l_0 + ... + l_" + std::to_string(m - 1) +
                      " (OMT: z3 reads it, most other solvers do not).");
  std::vector<Term> sum;
  for (int t = 0; t < m; ++t) {
    s.declarations.push_back(LName(t));
    std::vector<Term> bounds;
    for (const Direction& d : dirs) {
      std::vector<Term> terms;
      AddComponent(d.wx, X(t + 1), X(t), &terms);
      AddComponent(d.wy, Y(t + 1), Y(t), &terms);
      bounds.push_back(Ge(Var(LName(t)), Add(std::move(terms))));
    }
    s.assertions.push_back({"length_" + std::to_string(t), And(std::move(bounds))});
    sum.push_back(Var(LName(t)));
  }
  f->sections.push_back(std::move(s));
  f->minimize.push_back(Add(std::move(sum)));
}

bool HasObjective(const std::string& text) {
  for (const char* command : {"(minimize", "(maximize"}) {
    for (size_t at = text.find(command); at != std::string::npos; at = text.find(command, at + 1)) {
      // A command, not a word inside a comment or a symbol: at a line start after blanks.
      size_t line = text.rfind('\n', at);
      size_t from = line == std::string::npos ? 0 : line + 1;
      if (text.find_first_not_of(" \t", from) == at) return true;
    }
  }
  return false;
}

bool HasCheckSat(const std::string& text) {
  const std::string command = "(check-sat";
  for (size_t at = text.find(command); at != std::string::npos; at = text.find(command, at + 1)) {
    size_t line = text.rfind('\n', at);
    size_t from = line == std::string::npos ? 0 : line + 1;
    if (text.find(';', from) > at) return true;  // no ';' before it on its line: not a comment
  }
  return false;
}

bool SupportsObjectives(const std::string& solver) {
  if (solver == "z3") return true;
  std::vector<std::string> words = SplitCommand(solver);
  const std::string& program = words.front();
  size_t slash = program.rfind('/');
  return (slash == std::string::npos ? program : program.substr(slash + 1)) == "z3";
}

}  // namespace autonav::smt
