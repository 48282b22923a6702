// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

namespace autonav::eval {

// Summary statistics of a list of errors: root mean square, mean, median (the mean of the two
// middle values for an even count) and maximum. All are NaN when the list is empty.
struct ErrorSummary {
  long long count = 0;
  double rmse = 0;
  double mean = 0;
  double median = 0;
  double max = 0;
};

ErrorSummary Summarize(std::vector<double> values);

}  // namespace autonav::eval
