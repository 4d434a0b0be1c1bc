#pragma once
// User-input errors: the one kind of failure the CLI reports as a single line with exit code 2.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace etasim {

/// A problem with something the user gave us (scenario, asset, option value). what() is one
/// line of the form `file:line: key: what is wrong (allowed ...)`, ready to print.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Builds the `file:line: key: message` line. line <= 0 omits the line, empty key omits the key.
std::string FormatInputError(std::string_view file, int line, std::string_view key,
                             std::string_view message);

/// A number as people write it in messages: "7.5", "0.3", "1e-05".
std::string FormatValue(double v);

/// "a, b, c": the allowed names of a message.
std::string JoinNames(const std::vector<std::string>& names);

[[noreturn]] void ThrowInputError(std::string_view file, int line, std::string_view key,
                                  std::string_view message);

}  // namespace etasim
