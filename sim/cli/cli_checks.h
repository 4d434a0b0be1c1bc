#pragma once
// The one range check of numeric command-line options. CLI::Range compares with < and >, and
// every comparison with NaN is false, so `--start nan` passed it and stamped every frame `nan`
// (issue 15); "inf" passed a range with an open end. FiniteRange parses the text itself and
// refuses NaN, infinity, non-integers for integer options and values outside [lo, hi].

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <type_traits>

#include "scenes/input_error.h"

namespace etasim {

/// Validator for a numeric option: a finite number in [lo, hi], an integer when T is one.
/// CLI11 prefixes the option's name, so the user sees one line such as
/// `--start: 'nan' is not a finite number (allowed 0..1e+06)`.
template <class T>
CLI::Validator FiniteRange(T lo, T hi) {
  static_assert(std::is_arithmetic_v<T>);
  constexpr bool kInteger = std::is_integral_v<T>;
  const auto show = [](T v) { return kInteger ? std::to_string(v) : FormatValue(double(v)); };
  const std::string allowed = "allowed " + show(lo) + ".." + show(hi);
  auto check = [lo, hi, allowed](std::string& input) -> std::string {
    const std::string quoted = "'" + input + "'";
    if constexpr (kInteger) {
      // Integers are compared exactly: 2^53 + 1 must not round into a range that ends at 2^53.
      long long v = 0;
      const char* end = input.data() + input.size();
      const auto [ptr, ec] = std::from_chars(input.data(), end, v);
      if (ec == std::errc() && ptr == end) {
        if (v < static_cast<long long>(lo) || v > static_cast<long long>(hi))
          return quoted + " is out of range (" + allowed + ")";
        return "";
      }
    }
    char* end = nullptr;
    const double v = input.empty() ? 0.0 : std::strtod(input.c_str(), &end);
    if (input.empty() || end != input.c_str() + input.size())
      return quoted + " is not a number (" + allowed + ")";
    if (!std::isfinite(v)) return quoted + " is not a finite number (" + allowed + ")";
    if (kInteger && v != std::floor(v)) return quoted + " is not an integer (" + allowed + ")";
    // CLI11 converts integers from digits only: "1e3" would fail later with a vaguer message.
    if (kInteger) return quoted + " is not written in digits (" + allowed + ")";
    if (v < double(lo) || v > double(hi)) return quoted + " is out of range (" + allowed + ")";
    return "";
  };
  return CLI::Validator(check, "[" + show(lo) + " - " + show(hi) + "]", "FINITE_RANGE");
}

}  // namespace etasim
