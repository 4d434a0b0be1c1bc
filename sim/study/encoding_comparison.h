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
#include "trials/statistics.h"
#include "trials/trial_summary.h"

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
/// the top confusions and the full trained matrix. Every figure is held as compare.json states
/// it (rounded), so that the tables printed from it show the file's digits.
struct EncodingPrediction {
  std::string name, file, source, modality, interrupt;
  int actuators = 0;
  std::vector<std::string> codes, outcomes;  ///< outcomes: the confusion matrix's columns
  double bits_per_code = 0;
  double information_trained = 0, information_novice = 0;  ///< mutual information, bits
  double accuracy_trained = 0, accuracy_novice = 0;        ///< mean accuracy, 0..1
  std::vector<double> accuracy;                            ///< trained, per code
  double delivery_min_s = 0, delivery_mean_s = 0, delivery_max_s = 0;
  struct Confusion {
    std::string delivered, perceived;
    double p = 0;
  };
  std::vector<Confusion> top_confusions;  ///< largest off-diagonal cells first, at most 8
  /// P(perceived | delivered): rows = codes, columns = outcomes.
  std::vector<std::vector<double>> trained, novice;

  nlohmann::json ToJson() const;
};

EncodingPrediction PredictEncoding(const std::string& name_or_path);

/// One arm of a comparison: what its encoding predicts (none for "none", walking without a
/// device) and, with walkers, how its trials went.
struct ComparisonArm {
  std::string name;  ///< the encoding's or preset's name, or "none"
  std::optional<EncodingPrediction> prediction;
  /// A device preset arm (scenes/device_preset.h): the preset it wears.
  struct Preset {
    std::string preset, source, sensor, detector, encoding;
  };
  std::optional<Preset> preset;
  struct Trial {
    TrialSummary summary;
    /// The trials' results.json "device" block (null without a device), and the sensor and
    /// detector it names (empty without a device).
    nlohmann::json device;
    std::string sensor, detector;
    nlohmann::json realtime_factor;                  ///< results.json timing.realtime_factor
    std::optional<nlohmann::json> detection_frames;  ///< results.json detection.frames
  };
  std::optional<Trial> trial;

  nlohmann::json ToJson() const;
};

/// The whole comparison, typed; ToJson() is compare.json.
struct EncodingComparisonResult {
  std::string scenario;
  int walkers = 0;
  /// With walkers only: the trials' profile, seed and detector, and the --device preset.
  std::optional<std::string> profile, detector, device;
  std::optional<uint64_t> seed;
  std::vector<ComparisonArm> arms;
  /// b - a of the same walkers (paired t test) for every arm b after the first (a), of the
  /// compared metrics: collisions, head_collisions, falls, near_misses, walking_speed, ppws, time.
  struct Paired {
    std::string a, b;                         ///< the arms as the command line names them
    std::vector<DifferenceTest> differences;  ///< in the compared metrics' order
  };
  std::vector<Paired> paired;
  std::string completion_warning;  ///< CompletionWarning of the arms, or ""

  /// {"scenario", "walkers", "profile", "seed", "detector", "device", "encodings": [prediction
  /// + "trial": {"summary", "device", "realtime_factor", "detection_frames"}], "paired": [{"a",
  /// "b", metric: {mean, ci95, t, p, dof, n}}], "completion_warning"}
  nlohmann::json ToJson() const;
  /// The table `etasim encodings compare` prints: the prediction, the confusion matrices and,
  /// with trials, the completion rows, the metrics, why walkers did not reach the goal, the
  /// paired differences and the completion warning.
  std::string Table() const;
};

/// Every encoding is loaded and validated before any trial runs.
EncodingComparisonResult CompareEncodings(const Scenario& scenario,
                                          const EncodingComparisonOptions& options,
                                          const ProgressCallback& progress = {});

/// Self-contained HTML page: the table side by side and one heatmap per confusion matrix.
std::string RenderComparisonHtml(const EncodingComparisonResult& comparison);

/// One confusion matrix as CSV (header: delivered, then the outcomes).
std::string ConfusionCsv(const EncodingPrediction& prediction);

/// One encoding's full confusion matrix as the table prints it, headed by `name` (the arm's).
std::string MatrixText(const std::string& name, const EncodingPrediction& prediction);

}  // namespace etasim
