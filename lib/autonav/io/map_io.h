// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "autonav/grid/map.h"
#include "autonav/io/files.h"
#include "autonav/io/pgm.h"

namespace autonav::io {

// The fields of a ROS map_server YAML file.
struct MapYaml {
  std::string image;
  double resolution = 0;
  double origin_x = 0;
  double origin_y = 0;
  double origin_yaw = 0;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  std::string mode = "trinary";  // trinary | scale | raw
};

// Parses map YAML; errors name `source` and the line of the offending key.
MapYaml ParseMapYaml(std::istream& in, const std::string& source);

// Classifies image pixels with map_server semantics: p = (255 - v) / 255 (v / 255 when negated);
// occupied when p > occupied_thresh, free when p < free_thresh, unknown otherwise. In raw mode
// the value is a percentage (0..100), anything else unknown. Row 0 of the image is the top.
grid::Map MapFromImage(const MapYaml& yaml, const PgmImage& image);

// Reads a map: a map_server YAML (image resolved relative to the YAML's folder) or, for a path
// ending in ".map", a MovingAI grid with `movingai_cell` metres per cell.
grid::Map ReadMap(const std::string& path, long long max_cells = kDefaultMaxCells,
                  double movingai_cell = 1.0);

// The image WriteMap writes beside `yaml_path`: its base name with ".pgm".
std::string MapImagePath(const std::string& yaml_path);

// The files a map input is read from, for io::CheckDistinctPaths: the path and, for a YAML map
// whose image field can be read, its image (resolved against the YAML's folder). Never throws:
// a broken map is reported by ReadMap.
std::vector<NamedPath> MapInputPaths(const std::string& path, const std::string& role);

// Writes `yaml_path` and its image (same base name, ".pgm") atomically: 0 occupied, 254 free,
// 205 unknown, trinary mode.
void WriteMap(const std::string& yaml_path, const grid::Map& map);

// The PGM image of a map as WriteMap stores it.
PgmImage MapToImage(const grid::Map& map);

}  // namespace autonav::io
