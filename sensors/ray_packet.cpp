#include "sensors/ray_packet.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace etasim {
namespace {

std::atomic<bool>& Checks() {
  static std::atomic<bool> on{[] {
    const char* e = std::getenv("ETASIM_CHECK_PACKETS");
    return e && std::strcmp(e, "1") == 0;
  }()};
  return on;
}

void FillNaN(void* p, size_t bytes) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto* f = static_cast<float*>(p);
  for (size_t k = 0; k < bytes / sizeof(float); ++k) f[k] = nan;
}

std::string Lane(int i, const std::string& what) {
  return "lane " + std::to_string(i) + ": " + what;
}

}  // namespace

void CheckPackets(bool on) {
  Checks().store(on);
}
bool PacketChecksOn() {
  return Checks().load(std::memory_order_relaxed);
}

void PoisonPacket(RTCRay16& r) {
  if (PacketChecksOn()) FillNaN(&r, sizeof r);
}
void PoisonPacket(RTCRayHit16& rh) {
  if (PacketChecksOn()) FillNaN(&rh, sizeof rh);
}

std::string PacketProblem(const int* valid, const RTCRay16& r) {
  for (int i = 0; i < 16; ++i) {
    const bool finite = std::isfinite(r.org_x[i]) && std::isfinite(r.org_y[i]) &&
                        std::isfinite(r.org_z[i]) && std::isfinite(r.dir_x[i]) &&
                        std::isfinite(r.dir_y[i]) && std::isfinite(r.dir_z[i]) &&
                        std::isfinite(r.time[i]);
    if (valid[i] == -1) {
      if (!finite) return Lane(i, "active with a non-finite origin, direction or time");
      if (!(r.tnear[i] >= 0.0f && r.tnear[i] <= r.tfar[i]))
        return Lane(i, "active with tnear outside [0, tfar]");
    } else if (valid[i] == 0) {
      if (!finite || r.tnear[i] != 0.0f || r.tfar[i] != -1.0f || r.mask[i] != 0)
        return Lane(i, "inactive but not written as SetInactiveLane's ray (sensors/ray_packet.h)");
    } else {
      return Lane(i, "valid entry " + std::to_string(valid[i]) + " (allowed: 0 or -1)");
    }
  }
  return {};
}

}  // namespace etasim
