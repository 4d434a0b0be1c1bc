#include "sim/cli/bench_command.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "detectors/evaluation.h"
#include "detectors/fast_plane_extractor.h"
#include "detectors/organized_cloud.h"
#include "detectors/plane_segmentation.h"
#include "detectors/ransac_vlaminck.h"
#include "detectors/seed003_matcher.h"
#include "detectors/stereo_matcher.h"
#include "scenes/input_error.h"
#include "scenes/scenario_loader.h"
#include "sensors/isa_report.h"
#include "sensors/kinect_v1.h"
#include "sensors/player_mask.h"
#include "sensors/rgb_shader.h"
#include "sensors/stereo_camera.h"
#include "sim/cli/cli_checks.h"
#include "sim/engine/device_rig.h"
#include "sim/engine/trial_runner.h"
#include "sim/output/output_dir.h"
#include "sim/study/detector_bench.h"
#include "sim/study/interleaved_timer.h"
#include "sim/version.h"

namespace etasim {
namespace {

struct BenchArgs {
  std::string scenario;
  int reps = 20;
  bool json = false;
  std::string json_file;  ///< detect: write the JSON here
  bool qvga = false;      ///< render: the 320x240 mode
  double time = 5.0;
};

// Every figure says which code made it: the ISA path and Embree's native packet width.
void ReportIsa(nlohmann::json& out, bool json) {
  const IsaReport r = MakeIsaReport();
  out.update(nlohmann::json(r));
  if (!json) std::printf("%s\n", FormatIsaReport(r).c_str());
}

void BenchRender(const BenchArgs& a) {
  const Scenario s =
      a.scenario.empty() || a.scenario == "default" ? DefaultScenario() : LoadScenario(a.scenario);
  const DeviceRig rig = MakeDeviceRig(s);
  // The stages measured here are the Kinect model's (geometry pass, depth model, IR, RGB).
  const auto* kinect_in = std::get_if<KinectOptions>(&rig.sensor);
  if (!kinect_in)
    ThrowInputError(
        s.device.file, s.device.sensor.line, "device.sensor.model",
        "'" + s.device.sensor.model +
            "': bench render measures the kinect_v1 model's stages (allowed: kinect_v1)");
  const KinectOptions kinect =
      a.qvga ? kinect_in->Qvga() : *kinect_in;  // QVGA: the mode trials run in
  auto scene = std::make_shared<Scene>(BuildScene(s));
  nlohmann::json out;
  // One core: the figure the issue asks for, and comparable from machine to machine.
  tbb::task_arena arena(1);
  arena.execute([&] {
    const auto tb = std::chrono::steady_clock::now();
    auto geometry = std::make_shared<SceneGeometry>(scene, 1);
    const double build_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tb).count();
    RayCaster caster(geometry);
    const KinectV1 sensor(kinect, s.seed);
    const StraightWalk body(s, *scene, 1.0, false);
    caster.SetTime(a.time);
    const MountedCamera cam = body.Camera(rig.mount, a.time);
    const GeometryPassOptions gopt = sensor.geometry_options();

    std::vector<float> raw;
    const CameraRays& rays = sensor.rays();
    GeometryBuffer g;
    GeometryPassOptions bare = gopt, no_sun = gopt, ray_shadows = gopt;
    bare.shadows = GeometryPassOptions::Shadows::kNone;
    bare.sunlight = false;
    no_sun.sunlight = false;
    ray_shadows.shadows = GeometryPassOptions::Shadows::kRays;
    cv::Mat depth, ir, rgb, player;
    const CounterRng rng = sensor.StreamFor(0, "kinect_v1/depth");
    RunGeometryPass(caster, rays, cam.X_WC, gopt, g);
    Interleaved t;
    t.Add("raw_cast_ms", [&] { RunRawCast(caster, rays, cam.X_WC, gopt.projector_C, raw); });
    t.Add("full_model_ms", [&] {
      RunGeometryPass(caster, rays, cam.X_WC, gopt, g);
      ApplyKinectDepthModel(g, scene->materials, kinect, rng, depth);
    });
    t.Add("primary_only_ms", [&] { RunGeometryPass(caster, rays, cam.X_WC, bare, g); });
    // The same primary rays with the other packet width (RayCaster::Trace): 16-wide calls
    // against two 8-wide ones, whichever the path does not use by default.
    t.Add("primary_only_other_width_ms", [&] {
      caster.set_split_into_8(!caster.split_into_8());
      RunGeometryPass(caster, rays, cam.X_WC, bare, g);
      caster.set_split_into_8(!caster.split_into_8());
    });
    t.Add("primary_shadows_ms", [&] { RunGeometryPass(caster, rays, cam.X_WC, no_sun, g); });
    t.Add("geometry_pass_ms", [&] { RunGeometryPass(caster, rays, cam.X_WC, gopt, g); });
    t.Add("depth_model_ms",
          [&] { ApplyKinectDepthModel(g, scene->materials, kinect, rng, depth); });
    t.Add("depth_model_ir_ms",
          [&] { ApplyKinectDepthModel(g, scene->materials, kinect, rng, depth, &ir); });
    t.Add("geometry_pass_shadow_rays_ms",
          [&] { RunGeometryPass(caster, rays, cam.X_WC, ray_shadows, g); });
    // The scalar lane loop for every tile (what the avx2 and sse2 paths run): the static-tile
    // kernel's gain on the avx512 path.
    GeometryPassOptions scalar_tiles = gopt;
    scalar_tiles.simd_tiles = false;
    t.Add("geometry_pass_scalar_tiles_ms",
          [&] { RunGeometryPass(caster, rays, cam.X_WC, scalar_tiles, g); });
    t.Add("rgb_ms", [&] {
      RunGeometryPass(caster, rays, cam.X_WC, gopt, g);  // restore the default geometry first
      ShadeRgb(g, *scene, rays, cam.X_WC, rng, rgb);
    });
    t.Add("player_mask_ms", [&] { ComputePlayerMask(g, *scene, depth, {}, rng, player); });
    t.Add("capture_all_channels_ms",
          [&] { (void)sensor.Capture(caster, cam, body.X_WB(a.time), a.time, 0); });
    t.Add("actor_update_ms", [&] { caster.SetTime(a.time); });
    t.Run(a.reps);
    // Single rays vs 16-ray packets for the same primary rays: why the geometry pass uses packets.
    const PinholeIntrinsics& K = kinect.intrinsics;
    const Eigen::Matrix3f R = cam.X_WC.linear().cast<float>();
    const Eigen::Vector3f o = cam.X_WC.translation().cast<float>();
    Interleaved single;
    single.Add("single", [&] {
      for (int v = 0; v < K.height; ++v)
        for (int u = 0; u < K.width; ++u) (void)caster.Cast(o, R * rays.Direction(u, v), 0, 1e30f);
    });
    single.Run(std::max(3, a.reps / 5));
    const double rgb_ms = t.Median("rgb_ms") - t.Median("geometry_pass_ms");
    nlohmann::json fastest;
    for (const char* k : {"raw_cast_ms", "full_model_ms", "geometry_pass_ms", "depth_model_ms"})
      fastest[k] = t.Min(k);
    fastest["ratio"] = t.Min("full_model_ms") / t.Min("raw_cast_ms");
    out = {
        {"scenario", s.name},
        {"etasim_version", kEtasimVersion},
        {"threads", 1},
        {"reps", a.reps},
        {"resolution", {K.width, K.height}},
        {"triangles", scene->TriangleCount()},
        {"bvh_build_ms", build_ms},
        {"raw_cast_ms", t.Median("raw_cast_ms")},
        {"full_model_ms", t.Median("full_model_ms")},
        {"ratio", t.Median("full_model_ms") / t.Median("raw_cast_ms")},
        {"primary_only_ms", t.Median("primary_only_ms")},
        {"packets", caster.split_into_8() ? "2x8" : "16"},
        {caster.split_into_8() ? "primary_only_16wide_ms" : "primary_only_2x8_ms",
         t.Median("primary_only_other_width_ms")},
        {"projector_shadows_epipolar_ms",
         t.Median("primary_shadows_ms") - t.Median("primary_only_ms")},
        {"projector_shadows_rays_ms",
         t.Median("geometry_pass_shadow_rays_ms") - t.Median("geometry_pass_ms")},
        {"sun_rays_ms", t.Median("geometry_pass_ms") - t.Median("primary_shadows_ms")},
        {"geometry_pass_ms", t.Median("geometry_pass_ms")},
        {"geometry_pass_scalar_tiles_ms", t.Median("geometry_pass_scalar_tiles_ms")},
        {"depth_model_ms", t.Median("depth_model_ms")},
        {"ir_image_ms", std::max(0.0, t.Median("depth_model_ir_ms") - t.Median("depth_model_ms"))},
        {"rgb_ms", std::max(0.0, rgb_ms)},
        {"player_mask_ms", t.Median("player_mask_ms")},
        {"capture_all_channels_ms", t.Median("capture_all_channels_ms")},
        {"single_ray_primary_ms", single.Median("single")},
        {"actor_update_ms", t.Median("actor_update_ms")},
        {"fastest", fastest},
        {"target", {{"full_model_ms_max", 10.0}, {"ratio_max", 2.0}}}};
  });
  ReportIsa(out, a.json);
  if (a.json) {
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  std::printf("etasim bench render  (%s, %dx%d, 1 thread, median of %d)\n", s.name.c_str(),
              kinect.intrinsics.width, kinect.intrinsics.height, a.reps);
  for (const char* k :
       {"raw_cast_ms", "full_model_ms", "ratio", "primary_only_ms", "primary_only_16wide_ms",
        "primary_only_2x8_ms", "projector_shadows_epipolar_ms", "projector_shadows_rays_ms",
        "sun_rays_ms", "geometry_pass_ms", "geometry_pass_scalar_tiles_ms", "depth_model_ms",
        "ir_image_ms", "rgb_ms", "player_mask_ms", "capture_all_channels_ms",
        "single_ray_primary_ms", "actor_update_ms", "bvh_build_ms"})
    if (out.contains(k)) std::printf("  %-34s %8.3f\n", k, out[k].get<double>());
  for (const auto& [k, v] : out["fastest"].items())
    std::printf("  fastest %-26s %8.3f\n", k.c_str(), v.get<double>());
}

// The closed loop's cost per sensor frame: what bounds `etasim trial`'s realtime factor. The
// frames are taken along the walk (a frame every 0.8 s over the first 24 s) so the scene's
// content varies as in a trial; the figure of merit is the realtime factor that per-frame cost
// implies at the trial's frame rate, max(1/rate, compute_time) apart.
void BenchTrial(const BenchArgs& a) {
  Scenario s =
      a.scenario.empty() || a.scenario == "default" ? DefaultScenario() : LoadScenario(a.scenario);
  TrialOverrides ov;
  ov.walkers = 1;
  const TrialPlan plan = MakeTrialPlan(s, ov);
  const TrialSetup& setup = plan.setup;
  if (!setup.device) throw std::invalid_argument("bench trial: the scenario has no device");
  nlohmann::json out;
  tbb::task_arena arena(1);
  arena.execute([&] {
    RayCaster caster(setup.geometry);
    const std::unique_ptr<Sensor> sensor = MakeSensor(setup.sensor, plan.seed);
    auto detector = MakeTrialDetector(setup);
    const StraightWalk body(plan.scenario, *setup.scene, 1.0, true);
    constexpr int kPoses = 30;
    std::vector<Frame> frames;
    std::vector<Detections> dets;
    for (int k = 0; k < kPoses; ++k) {
      const double t = 0.8 * k;
      caster.SetTime(t);
      frames.push_back(sensor->Capture(caster, body.Camera(setup.mount, t), body.X_WB(t), t, k));
      dets.push_back(detector->Detect(frames.back().observed));
    }
    int ci = 0, di = 0, ei = 0;
    Interleaved st;
    st.Add("capture_ms", [&] {
      const double t = 0.8 * (ci % kPoses);
      caster.SetTime(t);
      (void)sensor->Capture(caster, body.Camera(setup.mount, t), body.X_WB(t), t, ci++ % kPoses);
    });
    st.Add("detect_ms", [&] { (void)detector->Detect(frames[di++ % kPoses].observed); });
    st.Add("evaluate_ms", [&] {
      const int k = ei++ % kPoses;
      (void)Evaluate(dets[k], frames[k].truth, *setup.scene, frames[k].observed.intrinsics);
    });
    st.Run(std::max(a.reps, kPoses));
    const double frame_ms =
        st.Median("capture_ms") + st.Median("detect_ms") + st.Median("evaluate_ms");
    const double period = std::max(1.0 / setup.rate, setup.compute_time);
    out = {{"scenario", s.name},
           {"etasim_version", kEtasimVersion},
           {"threads", 1},
           {"sensor", ModelName(setup.sensor)},
           {"resolution", {IntrinsicsOf(setup.sensor).width, IntrinsicsOf(setup.sensor).height}},
           {"detector", setup.detector},
           {"capture_ms", st.Median("capture_ms")},
           {"detect_ms", st.Median("detect_ms")},
           {"evaluate_ms", st.Median("evaluate_ms")},
           {"frame_ms", frame_ms},
           {"frame_period_s", period},
           {"implied_realtime_factor", 1000.0 * period / frame_ms},
           {"fastest",
            {{"capture_ms", st.Min("capture_ms")},
             {"detect_ms", st.Min("detect_ms")},
             {"evaluate_ms", st.Min("evaluate_ms")}}},
           {"target", {{"realtime_factor_min", 20.0}}}};
  });
  ReportIsa(out, a.json);
  if (a.json) {
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  std::printf("etasim bench trial  (%s, %dx%d, %s, 1 thread, median over %d frames of the walk)\n",
              s.name.c_str(), out["resolution"][0].get<int>(), out["resolution"][1].get<int>(),
              out["detector"].get<std::string>().c_str(), std::max(a.reps, 30));
  for (const char* k : {"capture_ms", "detect_ms", "evaluate_ms", "frame_ms", "frame_period_s",
                        "implied_realtime_factor"})
    std::printf("  %-34s %8.3f\n", k, out[k].get<double>());
  for (const auto& [k, v] : out["fastest"].items())
    std::printf("  fastest %-26s %8.3f\n", k.c_str(), v.get<double>());
}

// plane_segmentation's own plane extraction against PCL's normals + OMPS alone on the same
// 320x240 cloud (the target of an earlier issue: at most half PCL's time).
nlohmann::json MeasurePlaneSegmentationVsPcl(const BenchArgs& a) {
  const Scenario s =
      a.scenario.empty() || a.scenario == "default" ? DefaultScenario() : LoadScenario(a.scenario);
  const DeviceRig rig = MakeDeviceRig(s);
  auto scene = std::make_shared<Scene>(BuildScene(s));
  nlohmann::json out;
  tbb::task_arena arena(1);
  arena.execute([&] {
    RayCaster caster(std::make_shared<SceneGeometry>(scene, 1));
    caster.SetTime(a.time);
    const StraightWalk body(s, *scene, 1.0, false);
    const Frame f =
        MakeSensor(rig.sensor, s.seed)
            ->Capture(caster, body.Camera(rig.mount, a.time), body.X_WB(a.time), a.time, 0);
    const DeviceMounting mount{rig.mount.height, ChannelsOf(rig.sensor),
                               std::string(ModelName(rig.sensor))};
    PlaneSegmentationOptions fast_opt, pcl_opt;
    for (auto* o : {&fast_opt, &pcl_opt}) {
      o->ground_height_min = mount.sensor_height - 0.2,
      o->ground_height_max = mount.sensor_height + 0.2;
      o->assumed_sensor_height = mount.sensor_height;
    }
    fast_opt.planes = PlaneSegmentationOptions::Planes::kFast;
    pcl_opt.planes = PlaneSegmentationOptions::Planes::kPcl;
    PlaneSegmentation fast(fast_opt), pcl(pcl_opt);
    RansacVlaminck ransac({});
    // The reference: PCL's two stages alone, on the same 320x240 cloud the pipeline builds.
    cv::Mat small = DownsampleDepth(f.observed.depth, 2);
    FillIsolatedHoles(small);
    const auto cloud = ToOrganizedCloud(small, f.observed.intrinsics.Downsampled(2));
    PclPlaneExtractor reference(pcl_opt.extraction);
    FastPlaneExtractor own(fast_opt.extraction);
    Detections last;
    Interleaved t;
    t.Add("pipeline_ms", [&] { last = fast.Detect(f.observed); });
    t.Add("pcl_reference_ms", [&] { (void)reference.Extract(*cloud); });
    t.Add("pipeline_pcl_planes_ms", [&] { (void)pcl.Detect(f.observed); });
    t.Add("fast_planes_only_ms", [&] { (void)own.Extract(*cloud); });
    t.Add("ransac_vlaminck_ms", [&] { (void)ransac.Detect(f.observed); });
    t.Run(a.reps);
    nlohmann::json stages;
    for (const auto& [name, ms] : last.timings_ms) stages[name] = ms;
    out = {{"scenario", s.name},
           {"etasim_version", kEtasimVersion},
           {"threads", 1},
           {"reps", a.reps},
           {"resolution", {cloud->width, cloud->height}},
           {"pipeline_ms", t.Median("pipeline_ms")},
           {"pcl_reference_ms", t.Median("pcl_reference_ms")},
           {"ratio", t.Median("pipeline_ms") / t.Median("pcl_reference_ms")},
           {"pipeline_hz", 1000.0 / t.Median("pipeline_ms")},
           {"pipeline_pcl_planes_ms", t.Median("pipeline_pcl_planes_ms")},
           {"fast_planes_only_ms", t.Median("fast_planes_only_ms")},
           {"ransac_vlaminck_ms", t.Median("ransac_vlaminck_ms")},
           {"pipeline_stages_ms", stages},
           {"fastest",
            {{"pipeline_ms", t.Min("pipeline_ms")},
             {"pcl_reference_ms", t.Min("pcl_reference_ms")},
             {"ratio", t.Min("pipeline_ms") / t.Min("pcl_reference_ms")}}},
           {"target", {{"ratio_max", 0.5}}}};
  });
  return out;
}

// The stereo matchers on one 640x480 pair (seed 003's resolution) and the seed's d = 0..110:
// the Middlebury Aloe pair opencv-doc ships, at half size and cropped to 640x480 (its
// disparities then fit the range), else a smoothed random texture shifted by 40 px.
nlohmann::json MeasureDisparity(int reps) {
  const std::string dir = "/usr/share/doc/opencv-doc/examples/data/";
  cv::Mat l = cv::imread(dir + "aloeL.jpg", cv::IMREAD_GRAYSCALE),
          r = cv::imread(dir + "aloeR.jpg", cv::IMREAD_GRAYSCALE);
  std::string pair = "aloe (Middlebury 2006, half size, cropped)";
  if (l.empty() || r.empty() || l.size() != r.size()) {
    cv::Mat tex(480, 680, CV_32F);
    cv::RNG(1).fill(tex, cv::RNG::UNIFORM, 0.0, 255.0);
    cv::GaussianBlur(tex, tex, cv::Size(0, 0), 1.5);
    cv::normalize(tex, tex, 0, 255, cv::NORM_MINMAX);
    tex.convertTo(tex, CV_8U);
    r = tex(cv::Rect(40, 0, 640, 480)).clone(), l = tex(cv::Rect(0, 0, 640, 480)).clone();
    pair = "random texture, 40 px shift (opencv-doc's aloe pair is not installed)";
  } else {
    cv::resize(l, l, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
    cv::resize(r, r, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
    const cv::Rect crop(0, (l.rows - 480) / 2, 640, 480);
    l = l(crop).clone(), r = r(crop).clone();
  }
  const StereoMatcherOptions opt;  // d = 0..110, 9x9: seed 003 §IV
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);  // one core, as the target is stated
  nlohmann::json out;
  tbb::task_arena arena(1);
  arena.execute([&] {
    Interleaved t;
    std::vector<std::unique_ptr<StereoMatcher>> matchers;
    for (const auto& n : StereoMatcherNames()) {
      matchers.push_back(MakeStereoMatcher(n, opt));
      StereoMatcher* m = matchers.back().get();
      t.Add(n + "_ms", [m, &l, &r] { (void)m->Match(l, r); });
    }
    Seed003Matcher edges_only(opt);
    t.Add("seed003_edges_only_ms", [&] { (void)edges_only.MatchEdges(l, r); });
    t.Run(reps);
    out = {{"pair", pair},
           {"etasim_version", kEtasimVersion},
           {"threads", 1},
           {"reps", reps},
           {"resolution", {l.cols, l.rows}},
           {"max_disparity_px", opt.max_disparity},
           {"block_size_px", opt.block_size},
           {"edge_fraction", double(cv::countNonZero(edges_only.edges())) / double(l.total())},
           {"ratio", t.Median("seed003_ms") / t.Median("sgbm_ms")},
           {"fastest",
            {{"seed003_ms", t.Min("seed003_ms")},
             {"sgbm_ms", t.Min("sgbm_ms")},
             {"ratio", t.Min("seed003_ms") / t.Min("sgbm_ms")}}},
           {"target", {{"ratio_max", 0.5}}}};
    for (const auto& n : StereoMatcherNames()) out[n + "_ms"] = t.Median(n + "_ms");
    out["seed003_edges_only_ms"] = t.Median("seed003_edges_only_ms");
  });
  cv::setNumThreads(threads);
  return out;
}

void BenchDisparity(const BenchArgs& a) {
  nlohmann::json out = MeasureDisparity(a.reps);
  ReportIsa(out, a.json);
  if (a.json) {
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  std::printf("etasim bench disparity  (%s, 640x480, d 0..%d, 1 thread, median of %d)\n",
              out["pair"].get<std::string>().c_str(), out["max_disparity_px"].get<int>(), a.reps);
  for (const char* k :
       {"seed003_ms", "sgbm_ms", "bm_ms", "seed003_edges_only_ms", "ratio", "edge_fraction"})
    std::printf("  %-34s %8.3f\n", k, out[k].get<double>());
  for (const auto& [k, v] : out["fastest"].items())
    std::printf("  fastest %-26s %8.3f\n", k.c_str(), v.get<double>());
}

// Stereo capture (both cameras) against one Kinect capture at the same resolution, the same
// scene, pose and core (issue 12's target: stereo at most 2x the Kinect). The scenario's mount
// is used; the sensors are both models' defaults (640x480, or 320x240 with --qvga).
nlohmann::json MeasureStereoCapture(const BenchArgs& a) {
  const Scenario s =
      a.scenario.empty() || a.scenario == "default" ? DefaultScenario() : LoadScenario(a.scenario);
  const DeviceRig rig = MakeDeviceRig(s);
  auto scene = std::make_shared<Scene>(BuildScene(s));
  const StereoOptions stereo_opts = StereoOptions{}.AtTrialResolution(!a.qvga);
  KinectOptions kinect_opts = KinectOptions{}.AtTrialResolution(!a.qvga), depth_only = kinect_opts;
  depth_only.KeepOnly({});
  nlohmann::json out;
  tbb::task_arena arena(1);
  arena.execute([&] {
    RayCaster caster(std::make_shared<SceneGeometry>(scene, 1));
    const StereoCamera stereo(stereo_opts, s.seed);
    const KinectV1 kinect(kinect_opts, s.seed), kinect_depth(depth_only, s.seed);
    const StraightWalk body(s, *scene, 1.0, false);
    caster.SetTime(a.time);
    const MountedCamera cam = body.Camera(rig.mount, a.time);
    const Eigen::Isometry3d X_WB = body.X_WB(a.time);
    Interleaved t;
    t.Add("stereo", [&] { (void)stereo.Capture(caster, cam, X_WB, a.time, 0); });
    t.Add("kinect", [&] { (void)kinect.Capture(caster, cam, X_WB, a.time, 0); });
    t.Add("kinect_depth", [&] { (void)kinect_depth.Capture(caster, cam, X_WB, a.time, 0); });
    t.Run(a.reps);
    out = {{"scenario", s.name},
           {"etasim_version", kEtasimVersion},
           {"threads", 1},
           {"reps", a.reps},
           {"resolution", {stereo_opts.intrinsics.width, stereo_opts.intrinsics.height}},
           {"stereo_capture_ms", t.Median("stereo")},
           {"kinect_capture_ms", t.Median("kinect")},
           {"kinect_capture_depth_only_ms", t.Median("kinect_depth")},
           {"ratio", t.Median("stereo") / t.Median("kinect")},
           {"ratio_to_depth_only", t.Median("stereo") / t.Median("kinect_depth")},
           {"target", {{"ratio_max", 2.0}}}};
  });
  return out;
}

void BenchStereo(const BenchArgs& a) {
  nlohmann::json out = MeasureStereoCapture(a);
  ReportIsa(out, a.json);
  if (a.json) {
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  std::printf("etasim bench stereo  (%s, %dx%d, 1 thread, median of %d)\n",
              out["scenario"].get<std::string>().c_str(), out["resolution"][0].get<int>(),
              out["resolution"][1].get<int>(), a.reps);
  for (const char* k : {"stereo_capture_ms", "kinect_capture_ms", "kinect_capture_depth_only_ms",
                        "ratio", "ratio_to_depth_only"})
    std::printf("  %-34s %8.3f\n", k, out[k].get<double>());
}

// Issue 12's speed targets in one run: every registry detector at its seed's resolution next to
// its paper's time (sim/study/detector_bench.h), the seed 003 matcher against SGBM on the same pair
// and range (MeasureDisparity), the stereo capture against one Kinect capture at the seeds' 640x480
// (MeasureStereoCapture), and plane_segmentation against PCL (MeasurePlaneSegmentationVsPcl).
void BenchDetect(const BenchArgs& a) {
  std::optional<OutputFile> json;  // checked before the run, not after it
  if (!a.json_file.empty()) json.emplace(a.json_file, "--json");
  DetectorBenchOptions dopt;
  dopt.reps = a.reps;
  BenchArgs full = a;
  full.qvga = false;  // the seeds' 640x480
  nlohmann::json out = {{"etasim_version", kEtasimVersion}, {"threads", 1}, {"reps", a.reps}};
  out["detectors"] = BenchDetectors(dopt);
  const nlohmann::json disparity = MeasureDisparity(a.reps), capture = MeasureStereoCapture(full);
  const double matcher_ratio = disparity["ratio"], capture_ratio = capture["ratio"];
  out["seed003_matcher_vs_sgbm"] = {{"ratio", matcher_ratio},
                                    {"seed003_ms", disparity["seed003_ms"]},
                                    {"sgbm_ms", disparity["sgbm_ms"]},
                                    {"pair", disparity["pair"]},
                                    {"resolution", disparity["resolution"]},
                                    {"max_disparity_px", disparity["max_disparity_px"]},
                                    {"target_ratio_max", 0.5},
                                    {"target_holds", matcher_ratio <= 0.5}};
  out["stereo_vs_kinect_capture"] = {{"ratio", capture_ratio},
                                     {"stereo_capture_ms", capture["stereo_capture_ms"]},
                                     {"kinect_capture_ms", capture["kinect_capture_ms"]},
                                     {"scenario", capture["scenario"]},
                                     {"resolution", capture["resolution"]},
                                     {"target_ratio_max", 2.0},
                                     {"target_holds", capture_ratio <= 2.0}};
  out["plane_segmentation_vs_pcl"] = MeasurePlaneSegmentationVsPcl(a);
  ReportIsa(out, false);
  auto yes = [](const nlohmann::json& holds) {
    return holds.is_null() ? "-" : holds.get<bool>() ? "yes" : "NO";
  };
  std::printf(
      "etasim bench detect  (1 thread, median of %d; paper times on the seeds' own hardware)\n",
      a.reps);
  std::printf("  %-26s %-14s %-9s %9s %9s %8s %6s\n", "detector", "sensor", "res", "ms/frame",
              "paper ms", "speedup", ">=10x");
  for (const auto& d : out["detectors"]) {
    char paper[16] = "-", speedup[16] = "-";
    if (!d["paper_ms"].is_null()) {
      std::snprintf(paper, sizeof paper, "%.0f", d["paper_ms"].get<double>());
      std::snprintf(speedup, sizeof speedup, "%.1f", d["speedup"].get<double>());
    }
    const std::string res = std::to_string(d["resolution"][0].get<int>()) + "x" +
                            std::to_string(d["resolution"][1].get<int>());
    std::printf("  %-26s %-14s %-9s %9.2f %9s %8s %6s\n", d["detector"].get<std::string>().c_str(),
                d["sensor"].get<std::string>().c_str(), res.c_str(), d["ms"].get<double>(), paper,
                speedup, yes(d["target_holds"]));
  }
  const auto& m = out["seed003_matcher_vs_sgbm"];
  std::printf(
      "  seed 003 matcher / SGBM, 640x480, d 0..%d: %.2f (%.1f / %.1f ms; target <= 0.5: %s)\n",
      m["max_disparity_px"].get<int>(), matcher_ratio, m["seed003_ms"].get<double>(),
      m["sgbm_ms"].get<double>(), yes(m["target_holds"]));
  const auto& c = out["stereo_vs_kinect_capture"];
  std::printf(
      "  stereo capture (both cameras) / Kinect capture, 640x480: %.2f (%.1f / %.1f ms; target <= "
      "2: %s)\n",
      capture_ratio, c["stereo_capture_ms"].get<double>(), c["kinect_capture_ms"].get<double>(),
      yes(c["target_holds"]));
  const auto& p = out["plane_segmentation_vs_pcl"];
  std::printf(
      "  plane_segmentation / PCL normals + OMPS, 320x240 cloud: %.2f (%.2f / %.2f ms; target <= "
      "0.5: %s)\n",
      p["ratio"].get<double>(), p["pipeline_ms"].get<double>(), p["pcl_reference_ms"].get<double>(),
      p["ratio"].get<double>() <= 0.5 ? "yes" : "NO");
  if (json) json->Write(out.dump(2) + "\n");
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  CLI::App* bench = app.add_subcommand(
      "bench", "Benchmarks of the hot stages, as ratios to their reference paths");
  bench->require_subcommand(1);
  auto args = std::make_shared<BenchArgs>();
  CLI::App* render = bench->add_subcommand(
      "render", "Kinect v1 frame: full model vs a raw Embree cast of the same rays");
  render->add_option("--scenario", args->scenario, "Scenario YAML (default: built-in default)");
  render->add_option("--reps", args->reps, "Timed repetitions (median reported)")
      ->check(FiniteRange(1, 10000));
  render->add_option("--time", args->time, "Scene time of the frame, s")
      ->check(FiniteRange(0.0, 1e6));
  render->add_flag("--json", args->json, "Print JSON");
  render->add_flag("--qvga", args->qvga,
                   "Render the Kinect's 320x240 mode (what `etasim trial` runs)");
  render->callback([args] { BenchRender(*args); });
  CLI::App* stereo = bench->add_subcommand(
      "stereo", "Stereo pair capture (both cameras) vs one Kinect v1 capture, same resolution");
  stereo->add_option("--scenario", args->scenario, "Scenario YAML (default: built-in default)");
  stereo->add_option("--reps", args->reps, "Timed repetitions (median reported)")
      ->check(FiniteRange(1, 10000));
  stereo->add_option("--time", args->time, "Scene time of the frame, s")
      ->check(FiniteRange(0.0, 1e6));
  stereo->add_flag("--json", args->json, "Print JSON");
  stereo->add_flag("--qvga", args->qvga, "Both at 320x240 (what `etasim trial` runs)");
  stereo->callback([args] { BenchStereo(*args); });
  CLI::App* detect =
      bench->add_subcommand("detect",
                            "Every detector at its seed's resolution next to its paper's time; "
                            "seed 003 matcher vs SGBM; stereo vs Kinect "
                            "capture; plane_segmentation vs PCL");
  detect->add_option(
      "--scenario", args->scenario,
      "Scene of the capture and PCL comparisons (default: built-in default; the detectors run on "
      "their seeds' scenes)");
  detect->add_option("--reps", args->reps, "Timed repetitions (median reported)")
      ->check(FiniteRange(1, 10000));
  detect->add_option("--time", args->time, "Scene time of the frame, s")
      ->check(FiniteRange(0.0, 1e6));
  detect->add_option("--json", args->json_file, "Also write the results as JSON to this file");
  detect->callback([args] { BenchDetect(*args); });
  CLI::App* trial = bench->add_subcommand(
      "trial",
      "One closed-loop sensor frame: capture, detect, evaluate; the realtime factor they imply");
  trial->add_option("--scenario", args->scenario, "Scenario YAML (default: built-in default)");
  trial
      ->add_option("--reps", args->reps,
                   "Timed repetitions (at least 30: one per frame of the walk)")
      ->check(FiniteRange(1, 10000));
  trial->add_flag("--json", args->json, "Print JSON");
  trial->callback([args] { BenchTrial(*args); });
  CLI::App* disparity = bench->add_subcommand(
      "disparity",
      "Stereo matchers on a 640x480 pair, d 0..110: seed 003's vs OpenCV's SGBM and BM");
  disparity->add_option("--reps", args->reps, "Timed repetitions (median reported)")
      ->check(FiniteRange(1, 10000));
  disparity->add_flag("--json", args->json, "Print JSON");
  disparity->callback([args] { BenchDisparity(*args); });
}

}  // namespace etasim
