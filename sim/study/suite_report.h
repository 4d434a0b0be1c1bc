#pragma once
// A suite's report.html (issue 14): one row per case with pass or fail, its figures, its checks
// against their bounds, the paper's figures beside ours where the suite gives them, and a link
// to the case's own trial report (cases/NN_ID/report.html, written by sim/study/suite_runner.cpp);
// under the table, plots (sim/report/interval_plot.h) of collisions and walking speed per case, of
// each checked figure against its bound and of each paper figure against ours. The plots are
// embedded as data URIs (the page needs no network and no other file but the case reports) and
// also returned as PNG files for papers.

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace etasim {

/// The relative path of case `index`'s trial report: "cases/03_seed000-corridor_1-.../report.html"
/// (the index keeps it unique whatever the id's characters).
std::string CaseReportPath(size_t index, const std::string& case_id);

struct SuiteReport {
  std::string html;
  std::vector<std::pair<std::string, std::string>> plots;  ///< "plots/NAME.png", PNG bytes
};

/// `results`: results.json without its timing block; `manifest`: suite.json.
SuiteReport RenderSuiteReport(const nlohmann::json& results, const nlohmann::json& manifest);

}  // namespace etasim
