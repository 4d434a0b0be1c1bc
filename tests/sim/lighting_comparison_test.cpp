// `etasim reproduce lighting` (sim/study/lighting_comparison.h): the two sensors fail where each
// physically fails. The Kinect's structured light drowns in sunlight, passive stereo does not;
// passive stereo finds nothing to match on a texture-less wall, the Kinect's own pattern does.
// Everything is measured from rendered frames (valid depth against the true disparity, warnings
// against the evaluator's truth), nothing is looked up.
#include "sim/study/lighting_comparison.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace etasim {
namespace {

class LightingComparisonTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { result_ = new LightingComparison(RunLightingComparison(6)); }
  static void TearDownTestSuite() { delete result_; }
  static const LightingCondition& Texture(const std::string& label) {
    for (const auto& c : result_->texture)
      if (c.label == label) return c;
    throw std::logic_error("no texture case " + label);
  }
  static LightingComparison* result_;
};
LightingComparison* LightingComparisonTest::result_ = nullptr;

TEST_F(LightingComparisonTest, KinectLosesDepthInSunWhileStereoHolds) {
  const auto& sun = result_->sun;
  ASSERT_GE(sun.size(), 3u);
  EXPECT_EQ(sun.front().value, 0.0);
  EXPECT_EQ(sun.back().value, 1000.0);  // full sun
  // More sun, less Kinect depth, at every step of the sweep.
  for (size_t i = 1; i < sun.size(); ++i)
    EXPECT_LT(sun[i].kinect.valid, sun[i - 1].kinect.valid) << sun[i].label;
  // Full sun takes more than a tenth of the Kinect's view (the sunlit floor beyond ~3 m) ...
  EXPECT_GT(sun.front().kinect.valid - sun.back().kinect.valid, 0.10);
  // ... and the stereo pair, exposed for the sun, keeps what it measured in the dark.
  EXPECT_NEAR(sun.back().stereo.valid, sun.front().stereo.valid, 0.02);
  EXPECT_GT(sun.back().stereo.valid, sun.back().kinect.valid - 0.05);
}

TEST_F(LightingComparisonTest, StereoFailsOnATexturelessWallWhereTheKinectDoesNot) {
  const LightingCondition &none = Texture("texture-less"), &textured = Texture("textured");
  // Stereo: nothing to match on texture-less surfaces, most of the view on textured ones.
  EXPECT_LT(none.stereo.valid, 0.2 * textured.stereo.valid);
  EXPECT_GT(textured.stereo.valid, 0.5);
  // The Kinect projects its own texture: visible texture changes nothing.
  EXPECT_GT(none.kinect.valid, 0.9);
  EXPECT_NEAR(none.kinect.valid, textured.kinect.valid, 0.01);
  // And it warns of the texture-less wall ahead, the stereo device does not.
  ASSERT_GT(none.kinect.obstacle_frames, 0);
  EXPECT_GT(none.kinect.detected, 0);
  EXPECT_EQ(none.stereo.detected, 0);
  // Repeated stripes: the matcher finds a match, often the wrong one.
  EXPECT_LT(Texture("stripes 10 cm").stereo.valid, textured.stereo.valid);
}

TEST(LightingCli, WritesTablePlotsAndJson) {
  const std::string dir = test::TempDir("lighting");
  std::string out;
  ASSERT_EQ(test::RunEtasim("reproduce lighting --frames 2 -q --json " + dir + "/l.json --out " +
                                dir + "/plots",
                            &out),
            0)
      << out;
  EXPECT_TRUE(Contains(out, "(i) sun irradiance"));
  EXPECT_TRUE(Contains(out, "texture-less"));
  EXPECT_GT(std::filesystem::file_size(dir + "/plots/sun.png"), 1000u);
  EXPECT_GT(std::filesystem::file_size(dir + "/plots/texture.png"), 1000u);
  const auto j = nlohmann::json::parse(test::ReadFile(dir + "/l.json"));
  EXPECT_EQ(j["sun"].size(), 6u);
  EXPECT_EQ(j["texture"].size(), 4u);
  EXPECT_EQ(j["stereo"]["detector"], "stereo_path_finder");
  for (const char* k : {"valid_depth", "recall", "false_alarms"})
    EXPECT_TRUE(j["sun"][0]["kinect"].contains(k)) << k;
  EXPECT_EQ(test::RunEtasim("reproduce lighting --frames 1", &out), 2);
}

}  // namespace
}  // namespace etasim
