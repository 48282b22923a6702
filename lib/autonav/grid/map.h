// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "autonav/core/geometry.h"

namespace autonav::grid {

enum class Cell : uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

// An occupancy grid in world coordinates. Cell (i, j) has column i counted from the left and row j
// counted from the bottom; its centre is origin + ((i + 0.5) * resolution, (j + 0.5) * resolution).
// One byte per cell. The image row flip of PGM files is handled in io, never here.
class Map {
 public:
  Map() = default;
  Map(int width, int height, double resolution, core::Vec2 origin, Cell fill = Cell::kFree);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  core::Vec2 origin() const { return origin_; }
  long long CellCount() const { return static_cast<long long>(width_) * height_; }

  bool InBounds(int i, int j) const { return i >= 0 && j >= 0 && i < width_ && j < height_; }
  Cell at(int i, int j) const { return cells_[Index(i, j)]; }
  void set(int i, int j, Cell c) { cells_[Index(i, j)] = c; }
  const std::vector<Cell>& cells() const { return cells_; }

  core::Vec2 CellCenter(int i, int j) const {
    return {origin_.x + (i + 0.5) * resolution_, origin_.y + (j + 0.5) * resolution_};
  }
  // The square that cell (i, j) covers.
  core::Rect CellRect(int i, int j) const {
    return {origin_.x + i * resolution_, origin_.y + j * resolution_,
            origin_.x + (i + 1) * resolution_, origin_.y + (j + 1) * resolution_};
  }
  // The cell containing p (may be out of bounds; points on a shared edge go to the upper cell).
  void WorldToCell(core::Vec2 p, int* i, int* j) const;
  // The extent of the whole map.
  core::Rect Bounds() const {
    return {origin_.x, origin_.y, origin_.x + width_ * resolution_,
            origin_.y + height_ * resolution_};
  }

 private:
  size_t Index(int i, int j) const { return static_cast<size_t>(j) * width_ + i; }

  int width_ = 0;
  int height_ = 0;
  double resolution_ = 1;
  core::Vec2 origin_;
  std::vector<Cell> cells_;
};

// Whether p lies in an occupied cell of `map` (outside the map: no).
bool OccupiedAt(const Map& map, core::Vec2 p);
// Whether the segment from a to b touches an occupied cell, tested at half-cell steps (end
// points included): a quick check for short moves, not an exact cell walk.
bool SegmentTouchesOccupied(const Map& map, core::Vec2 a, core::Vec2 b);

}  // namespace autonav::grid
