#include "scenes/yaml_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenes/input_error.h"

namespace etasim {
namespace {


std::string DescribeRange(const Range& r) {
  const bool has_min = r.min > -1e299, has_max = r.max < 1e299;
  if (has_min && has_max) return "allowed " + FormatValue(r.min) + ".." + FormatValue(r.max);
  if (has_min) return std::string("allowed ") + (r.min_exclusive ? "> " : ">= ") + FormatValue(r.min);
  if (has_max) return "allowed <= " + FormatValue(r.max);
  return "allowed: a finite number";
}

YamlMap FromRoot(const YAML::Node& root, const std::string& name) {
  if (root.IsNull()) ThrowInputError(name, 1, "", "empty document (expected a YAML mapping)");
  if (!root.IsMap())
    ThrowInputError(name, root.Mark().line + 1, "", "top level is not a mapping of keys");
  return YamlMap(root, name, "");
}

}  // namespace

std::string DescribeNode(const YAML::Node& node) {
  if (!node || node.IsNull()) return "(empty)";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  return "a mapping";
}

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap())
    ThrowInputError(file_, line(), path_, DescribeNode(node_) + " is not a mapping of keys");
}

YamlMap YamlMap::LoadFile(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    ThrowInputError(file, 0, "", "no such file");
  std::ifstream in(file);
  if (!in) ThrowInputError(file, 0, "", "cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return LoadString(text.str(), file);
}

YamlMap YamlMap::LoadString(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    ThrowInputError(name, e.mark.line + 1, "", "malformed YAML: " + e.msg);
  }
  return FromRoot(root, name);
}

int YamlMap::line() const {
  if (!node_ || node_.IsNull()) return 0;
  return node_.Mark().line + 1;
}

int YamlMap::LineOf(const std::string& key) const {
  if (!node_ || !node_.IsMap()) return line();
  for (const auto& kv : node_) {
    if (kv.first.Scalar() == key) return kv.first.Mark().line + 1;
  }
  return line();
}

std::string YamlMap::KeyPath(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

void YamlMap::Fail(const std::string& key, const std::string& message) const {
  ThrowInputError(file_, key.empty() ? line() : LineOf(key), KeyPath(key), message);
}

bool YamlMap::Has(const std::string& key) const {
  read_.insert(key);  // asking about a key declares it: it is allowed, and `key:` alone is fine
  if (!node_ || !node_.IsMap()) return false;
  const YAML::Node& n = node_;
  YAML::Node v = n[key];
  return v.IsDefined() && !v.IsNull();
}

YAML::Node YamlMap::Get(const std::string& key) {
  read_.insert(key);
  if (!node_ || !node_.IsMap()) return YAML::Node();
  const YAML::Node& n = node_;
  return n[key];
}

double YamlMap::ToNumber(const YAML::Node& n, const std::string& key, Range range) const {
  if (!n.IsScalar()) Fail(key, DescribeNode(n) + " is not a number (" + DescribeRange(range) + ")");
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    Fail(key, DescribeNode(n) + " is not a number (" + DescribeRange(range) + ")");
  }
  if (!std::isfinite(v)) Fail(key, DescribeNode(n) + " is not finite (" + DescribeRange(range) + ")");
  const bool below = range.min_exclusive ? v <= range.min : v < range.min;
  if (below || v > range.max) Fail(key, DescribeNode(n) + " is out of range (" + DescribeRange(range) + ")");
  return v;
}

double YamlMap::Number(const std::string& key, double default_value, Range range) {
  if (!Has(key)) {
    read_.insert(key);
    return default_value;
  }
  return ToNumber(Get(key), key, range);
}

double YamlMap::RequiredNumber(const std::string& key, Range range) {
  if (!Has(key)) Fail(key, "missing (" + DescribeRange(range) + ")");
  return ToNumber(Get(key), key, range);
}

