// SPDX-License-Identifier: MIT
#include "autonav/eval/error_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autonav::eval {

ErrorSummary Summarize(std::vector<double> values) {
  ErrorSummary s;
  s.count = static_cast<long long>(values.size());
  if (values.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.rmse = s.mean = s.median = s.max = nan;
    return s;
  }
  // Summed in sorted order, so the result does not depend on the order of the input.
  std::sort(values.begin(), values.end());
  double sum = 0, sum2 = 0;
  for (double v : values) {
    sum += v;
    sum2 += v * v;
  }
  const double n = static_cast<double>(values.size());
  const size_t mid = values.size() / 2;
  s.rmse = std::sqrt(sum2 / n);
  s.mean = sum / n;
  s.median = values.size() % 2 == 1 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
  s.max = values.back();
  return s;
}

}  // namespace autonav::eval
