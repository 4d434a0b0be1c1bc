#pragma once
// The channels a sensor delivers and a detector needs.

#include <string>

namespace etasim {

/// What a sensor delivers in SensorFrame. A detector states what it needs
/// (detectors/detector_registry.cpp), and a device that pairs it with a sensor lacking it is
/// refused before any frame is rendered.
struct SensorChannels {
  bool depth = false;   ///< SensorFrame::depth (an active depth camera)
  bool ir = false;      ///< SensorFrame::ir
  bool rgb = false;     ///< SensorFrame::rgb
  bool player = false;  ///< SensorFrame::player
  bool stereo = false;  ///< SensorFrame::left / right (a rectified grey pair)

  /// True when every channel `needed` asks for is here.
  bool Covers(const SensorChannels& needed) const {
    return (!needed.depth || depth) && (!needed.ir || ir) && (!needed.rgb || rgb) &&
           (!needed.player || player) && (!needed.stereo || stereo);
  }
  /// "depth, rgb": for messages.
  std::string Describe() const;
};

}  // namespace etasim
