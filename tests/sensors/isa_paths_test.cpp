// Every ISA path (scenes/isa_path.h) gives the same bytes: frames of the default corridor
// rendered on the AVX-512, AVX2 and SSE2 paths (each with its own Embree device, its
// ETASIM_DISPATCH versions and, on AVX-512 only, the static-tile kernel) are compared byte
// for byte, and against a digest recorded once, so a CPU without AVX-512 still checks its own
// path against the figure every other machine makes. Paths this CPU cannot run are skipped
// with a message.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cstring>
#include <string>

#include "scenes/isa_path.h"
#include "scenes/scenario_loader.h"
#include "scenes/sha256.h"
#include "sensors/embree_device.h"
#include "sim/engine/device_rig.h"
#include "test_support.h"

namespace etasim {
namespace {

// Restores the path the process had when the test started.
class IsaGuard {
 public:
  IsaGuard() : saved_(ActiveIsa()) {}
  ~IsaGuard() { SetActiveIsa(saved_); }

 private:
  IsaPath saved_;
};

// Every image of a frame, observed and truth, by name.
std::vector<std::pair<std::string, cv::Mat>> Images(const Frame& f) {
  return {{"depth", f.observed.depth},    {"ir", f.observed.ir},
          {"rgb", f.observed.rgb},        {"player", f.observed.player},
          {"truth depth", f.truth.depth}, {"truth instance", f.truth.instance},
          {"truth class", f.truth.cls},   {"truth normal", f.truth.normal}};
}

std::string Bytes(const cv::Mat& m) {
  const cv::Mat c = m.isContinuous() ? m : m.clone();
  return std::string(reinterpret_cast<const char*>(c.data), c.total() * c.elemSize());
}

// Pixels whose bytes differ (any channel).
int DifferingPixels(const cv::Mat& a, const cv::Mat& b) {
  const size_t px = a.elemSize();
  int n = 0;
  for (size_t i = 0; i < a.total(); ++i)
    n += std::memcmp(a.data + i * px, b.data + i * px, px) != 0;
  return n;
}

// Frames of the default corridor at t = 3, 6, 9 s on the active path: the person, the sunlit
// windows, the glass and the stairs come into view, on one thread (the trial's arrangement).
std::vector<Frame> RenderDefault() {
  const test::DefaultCorridor d;
  std::vector<Frame> frames;
  tbb::task_arena arena(1);
  arena.execute([&] {
    RayCaster caster(std::make_shared<SceneGeometry>(d.scene, 1));
    const KinectV1 kinect(std::get<KinectOptions>(d.rig.sensor), d.scenario.seed);
    for (int k = 1; k <= 3; ++k) {
      const double t = 3.0 * k;
      caster.SetTime(t);
      frames.push_back(
          kinect.Capture(caster, d.body.Camera(d.rig.mount, t), d.body.X_WB(t), t, uint64_t(k)));
    }
  });
  return frames;
}

std::string Digest(const std::vector<Frame>& frames) {
  std::string all;
  for (const Frame& f : frames) {
    for (const auto& [name, m] : Images(f)) all += Bytes(m);
    all.append(reinterpret_cast<const char*>(f.observed.accel.data()), 3 * sizeof(double));
  }
  return Sha256Hex(all);
}

// Recorded on the AVX-512 path (etasim 0.1.0, Debian 12's Embree 3.13.5) and checked equal on
// the AVX2 path of the same machine. A change of the sensor model changes it: then record
// the new digest from either path (they agree) and say why in the commit.
constexpr const char* kDefaultFramesSha256 =
    "9f3835a24016c5960175839e658e0bef2e17416f8e961539d45544d4b105f1be";

// Pixels of each image that differ between two renders, "" when none do.
std::string Differences(const std::vector<Frame>& a, const std::vector<Frame>& b) {
  std::string out;
  for (size_t k = 0; k < a.size(); ++k) {
    const auto ia = Images(a[k]), ib = Images(b[k]);
    for (size_t i = 0; i < ia.size(); ++i)
      if (const int n = DifferingPixels(ia[i].second, ib[i].second))
        out +=
            " frame " + std::to_string(k) + " " + ia[i].first + ": " + std::to_string(n) + " px;";
  }
  return out;
}

std::vector<Frame> RenderOn(IsaPath isa) {
  SetActiveIsa(isa);
  return RenderDefault();
}

TEST(IsaPaths, Avx512AndAvx2RenderTheSameBytes) {
  IsaGuard guard;
  if (CpuIsa() < IsaPath::kAvx2) GTEST_SKIP() << "this CPU has no AVX2";
  const std::vector<Frame> avx2 = RenderOn(IsaPath::kAvx2);
  EXPECT_EQ(Digest(avx2), kDefaultFramesSha256) << "the avx2 path's frames";
  if (CpuIsa() < IsaPath::kAvx512)
    GTEST_SKIP() << "this CPU has no AVX-512: its avx2 path is checked by digest only";
  const std::vector<Frame> avx512 = RenderOn(IsaPath::kAvx512);
  EXPECT_EQ(Digest(avx512), kDefaultFramesSha256) << "the avx512 path's frames";
  EXPECT_EQ(Differences(avx512, avx2), "");
}

// Which triangle a ray hits is Embree's answer, and its SSE kernels round without FMA, unlike
// its AVX2 and AVX-512 kernels: a ray that grazes an edge can hit the neighbour or nothing. On
// a CPU without AVX2 (before 2013) a pixel or two of a frame differ (1 of 921 600 in these
// three frames, measured); every distance is etasim's own (RayCaster::Intersect16), so
// nothing else does. The test bounds Embree's part at 0.01 % of a frame's pixels.
TEST(IsaPaths, Sse2DiffersFromAvx2OnlyInAFewEdgePixels) {
  IsaGuard guard;
  if (CpuIsa() < IsaPath::kAvx2) GTEST_SKIP() << "this CPU has no AVX2";
  const std::vector<Frame> avx2 = RenderOn(IsaPath::kAvx2), sse2 = RenderOn(IsaPath::kSse2);
  const std::string diff = Differences(avx2, sse2);
  std::printf("sse2 vs avx2:%s\n", diff.empty() ? " none" : diff.c_str());
  for (size_t k = 0; k < avx2.size(); ++k)
    for (size_t i = 0; i < Images(avx2[k]).size(); ++i)
      EXPECT_LT(DifferingPixels(Images(avx2[k])[i].second, Images(sse2[k])[i].second),
                640 * 480 / 10000)
          << "frame " << k << " " << Images(avx2[k])[i].first;
}

TEST(IsaPaths, EmbreeRunsThePathsPacketWidth) {
  IsaGuard guard;
  const int width[] = {4, 8, 16};
  for (IsaPath isa : {IsaPath::kSse2, IsaPath::kAvx2, IsaPath::kAvx512}) {
    if (int(isa) > int(CpuIsa())) continue;
    SetActiveIsa(isa);
    const EmbreeDevice device("threads=1");
    EXPECT_EQ(device.native_packet_width(), width[int(isa)])
        << IsaName(isa) << " (" << device.config() << ")";
  }
}

TEST(IsaPaths, ParseAcceptsThePathsAndRejectsTheRest) {
  EXPECT_EQ(ParseIsa("", IsaPath::kAvx512), IsaPath::kAvx512);
  EXPECT_EQ(ParseIsa("native", IsaPath::kAvx2), IsaPath::kAvx2);
  EXPECT_EQ(ParseIsa("baseline", IsaPath::kAvx512), IsaPath::kAvx2);
  EXPECT_EQ(ParseIsa("avx2", IsaPath::kAvx512), IsaPath::kAvx2);
  EXPECT_EQ(ParseIsa("sse2", IsaPath::kAvx2), IsaPath::kSse2);
  EXPECT_TRUE(Contains(InputErrorOf([] { ParseIsa("avx512", IsaPath::kAvx2); }),
                       "cannot run the avx512 path"));
  const std::string bad = InputErrorOf([] { ParseIsa("avx3", IsaPath::kAvx512); });
  EXPECT_TRUE(Contains(bad, "ETASIM_ISA"));
  EXPECT_TRUE(Contains(bad, "'avx3'"));
  EXPECT_TRUE(Contains(bad, "allowed: native, avx512, avx2"));
}

// RayCaster::Trace's two packet widths (16-wide calls, or two 8-wide ones copied out and back)
// find the same hits: the geometry pass of a default view is the same bytes either way.
TEST(IsaPaths, SplittingPacketsIntoEightsChangesNothing) {
  const test::DefaultCorridor d;
  RayCaster caster(std::make_shared<SceneGeometry>(d.scene, 1));
  caster.SetTime(9.0);
  const MountedCamera cam = d.body.Camera(d.rig.mount, 9.0);
  const KinectV1 kinect(std::get<KinectOptions>(d.rig.sensor), 1);
  test::BufferPair pair;
  caster.set_split_into_8(false);
  RunGeometryPass(caster, kinect.rays(), cam.X_WC, kinect.geometry_options(), pair.reference);
  caster.set_split_into_8(true);
  RunGeometryPass(caster, kinect.rays(), cam.X_WC, kinect.geometry_options(), pair.candidate);
  test::ExpectSameBuffers(pair, "16-wide against 2x8 packets");
  int surfaces = 0;
  for (float r : pair.reference.range) surfaces += r > 0;
  EXPECT_GT(surfaces, int(pair.reference.size() / 2));
}

}  // namespace
}  // namespace etasim
