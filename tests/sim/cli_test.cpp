// Black-box tests of the `etasim` binary: exit codes, one-line errors, output folders.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "scenes/gltf_io.h"
#include "scenes/scenario_loader.h"
#include "test_support.h"

namespace etasim {
namespace {

namespace fs = std::filesystem;
using test::IsOneLine;
using test::List;
using test::ReadFile;
using test::RunEtasim;
using test::TempDir;

std::string Data(const std::string& name) {
  return std::string(ETASIM_TEST_DATA) + "/" + name;
}

// Sorted file names in dir that end in `ext`.
std::vector<std::string> FilesWith(const std::string& dir, const std::string& ext) {
  std::vector<std::string> names;
  for (const auto& n : List(dir))
    if (fs::path(n).extension() == ext) names.push_back(n);
  return names;
}

// Data rows (not comments) of a TUM index file, split into fields.
std::vector<std::vector<std::string>> Rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(ReadFile(path));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    rows.emplace_back(std::istream_iterator<std::string>(fields),
                      std::istream_iterator<std::string>());
  }
  return rows;
}

// ---------------------------------------------------------------------------------------------
// Bad input: exit code 2, one line, nothing left behind.

struct BadInput {
  const char* file;
  std::vector<std::string> expected;  ///< parts the message must contain
};

// Names the fixture in test output instead of dumping the struct's bytes.
void PrintTo(const BadInput& bad, std::ostream* os) {
  *os << bad.file;
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ExitsWithTwoPrintsOneLineAndLeavesNothing) {
  const BadInput& bad = GetParam();
  const std::string parent = TempDir(std::string("bad_") + bad.file);
  const std::string out = parent + "/out";
  std::string output;
  const int rc =
      RunEtasim("render '" + Data(bad.file) + "' --frames 1 --out '" + out + "'", &output);
  EXPECT_EQ(rc, 2) << output;
  EXPECT_TRUE(IsOneLine(output));
  EXPECT_EQ(output.rfind("etasim: ", 0), 0u) << output;
  for (const auto& part : bad.expected) EXPECT_TRUE(Contains(output, part));
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(List(parent).empty()) << "left behind: " << List(parent).front();  // no staging
  fs::remove_all(parent);
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BadInputTest,
    ::testing::Values(
        BadInput{
            "bad_unknown_key.yaml",
            {"bad_unknown_key.yaml:6: world.corridor.lenght: unknown key (allowed: ", "length"}},
        BadInput{"bad_wrong_type.yaml",
                 {"bad_wrong_type.yaml:6: world.corridor.width: 'wide' is not a number"}},
        BadInput{"bad_negative_size.yaml",
                 {"bad_negative_size.yaml:6: world.obstacles[0].size: '-0.4' is out of range"}},
        BadInput{"bad_malformed.yaml", {"bad_malformed.yaml:6: malformed YAML"}},
        BadInput{"bad_missing_mesh.yaml",
                 {"bad_missing_mesh.yaml:6: world.obstacles[0].mesh: "
                  "'models/does_not_exist.glb': no such file"}},
        BadInput{"bad_broken_gltf.yaml", {Data("broken.glb") + ": broken glTF"}}),
    [](const ::testing::TestParamInfo<BadInput>& info) {
      std::string name = fs::path(info.param.file).stem();
      std::replace(name.begin(), name.end(), '.', '_');
      return name;
    });

TEST(Cli, MissingScenarioFile) {
  const std::string parent = TempDir("cli_missing");
  std::string output;
  EXPECT_EQ(
      RunEtasim("render /nonexistent/etasim/nothing.yaml --frames 1 --out '" + parent + "/out'",
                &output),
      2);
  EXPECT_TRUE(IsOneLine(output));
  EXPECT_TRUE(Contains(output, "/nonexistent/etasim/nothing.yaml: no such scenario file"));
  EXPECT_TRUE(List(parent).empty());
  fs::remove_all(parent);
}

TEST(Cli, ZeroFramesIsAUsageError) {
  const std::string parent = TempDir("cli_frames0");
  std::string output;
  EXPECT_EQ(RunEtasim("render --frames 0 --out '" + parent + "/out'", &output), 2);
  EXPECT_TRUE(IsOneLine(output));
  EXPECT_TRUE(Contains(output, "--frames"));
  EXPECT_TRUE(List(parent).empty());
  fs::remove_all(parent);
}

