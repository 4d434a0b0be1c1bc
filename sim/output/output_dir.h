#pragma once
// Outputs that appear complete or not at all, and that never cost the user a file.
//  - OutputDir: a folder (--out). Everything is written into a hidden staging folder beside it
//    (`.NAME.partial-PID`) and renamed into place by Commit(). A folder is only replaced when it
//    is empty or carries etasim's marker `.etasim-output`, which lists every entry etasim wrote
//    there; a folder holding anything else is refused up front, and replacing removes only the
//    listed entries. Nothing above or beside the output is ever removed, except this output's
//    own stale temporaries (sim/output/temporary_paths.h).
//  - OutputFile: a file (--json, scene export's OUT), written to `.NAME.tmp-PID` beside it and
//    renamed over it.
// Both resolve the path once (sim/output/output_path.h) and check it before the run does any work.

#include <functional>
#include <memory>
#include <string>

#include "sim/output/temporary_paths.h"

namespace etasim {

class OutputDir {
 public:
  /// Resolves `path` and checks that it is absent, an empty folder or an earlier etasim output
  /// holding only what etasim wrote (InputError naming `option` otherwise); removes stale
  /// temporaries of killed runs and creates the staging folder.
  explicit OutputDir(const std::string& path, const std::string& option = "--out");
  ~OutputDir();  ///< removes the staging folder unless committed
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Path inside the staging folder; creates the parent folders.
  std::string Path(const std::string& relative) const;
  /// Records what was written in the marker and replaces the output with the staged folder.
  void Commit();
  /// The resolved output folder.
  const std::string& final_path() const { return final_; }

 private:
  std::string option_, user_, final_, staging_;
  std::unique_ptr<SignalCleanup> cleanup_;
  bool committed_ = false;
};

class OutputFile {
 public:
  /// Resolves `path` and checks that it names a file (not a folder) that may be written, in a
  /// folder that exists.
  OutputFile(const std::string& path, const std::string& option);
  /// Calls `write` with a temporary path beside the file (same extension), then renames it over
  /// the file. The temporary, and a `.partial` its writer may stage itself (ExportGltf,
  /// scenes/gltf_io.cpp), are removed if `write` throws or a signal ends the run.
  void Replace(const std::function<void(const std::string& temporary)>& write) const;
  void Write(const std::string& content) const;
  /// The resolved file.
  const std::string& path() const { return final_; }

 private:
  std::string final_;
};

/// Writes a whole file atomically (temp + rename) at `path`, one etasim chose (inside an
/// OutputDir's staging folder): no checks.
void WriteFileAtomic(const std::string& path, const std::string& content);

}  // namespace etasim
