#pragma once
// Side-by-side comparison of encodings (`etasim encodings compare`): what the perception model
// predicts from each layout alone (confusion, information transfer, delivery time) and, when
// asked, what the same simulated people do with each in closed-loop trials. The people are the
// same walker for walker (their seeds exclude the device), so the differences are paired.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scenes/scenario.h"
#include "sim/engine/progress_callback.h"

namespace etasim {

struct EncodingComparisonOptions {
  /** The arms; at least one. Each is an encoding (built-in name or YAML file), "none" (walk
      without a device), or a whole device preset (scenes/device_preset.h): a built-in preset
      name such as seed003_belt, or "device:FILE" -- its sensor, detector and encoding. */
  std::vector<std::string> encodings;
  /** Device preset the encoding arms wear (their sensor, mount and detector); default: the
      scenario's device. Preset arms wear their own. */
  std::optional<std::string> device;
  /** Closed-loop trials per encoding; 0 = the prediction only. */
  int walkers = 10;
  std::optional<std::string> profile;  ///< walker profile; default: the scenario's
  std::optional<uint64_t> seed;        ///< default: the scenario's
  /** Largest confusion matrix printed and drawn in full (more codes: the top confusions). */
  int full_matrix_max_codes = 12;
  int top_confusions = 5;  ///< off-diagonal cells listed per encoding
  void Validate() const;   ///< InputError naming the bad option
};

/// The device preset an arm names ("seed003_belt" or "device:FILE"), or nullopt for an
/// encoding or "none". A name that is both a preset and an encoding is an InputError.
std::optional<std::string> DevicePresetOfArm(const std::string& arm);

/// Prediction of one encoding (no trials): modality, actuators, codes, bits per code, mutual
/// information and mean accuracy for a trained and a novice user, delivery time of its codes,
/// the top confusions and the full trained matrix.
nlohmann::json PredictEncoding(const std::string& name_or_path);

/// The whole comparison: {"scenario", "profile", "seed", "walkers", "encodings": [prediction
/// + "trial": results summary], "paired": [{"a", "b", metric: {mean, ci95, t, p, dof, n}} of
/// b - a, paired t test], "completion_warning": CompletionWarning of the arms or ""}.
/// Every encoding is loaded and validated before any trial runs.
nlohmann::json CompareEncodings(const Scenario& scenario, const EncodingComparisonOptions& options,
                                const ProgressCallback& progress = {});

/// Self-contained HTML page: the table side by side and one heatmap per confusion matrix.
std::string RenderComparisonHtml(const nlohmann::json& comparison);

/// One confusion matrix as CSV (header: delivered, then the outcomes).
std::string ConfusionCsv(const nlohmann::json& prediction);

}  // namespace etasim
