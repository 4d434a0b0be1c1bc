#include "scenes/yaml_reader.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "scenes/input_error.h"

namespace etasim {
namespace {

std::string JoinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// Checks, while the parser walks the text once, what YAML::Load passes silently: a key given
// twice (Load keeps the first value), a second document (Load reads only the first) and explicit
// tags (`!!int 5.5` reads as 5.5, `!secret x` as 'x'). Aliases are not expanded here, so a
// document of nested aliases costs no more than its text. Messages name the key path as YamlMap's
// do.
class StrictStructure : public YAML::EventHandler {
 public:
  explicit StrictStructure(const std::string& file) : file_(file) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      ThrowInputError(file_, mark.line + 1, "",
                      "a second YAML document starts here (allowed: one document per file)");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Place(mark, "?", nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Place(mark, "?", nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                const std::string& value) override {
    Place(mark, tag, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    frames_.push_back({false, Place(mark, tag, nullptr)});
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    frames_.push_back({true, Place(mark, tag, nullptr)});
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  struct Frame {
    Frame(bool is_map, std::string key_path) : map(is_map), path(std::move(key_path)) {}
    bool map = false;
    std::string path;
    size_t index = 0;    ///< next item of a sequence
    bool at_key = true;  ///< a mapping expects a key next (else its value)
    std::string key;     ///< the key whose value comes next
    std::map<std::string, int> key_lines;
  };

  // Places a node in its parent, checks it, and returns its key path. `scalar` is its text
  // (null for anything that is not a scalar: only scalars may be keys).
  std::string Place(const YAML::Mark& mark, const std::string& tag, const std::string* scalar) {
    const int line = mark.line + 1;
    std::string path;
    if (!frames_.empty()) {
      Frame& f = frames_.back();
      if (f.map && f.at_key) {
        f.at_key = false;
        if (!scalar)
          ThrowInputError(file_, line, f.path,
                          "a key that is not a name (a list, mapping, alias or empty key)");
        const std::string key = JoinPath(f.path, *scalar);
        CheckTag(line, key, tag);
        const auto [first, fresh] = f.key_lines.emplace(*scalar, line);
        if (!fresh)
          ThrowInputError(file_, line, key,
                          "duplicate key (first on line " + std::to_string(first->second) +
                              "; allowed: each key once)");
        f.key = *scalar;
        return key;
      }
      if (f.map) {
        f.at_key = true;
        path = JoinPath(f.path, f.key);
      } else {
        path = f.path + "[" + std::to_string(f.index++) + "]";
      }
    }
    CheckTag(line, path, tag);
    return path;
  }

  // "?" (plain) and "!" (quoted) are the tags yaml-cpp gives untagged nodes.
  void CheckTag(int line, const std::string& path, const std::string& tag) const {
    if (tag == "?" || tag == "!") return;
    const std::string core = "tag:yaml.org,2002:";
    const std::string shown = tag.rfind(core, 0) == 0 ? "!!" + tag.substr(core.size()) : tag;
    ThrowInputError(file_, line, path,
                    "tag '" + shown + "' is not supported (allowed: untagged values)");
  }

  const std::string& file_;
  int documents_ = 0;
  std::vector<Frame> frames_;
};

YamlMap FromRoot(const YAML::Node& root, const std::string& name) {
  if (root.IsNull()) ThrowInputError(name, 1, "", "empty document (expected a YAML mapping)");
  if (!root.IsMap())
    ThrowInputError(name, root.Mark().line + 1, "", "top level is not a mapping of keys");
  return YamlMap(root, name, "");
}

}  // namespace

std::string DescribeRange(const Range& r) {
  const bool has_min = r.min > -1e299, has_max = r.max < 1e299;
  if (has_min && has_max && r.min_exclusive)
    return "allowed > " + FormatValue(r.min) + " and <= " + FormatValue(r.max);
  if (has_min && has_max) return "allowed " + FormatValue(r.min) + ".." + FormatValue(r.max);
  if (has_min)
    return std::string("allowed ") + (r.min_exclusive ? "> " : ">= ") + FormatValue(r.min);
  if (has_max) return "allowed <= " + FormatValue(r.max);
  return "allowed: a finite number";
}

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
  if (!std::filesystem::is_regular_file(file, ec)) ThrowInputError(file, 0, "", "no such file");
  std::ifstream in(file);
  if (!in) ThrowInputError(file, 0, "", "cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return LoadString(text.str(), file);
}

YamlMap YamlMap::LoadString(const std::string& text, const std::string& name) {
  // yaml-cpp holds a node tree of ~100 bytes per scalar: a document of hundreds of MB (10^7
  // obstacles) is refused before it is parsed, not run out of memory. The largest shipped
  // files are a few KB; 10 000 obstacles (scenes/run_limits.h) fit in about 1 MB.
  constexpr size_t kMaxBytes = size_t(8) << 20;
  if (text.size() > kMaxBytes)
    ThrowInputError(name, 0, "",
                    "file of " + std::to_string(text.size()) + " bytes (allowed: at most 8 MiB)");
  YAML::Node root;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    StrictStructure check(name);
    while (parser.HandleNextDocument(check)) {
    }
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
  return key.empty() ? path_ : JoinPath(path_, key);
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
  if (!std::isfinite(v))
    Fail(key, DescribeNode(n) + " is not finite (" + DescribeRange(range) + ")");
  const bool below = range.min_exclusive ? v <= range.min : v < range.min;
  if (below || v > range.max)
    Fail(key, DescribeNode(n) + " is out of range (" + DescribeRange(range) + ")");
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

std::vector<std::array<double, 2>> YamlMap::Points2(const std::string& key, size_t min_count,
                                                    Range range) {
  YAML::Node n = Get(key);
  if (!n || n.IsNull())
    Fail(key, "missing (a list of at least " + std::to_string(min_count) + " [x, y] points)");
  if (!n.IsSequence() || n.size() < min_count)
    Fail(key, DescribeNode(n) + " is not a list of at least " + std::to_string(min_count) +
                  " [x, y] points");
  std::vector<std::array<double, 2>> out;
  for (const auto& p : n) {
    if (!p.IsSequence() || p.size() != 2) Fail(key, DescribeNode(p) + " is not an [x, y] point");
    out.push_back({ToNumber(p[0], key, range), ToNumber(p[1], key, range)});
  }
  return out;
}

YamlMap YamlMap::Map(const std::string& key) {
  YAML::Node n = Get(key);
  if (n && !n.IsNull() && !n.IsMap()) Fail(key, DescribeNode(n) + " is not a mapping of keys");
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
      ThrowInputError(file_, n[i].Mark().line + 1, item,
                      DescribeNode(n[i]) + " is not a mapping of keys");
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
    ThrowInputError(
        file_, kv.first.Mark().line + 1, KeyPath(key),
        "unknown key (allowed: " + (allowed.empty() ? std::string("none") : allowed) + ")");
  }
}

}  // namespace etasim
