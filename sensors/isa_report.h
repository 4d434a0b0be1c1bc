#pragma once
// What a run's figures depend on: the ISA path in force (scenes/isa_path.h), the CPU's best
// path, and the packet width Embree traces natively on that path. `etasim --version` prints
// it and every `etasim bench ... --json` records it, so a figure always says which code made it.

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace etasim {

struct IsaReport {
  std::string isa;                     ///< the active path: "avx512", "avx2" or "sse2"
  std::string cpu_isa;                 ///< the best path this CPU supports
  int embree_native_packet_width = 0;  ///< 16, 8 or 4 rays (Embree splits wider packets)
  std::string embree_version;
  std::string embree_config;  ///< the device configuration the path adds ("" = Embree's choice)
};

/// Creates a small Embree device of the active path to ask it.
IsaReport MakeIsaReport();

/// {"isa": ..., "cpu_isa": ..., "embree_native_packet_width": ..., "embree_version": ...}
void to_json(nlohmann::json& j, const IsaReport& r);

/// One line: "isa path avx2 (CPU: avx512; ETASIM_ISA), Embree 3.13.5 native packets of 8".
std::string FormatIsaReport(const IsaReport& r);

}  // namespace etasim
