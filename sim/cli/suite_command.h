#pragma once
#include <CLI/CLI.hpp>

namespace etasim {
/// `etasim suite`: a suite of trial cases with thresholds (scenes/suite_spec.h), sharded and
/// resumable; results.json, junit.xml, report.html; exit 1 when a case fails.
void AddSuiteCommand(CLI::App& app);
/// `etasim merge`: the folders of a suite's shards into the results of one run.
void AddMergeCommand(CLI::App& app);
}  // namespace etasim