// Every numeric option of every command goes through sim/cli/cli_checks.h: CLI::Range let NaN pass
// (`--start nan` stamped every frame `nan`, issue 15) and an open range let infinity pass.
struct BadNumber {
  const char* args;      ///< OUT stands for an output path in a fresh folder
  const char* expected;  ///< part of the one line
};

void PrintTo(const BadNumber& bad, std::ostream* os) {
  *os << bad.args;
}

class BadNumberTest : public ::testing::TestWithParam<BadNumber> {};

TEST_P(BadNumberTest, IsAUsageErrorOfOneLineNamingFlagValueAndRange) {
  const std::string parent = TempDir("cli_bad_number");
  std::string args = GetParam().args;
  const size_t at = args.find("OUT");
  if (at != std::string::npos) args.replace(at, 3, "'" + parent + "/out'");
  std::string output;
  EXPECT_EQ(RunEtasim(args, &output), 2) << output;
  EXPECT_TRUE(IsOneLine(output));
  EXPECT_EQ(output.rfind("etasim: ", 0), 0u) << output;
  EXPECT_TRUE(Contains(output, GetParam().expected));
  EXPECT_TRUE(List(parent).empty());  // nothing written, nothing staged
  fs::remove_all(parent);
}

INSTANTIATE_TEST_SUITE_P(
    EveryCommand, BadNumberTest,
    ::testing::Values(
        BadNumber{"render --start nan --frames 1 --out OUT",
                  "--start: 'nan' is not a finite number (allowed 0..1e+06)"},
        BadNumber{"render --start inf --frames 1 --out OUT",
                  "--start: 'inf' is not a finite number"},
        BadNumber{"render --start -1 --frames 1 --out OUT",
                  "--start: '-1' is out of range (allowed 0..1e+06)"},
        BadNumber{"render --frames nan --out OUT",
                  "--frames: 'nan' is not a finite number (allowed 1..3000)"},
        BadNumber{"render -n 2.5 --out OUT", "--frames: '2.5' is not an integer (allowed 1..3000)"},
        BadNumber{"detect default --frames 1e3 --out OUT",
                  "--frames: '1e3' is not written in digits"},
        BadNumber{"render --frames 1 --jobs ten --out OUT",
                  "--jobs: 'ten' is not a number (allowed 1..1024)"},
        BadNumber{"render --frames 1 --seed 9007199254740993 --out OUT",
                  "--seed: '9007199254740993' is out of range (allowed 0..9007199254740992)"},
        BadNumber{"detect default --start nan --frames 1 --out OUT",
                  "--start: 'nan' is not a finite number"},
        BadNumber{"detect default --overlays inf --out OUT",
                  "--overlays: 'inf' is not a finite number"},
        BadNumber{"scene export default OUT --time nan", "--time: 'nan' is not a finite number"},
        BadNumber{"scene export default OUT -t -infinity",
                  "--time: '-infinity' is not a finite number"},
        BadNumber{"bench render --time nan", "--time: 'nan' is not a finite number"},
        BadNumber{"bench detect --reps inf", "--reps: 'inf' is not a finite number"},
        BadNumber{"trial --walkers 1e999 --out OUT", "--walkers: '1e999' is not a finite number"},
        BadNumber{"trial --seed nan --out OUT", "--seed: 'nan' is not a finite number"},
        BadNumber{"trial --compute-time nan --out OUT", "--compute-time"},
        BadNumber{"encodings compare none --walkers nan --out OUT",
                  "--walkers: 'nan' is not a finite number"},
        BadNumber{"reproduce detection --frames nan --json OUT",
                  "--frames: 'nan' is not a finite number"},
        BadNumber{"reproduce trials --walkers -inf --json OUT",
                  "--walkers: '-inf' is not a finite number"},
        BadNumber{"calibrate --walkers nan --out OUT", "--walkers: 'nan' is not a finite number"}));

