// SPDX-License-Identifier: MIT
#include "autonav/io/rational.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace autonav::io {
namespace {

// A string of digits as a decimal integer. mpz_class(string) alone guesses the base from the
// prefix, so "075" would be octal 61 and "09" an exception.
mpz_class Decimal(const std::string& digits) { return mpz_class(digits, 10); }

bool AllDigits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

// Exact value of a finite double.
mpq_class ExactOf(double d) {
  mpq_class q;
  mpq_set_d(q.get_mpq_t(), d);
  return q;
}

}  // namespace

bool ParseRational(const std::string& text, mpq_class* out) {
  std::string s = text;
  bool negative = !s.empty() && s[0] == '-';
  if (negative) s.erase(0, 1);
  mpq_class value;
  size_t slash = s.find('/');
  size_t dot = s.find('.');
  if (slash != std::string::npos) {
    std::string num = s.substr(0, slash), den = s.substr(slash + 1);
    if (!AllDigits(num) || !AllDigits(den)) return false;
    mpz_class d = Decimal(den);
    if (d == 0) return false;
    value = mpq_class(Decimal(num), d);
  } else if (dot != std::string::npos) {
    std::string whole = s.substr(0, dot), frac = s.substr(dot + 1);
    if (!AllDigits(whole) || !AllDigits(frac)) return false;
    mpz_class scale;
    mpz_ui_pow_ui(scale.get_mpz_t(), 10, frac.size());
    value = mpq_class(Decimal(whole + frac), scale);
  } else {
    if (!AllDigits(s)) return false;
    value = mpq_class(Decimal(s));
  }
  value.canonicalize();
  *out = negative ? mpq_class(-value) : value;
  return true;
}

double ToDouble(const mpq_class& q) {
  // mpq_get_d truncates towards zero; the nearest double is that one or its neighbour away
  // from zero, whichever is closer to the exact value.
  double d = q.get_d();
  if (!std::isfinite(d)) return d;
  double away = std::nextafter(d, q < 0 ? -std::numeric_limits<double>::infinity()
                                        : std::numeric_limits<double>::infinity());
  if (!std::isfinite(away)) return d;
  mpq_class below = abs(q - ExactOf(d));
  mpq_class above = abs(ExactOf(away) - q);
  if (above < below) return away;
  if (above == below) {
    // Ties to even: the candidate whose last mantissa bit is zero.
    return (std::bit_cast<std::uint64_t>(d) & 1) ? away : d;
  }
  return d;
}

}  // namespace autonav::io
