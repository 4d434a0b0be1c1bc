#include "sensors/embree_device.h"

namespace etasim {

EmbreeDevice::EmbreeDevice(const std::string& config) {
  device_ = rtcNewDevice(config.empty() ? nullptr : config.c_str());
  if (!device_) throw EmbreeError("Embree: cannot create device (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::OnError, this);
}

EmbreeDevice::~EmbreeDevice() {
  if (device_) rtcReleaseDevice(device_);
}

void EmbreeDevice::OnError(void* self, RTCError code, const char* message) {
  auto* d = static_cast<EmbreeDevice*>(self);
  std::lock_guard<std::mutex> lock(d->mutex_);
  if (d->error_.empty()) d->error_ = "error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

void EmbreeDevice::Check(const char* operation) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (error_.empty()) return;
  const std::string msg = std::string("Embree ") + operation + ": " + error_;
  error_.clear();
  throw EmbreeError(msg);
}

}  // namespace etasim