int YamlMap::Integer(const std::string& key, int default_value, Range range) {
  if (!Has(key)) {
    read_.insert(key);
    return default_value;
  }
  YAML::Node n = Get(key);
  double parsed = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    parsed = n.as<double>();
  } catch (const YAML::Exception&) {
    Fail(key, DescribeNode(n) + " is not an integer (" + DescribeRange(range) + ")");
  }
  (void)parsed;
  const double v = ToNumber(n, key, range);  // range errors first: "99999999999" is out of range
  if (v != std::floor(v) || std::abs(v) > 2147483647.0)
    Fail(key, DescribeNode(n) + " is not an integer (" + DescribeRange(range) + ")");
  return static_cast<int>(v);
}

bool YamlMap::Bool(const std::string& key, bool default_value) {
  if (!Has(key)) {
    read_.insert(key);
    return default_value;
  }
  YAML::Node n = Get(key);
  try {
    if (n.IsScalar()) return n.as<bool>();
  } catch (const YAML::Exception&) {
  }
  Fail(key, DescribeNode(n) + " is not a boolean (allowed: true, false)");
}

std::string YamlMap::String(const std::string& key, const std::string& default_value) {
  if (!Has(key)) {
    read_.insert(key);
    return default_value;
  }
  return RequiredString(key);
}

std::string YamlMap::RequiredString(const std::string& key) {
  if (!Has(key)) Fail(key, "missing (a string)");
  YAML::Node n = Get(key);
  if (!n.IsScalar()) Fail(key, DescribeNode(n) + " is not a string");
  return n.Scalar();
}

std::string YamlMap::Choice(const std::string& key, const std::string& default_value,
                            std::initializer_list<const char*> allowed) {
  return Choice(key, default_value, std::vector<std::string>(allowed.begin(), allowed.end()));
}

std::string YamlMap::Choice(const std::string& key, const std::string& default_value,
                            const std::vector<std::string>& allowed) {
  const std::string v = String(key, default_value);
  for (const auto& a : allowed)
    if (v == a) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  Fail(key, "'" + v + "' is not allowed (allowed: " + list + ")");
}

std::vector<std::array<double, 2>> YamlMap::Points2(const std::string& key, size_t min_count) {
  YAML::Node n = Get(key);
  if (!n || n.IsNull())
    Fail(key, "missing (a list of at least " + std::to_string(min_count) + " [x, y] points)");
  if (!n.IsSequence() || n.size() < min_count)
    Fail(key, DescribeNode(n) + " is not a list of at least " + std::to_string(min_count) +
                  " [x, y] points");
  std::vector<std::array<double, 2>> out;
  for (const auto& p : n) {
    if (!p.IsSequence() || p.size() != 2)
      Fail(key, DescribeNode(p) + " is not an [x, y] point");
    out.push_back({ToNumber(p[0], key, {}), ToNumber(p[1], key, {})});
  }
  return out;
}

YamlMap YamlMap::Map(const std::string& key) {
  YAML::Node n = Get(key);
  if (n && !n.IsNull() && !n.IsMap())
    Fail(key, DescribeNode(n) + " is not a mapping of keys");
  return YamlMap(n && n.IsDefined() ? n : YAML::Node(), file_, KeyPath(key));
}

std::vector<YamlMap> YamlMap::MapList(const std::string& key) {
  YAML::Node n = Get(key);
  std::vector<YamlMap> out;
  if (!n || n.IsNull()) return out;
  if (!n.IsSequence()) Fail(key, DescribeNode(n) + " is not a list");
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string item = KeyPath(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap())
      ThrowInputError(file_, n[i].Mark().line + 1, item, DescribeNode(n[i]) + " is not a mapping of keys");
    out.emplace_back(n[i], file_, item);
  }
  return out;
}

void YamlMap::Finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (read_.count(key)) continue;
    std::string allowed;
    for (const auto& k : read_) allowed += (allowed.empty() ? "" : ", ") + k;
    ThrowInputError(file_, kv.first.Mark().line + 1, KeyPath(key),
                    "unknown key (allowed: " + (allowed.empty() ? std::string("none") : allowed) + ")");
  }
}

}  // namespace etasim
