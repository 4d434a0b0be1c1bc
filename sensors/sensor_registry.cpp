// The registry of sensor models: one entry per model. Adding a model: its options struct as an
// alternative of SensorOptions (sensors/sensor_registry.h), its class, and its lines here.
#include "sensors/sensor_registry.h"

#include <stdexcept>

#include "scenes/input_error.h"
#include "scenes/yaml_reader.h"
#include "sensors/kinect_v1.h"
#include "sensors/stereo_camera.h"

namespace etasim {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};

/// Builds the sensor class of each options type.
std::unique_ptr<Sensor> Construct(const SensorOptions& options, uint64_t seed) {
  return std::visit(Overloaded{
                        [&](const KinectOptions& o) -> std::unique_ptr<Sensor> {
                          return std::make_unique<KinectV1>(o, seed);
                        },
                        [&](const StereoOptions& o) -> std::unique_ptr<Sensor> {
                          return std::make_unique<StereoCamera>(o, seed);
                        },
                    },
                    options);
}

/// Sets `out` to the alternative of SensorOptions named `model`, default-constructed; false when
/// none is. (An out-parameter, not an optional: copying an optional of the variant made GCC 12
/// warn that the larger alternative's tail "may be used uninitialized".)
template <size_t I = 0>
bool DefaultOf(std::string_view model, SensorOptions& out) {
  if constexpr (I < std::variant_size_v<SensorOptions>) {
    using O = std::variant_alternative_t<I, SensorOptions>;
    if (model == O::kModel) {
      out.template emplace<I>();
      return true;
    }
    return DefaultOf<I + 1>(model, out);
  } else {
    return false;
  }
}

std::string AllowedModels() {
  return JoinNames(SensorModelNames());
}

}  // namespace

const std::vector<std::string>& SensorModelNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    [&]<size_t... I>(std::index_sequence<I...>) {
      (n.push_back(std::variant_alternative_t<I, SensorOptions>::kModel), ...);
    }
    (std::make_index_sequence<std::variant_size_v<SensorOptions>>{});
    return n;
  }();
  return names;
}

SensorOptions DefaultSensorOptions(const std::string& model) {
  SensorOptions o;
  if (!DefaultOf(model, o))
    throw std::invalid_argument("'" + model +
                                "' is not a sensor model (allowed: " + AllowedModels() + ")");
  return o;
}

SensorOptions ReadSensorOptions(const std::string& model, YamlMap& keys) {
  SensorOptions o;
  if (!DefaultOf(model, o))
    keys.Fail("model", "'" + model + "' is not a sensor model (allowed: " + AllowedModels() + ")");
  std::visit([&](auto& opts) { opts.Table().Read(keys, opts); }, o);
  try {
    ValidateSensorOptions(o);
  } catch (const std::invalid_argument& e) {
    keys.Fail("", e.what());
  }
  return o;
}

std::unique_ptr<Sensor> MakeSensor(const SensorOptions& options, uint64_t seed) {
  return Construct(options, seed);
}

std::string_view ModelName(const SensorOptions& o) {
  return std::visit([](const auto& x) -> std::string_view { return x.kModel; }, o);
}
const PinholeIntrinsics& IntrinsicsOf(const SensorOptions& o) {
  return std::visit([](const auto& x) -> const PinholeIntrinsics& { return x.intrinsics; }, o);
}
double MinRange(const SensorOptions& o) {
  return std::visit([](const auto& x) { return x.min_range; }, o);
}
double MaxRange(const SensorOptions& o) {
  return std::visit([](const auto& x) { return x.max_range; }, o);
}
SensorChannels ChannelsOf(const SensorOptions& o) {
  return std::visit([](const auto& x) { return x.Channels(); }, o);
}
SensorOptions ForTrial(const SensorOptions& o, bool full_resolution, const SensorChannels& needed) {
  return std::visit(
      [&](const auto& x) -> SensorOptions {
        auto t = x.AtTrialResolution(full_resolution);
        t.KeepOnly(needed);
        return t;
      },
      o);
}
void ValidateSensorOptions(const SensorOptions& o) {
  std::visit([](const auto& x) { x.Validate(); }, o);
}

nlohmann::json DescribeSensor(const SensorOptions& o) {
  return std::visit(
      [](const auto& x) {
        const PinholeIntrinsics& K = x.intrinsics;
        return nlohmann::json{{"model", x.kModel},
                              {"intrinsics",
                               {{"width", K.width},
                                {"height", K.height},
                                {"fx", K.fx},
                                {"fy", K.fy},
                                {"cx", K.cx},
                                {"cy", K.cy}}},
                              {"baseline_m", x.baseline},
                              {"min_range_m", x.min_range},
                              {"max_range_m", x.max_range},
                              {"options", x.Table().Write(x)}};
      },
      o);
}

}  // namespace etasim
