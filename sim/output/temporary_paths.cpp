#include "sim/output/temporary_paths.h"

#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>

namespace etasim {
namespace {

// The registry the signal handler reads: fixed-size C strings, so the handler neither allocates
// nor locks. A slot is claimed (kFree -> kFilling) with a compare-exchange, so threads may
// register concurrently; the handler only reads kActive slots.
constexpr int kSlots = 32;
constexpr size_t kMaxPath = 4096;
enum SlotState : int { kFree, kFilling, kActive };
std::atomic<int> g_state[kSlots];
char g_path[kSlots][kMaxPath];
constexpr char kDyingSuffix[] = ".removing";  // g_dying = g_path + kDyingSuffix, made beforehand
char g_dying[kSlots][kMaxPath + sizeof kDyingSuffix];

// struct linux_dirent64 of getdents64(2); glibc only declares it with _GNU_SOURCE and 2.30+.
struct Dirent64 {
  uint64_t ino;
  int64_t off;
  unsigned short reclen;
  unsigned char type;
  char name[1];
};

bool IsDotOrDotDot(const char* n) {
  return n[0] == '.' && (n[1] == 0 || (n[1] == '.' && n[2] == 0));
}

// Removes `name` in `dirfd`, a file or a folder tree, with async-signal-safe calls only.
// Symlinks are removed, never followed (O_NOFOLLOW). Bounded depth: staging trees are shallow.
void RemoveTreeAt(int dirfd, const char* name, int depth) {
  if (unlinkat(dirfd, name, 0) == 0 || errno == ENOENT) return;
  if (depth > 16) return;
  const int fd = openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  // Removing entries while reading the folder may make getdents skip some, so the folder is read
  // again from the start until a pass removes nothing. Other threads may still be writing into
  // it; a few passes catch most of that, the next run's stale cleanup the rest.
  alignas(8) char buf[2048];
  for (int pass = 0; pass < 8; ++pass) {
    bool removed = false;
    lseek(fd, 0, SEEK_SET);
    for (;;) {
      const long n = syscall(SYS_getdents64, fd, buf, sizeof buf);
      if (n <= 0) break;
      for (long off = 0; off < n;) {
        const auto* d = reinterpret_cast<const Dirent64*>(buf + off);
        off += d->reclen;
        if (IsDotOrDotDot(d->name)) continue;
        RemoveTreeAt(fd, d->name, depth + 1);
        removed = true;
      }
    }
    if (!removed) break;
  }
  close(fd);
  unlinkat(dirfd, name, AT_REMOVEDIR);
}

// Removes a registered path from the handler. Other threads of the run may still be writing into
// a staging folder, so it is first renamed away (rename is async-signal-safe): writers that name
// files by path can no longer add to the tree being removed. A writer that re-creates the folder
// (create_directories) in that instant is caught by the next round.
void RemoveRegistered(int slot) {
  for (int round = 0; round < 4; ++round) {
    if (rename(g_path[slot], g_dying[slot]) == 0) {
      RemoveTreeAt(AT_FDCWD, g_dying[slot], 0);
    } else {
      if (errno != ENOENT) RemoveTreeAt(AT_FDCWD, g_path[slot], 0);
      return;
    }
  }
}

extern "C" void RemoveTemporariesAndReraise(int sig) {
  const int saved_errno = errno;
  for (int i = 0; i < kSlots; ++i)
    if (g_state[i].load() == kActive) RemoveRegistered(i);
  errno = saved_errno;
  // SA_RESETHAND restored the default action; the signal is blocked while this handler runs,
  // so it is delivered (and ends the process with the usual status) as soon as we return.
  raise(sig);
}

void InstallHandlersOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
      struct sigaction sa {};
      sa.sa_handler = RemoveTemporariesAndReraise;
      sigemptyset(&sa.sa_mask);
      for (const int other : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, other);
      sa.sa_flags = SA_RESETHAND;
      sigaction(sig, &sa, nullptr);
    }
  });
}

}  // namespace

std::filesystem::path TemporaryName(const std::filesystem::path& final, const std::string& kind) {
  std::string name = ".";  // built by appending: GCC 12 warns (-Wrestrict) on "." + string&&
  name.append(final.filename().string()).append(".").append(kind).append("-");
  name.append(std::to_string(::getpid()));
  return final.parent_path() / name;
}

SignalCleanup::SignalCleanup(const std::string& path) : slot_(-1) {
  if (path.size() >= kMaxPath || path.empty() || path[0] != '/') return;  // absolute: cwd-proof
  InstallHandlersOnce();
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_state[i].compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(g_path[i], path.c_str(), path.size() + 1);
    std::memcpy(g_dying[i], path.c_str(), path.size());
    std::memcpy(g_dying[i] + path.size(), kDyingSuffix, sizeof kDyingSuffix);
    g_state[i].store(kActive);
    slot_ = i;
    return;
  }
}

SignalCleanup::~SignalCleanup() {
  if (slot_ >= 0) g_state[slot_].store(kFree);
}

bool IsStaleTemporary(const std::string& name, const std::filesystem::path& final,
                      const std::string& kind) {
  std::string prefix = ".";  // appended, not "." + string&& (GCC 12 -Wrestrict, as above)
  prefix.append(final.filename().string()).append(".").append(kind).append("-");
  if (name.compare(0, prefix.size(), prefix) != 0) return false;
  size_t end = prefix.size();
  long long pid = 0;
  while (end < name.size() && end - prefix.size() < 10 && name[end] >= '0' && name[end] <= '9')
    pid = pid * 10 + (name[end++] - '0');
  if (end == prefix.size() || (end < name.size() && name[end] != '.')) return false;
  if (pid == ::getpid()) return true;
  // kill(pid, 0) probes without signalling: ESRCH means no such process. A PID reused by an
  // unrelated process keeps the temporary until that process is gone too (harmless).
  return pid > 0 && pid <= INT32_MAX && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace etasim
