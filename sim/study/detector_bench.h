#pragma once
// `etasim bench detect`: every detector of the registry (detectors/detector_registry.cpp) timed
// on frames of its own seed's sensor at that seed's resolution, on one core, next to the time
// its paper reports. A detector added to the registry without an entry in DetectorBenchSpecs()
// makes the bench fail (tests/sim/bench_detect_test.cpp), so none goes unmeasured.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace etasim {

struct DetectorBenchSpec {
  const char* detector;
  const char* scenario;  ///< scenario file under assets/ the frames are rendered from
  const char* device;    ///< device preset (assets/devices) worn there, "" = the scenario's own
  int width, height;     ///< the seed's image resolution, px
  std::optional<double> paper_ms;  ///< the seed's time per frame, ms; none where it gives none
  const char* paper_source;        ///< where resolution and time are stated, and on what hardware
};

/// One spec per detector, in no particular order.
const std::vector<DetectorBenchSpec>& DetectorBenchSpecs();
/// The spec of `detector`; std::logic_error naming sim/study/detector_bench.cpp when it has none.
const DetectorBenchSpec& DetectorBenchSpecOf(const std::string& detector);

struct DetectorBenchOptions {
  int reps = 20;   ///< timed calls per detector (median reported)
  int frames = 6;  ///< distinct frames along the walk the calls cycle through
};

/// Speed target of issue 12: every detector at least this many times faster than its paper.
inline constexpr double kDetectorSpeedupMin = 10.0;

/// One entry per registry detector, in registry order: {"detector", "sensor", "resolution",
/// "scenario", "device", "ms" (median wall time), "fastest_ms", "cpu_ms" (median CPU time of
/// the one thread: what a loaded machine does not inflate), "paper_ms" (null if none),
/// "paper_source", "speedup" (paper_ms / ms, null), "target_speedup_min", "target_holds" (null
/// without paper)}.
nlohmann::json BenchDetectors(const DetectorBenchOptions& options);

}  // namespace etasim
