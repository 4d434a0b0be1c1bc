#include "sim/engine/frame_source.h"

#include <tbb/enumerable_thread_specific.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "detectors/stereo_rectifier.h"
#include "scenes/input_error.h"
#include "scenes/scenario_loader.h"
#include "sensors/tum_dataset.h"
#include "sim/engine/device_rig.h"
#include "trials/walker_profile.h"

namespace etasim {
namespace {

namespace fs = std::filesystem;

// --calib rectifies raw stereo pairs: with a source that has none it would be ignored.
void CheckCalibUse(const std::string& calib, bool raw_stereo, std::string_view what) {
  if (!raw_stereo)
    ThrowInputError("--calib", 0, "",
                    "'" + calib + "': the " + std::string(what) +
                        " has no raw stereo pair to rectify (allowed: a stereo device or folder "
                        "with raw: true)");
}

class ScenarioSource final : public FrameSource {
 public:
  ScenarioSource(Scenario s, const FrameSourceOptions& o) : s_(std::move(s)), o_(o) {
    if (o.seed) s_.seed = *o.seed;
    rig_ = MakeDeviceRig(s_);
    const WalkerProfile profile = LoadWalkerProfile(s_.walker.profile, s_.file);
    scene_ = std::make_shared<Scene>(BuildScene(s_));
    geometry_ = std::make_shared<SceneGeometry>(scene_);
    sensor_ = MakeSensor(rig_.sensor, s_.seed);
    body_ = std::make_unique<StraightWalk>(s_, *scene_, profile.preferred_speed, o.walk);
    // Device setup: a raw pair's calibration, once for every detector of the run.
    if (!o.calib.empty())
      CheckCalibUse(o.calib,
                    std::holds_alternative<StereoOptions>(rig_.sensor) &&
                        std::get<StereoOptions>(rig_.sensor).raw,
                    ModelName(rig_.sensor));
    rectifier_ = o.calib.empty() ? DeviceRectifier(rig_.sensor) : RectifierFromFile(o.calib);
  }
  size_t size() const override { return size_t(o_.frames); }
  SourceFrame Get(size_t k) const override {
    auto& caster = casters_.local();
    if (!caster) caster = std::make_unique<RayCaster>(geometry_);
    const double t = o_.start + double(k) / rig_.rate;
    caster->SetTime(t);
    Frame f = sensor_->Capture(*caster, body_->Camera(rig_.mount, t), body_->X_WB(t), t, k);
    if (o_.clean) {
      // An ideal depth camera: the true depth wherever the real one could measure at all.
      f.observed.depth = f.truth.depth.clone();
      for (float& z : cv::Mat_<float>(f.observed.depth))
        if (!(z >= MinRange(rig_.sensor) && z <= MaxRange(rig_.sensor)))
          z = std::numeric_limits<float>::quiet_NaN();
    }
    return {std::move(f.observed), std::move(f.truth)};
  }
  const Scene* scene() const override { return scene_.get(); }
  DeviceMounting mounting() const override {
    return {rig_.mount.height, ChannelsOf(rig_.sensor), std::string(ModelName(rig_.sensor)),
            rectifier_};
  }
  std::string description() const override { return s_.name + " (" + s_.file + ")"; }
  const Scenario* scenario() const override { return &s_; }

