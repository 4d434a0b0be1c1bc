#include "sensors/tum_dataset.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "scenes/input_error.h"
#include "sensors/image_file.h"

namespace etasim {
namespace fs = std::filesystem;
namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();

void WritePng(const std::string& path, const cv::Mat& img) {
  fs::create_directories(fs::path(path).parent_path());
  if (!cv::imwrite(path, img, {cv::IMWRITE_PNG_COMPRESSION, 3}))
    throw std::runtime_error("cannot write " + path);
}

cv::Mat TumDepth(const cv::Mat& depth) {
  cv::Mat out(depth.size(), CV_16U);
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const float z = depth.at<float>(v, u);
      out.at<uint16_t>(v, u) = std::isfinite(z) && z > 0 && z * 5000.0f < 65535.0f
                                   ? uint16_t(std::lround(z * 5000.0f))
                                   : 0;
    }
  return out;
}

// KITTI stereo benchmark disparity PNG (Geiger et al. 2012): uint16 = disparity * 256, 0 = none.
cv::Mat KittiDisparity(const cv::Mat& disparity) {
  cv::Mat out(disparity.size(), CV_16U);
  for (int v = 0; v < disparity.rows; ++v)
    for (int u = 0; u < disparity.cols; ++u) {
      const float d = disparity.at<float>(v, u);
      out.at<uint16_t>(v, u) =
          std::isfinite(d) && d > 0 ? uint16_t(std::lround(std::min(d * 256.0f, 65535.0f))) : 0;
    }
  return out;
}

// A 16-bit PNG of value x scale, 0 = none, as CV_32F with NaN = none: TUM depth (x 5000, m) and
// KITTI disparity (x 256, px).
cv::Mat FromScaledPng(const cv::Mat& raw, float scale) {
  cv::Mat out(raw.size(), CV_32F);
  for (int v = 0; v < raw.rows; ++v)
    for (int u = 0; u < raw.cols; ++u) {
      const uint16_t d = raw.at<uint16_t>(v, u);
      out.at<float>(v, u) = d ? d / scale : kNaN;
    }
  return out;
}

cv::Mat FromTumDepth(const cv::Mat& raw) {
  return FromScaledPng(raw, 5000.0f);
}

std::vector<std::vector<std::string>> ReadTable(const std::string& path, size_t min_fields,
                                                bool required) {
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
      ThrowInputError(path, n, "",
                      "'" + line + "' has " + std::to_string(f.size()) + " fields (need " +
                          std::to_string(min_fields) + ")");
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

// How people name an OpenCV image type: "16-bit 1-channel".
std::string TypeText(int type) {
  const int depth = CV_MAT_DEPTH(type);
  const char* bits = depth == CV_8U    ? "8-bit"
                     : depth == CV_16U ? "16-bit"
                     : depth == CV_16S ? "signed 16-bit"
                     : depth == CV_32F ? "32-bit float"
                                       : "other";
  return std::string(bits) + " " + std::to_string(CV_MAT_CN(type)) + "-channel";
}

// An image a frame lists, of exactly `type` and `size`; an InputError naming the file otherwise.
cv::Mat ReadImage(const std::string& path, int flags, int type, const cv::Size& size,
                  const char* what) {
  const cv::Mat img = ReadImageFile(path, flags, std::string("the frame's ") + what + " image");
  if (img.type() != type)
    ThrowInputError(
        path, 0, "",
        TypeText(img.type()) + " image (allowed: " + TypeText(type) + " " + what + " PNG)");
  if (img.size() != size)
    ThrowInputError(path, 0, "",
                    std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                        " pixels (allowed: " + std::to_string(size.width) + "x" +
                        std::to_string(size.height) +
                        ", the intrinsics' size: metadata.json's, else the Kinect's)");
  return img;
}

}  // namespace

TumWriter::TumWriter(std::string folder, TumWriteOptions options)
    : folder_(std::move(folder)), options_(options) {}

std::string TumWriter::Stamp(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6f", t);
  return b;
}

void TumWriter::Write(const Frame& f) {
  const std::string s = Stamp(f.observed.timestamp) + ".png";
  const std::string root = folder_ + "/";
  const bool depth = !f.observed.depth.empty(), stereo = !f.observed.left.empty();
  if (!f.observed.rgb.empty()) WritePng(root + "rgb/" + s, f.observed.rgb);
  if (depth) WritePng(root + "depth/" + s, TumDepth(f.observed.depth));
  if (stereo) {
    WritePng(root + "left/" + s, f.observed.left);
    WritePng(root + "right/" + s, f.observed.right);
  }
  if (options_.truth && !f.truth.disparity.empty())
    WritePng(root + "disparity_truth/" + s, KittiDisparity(f.truth.disparity));
  if (options_.ir && !f.observed.ir.empty()) WritePng(root + "ir/" + s, f.observed.ir);
  if (options_.player && !f.observed.player.empty())
    WritePng(root + "player/" + s, f.observed.player);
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
  rows_[f.observed.index] = {f.observed.timestamp,    f.truth.X_WC, f.observed.accel,     depth,
                             !f.observed.rgb.empty(), stereo,       f.observed.stereo_raw};
}

