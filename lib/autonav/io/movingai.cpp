// SPDX-License-Identifier: MIT
#include "autonav/io/movingai.h"
#include "autonav/io/files.h"

#include <istream>
#include <sstream>

#include "autonav/core/error.h"
#include "autonav/io/grid_limit.h"

namespace autonav::io {
namespace {

// The map is allocated once this many cells of rows have been read (or all of them): a header
// that promises more rows than the file holds costs no more memory than the file, and a real
// map one byte per cell plus at most one copy of the first rows.
constexpr size_t kEagerCells = size_t{1} << 20;

// The cell a terrain character stands for; false for an unknown character.
bool Terrain(char c, grid::Cell* cell) {
  if (c == '.' || c == 'G' || c == 'S') {
    *cell = grid::Cell::kFree;
  } else if (c == '@' || c == 'O' || c == 'T' || c == 'W') {
    *cell = grid::Cell::kOccupied;
  } else {
    return false;
  }
  return true;
}

}  // namespace

grid::Map ReadMovingAiMap(std::istream& in, const std::string& source, double cell_size,
                          long long max_cells) {
  std::string line;
  int line_no = 0;
  long long width = -1, height = -1;
  auto fail = [&](const std::string& what) { throw core::InputError(source, line_no, what); };
  while (ReadLine(in, &line, source, line_no + 1)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "map") break;
    if (key == "type") continue;
    long long value;
    if (!(words >> value) || value <= 0) fail("expected '" + key + " <positive integer>'");
    if (key == "height") {
      height = value;
    } else if (key == "width") {
      width = value;
    } else {
      fail("unknown header line '" + key + "' (expected type, height, width, map)");
    }
  }
  if (width < 0 || height < 0 || in.eof()) fail("missing header: need height, width and 'map'");
  if (!WithinCellLimit(width, height, max_cells)) {
    fail("map of " + std::to_string(width) + "x" + std::to_string(height) +
         " cells exceeds the limit of " + std::to_string(max_cells) + " cells (--max-cells)");
  }
  grid::Map map;
  std::string early;  // the rows read before the map is allocated, as grid::Cell values
  auto copy_rows = [&](long long first, long long count, const char* cells) {
    for (long long row = first; row < first + count; ++row, cells += width) {
      const int j = static_cast<int>(height - 1 - row);
      for (int i = 0; i < width; ++i) map.set(i, j, static_cast<grid::Cell>(cells[i]));
    }
  };
  for (long long row = 0; row < height; ++row) {
    if (!ReadLine(in, &line, source, line_no + 1)) {
      fail("truncated map: expected " + std::to_string(height) + " rows, got " +
           std::to_string(row));
    }
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (static_cast<long long>(line.size()) != width) {
      fail("row has " + std::to_string(line.size()) + " cells, expected " + std::to_string(width));
    }
    for (char& c : line) {
      grid::Cell cell;
      if (!Terrain(c, &cell)) fail(std::string("unknown terrain character '") + c + "'");
      c = static_cast<char>(cell);
    }
    if (map.CellCount() > 0) {
      copy_rows(row, 1, line.data());
      continue;
    }
    early += line;
    if (early.size() >= kEagerCells || row + 1 == height) {
      map = grid::Map(static_cast<int>(width), static_cast<int>(height), cell_size, {0, 0});
      copy_rows(0, row + 1, early.data());
      std::string().swap(early);
    }
  }
  return map;
}

}  // namespace autonav::io
