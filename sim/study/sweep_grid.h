#pragma once
// The grid of `etasim sweep`: each `--param PATH=v1,v2,...` is one axis (a scenario key path
// and its values), and the grid is their cartesian product, the last --param varying fastest
// (as nested loops in the order given). Parsing refuses, with one line naming the --param, a
// form without '=', an empty or malformed path, an empty value, a value given twice and a path
// given twice; the size is checked against scenes/run_limits.h before anything is built.

#include <cstddef>
#include <string>
#include <vector>

namespace etasim {

struct SweepParam {
  std::string path;                 ///< dotted scenario key path, "lighting.sun.irradiance"
  std::vector<std::string> values;  ///< YAML scalars or flow values ("300", "[0, 1.5]")
  /// Whether every value is a number: the plots then place the points by value.
  bool numeric() const;
};

/// "PATH=v1,v2,...": values are split at commas outside brackets, so a list value such as
/// `walker.start=[0,0.5],[0.5,0.5]` is two values. InputError ("--param 'ARG': ...") otherwise.
SweepParam ParseSweepParam(const std::string& arg);

/// One value per axis: an assignment PATH=VALUE for each --param.
struct SweepAssignment {
  std::string path, value;
};
using SweepPoint = std::vector<SweepAssignment>;
/// "lighting.sun.irradiance=300 device.sensor.pitch_deg=-10": a point as messages name it.
std::string Describe(const SweepPoint& point);

class SweepGrid {
 public:
  /// InputError when a path is given twice or the product exceeds kMaxSweepPoints.
  explicit SweepGrid(std::vector<SweepParam> params);
  const std::vector<SweepParam>& params() const { return params_; }
  size_t size() const { return size_; }
  /// Point `i` of the product (0 <= i < size()), last axis fastest.
  SweepPoint Point(size_t i) const;
  /// The value index of axis `axis` at point `i`.
  size_t IndexOf(size_t i, size_t axis) const;

 private:
  std::vector<SweepParam> params_;
  size_t size_ = 1;
};

}  // namespace etasim
