// Output paths as a careless or unlucky user spells them: every command that writes a folder or
// a file resolves the path before it checks anything, refuses places it must never write, and
// never removes what it did not write (sim/output/output_dir.h, sim/output/output_path.h).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "test_support.h"

namespace etasim {
namespace {

namespace fs = std::filesystem;
using test::IsOneLine;
using test::List;
using test::ReadFile;
using test::RunEtasim;
using test::RunEtasimIn;
using test::TempDir;

using Names = std::vector<std::string>;

// Every command that writes, with OUT where its output path goes; small and fast options.
struct Writer {
  const char* name;
  const char* args;  ///< "OUT" is replaced by the path
  bool folder;       ///< writes a folder (else a file)
};

void PrintTo(const Writer& w, std::ostream* os) {
  *os << w.name;
}

const Writer kWriters[] = {
    {"render", "render default --frames 1 --no-pcd -q --out OUT", true},
    {"detect", "detect default --frames 1 -q --out OUT", true},
    {"trial", "trial default --walkers 1 -q --out OUT", true},
    {"encodings_compare", "encodings compare vibration_belt none --walkers 0 -q --out OUT", true},
    {"scene_export", "scene export default OUT", false},
    {"reproduce_detection",
     "reproduce detection --frames 1 --situation-frames 1 --table6-frames 1 --stair-frames 1 "
     "--decision-frames 1 -q "
     "--json OUT",
     false},
    {"reproduce_trials", "reproduce trials --only seed002 --walkers 1 -q --json OUT", false},
};

std::string With(const Writer& w, const std::string& out) {
  std::string args = w.args;
  args.replace(args.find("OUT"), 3, "'" + out + "'");
  return args;
}

// A user's folder `victim` (a file and a subfolder) and a symlink `link` to it, in `parent`.
void MakeVictim(const std::string& parent) {
  fs::create_directories(parent + "/victim/keepdir");
  std::ofstream(parent + "/victim/precious.txt") << "precious\n";
  fs::create_directory_symlink("victim", parent + "/link");
}

void ExpectVictimUntouched(const std::string& parent, const std::string& what) {
  EXPECT_EQ(List(parent + "/victim"), (Names{"keepdir", "precious.txt"})) << what;
  EXPECT_EQ(ReadFile(parent + "/victim/precious.txt"), "precious\n") << what;
  EXPECT_TRUE(fs::is_directory(parent + "/victim/keepdir")) << what;
  EXPECT_EQ(List(parent), (Names{"link", "victim"})) << what << ": a temporary was left beside it";
}

class OutputPathsOfEveryWriter : public ::testing::TestWithParam<Writer> {};

// The sequence: `--out victim/new/..` once deleted every file in victim. Each spelling
// of the user's folder is refused with exit 2 and one line, before any work, leaving no temporary.
TEST_P(OutputPathsOfEveryWriter, RefusesEverySpellingOfAUsersFolderAndKeepsItsFiles) {
  const Writer& w = GetParam();
  const std::string parent = TempDir(std::string("paths_victim_") + w.name);
  MakeVictim(parent);
  for (const char* spelling :
       {"victim/new/..", "victim/./", "link", "link/", "victim/a/../", "victim/", "victim"}) {
    std::string output;
    EXPECT_EQ(RunEtasimIn(parent, With(w, spelling), &output), 2) << spelling << ": " << output;
    EXPECT_TRUE(IsOneLine(output)) << spelling;
    EXPECT_EQ(output.rfind("etasim: ", 0), 0u) << output;
    EXPECT_TRUE(Contains(output, parent + "/victim")) << "names the resolved folder";
    EXPECT_TRUE(Contains(
        output, w.folder ? "refusing to overwrite" : "is a folder; a file name is needed"));
    ExpectVictimUntouched(parent, spelling);
  }
  fs::remove_all(parent);
}

struct Place {
  std::string path, message;
};

// Runs `w` on each place with `cwd` as the current folder and HOME set to `home`; each is
// refused with exit 2 and a line naming why.
void ExpectRefused(const Writer& w, const std::string& cwd, const std::string& home,
                   const std::vector<Place>& places) {
  const char* old_home = std::getenv("HOME");
  const std::string saved_home = old_home ? old_home : "";
  setenv("HOME", home.c_str(), 1);  // the child etasim inherits it
  for (const Place& c : places) {
    std::string output;
    EXPECT_EQ(RunEtasimIn(cwd, With(w, c.path), &output), 2) << c.path << ": " << output;
    EXPECT_TRUE(IsOneLine(output)) << c.path;
    EXPECT_TRUE(Contains(output, c.message)) << c.path;
  }
  setenv("HOME", saved_home.c_str(), 1);
}

// `/`, the current folder and its parents, the home folder, the source tree.
TEST_P(OutputPathsOfEveryWriter, RefusesTheRootHomeCurrentFolderAndSourceTree) {
  const Writer& w = GetParam();
  const std::string parent = TempDir(std::string("paths_places_") + w.name);
  fs::create_directories(parent + "/cwd/sub");
  fs::create_directories(parent + "/home");
  std::ofstream(parent + "/home/.profile") << "mine\n";
  const std::string src = ETASIM_SOURCE_DIR;
  ExpectRefused(w, parent + "/cwd", parent + "/home",
                {{"/", "is the filesystem root"},
                 {".", "is the current folder or a parent of it"},
                 {"sub/..", "is the current folder or a parent of it"},
                 {"..", "or a parent of it"},  // the parent of the current folder and of home
                 {parent + "/home", "is the home folder or a parent of it"},
                 {src, "is the source tree"},
                 {src + "/scenes", "inside the source tree"}});
  EXPECT_EQ(List(parent + "/cwd"), Names{"sub"});
  EXPECT_EQ(List(parent + "/home"), Names{".profile"});
  fs::remove_all(parent);
}

INSTANTIATE_TEST_SUITE_P(Commands, OutputPathsOfEveryWriter, ::testing::ValuesIn(kWriters),
                         [](const auto& info) { return std::string(info.param.name); });

// More spellings of the same places, for one folder and one file writer.
TEST(OutputPaths, RefusesTheSourceTreeAndHomeHoweverSpelled) {
  const std::string parent = TempDir("paths_places_more");
  fs::create_directories(parent + "/cwd");
  fs::create_directories(parent + "/home");
  const std::string src = ETASIM_SOURCE_DIR;
  for (const Writer& w : {kWriters[0], kWriters[4]})
    ExpectRefused(w, parent + "/cwd", parent + "/home",
                  {{"./", "is the current folder or a parent of it"},
                   {parent + "/home/../home/", "is the home folder or a parent of it"},
                   {src + "/README.md", "inside the source tree"},
                   {src + "/out", "inside the source tree"},
                   {src + "/out/../sim/x.glb", "inside the source tree"},
                   {src + "/assets/models/x.glb", "inside the source tree"}});
  fs::remove_all(parent);
}

TEST(OutputPaths, JsonOfAFolderIsRefusedBeforeTheRunAndLeavesNoTemporary) {
  // Once it failed after the whole run and left DIR.tmp-PID beside DIR.
  const std::string parent = TempDir("paths_json_dir");
  MakeVictim(parent);
  std::string output;
  EXPECT_EQ(RunEtasim("reproduce detection -q --json '" + parent + "/victim'", &output), 2)
      << output;
  EXPECT_TRUE(IsOneLine(output));
  EXPECT_FALSE(Contains(output, "Table"));  // refused up front: no table was computed
  ExpectVictimUntouched(parent, "--json victim");
  fs::remove_all(parent);
}

TEST(OutputPaths, AnEarlierOutputIsReplacedAndOnlyWhatEtasimWroteIsRemoved) {
  const std::string parent = TempDir("paths_replace");
  const std::string out = parent + "/run";
  std::string output;
  const std::string render = "render default --no-pcd -q --out '" + parent + "/link/'";
  fs::create_directory(out);  // an empty folder is fine
  fs::create_directory_symlink("run", parent + "/link");
  ASSERT_EQ(RunEtasim(render + " --frames 2", &output), 0) << output;
  ASSERT_EQ(List(out + "/depth").size(), 2u);
  // Through the symlink the resolved folder was written; the symlink itself stays.
  EXPECT_TRUE(fs::is_symlink(parent + "/link"));
  const std::string marker = ReadFile(out + "/.etasim-output");
  EXPECT_TRUE(Contains(marker, "\nf metadata.json\n"));
  EXPECT_TRUE(Contains(marker, "\nd depth\n"));

  // A file the user added makes it no longer etasim's alone: refused, nothing removed.
  std::ofstream(out + "/depth/notes.txt") << "mine\n";
  EXPECT_EQ(RunEtasim(render + " --frames 1", &output), 2) << output;
  EXPECT_TRUE(IsOneLine(output));
  EXPECT_TRUE(Contains(output, "holds 'depth/notes.txt', which etasim did not write"));
  EXPECT_EQ(List(out + "/depth").size(), 3u);

  // Without it the earlier output is replaced whole; nothing is left beside it.
  fs::remove(out + "/depth/notes.txt");
  ASSERT_EQ(RunEtasim(render + " --frames 1", &output), 0) << output;
  EXPECT_EQ(List(out + "/depth").size(), 1u);
  EXPECT_EQ(List(parent), (Names{"link", "run"}));

  // A marker of an older etasim lists nothing, so it proves nothing: refused.
  std::ofstream(out + "/.etasim-output") << "etasim\n";
  EXPECT_EQ(RunEtasim(render + " --frames 1", &output), 2) << output;
  EXPECT_TRUE(Contains(output, "older etasim"));
  fs::remove_all(parent);
}

TEST(OutputPaths, ACraftedMarkerCannotReachOutsideTheOutput) {
  const std::string parent = TempDir("paths_crafted");
  MakeVictim(parent);
  fs::create_directories(parent + "/run");
  // Lists a path outside the folder and a folder that is really a symlink to the victim.
  std::ofstream(parent + "/run/.etasim-output")
      << "etasim output; the entries etasim wrote here (f file, d folder):\n"
      << "f ../victim/precious.txt\nd depth\nf depth/precious.txt\nd depth/keepdir\n";
  fs::create_directory_symlink("../victim", parent + "/run/depth");
  std::string output;
  EXPECT_EQ(RunEtasim("render default --frames 1 --no-pcd -q --out '" + parent + "/run'", &output),
            2)
      << output;
  EXPECT_TRUE(IsOneLine(output));
  EXPECT_TRUE(Contains(output, "holds 'depth', which etasim did not write"));
  EXPECT_EQ(List(parent + "/victim"), (Names{"keepdir", "precious.txt"}));
  fs::remove_all(parent);
}

TEST(OutputPaths, StaleTemporariesOfKilledRunsAreRemovedOthersKept) {
  const std::string parent = TempDir("paths_stale");
  // 2147483646 is above any pid_max: no such process. PID 1 is always alive.
  const std::string dead = parent + "/.run.partial-2147483646", alive = parent + "/.run.partial-1",
                    unmarked = parent + "/.run.partial-2147483645",
                    other = parent + "/.walk.partial-2147483646";
  for (const std::string& d : {dead, alive, unmarked, other}) {
    fs::create_directories(d + "/depth");
    std::ofstream(d + "/depth/0.png") << "x";
    if (d != unmarked) std::ofstream(d + "/.etasim-output") << "etasim\n";
  }
  std::ofstream(parent + "/.x.json.tmp-2147483646.json") << "stale";
  std::string output;
  ASSERT_EQ(RunEtasim("render default --frames 1 --no-pcd -q --out '" + parent + "/run'", &output),
            0)
      << output;
  EXPECT_FALSE(fs::exists(dead));     // its run is gone: removed
  EXPECT_TRUE(fs::exists(alive));     // its process may still be writing
  EXPECT_TRUE(fs::exists(unmarked));  // not etasim's
  EXPECT_TRUE(fs::exists(other));     // another output's
  EXPECT_TRUE(fs::exists(parent + "/.x.json.tmp-2147483646.json"));  // only x.json's run removes it
  fs::remove_all(parent);
}

TEST(OutputPaths, SigtermRemovesTheStagingFolder) {
  const std::string parent = TempDir("paths_sigterm");
  // Waits until the run is writing frames into its staging folder, then stops it.
  // `cd` on its own: `cd X && etasim ... &` would background a subshell, and $! be its PID.
  const std::string script =
      "cd '" + parent + "' || exit 1; " + ETASIM_BINARY +
      " render default --frames 3000 --no-pcd -q --out run & pid=$!; i=0; "
      "while ! ls .run.partial-$pid/depth/*.png >/dev/null 2>&1 && [ $i -lt 600 ]; do "
      "sleep 0.05; i=$((i+1)); done; "
      "ls -d .run.partial-$pid; kill -TERM $pid; wait $pid; echo status=$?";
  std::string output;
  test::RunShell(script, &output);
  EXPECT_TRUE(Contains(output, ".run.partial-")) << "the run never staged: " << output;
  EXPECT_TRUE(Contains(output, "status=143")) << output;  // 128 + SIGTERM: ended by the signal
  EXPECT_EQ(List(parent), Names{}) << output;
  fs::remove_all(parent);
}

TEST(OutputPaths, OutputsBelowTheSourceTreesOutFolderAreAllowed) {
  // scripts/run-default.sh writes out/default in the source tree.
  const fs::path out_folder = fs::path(ETASIM_SOURCE_DIR) / "out";
  const bool had_out = fs::exists(out_folder);
  const fs::path out = out_folder / ("etasim_test_" + std::to_string(::getpid()));
  std::string output;
  EXPECT_EQ(
      RunEtasim("render default --frames 1 --no-pcd -q --out '" + out.string() + "'", &output), 0)
      << output;
  EXPECT_TRUE(fs::exists(out / "metadata.json"));
  fs::remove_all(out);
  if (!had_out) fs::remove(out_folder);
}

}  // namespace
}  // namespace etasim
