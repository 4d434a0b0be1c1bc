#include "sensors/sensor_channels.h"

namespace etasim {

std::string SensorChannels::Describe() const {
  std::string s;
  for (auto [on, name] : {std::pair{depth, "depth"}, std::pair{ir, "ir"}, std::pair{rgb, "rgb"},
                          std::pair{player, "player mask"}, std::pair{stereo, "stereo pair"}})
    if (on) s += (s.empty() ? "" : ", ") + std::string(name);
  return s.empty() ? "nothing" : s;
}

}  // namespace etasim
