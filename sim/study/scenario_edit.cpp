#include "sim/study/scenario_edit.h"

#include <yaml-cpp/yaml.h>

#include <cctype>

#include "scenes/input_error.h"

namespace etasim {
namespace {

bool IsIndex(const std::string& seg) {
  for (const char c : seg)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return !seg.empty();
}

std::vector<std::string> Split(const std::string& path) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t dot; (dot = path.find('.', start)) != std::string::npos; start = dot + 1)
    out.push_back(path.substr(start, dot - start));
  out.push_back(path.substr(start));
  return out;
}

void Apply(YAML::Node root, const SweepAssignment& a) {
  const std::string where = "--param " + a.path + "=" + a.value;
  auto fail = [&](const std::string& why) { ThrowInputError(where, 0, "", why); };
  YAML::Node value;
  try {
    value = YAML::Load(a.value);
  } catch (const YAML::Exception& e) {
    fail("'" + a.value + "' is not a YAML value (" + e.msg + ")");
  }
  const std::vector<std::string> segs = Split(a.path);
  std::string done;  // the path walked so far, for messages
  YAML::Node cur = root;
  for (size_t i = 0; i < segs.size(); ++i) {
    const std::string& seg = segs[i];
    const bool last = i + 1 == segs.size();
    const std::string here = done.empty() ? seg : done + "." + seg;
    YAML::Node next;
    if (cur.IsSequence()) {
      const std::string allowed =
          cur.size() ? "allowed index 0.." + std::to_string(cur.size() - 1) : "it is empty";
      if (!IsIndex(seg)) fail("'" + done + "' is a list (" + allowed + ")");
      const size_t k = seg.size() > 9 ? cur.size() : std::stoul(seg);
      if (k >= cur.size())
        fail("'" + done + "' has " + std::to_string(cur.size()) + " entries (" + allowed + ")");
      if (last) {
        cur[k] = value;  // the whole entry: the loader reads it as one
        return;
      }
      next.reset(cur[k]);
    } else if (cur.IsMap() || cur.IsNull()) {
      if (cur.IsNull()) cur = YAML::Node(YAML::NodeType::Map);  // `sun:` alone: an empty mapping
      YAML::Node child = cur[seg];
      if (last) {
        if (child.IsSequence() && child.size() > 0 && child[0].IsMap()) {
          // A crowd of any size is the clutter generator's (scenes/clutter_options.h).
          const std::string crowd =
              here == "world.people"
                  ? "; or world.clutter.people.count: people standing in the corridor"
                  : "";
          fail("'" + here + "' is a list of entries (allowed: a key of one entry, such as " + here +
               ".0." +
               (child[0].begin() != child[0].end() ? child[0].begin()->first.Scalar() : "KEY") +
               crowd + ")");
        }
        cur[seg] = value;
        return;
      }
      // A mapping missing on the way is created: the loader then names its unknown key.
      if (!child.IsDefined() || child.IsNull()) cur[seg] = YAML::Node(YAML::NodeType::Map);
      next.reset(cur[seg]);
    } else {
      fail("'" + done + "' is a value, not a mapping or a list");
    }
    cur.reset(next);
    done = here;
  }
}

}  // namespace

std::string ApplyAssignments(const std::string& text, const SweepPoint& point) {
  YAML::Node root = YAML::Load(text);  // the scenario loaded once already: its text is valid
  for (const auto& a : point) Apply(root, a);
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace etasim
