#include "sensors/tum_dataset.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "scenes/input_error.h"

namespace etasim {
namespace fs = std::filesystem;
namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();

void WritePng(const std::string& path, const cv::Mat& img) {
  fs::create_directories(fs::path(path).parent_path());
  if (!cv::imwrite(path, img, {cv::IMWRITE_PNG_COMPRESSION, 3})) throw std::runtime_error("cannot write " + path);
}

cv::Mat TumDepth(const cv::Mat& depth) {
  cv::Mat out(depth.size(), CV_16U);
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const float z = depth.at<float>(v, u);
      out.at<uint16_t>(v, u) = std::isfinite(z) && z > 0 && z * 5000.0f < 65535.0f ? uint16_t(std::lround(z * 5000.0f)) : 0;
    }
  return out;
}

cv::Mat FromTumDepth(const cv::Mat& raw) {
  cv::Mat out(raw.size(), CV_32F);
  for (int v = 0; v < raw.rows; ++v)
    for (int u = 0; u < raw.cols; ++u) {
      const uint16_t d = raw.at<uint16_t>(v, u);
      out.at<float>(v, u) = d ? d / 5000.0f : kNaN;
    }
  return out;
}

std::vector<std::vector<std::string>> ReadTable(const std::string& path, size_t min_fields, bool required) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  if (!in) {
    if (required) ThrowInputError(path, 0, "", "no such file (not a TUM RGB-D folder)");
    return rows;
  }
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::vector<std::string> f;
    for (std::string x; s >> x;) f.push_back(x);
    if (f.size() < min_fields)
      ThrowInputError(path, n, "", "'" + line + "' has " + std::to_string(f.size()) + " fields (need " + std::to_string(min_fields) + ")");
    rows.push_back(f);
  }
  return rows;
}

