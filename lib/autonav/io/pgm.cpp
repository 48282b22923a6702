// SPDX-License-Identifier: MIT
#include "autonav/io/pgm.h"

#include <cctype>
#include <istream>
#include <ostream>

#include "autonav/core/error.h"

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
  long long maxval = header.Number("maxval");
  if (w <= 0 || h <= 0) header.Fail("image size must be positive");
  if (w * h > max_cells) {
    header.Fail("image of " + std::to_string(w) + "x" + std::to_string(h) +
                " pixels exceeds the limit of " + std::to_string(max_cells) + " cells");
  }
  if (maxval <= 0 || maxval > 255) header.Fail("maxval must be 1..255 (16-bit PGM unsupported)");
  image.width = static_cast<int>(w);
  image.height = static_cast<int>(h);
  image.maxval = static_cast<int>(maxval);
  image.pixels.resize(static_cast<size_t>(w * h));
  if (binary) {
    int sep = in.get();  // exactly one white-space byte ends the header
    if (sep == EOF || !std::isspace(sep)) header.Fail("truncated header after maxval");
    in.read(reinterpret_cast<char*>(image.pixels.data()), w * h);
    if (in.gcount() != w * h) {
      header.Fail("truncated pixel data: expected " + std::to_string(w * h) + " bytes, got " +
                  std::to_string(in.gcount()));
    }
  } else {
    for (auto& p : image.pixels) {
      long long v = header.Number("pixel value");
      if (v > maxval) header.Fail("pixel value " + std::to_string(v) + " exceeds maxval");
      p = static_cast<uint8_t>(v);
    }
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
