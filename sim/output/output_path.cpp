#include "sim/output/output_path.h"

#include <cstdlib>

#include "scenes/asset_paths.h"
#include "scenes/input_error.h"

namespace etasim {
namespace fs = std::filesystem;
namespace {

// weakly_canonical keeps a trailing separator ("victim/a/../" -> "/x/victim/"), whose empty
// file name would put a staging folder inside the output instead of beside it.
fs::path WithoutTrailingSlash(fs::path p) {
  while (!p.has_filename() && p.has_relative_path()) p = p.parent_path();
  return p;
}

fs::path Canonical(const fs::path& p, std::error_code& ec) {
  return WithoutTrailingSlash(fs::weakly_canonical(fs::absolute(p, ec), ec));
}

// Whether `p` is `base` or inside it, component by component (so /a/bc is not inside /a/b).
bool IsWithin(const fs::path& p, const fs::path& base) {
  auto it = p.begin();
  for (const auto& part : base) {
    if (it == p.end() || *it != part) return false;
    ++it;
  }
  return true;
}

// Inside the source tree, outputs go below out/ (scripts/run-default.sh writes out/default)
// or a build*/ folder: the folders .gitignore lists, which hold nothing tracked.
bool IsOutputFolderOfSourceTree(const fs::path& p, const fs::path& source) {
  const fs::path rel = p.lexically_relative(source);
  auto it = rel.begin();
  if (it == rel.end()) return false;
  const std::string first = it->string();
  return (first == "out" || first.rfind("build", 0) == 0) && ++it != rel.end();
}

}  // namespace

std::string DescribeOutputPath(const std::string& path, const fs::path& resolved) {
  const std::string quoted = "'" + path + "'";
  return resolved.string() == path ? quoted : quoted + " (= " + resolved.string() + ")";
}

fs::path ResolveOutputPath(const std::string& path, const std::string& option) {
  if (path.empty()) ThrowInputError(option, 0, "", "empty output path");
  std::error_code ec;
  const fs::path resolved = Canonical(path, ec);
  if (ec) ThrowInputError(option, 0, "", "cannot resolve '" + path + "': " + ec.message());
  const std::string name = DescribeOutputPath(path, resolved);
  auto refuse = [&](const std::string& what) {
    ThrowInputError(option, 0, "", name + " is " + what + " (refusing to write there)");
  };
  if (resolved == resolved.root_path()) refuse("the filesystem root");
  if (const char* home = std::getenv("HOME"); home && *home) {
    const fs::path h = Canonical(home, ec);
    if (!ec && IsWithin(h, resolved)) refuse("the home folder or a parent of it");
  }
  if (const fs::path cwd = Canonical(".", ec); !ec && IsWithin(cwd, resolved))
    refuse("the current folder or a parent of it");
  // The source tree as compiled in (sim/CMakeLists.txt), and the assets folder in use, which
  // $ETASIM_ASSETS may move elsewhere: inputs, never outputs.
  if (const fs::path source = Canonical(ETASIM_SOURCE_DIR, ec); !ec) {
    if (IsWithin(source, resolved))
      refuse("the source tree '" + source.string() + "' or a parent of it");
    if (IsWithin(resolved, source) && !IsOutputFolderOfSourceTree(resolved, source))
      refuse("inside the source tree '" + source.string() +
             "' (outputs there go below out/ or build*/)");
  }
  if (const fs::path assets = Canonical(AssetDir(), ec);
      !ec && (IsWithin(resolved, assets) || IsWithin(assets, resolved)))
    refuse("the assets folder '" + assets.string() + "', inside it or a parent of it");
  return resolved;
}

}  // namespace etasim
