// Device presets: every seed's whole device by name, on any scenario, from `trial --device`.
#include "scenes/device_preset.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "scenes/scenario_loader.h"
#include "sim/engine/trial_runner.h"
#include "test_support.h"

namespace etasim {
namespace {

TEST(DevicePreset, EverySeedsDeviceIsShippedAndBuildsAPlan) {
  const std::vector<std::string> names = DevicePresetNames();
  for (const char* n : {"seed000_tongue", "seed002_voice", "seed003_belt", "seed004_walker"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  for (const auto& n : names) {
    const DevicePreset p = LoadDevicePreset(n);
    EXPECT_FALSE(p.source.empty()) << n;
    TrialOverrides ov;
    ov.device = n;
    ov.walkers = 1;
    const TrialPlan plan =
        MakeTrialPlan(DefaultScenario(), ov);  // validates sensor, detector, encoding
    EXPECT_EQ(plan.device_preset, n);
    EXPECT_EQ(plan.setup.detector, p.device.detector) << n;
    EXPECT_EQ(plan.setup.encoding->name(), p.device.encoding) << n;
  }
}

TEST(DevicePreset, Seed003BeltRunsTheStereoChainInATrial) {
  const std::string dir = test::TempDir("preset_trial");
  std::string out;
  ASSERT_EQ(test::RunEtasim("trial --device seed003_belt -n 1 -q --out " + dir + "/t", &out), 0)
      << out;
  std::ifstream in(dir + "/t/results.json");
  const nlohmann::json r = nlohmann::json::parse(in);
  EXPECT_EQ(r["device"]["preset"], "seed003_belt");
  EXPECT_EQ(r["device"]["sensor"], "stereo_camera");
  EXPECT_EQ(r["device"]["detector"], "stereo_path_finder");
  EXPECT_GT(r["detection"]["frames"].get<int>(), 0) << r["detection"].dump();
}

TEST(DevicePreset, UnknownPresetsAndMismatchedDetectorsAreRefusedInOneLine) {
  std::string out;
  EXPECT_EQ(test::RunEtasim(
                "trial --device seed009 -n 1 --out " + test::TempDir("preset_bad") + "/t", &out),
            2);
  EXPECT_TRUE(
      Contains(out, "'seed009' is not a device preset (allowed: seed000_tongue, seed002_voice"))
      << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  // A stereo detector on the Kinect preset.
  EXPECT_EQ(
      test::RunEtasim("trial --device seed000_tongue --detector stereo_path_finder -n 1 --out " +
                          test::TempDir("preset_bad2") + "/t",
                      &out),
      2);
  EXPECT_TRUE(Contains(
      out, "'stereo_path_finder' needs stereo pair but the sensor 'kinect_v1' delivers depth"))
      << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
}

}  // namespace
}  // namespace etasim
