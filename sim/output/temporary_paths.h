#pragma once
// Temporary paths of an output (a staging folder, a file's temporary, an earlier output moved
// aside) and how they are removed on every way a run can end:
//  - normal exit and exceptions: the owners (OutputDir, OutputFile in sim/output/output_dir.h)
//  remove
//    them in their destructors;
//  - SIGINT, SIGTERM, SIGHUP: a handler removes every registered path with raw system calls
//    (openat, getdents64, unlinkat: no allocation, no locks, async-signal-safe), then lets the
//    signal end the process as it would have;
//  - SIGKILL, a crash, a power cut: nothing can run then, so every temporary's name carries the
//    PID of its run (`.NAME.partial-PID`), and the next run on the same output removes those
//    whose process is gone (RemoveStaleTemporaries).

#include <filesystem>
#include <string>

namespace etasim {

/// `.NAME.KIND-PID` beside `final` (in its parent folder): KIND is "partial" (a staging folder),
/// "old" (an earlier output moved aside while the new one takes its place) or "tmp" (a file).
std::filesystem::path TemporaryName(const std::filesystem::path& final, const std::string& kind);

/// While alive, `path` (a file or a folder tree) is removed if SIGINT, SIGTERM or SIGHUP ends
/// the process. The handlers are installed on first use, only for signals that still have their
/// default action (an ignored SIGHUP under nohup stays ignored).
class SignalCleanup {
 public:
  explicit SignalCleanup(const std::string& path);
  ~SignalCleanup();
  SignalCleanup(const SignalCleanup&) = delete;
  SignalCleanup& operator=(const SignalCleanup&) = delete;

 private:
  int slot_;  ///< -1 when all slots are taken: then only the next run's stale cleanup removes it
};

/// Whether `name` (a file name) is `.NAME.KIND-PID` or starts with it (a writer's own suffix,
/// such as ExportGltf's `.partial`), for `final`'s NAME, and the process PID is gone. Our own
/// PID counts as gone: this run has not made its temporaries yet when it looks.
bool IsStaleTemporary(const std::string& name, const std::filesystem::path& final,
                      const std::string& kind);

}  // namespace etasim
