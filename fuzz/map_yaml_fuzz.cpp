// SPDX-License-Identifier: MIT
// Fuzzes a map as io::ReadMap reads it: the input is the YAML, a NUL byte, then its PGM image
// (fuzz/seeds.sh joins real pairs that way). The map must survive WriteMap's encoding.
#include <sstream>

#include "autonav/io/map_io.h"
#include "fuzz.h"

using namespace autonav;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fuzz::Text(data, size);
  const size_t nul = text.find('\0');
  std::istringstream yaml_in(text.substr(0, nul));
  fuzz::Expect("map.yaml", [&] {
    io::MapYaml yaml = io::ParseMapYaml(yaml_in, "map.yaml");
    if (nul == std::string::npos) return;
    std::istringstream image_in(text.substr(nul + 1));
    fuzz::Expect("map.pgm", [&] {
      grid::Map map = io::MapFromImage(yaml, io::ReadPgm(image_in, "map.pgm"));
      io::MapYaml written;
      written.resolution = yaml.resolution;
      written.origin_x = yaml.origin_x;
      written.origin_y = yaml.origin_y;
      grid::Map back = io::MapFromImage(written, io::MapToImage(map));
      if (back.width() != map.width() || back.height() != map.height() ||
          back.cells() != map.cells()) {
        fuzz::Finding("map does not read back as WriteMap encodes it");
      }
    });
  });
  return 0;
}
