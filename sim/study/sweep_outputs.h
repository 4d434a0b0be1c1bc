#pragma once
// What `etasim sweep` writes (sim/study/sweep_runner.h), all into one OutputDir:
//  - sweep.csv: one row per grid point, the --param values first (in --param order), then the
//    walkers, then for each figure of SweepMetrics() its mean and 95 % interval
//    (NAME_mean, NAME_ci_lo, NAME_ci_hi; empty where no walker gave the figure);
//  - plots/METRIC_vs_PATH.png: each figure over each swept key of more than one value, its
//    interval as a band; with several keys, one curve per combination of the other keys' values
//    (at most 10);
//  - sweep.html: the table and the plots (as relative files beside it), no network.
// Numbers are printed to 6 significant digits: the files are the same bytes for the same
// inputs and seed.

#include <string>

#include "sim/study/sweep_runner.h"

namespace etasim {

class OutputDir;

std::string SweepCsv(const SweepResult& result);
/// Writes the three outputs into `dir` (not committed).
void WriteSweepOutputs(const SweepResult& result, const OutputDir& dir);
/// The plots' file names, relative to the output folder, in the order sweep.html shows them.
std::vector<std::string> SweepPlotFiles(const SweepResult& result);

}  // namespace etasim
