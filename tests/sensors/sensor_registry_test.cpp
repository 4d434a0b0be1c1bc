// The sensor registry: models by name, their keys declared once, every caller through it.
#include "sensors/sensor_registry.h"

#include <gtest/gtest.h>

#include "scenes/scenario_loader.h"
#include "scenes/yaml_reader.h"
#include "sim/engine/device_rig.h"
#include "test_support.h"

namespace etasim {
namespace {

std::string RigError(const std::string& yaml) {
  return InputErrorOf([&] { (void)MakeDeviceRig(ParseScenario(yaml, "s.yaml")); });
}

TEST(SensorRegistry, UnknownKeyInSensorListsTheSharedAndTheModelsKeys) {
  const std::string msg = RigError("device:\n  sensor: {mount: belt, hieght: 1.2}\n");
  EXPECT_TRUE(Contains(msg, "s.yaml:2: device.sensor.hieght: unknown key (allowed: ")) << msg;
  for (const char* key : {"height", "pitch_deg", "mount", "min_range", "max_range"})
    EXPECT_TRUE(Contains(msg, key)) << msg;
}

TEST(SensorRegistry, UnknownModelListsTheModels) {
  const std::string msg = RigError("device:\n  sensor: {model: kinect_v3}\n");
  EXPECT_TRUE(Contains(
      msg, "s.yaml:2: device.sensor.model: 'kinect_v3' is not a sensor model (allowed: kinect_v1"))
      << msg;
}

TEST(SensorRegistry, ModelKeysAreReadValidatedAndWrittenFromOneTable) {
  const DeviceRig rig =
      MakeDeviceRig(ParseScenario("device:\n  sensor: {min_range: 0.6, max_range: 5}\n", "s.yaml"));
  EXPECT_EQ(ModelName(rig.sensor), "kinect_v1");
  EXPECT_DOUBLE_EQ(MinRange(rig.sensor), 0.6);
  EXPECT_DOUBLE_EQ(MaxRange(rig.sensor), 5.0);
  const nlohmann::json d = DescribeSensor(rig.sensor);
  EXPECT_DOUBLE_EQ(d["options"]["max_range"].get<double>(), 5.0);
  EXPECT_EQ(d["intrinsics"]["width"].get<int>(), 640);
  // The cross-field rule and the range come from the same declaration in every path.
  EXPECT_TRUE(Contains(RigError("device:\n  sensor: {min_range: 2, max_range: 2.05}\n"),
                       "max_range = 2.05 (allowed >= min_range + 0.1 = 2.1)"));
  EXPECT_TRUE(Contains(RigError("device:\n  sensor: {max_range: 11}\n"),
                       "'11' is out of range (allowed 0.4..10)"));
  KinectOptions k;
  k.max_range = 0.2;
  EXPECT_THROW(KinectOptions::Table().Validate(k), std::invalid_argument);
}

TEST(SensorRegistry, ForTrialRendersOnlyWhatTheDetectorReads) {
  const SensorOptions full = DefaultSensorOptions("kinect_v1");
  const SensorOptions t = ForTrial(full, false, {.depth = true, .player = true});
  EXPECT_EQ(IntrinsicsOf(t).width, 320);  // the Kinect's QVGA mode
  const SensorChannels c = ChannelsOf(t);
  EXPECT_TRUE(c.depth && c.player);
  EXPECT_FALSE(c.rgb || c.ir || c.stereo);
  EXPECT_EQ(IntrinsicsOf(ForTrial(full, true, {})).width, 640);
  EXPECT_THROW((void)DefaultSensorOptions("sonar"), std::invalid_argument);
}

TEST(SensorRegistry, MadeSensorsAreTheModelTheyAreNamedFor) {
  for (const auto& name : SensorModelNames()) {
    const auto sensor = MakeSensor(DefaultSensorOptions(name), 1);
    EXPECT_EQ(sensor->name(), name);
    EXPECT_EQ(sensor->intrinsics().width, IntrinsicsOf(DefaultSensorOptions(name)).width);
  }
}

}  // namespace
}  // namespace etasim
