// The Vlaminck baseline (detectors/ransac_vlaminck.h) at seed 000 §4.4's 2x2 blocks, its
// default, and at full resolution (downsample: 1): the blocks are what it computes on, and
// they find what every pixel finds.
#include "detectors/ransac_vlaminck.h"

#include <gtest/gtest.h>

#include "detectors/evaluation.h"
#include "scenes/scenario_loader.h"
#include "scenes/yaml_reader.h"
#include "sim/engine/frame_source.h"
#include "test_support.h"

namespace etasim {
namespace {

TEST(RansacVlaminckBlocks, DefaultIsTheSeedsTwoByTwoBlocksAndTheKeyIsChecked) {
  EXPECT_EQ(RansacVlaminckOptions().downsample, 2);
  YamlMap bad = YamlMap::LoadString("downsample: 0\n", "o.yaml");
  const std::string e = InputErrorOf([&] { MakeDetector("ransac_vlaminck", &bad, {}); });
  EXPECT_TRUE(Contains(e, "downsample")) << e;
}

struct Seen {
  Detections d;
  FrameEvaluation e;
};

// A 0.6 x 0.4 x 1.6 m box 1.6 m ahead of the belt Kinect in a corridor, seen with `options`.
Seen BoxAhead(const std::string& options) {
  FrameSourceOptions o;
  o.frames = 1;
  const auto src = OpenScenarioSource(
      ParseScenario("world:\n  corridor: {length: 12, width: 2.2}\n  obstacles:\n"
                    "    - {kind: box, size: [0.6, 0.4, 1.6], at: [0.0, 2.2]}\n"
                    "walker: {start: [0, 0.5], goal: [0, 11]}\n",
                    "box.yaml"),
      o);
  const SourceFrame f = src->Get(0);
  YamlMap m = YamlMap::LoadString(options, "o.yaml");
  Seen r;
  r.d = MakeDetector("ransac_vlaminck", &m, src->mounting())->Detect(f.observed);
  r.e = Evaluate(r.d, *f.truth, *src->scene(), f.observed.intrinsics);
  return r;
}

// Whether every 2x2 block of `labels` holds one value.
bool ConstantOnBlocks(const cv::Mat& labels) {
  for (int v = 0; v + 1 < labels.rows; v += 2)
    for (int u = 0; u + 1 < labels.cols; u += 2) {
      const uint8_t l = labels.at<uint8_t>(v, u);
      if (labels.at<uint8_t>(v, u + 1) != l || labels.at<uint8_t>(v + 1, u) != l ||
          labels.at<uint8_t>(v + 1, u + 1) != l)
        return false;
    }
  return true;
}

TEST(RansacVlaminckBlocks, BlocksFindTheBoxAsEveryPixelDoes) {
  const Seen blocks = BoxAhead("downsample: 2\n"), full = BoxAhead("downsample: 1\n");
  for (const Seen* r : {&blocks, &full}) {
    EXPECT_TRUE(r->d.ground_found);
    EXPECT_EQ(r->d.warning.cls, Warning::Class::kStationary);
    ASSERT_TRUE(r->e.distance.has_value());
    EXPECT_LT(std::abs(r->e.distance->error), 0.10);
    ASSERT_EQ(r->d.labels.size(), cv::Size(640, 480)) << "labels at the frame's size";
  }
  // The blocks are what the default computes on; full resolution labels single pixels.
  EXPECT_TRUE(ConstantOnBlocks(blocks.d.labels));
  EXPECT_FALSE(ConstantOnBlocks(full.d.labels));
  // The same pixels found, within a few per cent (block edges).
  const auto pr = [](const FrameEvaluation& e) {
    PrecisionRecall p;
    p.tp = e.pixel_tp, p.fp = e.pixel_fp, p.fn = e.pixel_fn;
    return p;
  };
  EXPECT_GT(pr(blocks.e).f(), 0.8);
  EXPECT_NEAR(pr(blocks.e).precision(), pr(full.e).precision(), 0.03);
  EXPECT_NEAR(pr(blocks.e).recall(), pr(full.e).recall(), 0.03);
}

}  // namespace
}  // namespace etasim
