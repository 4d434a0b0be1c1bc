#include "sim/cli/reproduce_lighting_command.h"

#include <cstdio>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <optional>

#include "sim/cli/cli_checks.h"
#include "sim/cli/progress.h"
#include "sim/output/output_dir.h"
#include "sim/study/lighting_comparison.h"

namespace etasim {

void AddLightingCommand(CLI::App* reproduce) {
  struct Args {
    int frames = 12;
    std::string json, out;
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = reproduce->add_subcommand("lighting",
                                            "Kinect v1 vs stereo camera: valid depth and detection "
                                            "recall over sun irradiance and wall texture");
  cmd->add_option("--frames", a->frames,
                  "Frames per condition and sensor, along the walk to the wall")
      ->check(FiniteRange(2, 1000));
  cmd->add_option("--json", a->json, "Also write the results as JSON to this file");
  cmd->add_option("--out", a->out, "Folder for the plots (sun.png, texture.png)");
  cmd->add_flag("--quiet,-q", a->quiet, "No progress output");
  cmd->callback([a] {
    std::optional<OutputFile> json;  // both checked before the run, not after it
    if (!a->json.empty()) json.emplace(a->json, "--json");
    std::optional<OutputDir> dir;
    if (!a->out.empty()) dir.emplace(a->out, "--out");
    Progress progress("lighting", 0, a->quiet);
    const LightingComparison c = RunLightingComparison(a->frames, progress.Callback());
    std::fputs(FormatLightingTable(c).c_str(), stdout);
    if (dir) {
      cv::imwrite(
          dir->Path("sun.png"),
          LightingPlot(c.sun, "Valid depth and recall over sun irradiance", "sun irradiance"));
      cv::imwrite(
          dir->Path("texture.png"),
          LightingPlot(c.texture, "Valid depth and recall over wall and floor texture", "texture"));
      dir->Commit();
    }
    if (json) json->Write(ToJson(c).dump(2) + "\n");
  });
}

}  // namespace etasim