// Scenario files that YAML::Load read silently (a duplicate key, a start far outside any world)
// stop the run with one line naming the file and line.
TEST(Cli, DuplicateKeysAndHugePositionsInAScenarioAreInputErrors) {
  const std::string parent = TempDir("cli_bad_values");
  const std::string dup = parent + "/dup.yaml", far = parent + "/far.yaml";
  std::ofstream(dup) << "world:\n  corridor:\n    length: 30\n    length: abc\n";
  std::ofstream(far)
      << "world:\n  obstacles:\n    - {kind: box, at: [0, 5]}\nwalker: {start: [0, 1e39]}\n";
  std::string output;
  EXPECT_EQ(RunEtasim("render '" + dup + "' --frames 1 --out '" + parent + "/out'", &output), 2);
  EXPECT_TRUE(IsOneLine(output));
  EXPECT_TRUE(Contains(output, dup + ":4: world.corridor.length: duplicate key (first on line 3;"));
  EXPECT_EQ(RunEtasim("render '" + far + "' --walk --frames 1 --out '" + parent + "/out'", &output),
            2);
  EXPECT_TRUE(IsOneLine(output));
  EXPECT_TRUE(
      Contains(output, far + ":4: walker.start: '1e39' is out of range (allowed -1000..1000)"));
  EXPECT_FALSE(fs::exists(parent + "/out"));
  fs::remove_all(parent);
}

TEST(Cli, UnknownOptionAndMissingOutAreUsageErrors) {
  std::string output;
  EXPECT_EQ(RunEtasim("render --frobnicate", &output), 2);
  EXPECT_TRUE(IsOneLine(output));
  EXPECT_EQ(RunEtasim("render --frames 1", &output), 2);  // --out is required
  EXPECT_TRUE(Contains(output, "--out"));
  EXPECT_EQ(RunEtasim("", &output), 2);  // a subcommand is required
}

TEST(Cli, HelpExitsZero) {
  std::string output;
  EXPECT_EQ(RunEtasim("--help", &output), 0);
  EXPECT_TRUE(Contains(output, "render"));
  EXPECT_TRUE(Contains(output, "scene"));
  EXPECT_EQ(RunEtasim("render --help", &output), 0);
  EXPECT_TRUE(Contains(output, "--frames"));
  EXPECT_TRUE(Contains(output, "--out"));
  EXPECT_TRUE(Contains(output, "--seed"));
}

// A bad ETASIM_ISA (scenes/isa_path.h) is an input error before any work; --version names the path.
TEST(Cli, IsaPathFromTheEnvironment) {
  const char* saved = std::getenv("ETASIM_ISA");
  const std::string restore = saved ? saved : "";
  std::string bad, sse2;
  setenv("ETASIM_ISA", "avx3", 1);
  const int bad_rc = RunEtasim("--version", &bad);
  setenv("ETASIM_ISA", "sse2", 1);
  const int sse2_rc = RunEtasim("--version", &sse2);
  if (saved)
    setenv("ETASIM_ISA", restore.c_str(), 1);
  else
    unsetenv("ETASIM_ISA");
  EXPECT_EQ(bad_rc, 2);
  EXPECT_TRUE(
      Contains(bad, "ETASIM_ISA: 'avx3' is not an ISA path (allowed: native, avx512, avx2"));
  EXPECT_TRUE(IsOneLine(bad)) << bad;
  EXPECT_EQ(sse2_rc, 0);
  EXPECT_TRUE(Contains(sse2, "isa path sse2"));
  EXPECT_TRUE(Contains(sse2, "native packets of 4"));
}

TEST(Cli, SceneExportWritesTheScene) {
  const std::string dir = TempDir("cli_export");
  const std::string file = dir + "/scene.glb";
  std::string output;
  ASSERT_EQ(RunEtasim("scene export default '" + file + "'", &output), 0) << output;
  ASSERT_TRUE(fs::is_regular_file(file));
  EXPECT_EQ(ReadFile(file).substr(0, 4), "glTF");
  const Scene scene = BuildScene(DefaultScenario());
  size_t triangles = 0;
  for (const auto& m : LoadGltf(file, SemanticClass::kObstacle, "x"))
    triangles += m.mesh.triangles.size();
  EXPECT_EQ(triangles, scene.TriangleCount());
  EXPECT_TRUE(Contains(output, std::to_string(scene.TriangleCount()) + " triangles"));
  EXPECT_EQ(List(dir), std::vector<std::string>{"scene.glb"});  // no temporary left

  EXPECT_EQ(RunEtasim("scene export default '" + dir + "/scene.obj'", &output), 2);
  EXPECT_TRUE(IsOneLine(output));
  EXPECT_TRUE(Contains(output, "must end in .glb or .gltf"));
  fs::remove_all(dir);
}

