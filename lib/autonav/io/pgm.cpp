// SPDX-License-Identifier: MIT
#include "autonav/io/pgm.h"

#include <algorithm>
#include <cctype>
#include <istream>
#include <ostream>

#include "autonav/core/error.h"
#include "autonav/io/grid_limit.h"

namespace autonav::io {
namespace {

// Reads PGM header tokens, skipping white space and '#' comments, counting lines.
class HeaderReader {
 public:
  HeaderReader(std::istream& in, const std::string& source) : in_(in), source_(source) {}

  int line() const { return line_; }

  [[noreturn]] void Fail(const std::string& what) const {
    throw core::InputError(source_, line_, what);
  }

  void SkipSpace() {
    for (;;) {
      int c = in_.peek();
      if (c == '#') {
        while (c != EOF && c != '\n') c = in_.get(), c = in_.peek();
      } else if (c != EOF && std::isspace(c)) {
        if (in_.get() == '\n') ++line_;
      } else {
        return;
      }
    }
  }

  long long Number(const char* what) {
    SkipSpace();
    long long v = 0;
    int digits = 0;
    while (std::isdigit(in_.peek())) {
      v = v * 10 + (in_.get() - '0');
      if (++digits > 12) Fail(std::string(what) + " is too large");
    }
    if (digits == 0) {
      Fail(in_.peek() == EOF ? std::string("truncated file: missing ") + what
                             : std::string("expected ") + what + " (a non-negative integer)");
    }
    return v;
  }

 private:
  std::istream& in_;
  std::string source_;
  int line_ = 1;
};

// Pixels are stored as they arrive: the first kEagerPixels, then all that the header promises.
// A header that promises more than the file holds thus costs no more memory than the file (a
// 30-byte file that claims 40000 x 40000 pixels must not allocate 1.6 GB first), and a real
// image costs one byte per pixel plus at most one copy of the first step.
constexpr size_t kEagerPixels = size_t{1} << 20;

void ReadBinaryPixels(std::istream& in, size_t count, HeaderReader& header,
                      std::vector<uint8_t>* pixels) {
  while (pixels->size() < count) {
    const size_t have = pixels->size();
    pixels->resize(have < kEagerPixels ? std::min(count, kEagerPixels) : count);
    const auto want = static_cast<std::streamsize>(pixels->size() - have);
    in.read(reinterpret_cast<char*>(pixels->data() + have), want);
    if (in.gcount() != want) {
      header.Fail("truncated pixel data: expected " + std::to_string(count) + " bytes, got " +
                  std::to_string(have + static_cast<size_t>(in.gcount())));
    }
  }
}

void ReadAsciiPixels(size_t count, long long maxval, HeaderReader& header,
                     std::vector<uint8_t>* pixels) {
  pixels->reserve(std::min(count, kEagerPixels));
  for (size_t k = 0; k < count; ++k) {
    if (k == kEagerPixels) pixels->reserve(count);
    long long v = header.Number("pixel value");
    if (v > maxval) header.Fail("pixel value " + std::to_string(v) + " exceeds maxval");
    pixels->push_back(static_cast<uint8_t>(v));
  }
}

}  // namespace

PgmImage ReadPgm(std::istream& in, const std::string& source, long long max_cells) {
  HeaderReader header(in, source);
  char magic[2] = {0, 0};
  in.read(magic, 2);
  if (in.gcount() != 2 || magic[0] != 'P' || (magic[1] != '5' && magic[1] != '2')) {
    header.Fail("not a PGM file (expected magic P5 or P2)");
  }
  bool binary = magic[1] == '5';
  PgmImage image;
  long long w = header.Number("width"), h = header.Number("height");
  if (w <= 0 || h <= 0) header.Fail("image size must be positive");
  if (!WithinCellLimit(w, h, max_cells)) {
    header.Fail("image of " + std::to_string(w) + "x" + std::to_string(h) +
                " pixels exceeds the limit of " + std::to_string(max_cells) +
                " cells (--max-cells)");
  }
  long long maxval = header.Number("maxval");
  if (maxval <= 0 || maxval > 255) header.Fail("maxval must be 1..255 (16-bit PGM unsupported)");
  image.width = static_cast<int>(w);
  image.height = static_cast<int>(h);
  image.maxval = static_cast<int>(maxval);
  const auto count = static_cast<size_t>(w) * static_cast<size_t>(h);
  if (binary) {
    int sep = in.get();  // exactly one white-space byte ends the header
    if (sep == EOF || !std::isspace(sep)) header.Fail("truncated header after maxval");
    ReadBinaryPixels(in, count, header, &image.pixels);
  } else {
    ReadAsciiPixels(count, maxval, header, &image.pixels);
  }
  if (image.maxval != 255) {  // rescale to 0..255 so thresholds read the same everywhere
    for (auto& p : image.pixels)
      p = static_cast<uint8_t>((p * 255 + image.maxval / 2) / image.maxval);
    image.maxval = 255;
  }
  return image;
}

void WritePgm(std::ostream& out, const PgmImage& image) {
  out << "P5\n" << image.width << " " << image.height << "\n255\n";
  out.write(reinterpret_cast<const char*>(image.pixels.data()),
            static_cast<std::streamsize>(image.pixels.size()));
}

}  // namespace autonav::io
