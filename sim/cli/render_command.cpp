#include "sim/cli/render_command.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "detectors/stereo_rectifier.h"
#include "scenes/run_limits.h"
#include "scenes/scenario_loader.h"
#include "sensors/tum_dataset.h"
#include "sim/cli/cli_checks.h"
#include "sim/cli/progress.h"
#include "sim/engine/device_rig.h"
#include "sim/output/output_dir.h"
#include "sim/report/image_previews.h"
#include "sim/report/pcd_export.h"
#include "sim/version.h"
#include "trials/walker_profile.h"

namespace etasim {
namespace {

struct RenderArgs {
  std::string scenario;
  int frames = 10;
  int64_t seed = -1;
  bool walk = false;
  double start = 0.0;
  std::string out;
  int jobs = 0;
  bool no_pcd = false;
  bool quiet = false;
};

void Render(const RenderArgs& a) {
  Scenario s =
      a.scenario.empty() || a.scenario == "default" ? DefaultScenario() : LoadScenario(a.scenario);
  if (a.seed >= 0) s.seed = uint64_t(a.seed);
  const DeviceRig rig = MakeDeviceRig(s);
  const WalkerProfile profile = LoadWalkerProfile(s.walker.profile, s.file);
  auto scene = std::make_shared<Scene>(BuildScene(s));
  OutputDir out(a.out);  // validated before any work, removed again if anything fails

  std::unique_ptr<tbb::global_control> threads;
  if (a.jobs > 0)
    threads =
        std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, a.jobs);
  auto geometry = std::make_shared<SceneGeometry>(scene);
  const std::unique_ptr<Sensor> sensor = MakeSensor(rig.sensor, s.seed);
  const StraightWalk body(s, *scene, profile.preferred_speed, a.walk);
  TumWriter writer(out.Path(""), {});
  tbb::enumerable_thread_specific<std::unique_ptr<RayCaster>> casters;
  Progress progress("render", size_t(a.frames), a.quiet);
  // Five previews spread over the run (all frames when there are fewer).
  std::set<int> previews;
  for (int i = 0; i < 5; ++i)
    previews.insert(a.frames <= 5 ? std::min(i, a.frames - 1)
                                  : int(std::lround(i * (a.frames - 1) / 4.0)));

  // Frames are independent (noise is keyed by frame index), so they render in parallel, each
  // thread with its own top-level scene over the shared BVHs.
  tbb::parallel_for(0, a.frames, [&](int k) {
    auto& caster = casters.local();
    if (!caster) caster = std::make_unique<RayCaster>(geometry);
    const double t = a.start + k / rig.rate;
    caster->SetTime(t);
    const Frame f =
        sensor->Capture(*caster, body.Camera(rig.mount, t), body.X_WB(t), t, uint64_t(k));
    writer.Write(f);
    const bool has_depth = !f.observed.depth.empty();  // a stereo pair has none: no cloud either
    if (!a.no_pcd && has_depth)
      WriteFramePcd(f.observed, out.Path("cloud/" + TumWriter::Stamp(t) + ".pcd"));
    if (previews.count(k)) {
      char name[64];
      std::snprintf(name, sizeof name, "%04d", k);
      auto preview = [&](const char* what) {
        return out.Path(std::string("preview/") + what + "_" + name + ".png");
      };
      if (has_depth) {
        cv::imwrite(preview("overview"), Overview(f, MinRange(rig.sensor), MaxRange(rig.sensor)));
        cv::imwrite(preview("depth"),
                    ColorizeDepth(f.observed.depth, MinRange(rig.sensor), MaxRange(rig.sensor)));
      }
      if (!f.observed.left.empty()) {
        cv::imwrite(preview("left"), f.observed.left);
        cv::imwrite(preview("right"), f.observed.right);
        // Coloured over the disparities of the model's depth range (far = blue .. near = red).
        const double fb = IntrinsicsOf(rig.sensor).fx * f.observed.stereo_baseline;
        cv::imwrite(
            preview("disparity_truth"),
            ColorizeDepth(f.truth.disparity, fb / MaxRange(rig.sensor), fb / MinRange(rig.sensor)));
      }
      cv::imwrite(preview("labels"), ColorizeClasses(f.truth.cls));
    }
    progress.Advance();
  });
  writer.Finish(*scene);
  // A raw pair comes with the device's calibration, as a real rig's recordings do: what
  // `etasim detect` replaying the folder rectifies with (the same maps as the live run).
  if (const auto rectifier = DeviceRectifier(rig.sensor))
    SaveStereoCalibration(rectifier->calibration(), out.Path("stereo_calibration.yml"));

  nlohmann::json meta = {
      {"etasim_version", kEtasimVersion},
      {"scenario", s.name},
      {"scenario_file", s.file},
      {"scenario_sha256", s.sha256},
      {"seed", s.seed},
      {"frames", a.frames},
      {"rate_hz", rig.rate},
      {"walk", a.walk},
      {"walker_speed_mps", a.walk ? profile.preferred_speed : 0.0},
      {"sensor", DescribeSensor(rig.sensor)},
  };
  meta["sensor"].update({{"mount", s.device.sensor.mount},
                         {"height_m", rig.mount.height},
                         {"pitch_rad", rig.mount.pitch},
                         {"depth_png_scale", 5000}});
  if (ChannelsOf(rig.sensor).stereo) meta["sensor"]["disparity_png_scale"] = 256;
  WriteFileAtomic(out.Path("metadata.json"), meta.dump(2) + "\n");
  out.Commit();
  if (!a.quiet)
    std::fprintf(stderr, "render: %d frames of '%s' written to %s\n", a.frames, s.name.c_str(),
                 out.final_path().c_str());
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render",
                                     "Render the device's frames with ground truth as a TUM RGB-D "
                                     "folder (a stereo device: left/, right/, disparity_truth/)");
  cmd->add_option("scenario", args->scenario,
                  "Scenario YAML (default or 'default': the built-in default scenario)");
  cmd->add_option("--frames,-n", args->frames, "Number of frames, at the device rate")
      ->check(FiniteRange(1, kMaxRenderFrames));
  cmd->add_option("--seed", args->seed, "Seed for all noise (default: the scenario's)")
      ->check(FiniteRange(int64_t(0), int64_t(1) << 53));
  cmd->add_flag("--walk", args->walk,
                "Walk from walker.start towards walker.goal at the profile's speed");
  cmd->add_option("--start", args->start, "Time of the first frame, s")
      ->check(FiniteRange(0.0, 1e6));
  cmd->add_option("--out,-o", args->out, "Output folder (replaced atomically)")->required();
  cmd->add_option("--jobs,-j", args->jobs, "Threads (default: all cores)")
      ->check(FiniteRange(1, 1024));
  cmd->add_flag("--no-pcd", args->no_pcd, "Do not write PCD clouds");
  cmd->add_flag("--quiet,-q", args->quiet, "No progress output");
  cmd->callback([args] { Render(*args); });
}

}  // namespace etasim