TEST(Cli, SceneInfoListsInstances) {
  std::string output;
  ASSERT_EQ(RunEtasim("scene info default", &output), 0) << output;
  const Scene scene = BuildScene(DefaultScenario());
  EXPECT_TRUE(Contains(output, "corridor-mixed"));
  EXPECT_TRUE(Contains(output, std::to_string(scene.TriangleCount()) + " triangles"));
  ASSERT_GT(scene.instances.size(), 10u);
  for (size_t i = 1; i < scene.instances.size(); ++i)
    EXPECT_TRUE(Contains(output, " " + scene.instances[i].name + " "));
  for (const char* name : {"floor", "windows_left", "stairs_0", "fire_extinguisher_0", "box_1",
                           "sign_2", "plant_pot_3", "trash_bin_4", "person_0"})
    EXPECT_TRUE(Contains(output, name));
}

TEST(Cli, SceneInfoOfABadScenarioIsOneLine) {
  std::string output;
  EXPECT_EQ(RunEtasim("scene info '" + Data("bad_negative_size.yaml") + "'", &output), 2);
  EXPECT_TRUE(IsOneLine(output));
  EXPECT_TRUE(Contains(output, "world.obstacles[0].size"));
}

// ---------------------------------------------------------------------------------------------
// Render output

TEST(Cli, RenderWritesATumFolderWithGroundTruth) {
  const std::string parent = TempDir("cli_render");
  const std::string out = parent + "/run";
  std::string output;
  ASSERT_EQ(RunEtasim("render --frames 2 --out '" + out + "'", &output), 0) << output;
  EXPECT_EQ(List(parent), std::vector<std::string>{"run"});  // staging renamed into place

  for (const char* f :
       {"rgb.txt", "depth.txt", "groundtruth.txt", "accelerometer.txt", "classes.json",
        "instances.json", "metadata.json", "preview/overview_0000.png"})
    EXPECT_TRUE(fs::is_regular_file(out + "/" + f)) << f;
  const std::vector<std::string> stamps = {"0.000000.png", "0.100000.png"};
  EXPECT_EQ(FilesWith(out + "/depth", ".png"), stamps);
  EXPECT_EQ(FilesWith(out + "/rgb", ".png"), stamps);
  EXPECT_EQ(FilesWith(out + "/truth/class", ".png"), stamps);
  EXPECT_EQ(FilesWith(out + "/truth/depth", ".png"), stamps);
  EXPECT_EQ(FilesWith(out + "/cloud", ".pcd"),
            (std::vector<std::string>{"0.000000.pcd", "0.100000.pcd"}));
  EXPECT_EQ(ReadFile(out + "/cloud/0.000000.pcd").rfind("# .PCD", 0), 0u);

  // Index files: one row per frame, pointing at the images.
  const auto depth_rows = Rows(out + "/depth.txt");
  ASSERT_EQ(depth_rows.size(), 2u);
  EXPECT_EQ(depth_rows[1], (std::vector<std::string>{"0.100000", "depth/0.100000.png"}));
  const auto gt = Rows(out + "/groundtruth.txt");
  ASSERT_EQ(gt.size(), 2u);
  ASSERT_EQ(gt[0].size(), 8u);
  EXPECT_EQ(Rows(out + "/accelerometer.txt").size(), 2u);
  EXPECT_EQ(Rows(out + "/rgb.txt").size(), 2u);

  const auto meta = nlohmann::json::parse(ReadFile(out + "/metadata.json"));
  EXPECT_EQ(meta["frames"], 2);
  EXPECT_EQ(meta["seed"], 7);
  EXPECT_EQ(meta["scenario"], "corridor-mixed");
  EXPECT_EQ(meta["sensor"]["depth_png_scale"], 5000);
  const auto classes = nlohmann::json::parse(ReadFile(out + "/classes.json"));
  EXPECT_EQ(classes["1"]["name"], "floor");
  EXPECT_EQ(classes["7"]["name"], "person");
  EXPECT_EQ(classes["7"]["obstacle"], true);
  const auto instances = nlohmann::json::parse(ReadFile(out + "/instances.json"));
  const Scene scene = BuildScene(DefaultScenario());
  ASSERT_EQ(instances.size(), scene.instances.size());
  for (size_t i = 0; i < instances.size(); ++i) {
    EXPECT_EQ(instances[i]["id"], i);
    EXPECT_EQ(instances[i]["name"], scene.instances[i].name);
  }

  // Camera pose of frame 0 and intrinsics: where the floor must be in the depth image.
  auto num = [](const std::string& s) { return std::stod(s); };
  const Eigen::Vector3d t_WC(num(gt[0][1]), num(gt[0][2]), num(gt[0][3]));
  const Eigen::Quaterniond q_WC(num(gt[0][7]), num(gt[0][4]), num(gt[0][5]), num(gt[0][6]));
  const Eigen::Matrix3d R_WC = q_WC.normalized().toRotationMatrix();
  EXPECT_NEAR(t_WC.z(), 1.0, 0.01);  // belt height of the default scenario
  const auto& K = meta["sensor"]["intrinsics"];
  const double fx = K["fx"], fy = K["fy"], cx = K["cx"], cy = K["cy"];

  const cv::Mat depth = cv::imread(out + "/depth/0.000000.png", cv::IMREAD_ANYDEPTH);
  const cv::Mat truth = cv::imread(out + "/truth/depth/0.000000.png", cv::IMREAD_ANYDEPTH);
  const cv::Mat cls = cv::imread(out + "/truth/class/0.000000.png", cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(depth.empty());
  ASSERT_FALSE(truth.empty());
  ASSERT_FALSE(cls.empty());
  EXPECT_EQ(depth.type(), CV_16U);
  EXPECT_EQ(truth.type(), CV_16U);
  EXPECT_EQ(cls.type(), CV_8U);
  EXPECT_EQ(depth.cols, int(K["width"]));
  EXPECT_EQ(depth.rows, int(K["height"]));
  ASSERT_EQ(cls.size(), truth.size());

  // Floor pixels: true depth = ray-plane intersection with z = 0, stored as depth * 5000.
  int floor_pixels = 0, truth_ok = 0, observed = 0;
  std::vector<double> errors;
  for (int v = 0; v < truth.rows; v += 2)
    for (int u = 0; u < truth.cols; u += 2) {
      if (cls.at<uint8_t>(v, u) != uint8_t(SemanticClass::kFloor)) continue;
      const Eigen::Vector3d ray_W = R_WC * Eigen::Vector3d((u - cx) / fx, (v - cy) / fy, 1.0);
      if (ray_W.z() >= -1e-3) continue;
      const double z = -t_WC.z() / ray_W.z();  // depth along the optical axis
      if (z > 6.0) continue;
      ++floor_pixels;
      truth_ok += std::abs(truth.at<uint16_t>(v, u) / 5000.0 - z) < 2e-3;
      const uint16_t d = depth.at<uint16_t>(v, u);
      if (z > 1.0 && z < 3.5 && d > 0) {
        ++observed;
        errors.push_back(std::abs(d / 5000.0 - z));
      }
    }
  ASSERT_GT(floor_pixels, 1000);
  EXPECT_GT(truth_ok, 0.99 * floor_pixels);
  ASSERT_GT(observed, 500);
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.05);  // the sensor's depth, in the same units
  fs::remove_all(parent);
}

