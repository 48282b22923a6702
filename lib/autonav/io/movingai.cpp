// SPDX-License-Identifier: MIT
#include "autonav/io/movingai.h"

#include <istream>
#include <sstream>

#include "autonav/core/error.h"

namespace autonav::io {

grid::Map ReadMovingAiMap(std::istream& in, const std::string& source, double cell_size,
                          long long max_cells) {
  std::string line;
  int line_no = 0;
  long long width = -1, height = -1;
  auto fail = [&](const std::string& what) { throw core::InputError(source, line_no, what); };
  while (std::getline(in, line)) {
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
  if (width * height > max_cells)
    fail("map exceeds the limit of " + std::to_string(max_cells) + " cells");
  grid::Map map(static_cast<int>(width), static_cast<int>(height), cell_size, {0, 0});
  for (long long row = 0; row < height; ++row) {
    if (!std::getline(in, line)) {
      fail("truncated map: expected " + std::to_string(height) + " rows, got " +
           std::to_string(row));
    }
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (static_cast<long long>(line.size()) != width) {
      fail("row has " + std::to_string(line.size()) + " cells, expected " + std::to_string(width));
    }
    int j = static_cast<int>(height - 1 - row);
    for (int i = 0; i < width; ++i) {
      char c = line[i];
      if (c == '.' || c == 'G' || c == 'S') {
        map.set(i, j, grid::Cell::kFree);
      } else if (c == '@' || c == 'O' || c == 'T' || c == 'W') {
        map.set(i, j, grid::Cell::kOccupied);
      } else {
        fail(std::string("unknown terrain character '") + c + "'");
      }
    }
  }
  return map;
}

}  // namespace autonav::io
