// SPDX-License-Identifier: MIT
// The regression replayer: a fuzz target's LLVMFuzzerTestOneInput linked with this main instead
// of libFuzzer (the normal gcc build). `X_fuzz PATH...` runs the target once on every file
// given and on every file in every folder given (not recursively), in name order, and prints
// how many it ran. A finding aborts, so a test that replays fuzz/regressions/X/ and the seed
// corpus fails on any input that once crashed. Options in libFuzzer's `-name=value` form are
// ignored, so the same command line works with both builds.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  std::vector<fs::path> files;
  for (int k = 1; k < argc; ++k) {
    std::string arg = argv[k];
    if (arg.size() > 1 && arg[0] == '-') continue;
    std::error_code ec;
    if (fs::is_directory(arg, ec)) {
      std::vector<fs::path> in_dir;
      for (const auto& entry : fs::directory_iterator(arg)) {
        if (entry.is_regular_file()) in_dir.push_back(entry.path());
      }
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (fs::is_regular_file(arg, ec)) {
      files.push_back(arg);
    } else {
      std::fprintf(stderr, "%s: error: %s: no such file or folder\n", argv[0], arg.c_str());
      return 2;
    }
  }
  for (const fs::path& path : files) {
    std::ifstream in(path, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.eof() && in.fail()) {
      std::fprintf(stderr, "%s: error: %s: cannot read\n", argv[0], path.c_str());
      return 2;
    }
    std::fprintf(stderr, "replay %s (%zu bytes)\n", path.c_str(), bytes.size());
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("%s: %zu inputs replayed, no finding\n", argv[0], files.size());
  return 0;
}