TEST(Cli, RenderIsDeterministicForASeedAndAnyJobCount) {
  const std::string parent = TempDir("cli_determinism");
  std::string output;
  const std::string common = " --frames 2 --no-pcd --quiet";
  ASSERT_EQ(RunEtasim("render --seed 11 --jobs 1 --out '" + parent + "/a'" + common, &output), 0)
      << output;
  ASSERT_EQ(RunEtasim("render --seed 11 --jobs 2 --out '" + parent + "/b'" + common, &output), 0)
      << output;
  ASSERT_EQ(RunEtasim("render --seed 11 --jobs 2 --out '" + parent + "/c'" + common, &output), 0)
      << output;
  ASSERT_EQ(RunEtasim("render --seed 12 --jobs 2 --out '" + parent + "/d'" + common, &output), 0)
      << output;
  const std::vector<std::string> stamps = {"0.000000.png", "0.100000.png"};
  ASSERT_EQ(FilesWith(parent + "/a/depth", ".png"), stamps);
  for (const std::string run : {"b", "c"}) {
    SCOPED_TRACE(run);
    for (const auto& s : stamps)
      EXPECT_TRUE(ReadFile(parent + "/a/depth/" + s) ==
                  ReadFile(parent + "/" + run + "/depth/" + s))
          << s;
    EXPECT_EQ(ReadFile(parent + "/a/groundtruth.txt"),
              ReadFile(parent + "/" + run + "/groundtruth.txt"));
  }
  // Another seed: other noise, same trajectory.
  for (const auto& s : stamps)
    EXPECT_FALSE(ReadFile(parent + "/a/depth/" + s) == ReadFile(parent + "/d/depth/" + s)) << s;
  EXPECT_EQ(ReadFile(parent + "/a/groundtruth.txt"), ReadFile(parent + "/d/groundtruth.txt"));
  EXPECT_EQ(nlohmann::json::parse(ReadFile(parent + "/d/metadata.json"))["seed"], 12);
  fs::remove_all(parent);
}

