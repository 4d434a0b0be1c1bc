#include "sim/study/sweep_grid.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "scenes/input_error.h"
#include "scenes/run_limits.h"

namespace etasim {
namespace {

[[noreturn]] void Bad(const std::string& arg, const std::string& why) {
  ThrowInputError("--param", 0, "", "'" + arg + "': " + why);
}

bool IsNumber(const std::string& v) {
  char* end = nullptr;
  (void)std::strtod(v.c_str(), &end);
  return !v.empty() && end == v.c_str() + v.size();
}

std::string Trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

// A product of value counts, in digits however large.
std::string Count(double n) {
  char b[64];
  std::snprintf(b, sizeof b, "%.0f", n);
  return b;
}

}  // namespace

bool SweepParam::numeric() const {
  for (const auto& v : values)
    if (!IsNumber(v)) return false;
  return true;
}

SweepParam ParseSweepParam(const std::string& arg) {
  const size_t eq = arg.find('=');
  if (eq == std::string::npos)
    Bad(arg, "no '=' (allowed: PATH=v1,v2,... such as lighting.sun.irradiance=0,500,1000)");
  SweepParam p;
  p.path = Trim(arg.substr(0, eq));
  if (p.path.empty()) Bad(arg, "no key path before '='");
  // Segments: keys of letters, digits and '_' (as every scenario key is), or list indices.
  size_t start = 0;
  for (size_t dot; start <= p.path.size(); start = dot + 1) {
    dot = p.path.find('.', start);
    if (dot == std::string::npos) dot = p.path.size();
    const std::string seg = p.path.substr(start, dot - start);
    if (seg.empty()) Bad(arg, "empty key in path '" + p.path + "'");
    for (const char c : seg)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
        Bad(arg, "key '" + seg + "' has a '" + std::string(1, c) +
                     "' (allowed: letters, digits and '_', keys joined by '.')");
  }
  // Values: split at commas outside [] and {}.
  const std::string list = arg.substr(eq + 1);
  int depth = 0;
  std::string cur;
  std::set<std::string> seen;
  auto push = [&] {
    const std::string v = Trim(cur);
    cur.clear();
    if (v.empty()) Bad(arg, "an empty value (allowed: v1,v2,... with no empty entry)");
    if (!seen.insert(v).second) Bad(arg, "value '" + v + "' is given twice");
    p.values.push_back(v);
  };
  for (const char c : list) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (depth < 0) Bad(arg, "a '" + std::string(1, c) + "' without its opening bracket");
    if (c == ',' && depth == 0)
      push();
    else
      cur += c;
  }
  if (depth != 0) Bad(arg, "a bracket is not closed");
  push();
  return p;
}

std::string Describe(const SweepPoint& point) {
  std::string out;
  for (const auto& a : point) out += (out.empty() ? "" : " ") + a.path + "=" + a.value;
  return out;
}

SweepGrid::SweepGrid(std::vector<SweepParam> params) : params_(std::move(params)) {
  if (params_.empty())
    ThrowInputError("--param", 0, "", "none given (allowed: one or more --param PATH=v1,v2,...)");
  std::set<std::string> paths;
  for (const auto& p : params_) {
    if (!paths.insert(p.path).second)
      ThrowInputError(
          "--param", 0, "",
          "'" + p.path +
              "' is given twice (allowed: one --param per key, its values joined by ',')");
    // Refused before the product can overflow: every axis has at least one value.
    if (p.values.size() > kMaxSweepPoints / size_ + 1 ||
        size_ * p.values.size() > kMaxSweepPoints) {
      std::string sizes;
      double total = 1;
      for (const auto& q : params_) {
        sizes += (sizes.empty() ? "" : " x ") + std::to_string(q.values.size());
        total *= double(q.values.size());
      }
      ThrowInputError("--param", 0, "",
                      "a grid of " + sizes + " = " + Count(total) + " points (allowed: at most " +
                          std::to_string(kMaxSweepPoints) + "; split the sweep into several runs)");
    }
    size_ *= p.values.size();
  }
}

size_t SweepGrid::IndexOf(size_t i, size_t axis) const {
  size_t stride = 1;
  for (size_t k = params_.size(); k-- > axis + 1;) stride *= params_[k].values.size();
  return (i / stride) % params_[axis].values.size();
}

SweepPoint SweepGrid::Point(size_t i) const {
  SweepPoint out;
  for (size_t a = 0; a < params_.size(); ++a)
    out.push_back({params_[a].path, params_[a].values[IndexOf(i, a)]});
  return out;
}

}  // namespace etasim
