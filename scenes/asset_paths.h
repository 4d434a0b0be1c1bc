#pragma once
// Where shipped assets are found, and how relative paths in user files are resolved.

#include <string>

namespace etasim {

/// The assets folder: $ETASIM_ASSETS if set, else the source tree's assets/ (compiled in).
std::string AssetDir();
/// AssetDir()/relative.
std::string AssetPath(const std::string& relative);

/// Resolves `path` as written in `referring_file`: absolute paths stay; relative ones are
/// tried against the referring file's folder, then against the project root (the parent of
/// the assets folder, so "assets/models/x.glb" works from anywhere), then the assets folder.
/// Returns the first that exists, or the first candidate when none does (the caller reports).
std::string ResolveUserPath(const std::string& path, const std::string& referring_file);

}  // namespace etasim
