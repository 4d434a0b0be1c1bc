#include "sensors/isa_report.h"

#include <embree3/rtcore.h>

#include <nlohmann/json.hpp>

#include "scenes/isa_path.h"
#include "sensors/embree_device.h"

namespace etasim {

IsaReport MakeIsaReport() {
  IsaReport r;
  r.isa = IsaName(ActiveIsa());
  r.cpu_isa = IsaName(CpuIsa());
  const EmbreeDevice device("threads=1");
  r.embree_native_packet_width = device.native_packet_width();
  r.embree_version = RTC_VERSION_STRING;
  r.embree_config = EmbreeIsaConfig();
  return r;
}

void to_json(nlohmann::json& j, const IsaReport& r) {
  j = {{"isa", r.isa},
       {"cpu_isa", r.cpu_isa},
       {"embree_native_packet_width", r.embree_native_packet_width},
       {"embree_version", r.embree_version},
       {"embree_config", r.embree_config}};
}

std::string FormatIsaReport(const IsaReport& r) {
  std::string s = "isa path " + r.isa + " (CPU: " + r.cpu_isa +
                  (r.isa != r.cpu_isa ? ", forced by ETASIM_ISA" : "") + "), Embree " +
                  r.embree_version + " native packets of " +
                  std::to_string(r.embree_native_packet_width);
  return s;
}

}  // namespace etasim
