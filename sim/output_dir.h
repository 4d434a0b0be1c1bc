#pragma once
// An output folder that appears complete or not at all: everything is written into a hidden
// sibling and renamed into place by Commit(). A failed or killed run leaves the previous
// output (or nothing), never half a result.

#include <string>

namespace etasim {

class OutputDir {
 public:
  /// Checks that `path` is absent, empty or an earlier etasim output (InputError otherwise)
  /// and creates the staging folder.
  explicit OutputDir(std::string path);
  ~OutputDir();  ///< removes the staging folder unless committed
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Path inside the staging folder; creates the parent folders.
  std::string Path(const std::string& relative) const;
  /// Replaces `path` with the staged folder.
  void Commit();
  const std::string& final_path() const { return final_; }

 private:
  std::string final_, staging_;
  bool committed_ = false;
};

/// Writes a whole file atomically (temp + rename).
void WriteFileAtomic(const std::string& path, const std::string& content);

}  // namespace etasim
