#include "scenes/asset_paths.h"

#include <cstdlib>
#include <filesystem>

namespace etasim {
namespace fs = std::filesystem;

std::string AssetDir() {
  if (const char* env = std::getenv("ETASIM_ASSETS"); env && *env) return env;
  return ETASIM_ASSET_DIR;
}

std::string AssetPath(const std::string& relative) {
  return (fs::path(AssetDir()) / relative).string();
}

std::string ResolveUserPath(const std::string& path, const std::string& referring_file) {
  const fs::path p(path);
  if (p.is_absolute()) return path;
  std::error_code ec;
  const fs::path candidates[] = {
      fs::path(referring_file).parent_path() / p,
      fs::path(AssetDir()).parent_path() / p,
      fs::path(AssetDir()) / p,
  };
  for (const auto& c : candidates)
    if (fs::exists(c, ec)) return c.lexically_normal().string();
  return candidates[0].lexically_normal().string();
}

}  // namespace etasim
