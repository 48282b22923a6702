// SPDX-License-Identifier: MIT
#include "autonav/plan/bit_rows.h"

namespace autonav::plan {

BitRows::BitRows(const GridGraph& graph, bool transposed) {
  const int len = transposed ? graph.height() : graph.width();
  const int rows = transposed ? graph.width() : graph.height();
  words_ = (len + 2 + 63) / 64;
  bits_.assign(static_cast<size_t>(rows + 2) * words_, 0);
  for (int r = 0; r < rows; ++r) {
    uint64_t* row = &bits_[static_cast<size_t>(r + 1) * words_];
    for (int b = 0; b < len; ++b) {
      bool free = transposed ? graph.Free(r, b) : graph.Free(b, r);
      if (free) row[(b + 1) / 64] |= uint64_t{1} << ((b + 1) % 64);
    }
  }
}

int BitRows::ScanUp(int r, int b, bool* blocked) const {
  const uint64_t* mid = Row(r);
  const uint64_t* up = Row(r + 1);
  const uint64_t* down = Row(r - 1);
  for (int k = (b + 1) / 64; k < words_; ++k) {
    // Bit i of prev_x is bit i - 1 of x: the predecessor in the scan direction.
    uint64_t prev_up = (up[k] << 1) | (k > 0 ? up[k - 1] >> 63 : 0);
    uint64_t prev_down = (down[k] << 1) | (k > 0 ? down[k - 1] >> 63 : 0);
    uint64_t stop = ~mid[k] | (up[k] & ~prev_up) | (down[k] & ~prev_down);
    if (k == (b + 1) / 64) stop &= ~uint64_t{0} << ((b + 1) % 64);
    if (stop != 0) {
      int i = __builtin_ctzll(stop);
      *blocked = ((mid[k] >> i) & 1) == 0;
      return k * 64 + i;
    }
  }
  *blocked = true;  // unreachable: the last column is blocked
  return words_ * 64;
}

int BitRows::ScanDown(int r, int b, bool* blocked) const {
  const uint64_t* mid = Row(r);
  const uint64_t* up = Row(r + 1);
  const uint64_t* down = Row(r - 1);
  for (int k = (b - 1) / 64; k >= 0; --k) {
    // Bit i of next_x is bit i + 1 of x: the predecessor when scanning down.
    uint64_t next_up = (up[k] >> 1) | (k + 1 < words_ ? up[k + 1] << 63 : 0);
    uint64_t next_down = (down[k] >> 1) | (k + 1 < words_ ? down[k + 1] << 63 : 0);
    uint64_t stop = ~mid[k] | (up[k] & ~next_up) | (down[k] & ~next_down);
    if (k == (b - 1) / 64) stop &= ~uint64_t{0} >> (63 - (b - 1) % 64);
    if (stop != 0) {
      int i = 63 - __builtin_clzll(stop);
      *blocked = ((mid[k] >> i) & 1) == 0;
      return k * 64 + i;
    }
  }
  *blocked = true;  // unreachable: bit 0 is blocked
  return -1;
}

}  // namespace autonav::plan
