// SPDX-License-Identifier: MIT
#include "autonav/core/format.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace autonav::core {

std::string FormatFixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s(buf);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string EscapeControl(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
      continue;
    }
    char hex[8];
    std::snprintf(hex, sizeof hex, "\\x%02x", u);
    out += hex;
  }
  return out;
}

bool ParseDouble(const std::string& text, double* value) {
  if (text.empty()) return false;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(begin, &end);
  // ERANGE is also underflow: a valid subnormal such as 1e-320 (or a tinier value, read as 0) is a
  // number; only an overflow to infinity is not.
  if (end == begin || *end != '\0' || !std::isfinite(v)) return false;
  // strtod accepts hex floats and leading blanks; artifacts never contain them.
  if (text.find_first_of("xXpP \t") != std::string::npos) return false;
  *value = v;
  return true;
}

bool ParseNumberList(const std::string& text, int count, double* out) {
  size_t pos = 0;
  for (int k = 0; k < count; ++k) {
    size_t comma = text.find(',', pos);
    bool last = k == count - 1;
    if (last != (comma == std::string::npos)) return false;
    std::string item = text.substr(pos, last ? std::string::npos : comma - pos);
    if (!ParseDouble(item, &out[k])) return false;
    pos = comma + 1;
  }
  return true;
}

}  // namespace autonav::core