 private:
  Scenario s_;
  FrameSourceOptions o_;
  DeviceRig rig_;
  std::shared_ptr<Scene> scene_;
  std::shared_ptr<SceneGeometry> geometry_;
  std::unique_ptr<Sensor> sensor_;
  std::unique_ptr<StraightWalk> body_;
  std::shared_ptr<const StereoRectifier> rectifier_;
  mutable tbb::enumerable_thread_specific<std::unique_ptr<RayCaster>> casters_;
};

class TumSource final : public FrameSource {
 public:
  TumSource(const std::string& folder, const FrameSourceOptions& o)
      : folder_(folder), reader_(folder), o_(o) {
    // Intrinsics and mounting from an etasim metadata.json when there is one; else the Kinect
    // v1 defaults (the TUM benchmark's Kinects are close to them).
    std::ifstream meta(folder + "/metadata.json");
    if (meta) {
      try {
        const auto j = nlohmann::json::parse(meta);
        const auto& k = j.at("sensor").at("intrinsics");
        K_.width = k.at("width"), K_.height = k.at("height");
        K_.fx = k.at("fx"), K_.fy = k.at("fy"), K_.cx = k.at("cx"), K_.cy = k.at("cy");
        mount_.sensor_height = j.at("sensor").at("height_m");
        if (reader_.stereo()) {
          baseline_ = j.at("sensor").at("baseline_m");
          raw_ = j.at("sensor").at("options").value("raw", false);
        }
      } catch (const std::exception& e) {
        ThrowInputError(folder + "/metadata.json", 0, "sensor",
                        std::string("unreadable: ") + e.what());
      }
      CheckTumMetadata(K_, mount_.sensor_height, folder + "/metadata.json");
    } else if (reader_.stereo()) {
      ThrowInputError(folder + "/metadata.json", 0, "",
                      "no such file (a stereo folder needs its intrinsics and sensor.baseline_m)");
    }

    if (!o.calib.empty()) CheckCalibUse(o.calib, reader_.stereo() && raw_, "folder");
    if (reader_.stereo()) {
      // Only stereo detectors apply; a raw pair is rectified by --calib or the device's own
      // calibration, which `etasim render` writes beside the images.
      mount_.channels = SensorChannels{.stereo = true};
      mount_.sensor_model = StereoOptions::kModel;
      const std::string own = folder + "/stereo_calibration.yml";
      if (!o.calib.empty())
        mount_.stereo_rectifier = RectifierFromFile(o.calib);
      else if (raw_ && fs::exists(own))
        mount_.stereo_rectifier = RectifierFromFile(own);
      else if (raw_)
        ThrowInputError(own, 0, "",
                        "no such file (the folder's pairs are raw: rectifying them needs a "
                        "calibration; allowed: this file, or --calib FILE)");
    }
    std::ifstream inst(folder + "/instances.json");
    if (inst && reader_.has_truth()) {
      try {
        for (const auto& i : nlohmann::json::parse(inst)) {
          const auto cls = ClassFromName(i.at("class").get<std::string>());
          scene_.instances.push_back(
              {cls.value_or(SemanticClass::kObstacle), i.at("name"), i.at("moving")});
        }
        has_scene_ = true;
      } catch (const std::exception& e) {
        ThrowInputError(folder + "/instances.json", 0, "", std::string("unreadable: ") + e.what());
      }
    }
  }
  size_t size() const override { return std::min(reader_.size(), size_t(o_.frames)); }
  SourceFrame Get(size_t k) const override {
    TumFrame f = reader_.Read(k, K_);
    f.observed.stereo_baseline = baseline_;
    f.observed.stereo_raw = raw_;
    SourceFrame out{std::move(f.observed), std::nullopt};
    if (f.has_truth && has_scene_) {
      if (o_.clean) out.observed.depth = f.truth.depth.clone();
      out.truth = std::move(f.truth);
    }
    return out;
  }
  const Scene* scene() const override { return has_scene_ ? &scene_ : nullptr; }
  DeviceMounting mounting() const override { return mount_; }
  std::string description() const override { return "TUM folder " + folder_; }

 private:
  std::string folder_;
  TumReader reader_;
  FrameSourceOptions o_;
  PinholeIntrinsics K_;
  DeviceMounting mount_;
  double baseline_ = 0.0;  ///< m, a stereo folder's (metadata.json)
  bool raw_ = false;       ///< its pairs are raw
  Scene scene_;
  bool has_scene_ = false;
};

}  // namespace

std::unique_ptr<FrameSource> OpenScenarioSource(Scenario scenario, const FrameSourceOptions& o) {
  return std::make_unique<ScenarioSource>(std::move(scenario), o);
}

std::unique_ptr<FrameSource> OpenFrameSource(const std::string& input,
                                             const FrameSourceOptions& o) {
  std::error_code ec;
  if (fs::is_directory(input, ec)) return std::make_unique<TumSource>(input, o);
  return std::make_unique<ScenarioSource>(
      input.empty() || input == "default" ? DefaultScenario() : LoadScenario(input), o);
}

}  // namespace etasim
