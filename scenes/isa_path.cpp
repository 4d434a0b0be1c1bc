#include "scenes/isa_path.h"

#include <atomic>
#include <cstdlib>
#include <string>

#include "scenes/input_error.h"

namespace etasim {
namespace {

constexpr int kUnset = -1;
std::atomic<int> g_active{kUnset};

IsaPath Require(IsaPath want, IsaPath cpu, std::string_view source, std::string_view value) {
  if (int(want) > int(cpu))
    ThrowInputError(source, 0, "",
                    std::string(value) + ": this CPU cannot run the " + IsaName(want) +
                        " path (its best is " + IsaName(cpu) + ")");
  return want;
}

}  // namespace

const char* IsaName(IsaPath isa) {
  switch (isa) {
    case IsaPath::kAvx512:
      return "avx512";
    case IsaPath::kAvx2:
      return "avx2";
    case IsaPath::kSse2:
      break;
  }
  return "sse2";
}

#if defined(__x86_64__) && defined(__GNUC__)
// clang 14's __builtin_cpu_supports does not know "f16c" (the fuzz build, scripts/fuzz.sh,
// compiles this file with clang); every CPU with AVX2, FMA and BMI2 also has F16C.
static bool HasF16c() {
#if defined(__clang__)
  return true;
#else
  return __builtin_cpu_supports("f16c");
#endif
}
#endif

IsaPath CpuIsa() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const IsaPath best = [] {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
        __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") &&
        __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
        __builtin_cpu_supports("bmi2"))
      return IsaPath::kAvx512;
    // x86-64-v3: AVX2 with FMA, BMI1/2, F16C, LZCNT, MOVBE (GCC's target clones need all).
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
        __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") && HasF16c())
      return IsaPath::kAvx2;
    return IsaPath::kSse2;
  }();
  return best;
#else
  return IsaPath::kSse2;
#endif
}

IsaPath ParseIsa(std::string_view value, IsaPath cpu, std::string_view source) {
  if (value.empty() || value == "native") return cpu;
  if (value == "avx512") return Require(IsaPath::kAvx512, cpu, source, value);
  if (value == "avx2" || value == "baseline") return Require(IsaPath::kAvx2, cpu, source, value);
  if (value == "sse2") return IsaPath::kSse2;
  // Appended, not `"'" + std::string(value)`: GCC 12 warns falsely (-Wrestrict) on that form.
  std::string message = "'";
  message.append(value).append(
      "' is not an ISA path (allowed: native, avx512, avx2, baseline = avx2, sse2)");
  ThrowInputError(source, 0, "", message);
}

IsaPath ActiveIsa() {
  int a = g_active.load(std::memory_order_relaxed);
  if (a != kUnset) return IsaPath(a);
  const char* env = std::getenv("ETASIM_ISA");
  const IsaPath isa = ParseIsa(env ? env : "", CpuIsa());
  g_active.store(int(isa), std::memory_order_relaxed);
  return isa;
}

void SetActiveIsa(IsaPath isa) {
  g_active.store(int(Require(isa, CpuIsa(), "SetActiveIsa", IsaName(isa))),
                 std::memory_order_relaxed);
}

std::string EmbreeIsaConfig() {
  const IsaPath isa = ActiveIsa();
  if (isa == CpuIsa()) return "";
  return std::string("max_isa=") + IsaName(isa);
}

}  // namespace etasim
