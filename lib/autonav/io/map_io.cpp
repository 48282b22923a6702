// SPDX-License-Identifier: MIT
#include "autonav/io/map_io.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/io/files.h"
#include "autonav/io/movingai.h"

namespace autonav::io {
namespace {

int LineOf(const YAML::Node& node) { return node.Mark().line + 1; }

double NumberField(const YAML::Node& node, const std::string& key, const std::string& source) {
  try {
    double v = node.as<double>();
    if (!std::isfinite(v)) throw YAML::Exception(node.Mark(), "");
    return v;
  } catch (const YAML::Exception&) {
    throw core::InputError(source, LineOf(node), "'" + key + "' must be a number");
  }
}

}  // namespace

MapYaml ParseMapYaml(std::istream& in, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw core::InputError(source, e.mark.line + 1, "malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw core::InputError(source, 1, "not a map YAML file (expected key: value)");
  MapYaml m;
  auto require = [&](const char* key) {
    YAML::Node n = root[key];
    if (!n) throw core::InputError(source, 0, std::string("missing '") + key + "'");
    return n;
  };
  YAML::Node image = require("image");
  if (!image.IsScalar() || image.Scalar().empty()) {
    throw core::InputError(source, LineOf(image), "'image' must be a file name");
  }
  m.image = image.Scalar();
  YAML::Node res = require("resolution");
  m.resolution = NumberField(res, "resolution", source);
  // A cell between a micrometre and a kilometre, a map within a million kilometres of its origin:
  // beyond, a map's extent overflows (resolution 1e307 gave bounds=inf in every obstacle file).
  if (!(m.resolution >= 1e-6 && m.resolution <= 1e3))
    throw core::InputError(
        source, LineOf(res),
        "'resolution' must be in [0.000001, 1000] m, got '" + res.as<std::string>() + "'");
  YAML::Node origin = require("origin");
  if (!origin.IsSequence() || origin.size() != 3) {
    throw core::InputError(source, LineOf(origin), "'origin' must be [x, y, yaw]");
  }
  m.origin_x = NumberField(origin[0], "origin", source);
  m.origin_y = NumberField(origin[1], "origin", source);
  m.origin_yaw = NumberField(origin[2], "origin", source);
  if (!(std::abs(m.origin_x) <= 1e9 && std::abs(m.origin_y) <= 1e9))
    throw core::InputError(source, LineOf(origin), "'origin' must lie within 1e9 m of 0, 0");
  if (m.origin_yaw != 0) {
    throw core::InputError(source, LineOf(origin),
                           "rotated maps (origin yaw != 0) are not supported");
  }
  if (YAML::Node n = root["negate"]) {
    double v = NumberField(n, "negate", source);
    if (v != 0 && v != 1) throw core::InputError(source, LineOf(n), "'negate' must be 0 or 1");
    m.negate = v == 1;
  }
  if (YAML::Node n = root["occupied_thresh"])
    m.occupied_thresh = NumberField(n, "occupied_thresh", source);
  if (YAML::Node n = root["free_thresh"]) m.free_thresh = NumberField(n, "free_thresh", source);
  if (m.occupied_thresh < 0 || m.occupied_thresh > 1 || m.free_thresh < 0 ||
      m.free_thresh > m.occupied_thresh) {
    // The line of occupied_thresh when it is out of [0, 1], else of the free_thresh that is
    // out of order (or of occupied_thresh, when free_thresh is the default).
    bool occupied_bad = m.occupied_thresh < 0 || m.occupied_thresh > 1;
    YAML::Node culprit =
        occupied_bad || !root["free_thresh"] ? root["occupied_thresh"] : root["free_thresh"];
    throw core::InputError(source, LineOf(culprit),
                           "thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1");
  }
  if (YAML::Node n = root["mode"]) {
    m.mode = n.Scalar();
    if (m.mode != "trinary" && m.mode != "scale" && m.mode != "raw") {
      throw core::InputError(source, LineOf(n), "'mode' must be trinary, scale or raw");
    }
  }
  return m;
}

grid::Map MapFromImage(const MapYaml& yaml, const PgmImage& image) {
  grid::Map map(image.width, image.height, yaml.resolution, {yaml.origin_x, yaml.origin_y});
  for (int row = 0; row < image.height; ++row) {
    int j = image.height - 1 - row;  // the one place where the PGM row flip happens
    for (int i = 0; i < image.width; ++i) {
      int v = image.pixels[static_cast<size_t>(row) * image.width + i];
      double p;
      if (yaml.mode == "raw") {
        if (v > 100) {
          map.set(i, j, grid::Cell::kUnknown);
          continue;
        }
        p = v / 100.0;
      } else {
        p = yaml.negate ? v / 255.0 : (255 - v) / 255.0;
      }
      grid::Cell c = p > yaml.occupied_thresh ? grid::Cell::kOccupied
                     : p < yaml.free_thresh   ? grid::Cell::kFree
                                              : grid::Cell::kUnknown;
      map.set(i, j, c);
    }
  }
  return map;
}

grid::Map ReadMap(const std::string& path, long long max_cells, double movingai_cell) {
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".map") == 0) {
    InputFile in(path);
    return ReadMovingAiMap(in.stream(), in.name(), movingai_cell, max_cells);
  }
  InputFile in(path);
  MapYaml yaml = ParseMapYaml(in.stream(), in.name());
  std::string image_path = JoinPath(DirName(path), yaml.image);
  InputFile image_in(image_path);
  PgmImage image = ReadPgm(image_in.stream(), image_in.name(), max_cells);
  return MapFromImage(yaml, image);
}

