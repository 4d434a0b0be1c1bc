#include "scenes/input_error.h"

#include <cstdio>

namespace etasim {

std::string FormatInputError(std::string_view file, int line, std::string_view key,
                             std::string_view message) {
  std::string out;
  out.append(file.empty() ? std::string_view("<input>") : file);
  if (line > 0) {
    out.push_back(':');
    out.append(std::to_string(line));
  }
  out.append(": ");
  if (!key.empty()) {
    out += key;
    out += ": ";
  }
  out += message;
  // One line, always: messages quoting user values must not break the contract.
  for (char& c : out)
    if (c == '\n' || c == '\r') c = ' ';
  return out;
}

std::string FormatValue(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

void ThrowInputError(std::string_view file, int line, std::string_view key,
                     std::string_view message) {
  throw InputError(FormatInputError(file, line, key, message));
}

}  // namespace etasim
