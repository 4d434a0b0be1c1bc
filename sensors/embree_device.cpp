#include "sensors/embree_device.h"

#include "scenes/isa_path.h"

namespace etasim {

EmbreeDevice::EmbreeDevice(const std::string& config) : config_(config) {
  const std::string isa = EmbreeIsaConfig();
  if (!isa.empty()) config_ += (config_.empty() ? "" : ",") + isa;
  device_ = rtcNewDevice(config_.empty() ? nullptr : config_.c_str());
  if (!device_)
    throw EmbreeError("Embree: cannot create device '" + config_ + "' (error " +
                      std::to_string(rtcGetDeviceError(nullptr)) + ")");
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::OnError, this);
}

EmbreeDevice::~EmbreeDevice() {
  if (device_) rtcReleaseDevice(device_);
}

int EmbreeDevice::native_packet_width() const {
  if (rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)) return 16;
  if (rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)) return 8;
  if (rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED)) return 4;
  return 1;
}

void EmbreeDevice::OnError(void* self, RTCError code, const char* message) {
  auto* d = static_cast<EmbreeDevice*>(self);
  std::lock_guard<std::mutex> lock(d->mutex_);
  if (d->error_.empty())
    d->error_ = "error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

void EmbreeDevice::Check(const char* operation) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (error_.empty()) return;
  const std::string msg = std::string("Embree ") + operation + ": " + error_;
  error_.clear();
  throw EmbreeError(msg);
}

}  // namespace etasim