TEST(Cli, RefusesToOverwriteAForeignFolder) {
  const std::string parent = TempDir("cli_foreign");
  const std::string out = parent + "/mine";
  fs::create_directories(out);
  std::ofstream(out + "/notes.txt") << "keep me\n";
  std::string output;
  EXPECT_EQ(RunEtasim("render --frames 1 --quiet --out '" + out + "'", &output), 2);
  EXPECT_TRUE(IsOneLine(output));
  EXPECT_TRUE(Contains(output, "refusing to overwrite"));
  EXPECT_TRUE(Contains(output, out));
  EXPECT_EQ(List(out), std::vector<std::string>{"notes.txt"});
  EXPECT_EQ(ReadFile(out + "/notes.txt"), "keep me\n");
  EXPECT_EQ(List(parent), std::vector<std::string>{"mine"});  // no staging folder
  // A file where the folder should be is refused too.
  std::ofstream(parent + "/file") << "x";
  EXPECT_EQ(RunEtasim("render --frames 1 --quiet --out '" + parent + "/file'", &output), 2);
  EXPECT_TRUE(IsOneLine(output));
  EXPECT_EQ(ReadFile(parent + "/file"), "x");
  fs::remove_all(parent);
}

TEST(Cli, ReplacesAnEarlierOutputAndAcceptsAnEmptyFolder) {
  const std::string parent = TempDir("cli_replace");
  const std::string out = parent + "/run";
  fs::create_directories(out);  // empty: fine
  std::string output;
  ASSERT_EQ(RunEtasim("render --frames 1 --no-pcd --quiet --out '" + out + "'", &output), 0)
      << output;
  EXPECT_EQ(FilesWith(out + "/depth", ".png").size(), 1u);
  std::ofstream(out + "/metadata.json") << "from an older run\n";  // a file etasim wrote

  // A failing run leaves the earlier output alone.
  EXPECT_EQ(RunEtasim("render '" + Data("bad_wrong_type.yaml") + "' --frames 1 --out '" + out + "'",
                      &output),
            2);
  EXPECT_EQ(ReadFile(out + "/metadata.json"), "from an older run\n");
  EXPECT_EQ(FilesWith(out + "/depth", ".png").size(), 1u);

  // A successful one replaces it entirely (files the user added are refused instead:
  // tests/sim/output_paths_test.cpp).
  ASSERT_EQ(RunEtasim("render --frames 2 --no-pcd --quiet --out '" + out + "'", &output), 0)
      << output;
  EXPECT_NE(ReadFile(out + "/metadata.json"), "from an older run\n");
  EXPECT_EQ(FilesWith(out + "/depth", ".png").size(), 2u);
  EXPECT_EQ(Rows(out + "/depth.txt").size(), 2u);
  EXPECT_EQ(List(parent), std::vector<std::string>{"run"});
  fs::remove_all(parent);
}

}  // namespace
}  // namespace etasim
