// etasim: simulation testbed for electronic travel aids. One executable, one subcommand per job.

#include <malloc.h>
#include <pcl/console/print.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "scenes/input_error.h"
#include "scenes/isa_path.h"
#include "sensors/isa_report.h"
#include "sim/cli/bench_command.h"
#include "sim/cli/calibrate_command.h"
#include "sim/cli/detect_command.h"
#include "sim/cli/disparity_command.h"
#include "sim/cli/encodings_command.h"
#include "sim/cli/render_command.h"
#include "sim/cli/reproduce_command.h"
#include "sim/cli/scene_command.h"
#include "sim/cli/suite_command.h"
#include "sim/cli/sweep_command.h"
#include "sim/cli/trial_command.h"
#include "sim/version.h"

namespace {

// A message as one line: a value the user gave may hold a newline (`--frames $'1\n2'`), and
// CLI11 and InputError messages quote values as given.
std::string OneLine(std::string msg) {
  for (size_t i = 0; (i = msg.find_first_of("\r\n", i)) != std::string::npos;)
    msg.replace(i, 1, msg[i] == '\n' ? "\\n" : "\\r");
  return msg;
}

}  // namespace

int main(int argc, char** argv) {
  // Frames allocate the same few large images over and over. glibc serves blocks over 128 KiB
  // with fresh mmap()s, and the kernel then zeroes every page again: ~10 % of a trial's time in
  // page faults (perf, `etasim trial`). Keeping them on the heap reuses the memory.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  // PCL reports "RANSAC found no model" on stderr; for a detector that is an ordinary outcome
  // (no ground in view), and the one-line error contract of the CLI must not be broken by it.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  CLI::App app(
      "etasim: test electronic travel aids (sensor, detector, warning code, walker) in simulation",
      "etasim");
  // The version says which ISA path runs (scenes/isa_path.h): figures and bugs depend on it.
  app.set_version_flag("--version", [] {
    return std::string("etasim ") + etasim::kEtasimVersion + "\n" +
           etasim::FormatIsaReport(etasim::MakeIsaReport());
  });
  app.require_subcommand(1);
  etasim::AddRenderCommand(app);
  etasim::AddDetectCommand(app);
  etasim::AddDisparityCommand(app);
  etasim::AddSceneCommand(app);
  etasim::AddReproduceCommand(app);
  etasim::AddTrialCommand(app);
  etasim::AddCalibrateCommand(app);
  etasim::AddEncodingsCommand(app);
  etasim::AddBenchCommand(app);
  etasim::AddSuiteCommand(app);
  etasim::AddMergeCommand(app);
  etasim::AddSweepCommand(app);
  try {
    (void)etasim::ActiveIsa();  // a bad ETASIM_ISA is an input error before any work
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Usage errors are input errors: one line, exit code 2.
    std::fprintf(stderr, "etasim: %s (see --help)\n", OneLine(e.what()).c_str());
    return 2;
  } catch (const etasim::InputError& e) {
    std::fprintf(stderr, "etasim: %s\n", OneLine(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "etasim: internal error: %s\n", OneLine(e.what()).c_str());
    return 1;
  }
  return 0;
}
