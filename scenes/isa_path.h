#pragma once
// Which instruction-set path this process runs: the AVX-512 kernels, the AVX2 code that most
// users' CPUs run, or plain x86-64 (SSE2). The best path the CPU has is the default;
// ETASIM_ISA in the environment forces a lower one, so that a machine with AVX-512 runs and
// tests exactly the code an AVX2 machine runs (a 2-core AVX2 EPYC once crashed in a path no
// AVX-512 machine ever took). Every path gives the same bytes (tests/sensors/isa_paths_test.cpp).
//
// What follows the path: Embree's device (max_isa, sensors/ray_caster.cpp), the static-tile
// kernel (AVX-512 only, sensors/static_tile_avx512.h) and every ETASIM_DISPATCH function
// (scenes/isa_dispatch.h).

#include <string>
#include <string_view>

namespace etasim {

/// Ordered: a CPU that runs a path runs every lower one.
enum class IsaPath { kSse2 = 0, kAvx2 = 1, kAvx512 = 2 };

/// "sse2", "avx2", "avx512".
const char* IsaName(IsaPath isa);

/// The best path this CPU supports (AVX-512 = F, BW, DQ, VL: what x86-64-v4 needs).
IsaPath CpuIsa();

/// The path in force: CpuIsa(), or what ETASIM_ISA asks for (`native`, `avx512`, `avx2`,
/// `baseline` = `avx2`, the path of a CPU without AVX-512, `sse2`). Read once, on first use.
/// Throws InputError (one line) for an unknown value or a path this CPU cannot run.
IsaPath ActiveIsa();

/// Parses an ETASIM_ISA value against `cpu` (the rules above); `source` names where it came
/// from in the error.
IsaPath ParseIsa(std::string_view value, IsaPath cpu, std::string_view source = "ETASIM_ISA");

/// Forces the path for what is constructed next (tests compare paths in one process). Embree
/// devices already made keep theirs. Throws InputError when the CPU cannot run `isa`.
void SetActiveIsa(IsaPath isa);

/// Embree's device configuration for the active path ("" at the CPU's best, where Embree
/// chooses; "max_isa=avx2" or "max_isa=sse2" below it).
std::string EmbreeIsaConfig();

}  // namespace etasim