void TumWriter::Finish(const Scene& scene) {
  std::ofstream rgb(folder_ + "/rgb.txt"), depth(folder_ + "/depth.txt"),
      gt(folder_ + "/groundtruth.txt"), acc(folder_ + "/accelerometer.txt");
  std::ofstream left, right;  // opened by the first stereo frame
  rgb << "# color images\n# file: etasim\n# timestamp filename\n";
  depth << "# depth maps\n# file: etasim\n# timestamp filename\n";
  gt << "# ground truth trajectory (camera in world, frames of docs/ARCHITECTURE.md §2)\n# file: "
        "etasim\n# timestamp tx ty tz qx qy qz qw\n";
  acc << "# accelerometer data (m/s^2, camera frame: gravity minus acceleration)\n# file: "
         "etasim\n# timestamp ax ay az\n";
  char line[256];
  for (const auto& [index, r] : rows_) {
    const std::string s = Stamp(r.t);
    // rgb.txt lists every frame, as before: the Kinect's TUM folders name its RGB images there.
    if (r.rgb || !r.stereo) rgb << s << " rgb/" << s << ".png\n";
    if (r.depth) depth << s << " depth/" << s << ".png\n";
    if (r.stereo) {
      if (!left.is_open()) {
        left.open(folder_ + "/left.txt"), right.open(folder_ + "/right.txt");
        const char* kind = r.raw ? "raw, as the cameras took them" : "rectified";
        left << "# left grey images (" << kind << ")\n# file: etasim\n# timestamp filename\n";
        right << "# right grey images (" << kind << ")\n# file: etasim\n# timestamp filename\n";
      }
      left << s << " left/" << s << ".png\n";
      right << s << " right/" << s << ".png\n";
    }
    const Eigen::Quaterniond q(r.X_WC.linear());
    const Eigen::Vector3d p = r.X_WC.translation();
    std::snprintf(line, sizeof line, "%s %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n", s.c_str(), p.x(),
                  p.y(), p.z(), q.x(), q.y(), q.z(), q.w());
    gt << line;
    std::snprintf(line, sizeof line, "%s %.6f %.6f %.6f\n", s.c_str(), r.accel.x(), r.accel.y(),
                  r.accel.z());
    acc << line;
  }
  nlohmann::json classes = nlohmann::json::object();
  for (int c = 0; c < kSemanticClassCount; ++c) {
    const auto cls = static_cast<SemanticClass>(c);
    const auto col = ClassColor(cls);
    classes[std::to_string(c)] = {{"name", ClassName(cls)},
                                  {"color_rgb", {col[0], col[1], col[2]}},
                                  {"obstacle", IsObstacle(cls)}};
  }
  std::ofstream(folder_ + "/classes.json") << classes.dump(2) << "\n";
  nlohmann::json inst = nlohmann::json::array();
  for (size_t i = 0; i < scene.instances.size(); ++i)
    inst.push_back({{"id", i},
                    {"class", ClassName(scene.instances[i].cls)},
                    {"name", scene.instances[i].name},
                    {"moving", scene.instances[i].moving}});
  std::ofstream(folder_ + "/instances.json") << inst.dump(2) << "\n";
}

TumReader::TumReader(const std::string& folder) : folder_(folder) {
  // A stereo device's folder (TumWriter) lists its pairs in left.txt and right.txt and no depth
  // images (its depth.txt has only the header).
  for (const auto& r : ReadTable(folder + "/depth.txt", 2, !fs::exists(folder + "/left.txt")))
    depth_.push_back({ToDouble(r[0], folder + "/depth.txt"), r[1]});
  stereo_ = depth_.empty() && fs::exists(folder + "/left.txt");
  if (stereo_) {
    const std::string lt = folder + "/left.txt", rt = folder + "/right.txt";
    for (const auto& r : ReadTable(lt, 2, true)) depth_.push_back({ToDouble(r[0], lt), r[1]});
    for (const auto& r : ReadTable(rt, 2, true)) right_.push_back({ToDouble(r[0], rt), r[1]});
    if (depth_.empty()) ThrowInputError(lt, 0, "", "lists no left images");
    if (right_.size() != depth_.size())
      ThrowInputError(rt, 0, "",
                      "lists " + std::to_string(right_.size()) + " right images for " +
                          std::to_string(depth_.size()) + " left ones (allowed: one per pair)");
  }
  if (depth_.empty()) ThrowInputError(folder + "/depth.txt", 0, "", "lists no depth images");
  for (const auto& r : ReadTable(folder + "/rgb.txt", 2, false))
    rgb_.push_back({ToDouble(r[0], folder + "/rgb.txt"), r[1]});
  const std::string acc = folder + "/accelerometer.txt", gt = folder + "/groundtruth.txt";
  for (const auto& r : ReadTable(acc, 4, false))
    accel_.push_back(
        {ToDouble(r[0], acc), {ToDouble(r[1], acc), ToDouble(r[2], acc), ToDouble(r[3], acc)}});
  for (const auto& r : ReadTable(gt, 8, false)) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(ToDouble(r[1], gt), ToDouble(r[2], gt), ToDouble(r[3], gt));
    const Eigen::Quaterniond q(ToDouble(r[7], gt), ToDouble(r[4], gt), ToDouble(r[5], gt),
                               ToDouble(r[6], gt));
    // A zero quaternion would normalise to NaN and pass as a pose.
    if (!(q.norm() > 1e-9))
      ThrowInputError(gt, 0, "", "'" + r[0] + "': quaternion of length 0 (allowed: a rotation)");
    X.linear() = q.normalized().toRotationMatrix();
    poses_.push_back({ToDouble(r[0], gt), X});
  }
}

