#pragma once
// RAII over Embree 3 devices and scenes. Embree reports errors through a C callback; throwing
// from it would unwind through Embree's C ABI, so the callback records the error and every
// wrapper call checks it and throws EmbreeError with the operation that failed.

#include <embree3/rtcore.h>

#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

namespace etasim {

class EmbreeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EmbreeDevice {
 public:
  /// `config` is Embree's device configuration string (e.g. "threads=1"); the active ISA
  /// path's limit (scenes/isa_path.h: "max_isa=avx2" when ETASIM_ISA forces AVX2) is appended,
  /// so every device of the process traces with the kernels of that path.
  explicit EmbreeDevice(const std::string& config = "");
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice get() const { return device_; }
  /// The widest ray packet Embree traces natively on this device (16 with AVX-512, 8 with
  /// AVX2, 4 with SSE): wider packets are split into packets of this width.
  int native_packet_width() const;
  /// The configuration string the device was made with.
  const std::string& config() const { return config_; }
  /// Throws EmbreeError if Embree reported an error since the last check.
  void Check(const char* operation) const;

 private:
  static void OnError(void* self, RTCError code, const char* message);
  RTCDevice device_ = nullptr;
  std::string config_;
  mutable std::mutex mutex_;
  mutable std::string error_;
};

struct SceneDeleter {
  void operator()(RTCSceneTy* s) const { rtcReleaseScene(s); }
};
using ScenePtr = std::unique_ptr<RTCSceneTy, SceneDeleter>;

struct GeometryDeleter {
  void operator()(RTCGeometryTy* g) const { rtcReleaseGeometry(g); }
};
using GeometryPtr = std::unique_ptr<RTCGeometryTy, GeometryDeleter>;

}  // namespace etasim
