#include "sim/output/output_dir.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <vector>

#include "scenes/input_error.h"
#include "sim/output/output_path.h"

namespace etasim {
namespace fs = std::filesystem;
namespace {

constexpr const char* kMarker = ".etasim-output";
// The marker's first line. Markers of etasim before it held "etasim" alone and listed nothing,
// so such a folder cannot be told apart from one the user added files to: it is refused.
constexpr const char* kMarkerHeader =
    "etasim output; the entries etasim wrote here (f file, d folder):";

/// Relative path ('/'-separated) -> 'f' or 'd'.
using Listing = std::map<std::string, char>;

char TypeOf(const fs::path& p) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(p, ec);
  return fs::is_directory(st) ? 'd' : fs::is_regular_file(st) ? 'f' : '?';
}

// Every entry below `dir` but the marker, parents before children. Symlinks are listed as
// entries ('?'), never followed.
std::vector<std::pair<std::string, char>> Entries(const fs::path& dir) {
  std::vector<std::pair<std::string, char>> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const std::string rel = it->path().lexically_relative(dir).generic_string();
    if (rel != kMarker) out.emplace_back(rel, TypeOf(it->path()));
  }
  return out;
}

bool WriteMarker(const fs::path& dir, const Listing& listing) {
  std::ofstream out(dir / kMarker, std::ios::binary | std::ios::trunc);
  out << kMarkerHeader << "\n";
  for (const auto& [rel, type] : listing) out << type << ' ' << rel << "\n";
  return bool(out.flush());
}

std::optional<Listing> ReadMarker(const fs::path& dir) {
  std::ifstream in(dir / kMarker, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line != kMarkerHeader) return std::nullopt;
  Listing listing;
  while (std::getline(in, line))
    if (line.size() > 2 && (line[0] == 'f' || line[0] == 'd') && line[1] == ' ')
      listing[line.substr(2)] = line[0];
  return listing;
}

bool HasMarker(const fs::path& dir) {
  return TypeOf(dir / kMarker) == 'f';
}

// Removes from `dir` the entries `listing` names with the type it names, children first, each
// on its own (a folder only once empty), then the marker and `dir` if nothing else is left.
// Walking the real tree rather than the list means a listed name never reaches outside `dir`
// (no `..`, no symlink followed). Returns whether `dir` is gone.
bool RemoveListed(const fs::path& dir, const Listing& listing) {
  auto entries = Entries(dir);
  std::error_code ec;
  for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
    const auto found = listing.find(it->first);
    if (found != listing.end() && found->second == it->second) fs::remove(dir / it->first, ec);
  }
  fs::remove(dir / kMarker, ec);
  return fs::remove(dir, ec) && !ec;
}

// Absent or an empty folder: nullopt (the staging folder is renamed onto it). An earlier etasim
// output holding only what etasim wrote: its listing. Anything else: InputError.
std::optional<Listing> CheckReplaceable(const fs::path& p, const std::string& name,
                                        const std::string& option) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(p, ec);
  if (!fs::exists(st)) return std::nullopt;
  // The path was resolved, so a symlink left here points nowhere.
  if (fs::is_symlink(st))
    ThrowInputError(option, 0, "",
                    name + " is a symlink to nothing (refusing to write through it)");
  if (!fs::is_directory(st)) ThrowInputError(option, 0, "", name + " exists and is not a folder");
  if (fs::is_empty(p, ec)) return std::nullopt;
  if (!HasMarker(p))
    ThrowInputError(option, 0, "",
                    name + " is not empty and not an etasim output (refusing to overwrite)");
  const std::optional<Listing> listing = ReadMarker(p);
  if (!listing)
    ThrowInputError(option, 0, "",
                    name +
                        " is an output of an older etasim that did not record its files "
                        "(refusing to overwrite; delete it or choose another folder)");
  for (const auto& [rel, type] : Entries(p)) {
    const auto found = listing->find(rel);
    if (found == listing->end() || found->second != type)
      ThrowInputError(option, 0, "",
                      name + " holds '" + rel + "', which etasim did not write " +
                          "(refusing to overwrite; move it away or choose another folder)");
  }
  return listing;
}

// Names in `folder`, read before any of them is removed or renamed.
std::vector<fs::path> Children(const fs::path& folder) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator();
       it.increment(ec))
    out.push_back(it->path());
  return out;
}

// Temporaries of `final` left by runs that are gone (sim/output/temporary_paths.h). Only folders
// that carry the marker are touched: a staging folder is removed whole (it holds only what a run
// staged); an earlier output moved aside is put back when nothing took its place, else cleared
// of what etasim wrote in it.
void RemoveStaleFolders(const fs::path& final) {
  std::error_code ec;
  for (const fs::path& child : Children(final.parent_path())) {
    const std::string name = child.filename().string();
    if (TypeOf(child) != 'd' || !HasMarker(child)) continue;
    if (IsStaleTemporary(name, final, "partial")) {
      fs::remove_all(child, ec);
    } else if (IsStaleTemporary(name, final, "old")) {
      if (!fs::exists(fs::symlink_status(final, ec)))
        fs::rename(child, final, ec);
      else if (const auto listing = ReadMarker(child))
        RemoveListed(child, *listing);
    }
  }
}

// Writes `final` through a temporary beside it (same extension, so writers that pick a format
// by extension still work); the temporary is gone on every exit path.
void ReplaceFile(const fs::path& final, const std::function<void(const std::string&)>& write) {
  const std::string tmp = TemporaryName(final, "tmp").string() + final.extension().string();
  const std::string partial = tmp + ".partial";
  const SignalCleanup tmp_cleanup(tmp), partial_cleanup(partial);
  try {
    write(tmp);
    std::error_code ec;
    fs::rename(tmp, final, ec);
    if (ec)
      throw std::runtime_error("cannot move " + tmp + " to " + final.string() + ": " +
                               ec.message());
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    fs::remove(partial, ec);
    throw;
  }
}