PgmImage MapToImage(const grid::Map& map) {
  PgmImage image;
  image.width = map.width();
  image.height = map.height();
  image.pixels.resize(static_cast<size_t>(map.CellCount()));
  for (int j = 0; j < map.height(); ++j) {
    int row = map.height() - 1 - j;
    for (int i = 0; i < map.width(); ++i) {
      grid::Cell c = map.at(i, j);
      image.pixels[static_cast<size_t>(row) * map.width() + i] = c == grid::Cell::kOccupied ? 0
                                                                 : c == grid::Cell::kFree   ? 254
                                                                                            : 205;
    }
  }
  return image;
}

std::string MapImagePath(const std::string& yaml_path) {
  std::string base = yaml_path;
  size_t dot = base.rfind('.');
  size_t slash = base.rfind('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) base.resize(dot);
  return base + ".pgm";
}

std::vector<NamedPath> MapInputPaths(const std::string& path, const std::string& role) {
  std::vector<NamedPath> paths{{role, path}};
  if (path.size() >= 4 && path.compare(path.size() - 4, 4, ".map") == 0) return paths;
  try {
    std::ifstream in(path);
    if (!in) return paths;
    const MapYaml yaml = ParseMapYaml(in, path);
    if (!yaml.image.empty())
      paths.push_back({"the image of " + role, JoinPath(DirName(path), yaml.image)});
  } catch (const std::exception&) {
    // ReadMap reports it
  }
  return paths;
}

void WriteMap(const std::string& yaml_path, const grid::Map& map) {
  const std::string pgm_path = MapImagePath(yaml_path);
  const size_t slash = pgm_path.rfind('/');
  const std::string pgm_name = pgm_path.substr(slash == std::string::npos ? 0 : slash + 1);
  OutputFile pgm(pgm_path);
  WritePgm(pgm.stream(), MapToImage(map));
  OutputFile yaml(yaml_path);
  yaml.stream() << "image: " << pgm_name << "\n"
                << "mode: trinary\n"
                << "resolution: " << core::FormatFixed(map.resolution(), 9) << "\n"
                << "origin: [" << core::FormatFixed(map.origin().x, 9) << ", "
                << core::FormatFixed(map.origin().y, 9) << ", 0]\n"
                << "negate: 0\n"
                << "occupied_thresh: 0.65\n"
                << "free_thresh: 0.196\n";
  pgm.Commit();
  yaml.Commit();
}

}  // namespace autonav::io