bool TumReader::has_truth() const {
  return fs::is_directory(folder_ + "/truth/class");
}

TumFrame TumReader::Read(size_t i, const PinholeIntrinsics& K) const {
  TumFrame out;
  const Entry& e = depth_.at(i);
  // Every image of the frame has the intrinsics' size (metadata.json's, else the Kinect's
  // 640x480) and its own type, checked before any pixel is read: the detectors index the
  // player mask and the truth by depth pixel.
  const cv::Size size(K.width, K.height);
  SensorFrame& s = out.observed;
  s.index = i;
  s.timestamp = e.t;
  s.intrinsics = K;
  if (stereo_) {
    s.left = ReadImage(folder_ + "/" + e.file, cv::IMREAD_UNCHANGED, CV_8UC1, size, "left");
    s.right =
        ReadImage(folder_ + "/" + right_.at(i).file, cv::IMREAD_UNCHANGED, CV_8UC1, size, "right");
  } else {
    s.depth = FromTumDepth(
        ReadImage(folder_ + "/" + e.file, cv::IMREAD_UNCHANGED, CV_16UC1, size, "depth"));
  }
  const Entry* best = nullptr;
  for (const auto& r : rgb_)
    if (!best || std::abs(r.t - e.t) < std::abs(best->t - e.t)) best = &r;
  if (best)
    s.rgb = ReadImage(folder_ + "/" + best->file, cv::IMREAD_COLOR, CV_8UC3, size, "colour");
  if (const auto* a = Nearest(accel_, e.t)) s.accel = *a;
  const std::string stamp = fs::path(e.file).filename().string();
  if (fs::exists(folder_ + "/player/" + stamp))
    s.player = ReadImage(folder_ + "/player/" + stamp, cv::IMREAD_UNCHANGED, CV_8UC1, size,
                         "player index");
  if (has_truth()) {
    out.has_truth = true;
    const std::string truth = folder_ + "/truth/";
    out.truth.depth = FromTumDepth(
        ReadImage(truth + "depth/" + stamp, cv::IMREAD_UNCHANGED, CV_16UC1, size, "true depth"));
    out.truth.cls =
        ReadImage(truth + "class/" + stamp, cv::IMREAD_UNCHANGED, CV_8UC1, size, "class");
    out.truth.instance =
        ReadImage(truth + "instance/" + stamp, cv::IMREAD_UNCHANGED, CV_16UC1, size, "instance");
    if (const auto* X = Nearest(poses_, e.t)) out.truth.X_WC = *X;
    const std::string disparity = folder_ + "/disparity_truth/" + stamp;
    if (stereo_ && fs::exists(disparity))
      out.truth.disparity = FromScaledPng(
          ReadImage(disparity, cv::IMREAD_UNCHANGED, CV_16UC1, size, "true disparity"), 256.0f);
  }
  return out;
}

void CheckTumMetadata(const PinholeIntrinsics& K, double sensor_height, const std::string& file) {
  auto need = [&](bool ok, const char* key, double v, const char* allowed) {
    if (!ok)
      ThrowInputError(file, 0, key,
                      "'" + FormatValue(v) + "' is out of range (allowed " + allowed + ")");
  };
  need(K.width >= 1 && K.width <= kMaxImageSide, "sensor.intrinsics.width", K.width, "1..16384 px");
  need(K.height >= 1 && K.height <= kMaxImageSide, "sensor.intrinsics.height", K.height,
       "1..16384 px");
  need(std::isfinite(K.fx) && K.fx > 0, "sensor.intrinsics.fx", K.fx, "> 0 px, finite");
  need(std::isfinite(K.fy) && K.fy > 0, "sensor.intrinsics.fy", K.fy, "> 0 px, finite");
  need(std::isfinite(K.cx) && K.cx >= -0.5 && K.cx <= K.width - 0.5, "sensor.intrinsics.cx", K.cx,
       "-0.5..width - 0.5 px");
  need(std::isfinite(K.cy) && K.cy >= -0.5 && K.cy <= K.height - 0.5, "sensor.intrinsics.cy", K.cy,
       "-0.5..height - 0.5 px");
  need(std::isfinite(sensor_height) && sensor_height > 0 && sensor_height <= 10, "sensor.height_m",
       sensor_height, "0..10 m, above 0");
}

}  // namespace etasim
