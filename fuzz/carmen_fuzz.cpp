// SPDX-License-Identifier: MIT
// Fuzzes the CARMEN log reader through io::ReadScanLog: from memory, or from a temporary file
// when the input is gzip data (CarmenLogInput inflates files). The scans it reads must write
// with CarmenLogWriter and read back, as many and as long.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "autonav/io/carmen_log.h"
#include "autonav/io/scan_log.h"
#include "fuzz.h"

using namespace autonav;

namespace {

// A temporary file for this process, removed at exit. The name lives in a plain array: a static
// std::string was destroyed before the atexit handler that removes the file ran (handlers and
// destructors run in reverse order of registration), so the file stayed in /tmp.
char g_temp_name[] = "/tmp/autonav-fuzz-XXXXXX";

const std::string& TempPath() {
  static const std::string path = [] {
    int fd = mkstemp(g_temp_name);
    if (fd < 0) fuzz::Finding("cannot create a temporary file");
    close(fd);
    std::atexit([] { std::remove(g_temp_name); });
    return std::string(g_temp_name);
  }();
  return path;
}

void CheckRoundTrip(const io::ScanLog& log) {
  std::stringstream written;
  io::CarmenLogWriter writer(written);
  for (const core::LaserScan& scan : log.scans) writer.Laser(scan);
  io::ScanLog back = io::ReadScanLog(written, "in.clf");
  if (back.scans.size() != log.scans.size()) fuzz::Finding("scans do not read back as written");
  for (size_t k = 0; k < log.scans.size(); ++k) {
    if (back.scans[k].ranges.size() != log.scans[k].ranges.size()) {
      fuzz::Finding("scan " + std::to_string(k) + " does not read back with its beams");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size >= 2 && data[0] == 0x1f && data[1] == 0x8b) {
    const std::string& path = TempPath();
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    fuzz::Expect(path, [&] { CheckRoundTrip(io::ReadScanLog(path)); });
    return 0;
  }
  std::istringstream in(fuzz::Text(data, size));
  fuzz::Expect("in.clf", [&] { CheckRoundTrip(io::ReadScanLog(in, "in.clf")); });
  return 0;
}