double ToDouble(const std::string& s, const std::string& file) {
  try {
    size_t k = 0;
    const double v = std::stod(s, &k);
    if (k == s.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  ThrowInputError(file, 0, "", "'" + s + "' is not a finite number");
}

template <class T>
const T* Nearest(const std::vector<std::pair<double, T>>& v, double t) {
  const T* best = nullptr;
  double dt = 1e300;
  for (const auto& [ts, x] : v)
    if (std::abs(ts - t) < dt) dt = std::abs(ts - t), best = &x;
  return best;
}

}  // namespace

TumWriter::TumWriter(std::string folder, TumWriteOptions options) : folder_(std::move(folder)), options_(options) {}

std::string TumWriter::Stamp(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6f", t);
  return b;
}

void TumWriter::Write(const Frame& f) {
  const std::string s = Stamp(f.observed.timestamp) + ".png";
  const std::string root = folder_ + "/";
  if (!f.observed.rgb.empty()) WritePng(root + "rgb/" + s, f.observed.rgb);
  WritePng(root + "depth/" + s, TumDepth(f.observed.depth));
  if (options_.ir && !f.observed.ir.empty()) WritePng(root + "ir/" + s, f.observed.ir);
  if (options_.player && !f.observed.player.empty()) WritePng(root + "player/" + s, f.observed.player);
  if (options_.truth) {
    WritePng(root + "truth/depth/" + s, TumDepth(f.truth.depth));
    WritePng(root + "truth/class/" + s, f.truth.cls);
    WritePng(root + "truth/instance/" + s, f.truth.instance);
    cv::Mat n16(f.truth.normal.size(), CV_16UC3);
    for (int v = 0; v < n16.rows; ++v)
      for (int u = 0; u < n16.cols; ++u) {
        const cv::Vec3f n = f.truth.normal.at<cv::Vec3f>(v, u);
        cv::Vec3w o(0, 0, 0);
        if (std::isfinite(n[0]))  // (n + 1) / 2 in 16 bits, BGR order holds (z, y, x)
          for (int k = 0; k < 3; ++k) o[2 - k] = uint16_t(std::lround((n[k] + 1) * 0.5 * 65535));
        n16.at<cv::Vec3w>(v, u) = o;
      }
    WritePng(root + "truth/normal/" + s, n16);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  rows_[f.observed.index] = {f.observed.timestamp, f.truth.X_WC, f.observed.accel};
}

void TumWriter::Finish(const Scene& scene) {
  std::ofstream rgb(folder_ + "/rgb.txt"), depth(folder_ + "/depth.txt"), gt(folder_ + "/groundtruth.txt"),
      acc(folder_ + "/accelerometer.txt");
  rgb << "# color images\n# file: etasim\n# timestamp filename\n";
  depth << "# depth maps\n# file: etasim\n# timestamp filename\n";
  gt << "# ground truth trajectory (camera in world, DESIGN.md frames)\n# file: etasim\n# timestamp tx ty tz qx qy qz qw\n";
  acc << "# accelerometer data (m/s^2, camera frame: gravity minus acceleration)\n# file: etasim\n# timestamp ax ay az\n";
  char line[256];
  for (const auto& [index, r] : rows_) {
    const std::string s = Stamp(r.t);
    rgb << s << " rgb/" << s << ".png\n";
    depth << s << " depth/" << s << ".png\n";
    const Eigen::Quaterniond q(r.X_WC.linear());
    const Eigen::Vector3d p = r.X_WC.translation();
    std::snprintf(line, sizeof line, "%s %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n", s.c_str(), p.x(), p.y(), p.z(), q.x(), q.y(),
                  q.z(), q.w());
    gt << line;
    std::snprintf(line, sizeof line, "%s %.6f %.6f %.6f\n", s.c_str(), r.accel.x(), r.accel.y(), r.accel.z());
    acc << line;
  }
  nlohmann::json classes = nlohmann::json::object();
  for (int c = 0; c < kSemanticClassCount; ++c) {
    const auto cls = static_cast<SemanticClass>(c);
    const auto col = ClassColor(cls);
    classes[std::to_string(c)] = {{"name", ClassName(cls)}, {"color_rgb", {col[0], col[1], col[2]}},
                                  {"obstacle", IsObstacle(cls)}};
  }
  std::ofstream(folder_ + "/classes.json") << classes.dump(2) << "\n";
  nlohmann::json inst = nlohmann::json::array();
  for (size_t i = 0; i < scene.instances.size(); ++i)
    inst.push_back({{"id", i}, {"class", ClassName(scene.instances[i].cls)}, {"name", scene.instances[i].name},
                    {"moving", scene.instances[i].moving}});
  std::ofstream(folder_ + "/instances.json") << inst.dump(2) << "\n";
}

TumReader::TumReader(const std::string& folder) : folder_(folder) {
  for (const auto& r : ReadTable(folder + "/depth.txt", 2, true)) depth_.push_back({ToDouble(r[0], folder + "/depth.txt"), r[1]});
  if (depth_.empty()) ThrowInputError(folder + "/depth.txt", 0, "", "lists no depth images");
  for (const auto& r : ReadTable(folder + "/rgb.txt", 2, false)) rgb_.push_back({ToDouble(r[0], folder + "/rgb.txt"), r[1]});
  for (const auto& r : ReadTable(folder + "/accelerometer.txt", 4, false))
    accel_.push_back({ToDouble(r[0], folder), {ToDouble(r[1], folder), ToDouble(r[2], folder), ToDouble(r[3], folder)}});
  for (const auto& r : ReadTable(folder + "/groundtruth.txt", 8, false)) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(ToDouble(r[1], folder), ToDouble(r[2], folder), ToDouble(r[3], folder));
    X.linear() = Eigen::Quaterniond(ToDouble(r[7], folder), ToDouble(r[4], folder), ToDouble(r[5], folder), ToDouble(r[6], folder))
                     .normalized()
                     .toRotationMatrix();
    poses_.push_back({ToDouble(r[0], folder), X});
  }
}

bool TumReader::has_truth() const { return fs::is_directory(folder_ + "/truth/class"); }

TumFrame TumReader::Read(size_t i, const PinholeIntrinsics& K) const {
  TumFrame out;
  const Entry& e = depth_.at(i);
  const std::string path = folder_ + "/" + e.file;
  cv::Mat raw = cv::imread(path, cv::IMREAD_ANYDEPTH);
  if (raw.empty() || raw.type() != CV_16U) ThrowInputError(path, 0, "", "not a 16-bit depth PNG");
  SensorFrame& s = out.observed;
  s.index = i;
  s.timestamp = e.t;
  s.intrinsics = K;
  s.intrinsics.width = raw.cols, s.intrinsics.height = raw.rows;
  s.depth = FromTumDepth(raw);
  const Entry* best = nullptr;
  for (const auto& r : rgb_)
    if (!best || std::abs(r.t - e.t) < std::abs(best->t - e.t)) best = &r;
  if (best) s.rgb = cv::imread(folder_ + "/" + best->file, cv::IMREAD_COLOR);
  if (const auto* a = Nearest(accel_, e.t)) s.accel = *a;
  const std::string stamp = fs::path(e.file).filename().string();
  if (fs::exists(folder_ + "/player/" + stamp)) s.player = cv::imread(folder_ + "/player/" + stamp, cv::IMREAD_UNCHANGED);
  if (has_truth()) {
    out.has_truth = true;
    out.truth.depth = FromTumDepth(cv::imread(folder_ + "/truth/depth/" + stamp, cv::IMREAD_ANYDEPTH));
    out.truth.cls = cv::imread(folder_ + "/truth/class/" + stamp, cv::IMREAD_UNCHANGED);
    out.truth.instance = cv::imread(folder_ + "/truth/instance/" + stamp, cv::IMREAD_UNCHANGED);
    if (const auto* X = Nearest(poses_, e.t)) out.truth.X_WC = *X;
  }
  return out;
}

}  // namespace etasim
