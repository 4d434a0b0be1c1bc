#pragma once
// Where an output may go. Every path etasim writes (--out, --json, scene export's OUT) is
// resolved once, here, and every later check and removal uses the resolved path: a spelling
// such as `victim/new/..`, `victim/./` or a symlink names a folder other than it seems to, and
// checking the literal path while removing the resolved one once deleted a user's files.

#include <filesystem>
#include <string>

namespace etasim {

/// `path` made absolute with symlinks, `.` and `..` resolved (std::filesystem::weakly_canonical)
/// and no trailing slash. Throws InputError, one line naming `option`, when it resolves to `/`,
/// the home folder or a parent of it, the current folder or a parent of it, the project's
/// source tree (or a parent of it, or anything inside it except below its out/ and build*/
/// folders, the ones .gitignore lists) or the assets folder.
std::filesystem::path ResolveOutputPath(const std::string& path, const std::string& option);

/// "'path'" or, when it resolves elsewhere, "'path' (= resolved)": how messages name an output.
std::string DescribeOutputPath(const std::string& path, const std::filesystem::path& resolved);

}  // namespace etasim
