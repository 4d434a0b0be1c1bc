// Google Benchmark micro benchmarks of the sensor stages on the default scenario (one frame,
// single thread). `etasim bench render` prints the same stages as a JSON contract; these are
// for profiling and for comparing builds: build/tests/etasim_microbench --benchmark_filter=...
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "scenes/scenario_loader.h"
#include "sensors/kinect_v1.h"
#include "sim/engine/device_rig.h"

namespace etasim {
namespace {

struct Fixture {
  Scenario s = DefaultScenario();
  std::shared_ptr<Scene> scene = std::make_shared<Scene>(BuildScene(s));
  DeviceRig rig = MakeDeviceRig(s);
  RayCaster caster{std::make_shared<SceneGeometry>(scene, 1)};
  KinectV1 sensor{std::get<KinectOptions>(rig.sensor), s.seed};
  Eigen::Isometry3d X_WC;
  GeometryBuffer g;
  Fixture() {
    caster.SetTime(5.0);
    X_WC = StraightWalk(s, *scene, 1.0, false).Camera(rig.mount, 5.0).X_WC;
    RunGeometryPass(caster, sensor.rays(), X_WC, sensor.geometry_options(), g);
  }
  static Fixture& Get() {
    static Fixture f;
    return f;
  }
};

void BM_RawCast(benchmark::State& state) {
  auto& f = Fixture::Get();
  std::vector<float> depth;
  for (auto _ : state)
    RunRawCast(f.caster, f.sensor.rays(), f.X_WC, f.sensor.geometry_options().projector_C, depth);
}
BENCHMARK(BM_RawCast)->Unit(benchmark::kMillisecond);

void BM_GeometryPass(benchmark::State& state) {
  auto& f = Fixture::Get();
  GeometryPassOptions o = f.sensor.geometry_options();
  o.shadows = state.range(0) ? GeometryPassOptions::Shadows::kRays
                             : GeometryPassOptions::Shadows::kEpipolar;
  GeometryBuffer g;
  for (auto _ : state) RunGeometryPass(f.caster, f.sensor.rays(), f.X_WC, o, g);
}
BENCHMARK(BM_GeometryPass)->Arg(0)->Arg(1)->ArgName("shadow_rays")->Unit(benchmark::kMillisecond);

void BM_DepthModel(benchmark::State& state) {
  auto& f = Fixture::Get();
  const CounterRng rng = f.sensor.StreamFor(0, "kinect_v1/depth");
  cv::Mat depth;
  for (auto _ : state)
    ApplyKinectDepthModel(f.g, f.scene->materials, std::get<KinectOptions>(f.rig.sensor), rng,
                          depth);
}
BENCHMARK(BM_DepthModel)->Unit(benchmark::kMillisecond);

void BM_SetTime(benchmark::State& state) {
  auto& f = Fixture::Get();
  double t = 0;
  for (auto _ : state) f.caster.SetTime(t += 0.01);
}
BENCHMARK(BM_SetTime)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace etasim

int main(int argc, char** argv) {
  tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
