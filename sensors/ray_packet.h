#pragma once
// The one rule for the 16-wide packets etasim hands Embree: every lane is written, active or
// not. Embree reads inactive lanes too: without native 16-wide packets (every CPU without
// AVX-512) it traces a 16-wide packet as two 8-wide halves through a path that reads each
// lane's ray, and Debian's Embree keeps its assertions (`ray.tnear() >= 0`), so a lane left
// with stale or uninitialised data aborted the trial on an AVX2 EPYC. An inactive lane is a
// finite ray with an empty interval (tnear 0 > tfar -1) and mask 0, which no path traces.
//
// Packet checking (tests): with CheckPackets(true), PoisonPacket() fills a new packet with
// NaN, and RayCaster's 16-wide queries verify every lane before Embree sees it
// (tests/sensors/ray_packet_test.cpp), so a fill site that leaves a lane unwritten fails on
// every CPU, not only where Embree happens to read it.

#include <embree3/rtcore.h>

#include <string>

namespace etasim {

/// Writes lane `i` as a ray no Embree path traces.
inline void SetInactiveLane(RTCRay16& r, int i) {
  r.org_x[i] = r.org_y[i] = r.org_z[i] = 0.0f;
  r.dir_x[i] = r.dir_y[i] = 0.0f, r.dir_z[i] = 1.0f;
  r.tnear[i] = 0.0f, r.tfar[i] = -1.0f;
  r.mask[i] = 0, r.flags[i] = 0, r.time[i] = 0.0f, r.id[i] = unsigned(i);
}
inline void SetInactiveLane(RTCRayHit16& rh, int i) {
  SetInactiveLane(rh.ray, i);
  rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
}

/// SetInactiveLane on every lane whose `valid` entry is 0.
template <class Packet>
void DeactivateInvalidLanes(const int* valid, Packet& p) {
  for (int i = 0; i < 16; ++i)
    if (!valid[i]) SetInactiveLane(p, i);
}

/// Turns packet checking on or off for the whole process (off by default; on when the
/// environment has ETASIM_CHECK_PACKETS=1).
void CheckPackets(bool on);
bool PacketChecksOn();

/// With checking on, fills the packet with NaN (a lane nobody writes then fails the check).
void PoisonPacket(RTCRay16& r);
void PoisonPacket(RTCRayHit16& rh);

/// Empty when every lane is well formed: active lanes (valid -1) have a finite origin and
/// direction and 0 <= tnear <= tfar, inactive ones (valid 0) are SetInactiveLane's ray, and
/// every valid entry is 0 or -1. Otherwise what is wrong with the first bad lane.
std::string PacketProblem(const int* valid, const RTCRay16& r);

}  // namespace etasim
