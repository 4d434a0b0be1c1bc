#include "scenes/semantic_class.h"

#include <string>

namespace etasim {
namespace {

struct ClassInfo {
  std::string_view name;
  std::array<uint8_t, 3> color;
  bool structure;
};

// Indexed by SemanticClass. Colours: structure in muted tones, obstacles saturated.
constexpr std::array<ClassInfo, kSemanticClassCount> kClasses = {{
    {"none", {0, 0, 0}, true},
    {"floor", {128, 64, 128}, true},
    {"wall", {102, 102, 156}, true},
    {"ceiling", {70, 70, 70}, true},
    {"window", {135, 206, 235}, true},
    {"stairs", {244, 35, 232}, true},
    {"handrail", {190, 153, 153}, true},
    {"person", {220, 20, 60}, false},
    {"fire_extinguisher", {255, 0, 0}, false},
    {"trash_bin", {0, 130, 180}, false},
    {"plant_pot", {107, 142, 35}, false},
    {"column", {153, 153, 153}, false},
    {"chair", {250, 170, 30}, false},
    {"table", {220, 220, 0}, false},
    {"box", {255, 127, 14}, false},
    {"door", {152, 78, 163}, false},
    {"sign", {0, 255, 255}, false},
    {"obstacle", {255, 255, 255}, false},
}};

}  // namespace

std::string_view ClassName(SemanticClass c) {
  const auto i = static_cast<size_t>(c);
  return i < kClasses.size() ? kClasses[i].name : "none";
}

std::optional<SemanticClass> ClassFromName(std::string_view name) {
  for (size_t i = 0; i < kClasses.size(); ++i)
    if (kClasses[i].name == name) return static_cast<SemanticClass>(i);
  return std::nullopt;
}

std::string_view AllClassNames() {
  static const std::string names = [] {
    std::string s;
    for (size_t i = 1; i < kClasses.size(); ++i)
      s += (s.empty() ? "" : ", ") + std::string(kClasses[i].name);
    return s;
  }();
  return names;
}

bool IsStructure(SemanticClass c) {
  const auto i = static_cast<size_t>(c);
  return i >= kClasses.size() || kClasses[i].structure;
}

std::array<uint8_t, 3> ClassColor(SemanticClass c) {
  const auto i = static_cast<size_t>(c);
  return i < kClasses.size() ? kClasses[i].color : std::array<uint8_t, 3>{0, 0, 0};
}

}  // namespace etasim