std::function<void(const std::string&)> ContentWriter(const std::string& content) {
  return [&content](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << content;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp);
  };
}

}  // namespace

OutputDir::OutputDir(const std::string& path, const std::string& option)
    : option_(option), user_(path) {
  const fs::path p = ResolveOutputPath(path, option);
  final_ = p.string();
  std::error_code ec;
  const fs::path parent = p.parent_path();
  fs::create_directories(parent, ec);
  if (ec)
    ThrowInputError(option, 0, "", "cannot create '" + parent.string() + "': " + ec.message());
  RemoveStaleFolders(p);
  CheckReplaceable(p, DescribeOutputPath(path, p), option);
  staging_ = TemporaryName(p, "partial").string();
  if (!fs::create_directory(staging_, ec))
    ThrowInputError(
        option, 0, "",
        "cannot create '" + staging_ + "': " + (ec ? ec.message() : "it is in the way"));
  cleanup_ = std::make_unique<SignalCleanup>(staging_);
  if (!WriteMarker(staging_, {})) {
    fs::remove_all(staging_, ec);
    ThrowInputError(option, 0, "", "cannot write in '" + staging_ + "'");
  }
}

OutputDir::~OutputDir() {
  if (!committed_ && !staging_.empty()) {
    std::error_code ec;
    fs::remove_all(staging_, ec);  // made by this run, holds only what it staged
  }
}

std::string OutputDir::Path(const std::string& relative) const {
  const fs::path p = fs::path(staging_) / relative;
  fs::create_directories(p.parent_path());
  return p.string();
}

void OutputDir::Commit() {
  Listing written;
  for (const auto& [rel, type] : Entries(staging_))
    if (type != '?') written[rel] = type;
  if (!WriteMarker(staging_, written))
    throw std::runtime_error("cannot write " + staging_ + "/" + kMarker);
  const fs::path fin(final_);
  // Checked again: the user may have put something into the output during the run.
  const std::optional<Listing> earlier =
      CheckReplaceable(fin, DescribeOutputPath(user_, fin), option_);
  std::error_code ec;
  if (!earlier) {
    fs::rename(staging_, fin, ec);  // onto nothing or an empty folder
    if (ec)
      throw std::runtime_error("cannot move " + staging_ + " to " + final_ + ": " + ec.message());
    committed_ = true;
    return;
  }
  // The earlier output steps aside (one rename), the new one takes its place (another), and only
  // then is the earlier one cleared of what etasim wrote: at no point is neither on disk.
  const fs::path aside = TemporaryName(fin, "old");
  fs::rename(fin, aside, ec);
  if (ec)
    throw std::runtime_error("cannot move " + final_ + " to " + aside.string() + ": " +
                             ec.message());
  fs::rename(staging_, fin, ec);
  if (ec) {
    std::error_code back;
    fs::rename(aside, fin, back);
    throw std::runtime_error("cannot move " + staging_ + " to " + final_ + ": " + ec.message());
  }
  committed_ = true;
  if (!RemoveListed(aside, *earlier))
    std::fprintf(stderr, "etasim: kept entries etasim did not write of the earlier output in %s\n",
                 aside.c_str());
}

OutputFile::OutputFile(const std::string& path, const std::string& option) {
  const fs::path p = ResolveOutputPath(path, option);
  const std::string name = DescribeOutputPath(path, p);
  const fs::path spelled(path);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(p, ec);
  if (!spelled.has_filename() || spelled.filename() == "." || spelled.filename() == ".." ||
      fs::is_directory(st))
    ThrowInputError(option, 0, "", name + " is a folder; a file name is needed");
  if (fs::is_symlink(st))
    ThrowInputError(option, 0, "",
                    name + " is a symlink to nothing (refusing to write through it)");
  if (fs::exists(st) && !fs::is_regular_file(st))
    ThrowInputError(option, 0, "", name + " exists and is not a regular file");
  const fs::path parent = p.parent_path();
  const fs::file_status ps = fs::status(parent, ec);
  // A file goes into a folder that is there: creating folders for it would leave them behind
  // when the run fails (and `scene export default /missing/dir/x.glb` once ended in exit 1).
  if (!fs::exists(ps))
    ThrowInputError(option, 0, "", name + ": the folder '" + parent.string() + "' does not exist");
  if (!fs::is_directory(ps))
    ThrowInputError(option, 0, "", name + ": '" + parent.string() + "' is not a folder");
  if (fs::is_directory(ps) && ::access(parent.c_str(), W_OK) != 0)
    ThrowInputError(option, 0, "",
                    name + ": cannot write in '" + parent.string() + "': " + std::strerror(errno));
  // Temporaries of this file left by runs that are gone; regular files only.
  for (const fs::path& child : Children(parent))
    if (TypeOf(child) == 'f' && IsStaleTemporary(child.filename().string(), p, "tmp"))
      fs::remove(child, ec);
  final_ = p.string();
}

void OutputFile::Replace(const std::function<void(const std::string&)>& write) const {
  ReplaceFile(final_, write);
}

void OutputFile::Write(const std::string& content) const {
  Replace(ContentWriter(content));
}

void WriteFileAtomic(const std::string& path, const std::string& content) {
  ReplaceFile(path, ContentWriter(content));
}

}  // namespace etasim
