// The bad-input catalogue (issue 14, "Hardening"): malformed scenarios, encodings, walker
// profiles, glTF files, TUM folders, command-line values, output paths and limits, each run
// through the built etasim binary. Every case must exit 2 with exactly one line naming the
// file, key or flag, leave no output and touch nothing in its folder. The data files are in
// tests/bad_input/; cases that need large or derived inputs make them in their folder first.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "test_support.h"

namespace etasim {
namespace {

namespace fs = std::filesystem;
using test::IsOneLine;
using test::ReadFile;
using test::RunEtasim;
using test::RunEtasimIn;
using test::TempDir;

const std::string kData = std::string(ETASIM_SOURCE_DIR) + "/tests/bad_input";

struct Case {
  const char* name;
  /// Makes the case's inputs in its folder (may be empty).
  std::function<void(const std::string& dir)> setup;
  /// etasim's arguments, run in the case's folder; {D} is tests/bad_input.
  std::string args;
  /// What the one line must contain: the file, key or flag, and the value or the limit.
  std::vector<std::string> expected;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

void Write(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// A scenario in `dir`/in.yaml of a corridor with `obstacle` (one flow mapping) as its obstacle.
std::string WithObstacle(const std::string& dir, const std::string& obstacle) {
  Write(dir + "/in.yaml",
        "world:\n  corridor: {length: 10}\n  obstacles:\n    - " + obstacle + "\n");
  return "render in.yaml --frames 1 --no-pcd -q --out out";
}

std::function<void(const std::string&)> MeshObstacle(const std::string& mesh) {
  return [mesh](const std::string& dir) {
    WithObstacle(dir, "{mesh: '" + (mesh[0] == '/' ? mesh : dir + "/" + mesh) + "', at: [0, 5]}");
  };
}
const std::string kRenderIn = "render in.yaml --frames 1 --no-pcd -q --out out";

// A scenario with `n` copies of the list entry `entry` under world.`key`.
std::function<void(const std::string&)> Many(const std::string& key, const std::string& entry,
                                             size_t n) {
  return [=](const std::string& dir) {
    std::string text = "world:\n  corridor: {length: 30}\n  " + key + ":\n";
    text.reserve(text.size() + n * (entry.size() + 7));
    for (size_t i = 0; i < n; ++i) text += "    - " + entry + "\n";
    Write(dir + "/in.yaml", text);
  };
}

const std::string kPlantPot = std::string(ETASIM_SOURCE_DIR) + "/assets/models/plant_pot.glb";

// plant_pot.glb with `edit` applied to its bytes, as `dir`/pot.glb.
std::function<void(const std::string&)> EditedPot(std::function<void(std::string&)> edit) {
  return [edit](const std::string& dir) {
    std::string bytes = ReadFile(kPlantPot);
    edit(bytes);
    Write(dir + "/pot.glb", bytes);
    WithObstacle(dir, "{mesh: pot.glb, at: [0, 5]}");
  };
}

// A TUM folder rendered once (one frame of the default scenario), copied into each case.
const std::string& RenderedTum() {
  static const std::string folder = [] {
    const std::string dir = TempDir("catalogue_tum") + "/tum";
    std::string output;
    EXPECT_EQ(RunEtasim("render default --frames 1 --no-pcd -q --out '" + dir + "'", &output), 0)
        << output;
    return dir;
  }();
  return folder;
}

// The rendered TUM folder in `dir`/tum with `edit` applied to it.
std::function<void(const std::string&)> EditedTum(
    std::function<void(const std::string& tum)> edit) {
  return [edit](const std::string& dir) {
    fs::copy(RenderedTum(), dir + "/tum", fs::copy_options::recursive);
    edit(dir + "/tum");
  };
}
const std::string kDetectTum = "detect tum --frames 1 -q --out out";
const std::string kFrame = "0.000000.png";

cv::Size DepthSize(const std::string& tum) {
  return cv::imread(tum + "/depth/" + kFrame, cv::IMREAD_UNCHANGED).size();
}

// Everything in `dir` (recursively) with its size and modification time: the run must leave
// this exactly as it was.
std::map<std::string, std::string> Snapshot(const std::string& dir) {
  std::map<std::string, std::string> entries;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const auto rel = fs::relative(e.path(), dir).string();
    std::string what = e.is_directory() ? "dir" : std::to_string(e.file_size());
    // Two appends, not " " + string: GCC 12 -O2 warns (-Wrestrict, a false positive) on that.
    what += ' ';
    what += std::to_string(e.last_write_time().time_since_epoch().count());
    entries[rel] = what;
  }
  return entries;
}

class BadInputCatalogue : public ::testing::TestWithParam<Case> {};

// Runs one case and checks the contract.
void Check(const Case& c) {
  const std::string dir = TempDir(std::string("catalogue_") + c.name);
  if (c.setup) c.setup(dir);
  const auto before = Snapshot(dir);
  std::string args = c.args;
  for (size_t i; (i = args.find("{D}")) != std::string::npos;) args.replace(i, 3, kData);
  std::string output;
  const int rc = RunEtasimIn(dir, args, &output);
  EXPECT_EQ(rc, 2) << args << "\n" << output;
  EXPECT_TRUE(IsOneLine(output)) << args;
  EXPECT_EQ(output.rfind("etasim: ", 0), 0u) << output;
  EXPECT_GT(output.size(), std::string("etasim: \n").size());
  for (const auto& part : c.expected) EXPECT_TRUE(Contains(output, part)) << args;
  EXPECT_EQ(Snapshot(dir), before) << "the run left or changed files in its folder: " << args;
  fs::remove_all(dir);
}

TEST_P(BadInputCatalogue, ExitsTwoWithOneLineNamingItAndTouchesNothing) {
  Check(GetParam());
}

// Names the cases, grouped by what they feed etasim.
std::vector<Case> Cases() {
  const std::string D = "{D}/";
  auto render = [&](const std::string& file) {
    return "render " + D + file + " --frames 1 --no-pcd -q --out out";
  };
  auto trial = [&](const std::string& opts) {
    return "trial default --walkers 1 -q " + opts + " --out out";
  };
  return {
      // --- Scenarios.
      {"scenario_unknown_top_key",
       {},
       render("scenario_unknown_top_key.yaml"),
       {"scenario_unknown_top_key.yaml:3: wrld: unknown key (allowed: "}},
      {"scenario_malformed",
       {},
       render("scenario_malformed.yaml"),
       {"scenario_malformed.yaml:", "malformed YAML"}},
      {"scenario_duplicate_key",
       {},
       render("scenario_duplicate_key.yaml"),
       {"scenario_duplicate_key.yaml:4:", "corridor"}},
      {"scenario_seed_fraction",
       {},
       render("scenario_seed_fraction.yaml"),
       {"scenario_seed_fraction.yaml:2: seed: is not an integer"}},
      {"scenario_width_nan",
       {},
       render("scenario_width_nan.yaml"),
       {"scenario_width_nan.yaml:3: world.corridor.width"}},
      {"scenario_unknown_obstacle_kind",
       {},
       render("scenario_unknown_obstacle_kind.yaml"),
       {"scenario_unknown_obstacle_kind.yaml:4: world.obstacles[0].kind", "piano"}},
      {"scenario_obstacles_not_list",
       {},
       render("scenario_obstacles_not_list.yaml"),
       {"scenario_obstacles_not_list.yaml:3: world.obstacles", "is not a list"}},
      {"scenario_stairs_without_corridor",
       {},
       render("scenario_stairs_without_corridor.yaml"),
       {"scenario_stairs_without_corridor.yaml", "world.stairs: stairs need a corridor"}},
      {"scenario_not_a_mapping",
       {},
       render("scenario_not_a_mapping.yaml"),
       {"scenario_not_a_mapping.yaml"}},
      {"scenario_walker_count_zero",
       {},
       render("scenario_walker_count_zero.yaml"),
       {"scenario_walker_count_zero.yaml:2: walker.count", "'0'"}},
      {"scenario_unknown_profile",
       {},
       render("scenario_unknown_profile.yaml"),
       {"scenario_unknown_profile.yaml", "walker.profile: unknown profile 'astronaut'"}},
      {"scenario_unknown_encoding",
       {},
       "trial " + D + "scenario_unknown_encoding.yaml --walkers 1 -q --out out",
       {"scenario_unknown_encoding.yaml", "unknown encoding 'morse_code'"}},
      {"scenario_unknown_detector",
       {},
       "detect " + D + "scenario_unknown_detector.yaml --frames 1 -q --out out",
       {"scenario_unknown_detector.yaml", "crystal_ball"}},
      {"scenario_missing_world_gltf",
       {},
       render("scenario_missing_world_gltf.yaml"),
       {"scenario_missing_world_gltf.yaml:2: world.gltf: 'nowhere/building.glb': no such file"}},
      {"scenario_explicit_tag",
       {},
       render("scenario_explicit_tag.yaml"),
       {"scenario_explicit_tag.yaml:1"}},
      {"scenario_two_documents",
       {},
       render("scenario_two_documents.yaml"),
       {"scenario_two_documents.yaml"}},
      {"scenario_binary", {}, render("scenario_binary.yaml"), {"scenario_binary.yaml"}},
      {"scenario_missing",
       {},
       render("no_such_scenario.yaml"),
       {"no_such_scenario.yaml: no such scenario file"}},
      {"scenario_yaml_nested_10000_deep",
       [](const std::string& dir) {
         Write(dir + "/in.yaml",
               "seed: " + std::string(10000, '[') + std::string(10000, ']') + "\n");
       },
       kRenderIn,
       {"in.yaml"}},

      // --- Encodings (a trial loads the device's encoding before it runs).
      {"encoding_unknown_key",
       {},
       trial("--encoding " + D + "encoding_unknown_key.yaml"),
       {"encoding_unknown_key.yaml:1: actuators: missing"}},
      {"encoding_malformed",
       {},
       trial("--encoding " + D + "encoding_malformed.yaml"),
       {"encoding_malformed.yaml:2: actuators[0]"}},
      {"encoding_bad_modality",
       {},
       trial("--encoding " + D + "encoding_bad_modality.yaml"),
       {"encoding_bad_modality.yaml:2: modality", "telepathy"}},
      {"encoding_missing_file",
       {},
       trial("--encoding " + D + "no_such_encoding.yaml"),
       {"no such encoding file", "no_such_encoding.yaml"}},

      // --- Walker profiles (a user's own file, as --profile or walker.profile).
      {"profile_unknown_key",
       {},
       trial("--profile " + D + "profile_unknown_key.yaml"),
       {"profile_unknown_key.yaml:2: prefered_speed_sd: unknown key"}},
      {"profile_speed_out_of_range",
       {},
       trial("--profile " + D + "profile_speed_out_of_range.yaml"),
       {"profile_speed_out_of_range.yaml:1: preferred_speed", "'9'"}},
      {"profile_error_scale_zero",
       {},
       trial("--profile " + D + "profile_error_scale_zero.yaml"),
       {"profile_error_scale_zero.yaml:2: error_scale", "'0'"}},
      {"profile_missing_speed",
       {},
       trial("--profile " + D + "profile_missing_speed.yaml"),
       {"profile_missing_speed.yaml", "preferred_speed"}},
      {"profile_sd_above_speed",
       {},
       trial("--profile " + D + "profile_sd_above_speed.yaml"),
       {"profile_sd_above_speed.yaml", "speed_sd = 0.6 (allowed 0..preferred_speed)"}},
      {"profile_veer_negative",
       {},
       trial("--profile " + D + "profile_veer_negative.yaml"),
       {"profile_veer_negative.yaml:2: veer", "'-1'"}},
      {"profile_missing_file",
       {},
       trial("--profile " + D + "no_such_profile.yaml"),
       {"walker.profile: no such profile file", "no_such_profile.yaml"}},

      // --- glTF models (as a scenario's obstacle mesh).
      {"gltf_accessor_99",
       MeshObstacle(kData + "/gltf_accessor_99.gltf"),
       kRenderIn,
       {"in.yaml:4: world.obstacles[0].mesh: ", "gltf_accessor_99.gltf", "accessor out of bounds"}},
      {"gltf_accessor_minus1",
       MeshObstacle(kData + "/gltf_accessor_minus1.gltf"),
       kRenderIn,
       {"gltf_accessor_minus1.gltf", "POSITION"}},
      {"gltf_index_0x80000000",
       MeshObstacle(kData + "/gltf_index_0x80000000.gltf"),
       kRenderIn,
       {"gltf_index_0x80000000.gltf", "indices: element 2 is 2147483648"}},
      {"gltf_index_count_overflow",
       MeshObstacle(kData + "/gltf_index_count_overflow.gltf"),
       kRenderIn,
       {"gltf_index_count_overflow.gltf", "count 2147483647"}},
      {"gltf_extras_nested_20000_deep",
       [](const std::string& dir) {
         std::string text = ReadFile(kData + "/gltf_ok_triangle.gltf");
         const std::string node = "{\n   \"mesh\": 0\n  }";
         const size_t at = text.find(node);
         ASSERT_NE(at, std::string::npos);
         std::string deep;
         for (int i = 0; i < 20000; ++i) deep += "{\"a\":";
         deep += "1" + std::string(20000, '}');
         text.replace(at, node.size(), "{\"mesh\": 0, \"extras\": " + deep + "}");
         Write(dir + "/deep.gltf", text);
         WithObstacle(dir, "{mesh: deep.gltf, at: [0, 5]}");
       },
       kRenderIn,
       {"deep.gltf", "JSON nested deeper than 64 levels"}},
      {"glb_truncated",
       EditedPot([](std::string& b) { b.resize(b.size() / 2); }),
       kRenderIn,
       {"pot.glb", "broken glTF"}},
      {"glb_chunk_length_flipped",
       EditedPot([](std::string& b) { b[12] = b[13] = b[14] = b[15] = '\xff'; }),
       kRenderIn,
       {"pot.glb", "broken glTF"}},
      {"glb_binary_chunk_flipped",
       EditedPot([](std::string& b) {
         uint32_t json = 0;
         std::memcpy(&json, b.data() + 12, 4);
         for (size_t i = 20 + json + 8; i < b.size(); ++i) b[i] = char(~b[i]);
       }),
       kRenderIn,
       {"pot.glb", "POSITION"}},
      {"glb_not_a_gltf",
       [](const std::string& dir) {
         Write(dir + "/text.glb", "this is not a model\n");
         WithObstacle(dir, "{mesh: text.glb, at: [0, 5]}");
       },
       kRenderIn,
       {"text.glb", "broken glTF"}},

      // --- TUM RGB-D folders (etasim detect on a folder).
      {"tum_depth_1x1",
       EditedTum([](const std::string& t) {
         cv::imwrite(t + "/depth/" + kFrame, cv::Mat(1, 1, CV_16UC1, cv::Scalar(1000)));
       }),
       kDetectTum,
       {"depth/" + kFrame, "1x1 pixels (allowed: "}},
      {"tum_depth_half_size",
       EditedTum([](const std::string& t) {
         const cv::Size s = DepthSize(t);
         cv::imwrite(t + "/depth/" + kFrame,
                     cv::Mat(s.height / 2, s.width / 2, CV_16UC1, cv::Scalar(1000)));
       }),
       kDetectTum,
       {"depth/" + kFrame, "pixels (allowed: "}},
      {"tum_depth_1x100000",
       EditedTum([](const std::string& t) {
         cv::imwrite(t + "/depth/" + kFrame, cv::Mat(100000, 1, CV_16UC1, cv::Scalar(1000)));
       }),
       kDetectTum,
       {"depth/" + kFrame, "1x100000 pixels"}},
      {"tum_depth_8bit",
       EditedTum([](const std::string& t) {
         cv::imwrite(t + "/depth/" + kFrame, cv::Mat(DepthSize(t), CV_8UC1, cv::Scalar(10)));
       }),
       kDetectTum,
       {"depth/" + kFrame, "8-bit 1-channel image (allowed: 16-bit 1-channel"}},
      {"tum_depth_missing",
       EditedTum([](const std::string& t) { fs::remove(t + "/depth/" + kFrame); }),
       kDetectTum,
       {"depth/" + kFrame, "no such file"}},
      // libpng printed "libpng error: ..." before etasim's line for these until the bytes were
      // checked before decoding (sensors/png_check.h).
      {"tum_depth_truncated",
       EditedTum([](const std::string& t) {
         const std::string p = t + "/depth/" + kFrame;
         const std::string b = ReadFile(p);
         Write(p, b.substr(0, b.size() / 2));
       }),
       kDetectTum,
       {"depth/" + kFrame, "not a readable image", "truncated: chunk IDAT"}},
      {"tum_depth_garbage",
       EditedTum([](const std::string& t) {
         Write(t + "/depth/" + kFrame, "\x89PNG\r\n\x1a\n garbage, not chunks");
       }),
       kDetectTum,
       {"depth/" + kFrame, "not a readable image", "the first chunk is bage, not a 13-byte IHDR"}},
      {"tum_depth_byte_flipped",
       EditedTum([](const std::string& t) {
         const std::string p = t + "/depth/" + kFrame;
         std::string b = ReadFile(p);
         b[b.find("IDAT") + 100] ^= 0x20;
         Write(p, b);
       }),
       kDetectTum,
       {"depth/" + kFrame, "not a readable image", "IDAT at byte 33 has a wrong CRC"}},
      {"tum_depth_empty",
       EditedTum([](const std::string& t) { Write(t + "/depth/" + kFrame, ""); }),
       kDetectTum,
       {"depth/" + kFrame, "not a readable image"}},
      {"tum_player_mask_rgb",
       EditedTum([](const std::string& t) {
         fs::create_directories(t + "/player");
         cv::imwrite(t + "/player/" + kFrame, cv::Mat(DepthSize(t), CV_8UC3, cv::Scalar(1, 1, 1)));
       }),
       kDetectTum,
       {"player/" + kFrame, "8-bit 3-channel image (allowed: 8-bit 1-channel"}},
      {"tum_truth_class_missing",
       EditedTum([](const std::string& t) { fs::remove(t + "/truth/class/" + kFrame); }),
       kDetectTum,
       {"truth/class/" + kFrame, "no such file"}},
      {"tum_truth_instance_wrong_type",
       EditedTum([](const std::string& t) {
         cv::imwrite(t + "/truth/instance/" + kFrame,
                     cv::Mat(DepthSize(t), CV_8UC3, cv::Scalar(1, 2, 3)));
       }),
       kDetectTum,
       {"truth/instance/" + kFrame, "(allowed: 16-bit 1-channel"}},
      {"tum_depth_index_bad_row",
       EditedTum([](const std::string& t) {
         Write(t + "/depth.txt", "# depth\nnot-a-time depth/x.png\n");
       }),
       kDetectTum,
       {"depth.txt", "not-a-time"}},

      // --- Command-line values and output paths.
      {"cli_walkers_zero",
       {},
       "trial default --walkers 0 -q --out out",
       {"--walkers: '0' is out of range (allowed 1..10000)"}},
      {"cli_jobs_negative",
       {},
       "trial default --walkers 1 --jobs -1 -q --out out",
       {"--jobs: '-1' is out of range (allowed 1..1024)"}},
      {"cli_value_with_newline",
       {},
       "render default --frames '1\n2' --out out",
       {"--frames: '1\\n2' is not a number"}},
      {"cli_seed_negative", {}, "render default --frames 1 --seed -5 --out out", {"--seed"}},
      {"cli_unknown_detector",
       {},
       "detect default --detector crystal_ball --frames 1 -q --out out",
       {"crystal_ball"}},
      {"cli_detector_options_malformed",
       {},
       "detect default --options " + D + "scenario_malformed.yaml --frames 1 -q --out out",
       {"scenario_malformed.yaml:4: malformed YAML"}},
      {"cli_unknown_device",
       {},
       trial("--device " + D + "no_such_device.yaml"),
       {"no_such_device.yaml"}},
      {"cli_empty_out",
       {},
       "render default --frames 1 -q --out ''",
       {"--out", "empty output path"}},
      {"out_dotdot_onto_a_full_folder",
       [](const std::string& dir) { Write(dir + "/victim/precious.txt", "precious\n"); },
       "render default --frames 1 --no-pcd -q --out victim/new/..",
       {"--out: 'victim/new/..'", "is not empty and not an etasim output"}},
      {"out_json_is_a_folder",
       [](const std::string& dir) { fs::create_directory(dir + "/res"); },
       "reproduce detection -q --json res",
       {"--json: 'res'", "is a folder; a file name is needed"}},
      {"scene_export_into_a_missing_folder",
       {},
       "scene export default missing/dir/x.glb",
       {"OUT: 'missing/dir/x.glb'", "missing/dir' does not exist"}},
      {"scene_export_wrong_extension",
       {},
       "scene export default scene.obj",
       {"OUT", "must end in .glb or .gltf"}},

      // --- Limits, refused before any work (scenes/run_limits.h).
      {"limit_render_frames",
       {},
       "render default --frames 100000 -q --out out",
       {"--frames: '100000' is out of range (allowed 1..3000)"}},
      {"limit_trial_walkers",
       {},
       "trial default --walkers 100000 -q --out out",
       {"--walkers: '100000' is out of range (allowed 1..10000)"}},
      {"limit_detect_frames",
       {},
       "detect default --frames 1000000 -q --out out",
       {"--frames: '1000000' is out of range (allowed 1..20000)"}},
      {"limit_walker_count",
       {},
       render("scenario_walker_count_over_limit.yaml"),
       {"scenario_walker_count_over_limit.yaml:2: walker.count", "allowed 1..10000"}},
      {"limit_obstacles_10001",
       Many("obstacles", "{kind: box, at: [0, 5]}", 10001),
       kRenderIn,
       {"in.yaml:3: world.obstacles: 10001 entries (allowed: at most 10000)"}},
      {"limit_obstacles_1e6",
       Many("obstacles", "{kind: box, at: [0, 5]}", 1000000),
       kRenderIn,
       {"in.yaml: file of ", "bytes (allowed: at most 8 MiB)"}},
      {"limit_people_10000",
       Many("people", "{path: [[0.5, 20.0], [0.5, 2.0]], speed: 1.3}", 10000),
       kRenderIn,
       {"in.yaml:3: world.people: 10000 entries (allowed: at most 200)"}},
      {"limit_gltf_dag_2pow30",
       MeshObstacle(kData + "/gltf_dag_2pow30.gltf"),
       kRenderIn,
       {"gltf_dag_2pow30.gltf", "node instances (allowed: at most 1000000)"}},
  };
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInputCatalogue, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return std::string(info.param.name); });

// The catalogue's size is part of the contract (issue 14 asks for at least 40 cases).
TEST(BadInputCatalogueSize, HasAtLeastFortyCases) {
  EXPECT_GE(Cases().size(), 40u);
}

}  // namespace
}  // namespace etasim
