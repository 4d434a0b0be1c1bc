#pragma once
// The sensor models etasim simulates, by name. A model is its options struct (one alternative
// of SensorOptions), its class, and one line in sensors/sensor_registry.cpp; every caller builds
// sensors through MakeSensor and reads their options through the functions below.
//
// What each options struct provides (KinectOptions is the example): kModel, a static Table()
// of its user keys, `intrinsics`, `min_range`/`max_range`, Channels(), KeepOnly(),
// AtTrialResolution(bool) and Validate().

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sensors/kinect_options.h"
#include "sensors/sensor.h"
#include "sensors/stereo_options.h"

namespace etasim {

class YamlMap;

using SensorOptions = std::variant<KinectOptions, StereoOptions>;

/// Names of the models, in registry order ("kinect_v1", ...).
const std::vector<std::string>& SensorModelNames();

/// The default options of `model` with the model's own keys read from `keys` (the
/// `device.sensor` mapping with the keys every model shares already consumed): an unknown model
/// or a bad key is an InputError at file:line naming what is allowed.
SensorOptions ReadSensorOptions(const std::string& model, YamlMap& keys);

/// The model's default options (std::invalid_argument for an unknown name).
SensorOptions DefaultSensorOptions(const std::string& model);

/// Builds the sensor; validates its options (std::invalid_argument naming the bad field).
std::unique_ptr<Sensor> MakeSensor(const SensorOptions& options, uint64_t seed);

std::string_view ModelName(const SensorOptions& options);
const PinholeIntrinsics& IntrinsicsOf(const SensorOptions& options);
/// The depth range the model reports or matches over, m (previews scale their colours by it).
double MinRange(const SensorOptions& options);
double MaxRange(const SensorOptions& options);
SensorChannels ChannelsOf(const SensorOptions& options);
/// What a trial renders: its resolution mode, and only the channels its detector reads.
SensorOptions ForTrial(const SensorOptions& options, bool full_resolution,
                       const SensorChannels& needed);
void ValidateSensorOptions(const SensorOptions& options);
/// The model, intrinsics, ranges and the model's keys as the user would write them (metadata).
nlohmann::json DescribeSensor(const SensorOptions& options);

}  // namespace etasim
