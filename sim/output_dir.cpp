#include "sim/output_dir.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "scenes/input_error.h"

namespace etasim {
namespace fs = std::filesystem;
namespace {
constexpr const char* kMarker = ".etasim-output";
}

OutputDir::OutputDir(std::string path) : final_(std::move(path)) {
  if (final_.empty()) ThrowInputError("", 0, "--out", "empty output folder name");
  std::error_code ec;
  const fs::path p(final_);
  if (fs::exists(p, ec)) {
    if (!fs::is_directory(p, ec)) ThrowInputError("", 0, "--out", "'" + final_ + "' exists and is not a folder");
    if (!fs::is_empty(p, ec) && !fs::exists(p / kMarker, ec))
      ThrowInputError("", 0, "--out", "'" + final_ + "' is not empty and not an etasim output (refusing to overwrite)");
  }
  const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) ThrowInputError("", 0, "--out", "cannot create '" + parent.string() + "': " + ec.message());
  std::string hidden = ".";  // built by appending: GCC 12 warns (-Wrestrict) on "." + string&&
  hidden.append(p.filename().string()).append(".partial-").append(std::to_string(::getpid()));
  staging_ = (parent / hidden).string();
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) ThrowInputError("", 0, "--out", "cannot create '" + staging_ + "': " + ec.message());
  std::ofstream(fs::path(staging_) / kMarker) << "etasim\n";
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

std::string OutputDir::Path(const std::string& relative) const {
  const fs::path p = fs::path(staging_) / relative;
  fs::create_directories(p.parent_path());
  return p.string();
}

void OutputDir::Commit() {
  std::error_code ec;
  if (fs::exists(final_, ec)) fs::remove_all(final_, ec);
  fs::rename(staging_, final_, ec);
  if (ec) throw std::runtime_error("cannot move " + staging_ + " to " + final_ + ": " + ec.message());
  committed_ = true;
}

void WriteFileAtomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << content;
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

}  // namespace etasim
