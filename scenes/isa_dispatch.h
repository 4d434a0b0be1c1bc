#pragma once
// ETASIM_DISPATCH compiles one function body three times, for the AVX-512 (x86-64-v4), AVX2
// (x86-64-v3) and baseline x86-64 (SSE2) paths, and calls the version of ActiveIsa()
// (scenes/isa_path.h). GCC's target_clones, used before, picked the clone once at load time:
// no test could run the AVX2 or SSE2 clone on an AVX-512 machine. This dispatch costs one
// well-predicted switch per call (the functions are row sweeps: hundreds of pixels per call).
//
// The project builds with -ffp-contract=off and without reassociation, so the three versions
// round every operation alike (x86-64-v3 and v4 have FMA, but nothing is fused): the same
// floats, whichever runs. Only for hot loops measured to gain (each copy is more code).
//
// Usage, in a .cpp file:
//   ETASIM_DISPATCH_BODY void RowsBody(const Args& a, int v0, int v1) { ... }
//   ETASIM_DISPATCH(void, Rows, (const Args& a, int v0, int v1), (a, v0, v1), RowsBody)
// The body is always inlined into each version, so each is vectorised for its own ISA; what
// the body calls and is not inlined runs its ordinary (baseline) code, which is correct on
// every CPU.

#include "scenes/isa_path.h"

#define ETASIM_DISPATCH_BODY static inline __attribute__((always_inline))

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define ETASIM_DISPATCH(ret, name, params, args, body)                       \
  static __attribute__((target("arch=x86-64-v4"))) ret name##Avx512 params { \
    return body args;                                                        \
  }                                                                          \
  static __attribute__((target("arch=x86-64-v3"))) ret name##Avx2 params {   \
    return body args;                                                        \
  }                                                                          \
  static ret name##Sse2 params {                                             \
    return body args;                                                        \
  }                                                                          \
  ret name params {                                                          \
    switch (::etasim::ActiveIsa()) {                                         \
      case ::etasim::IsaPath::kAvx512:                                       \
        return name##Avx512 args;                                            \
      case ::etasim::IsaPath::kAvx2:                                         \
        return name##Avx2 args;                                              \
      case ::etasim::IsaPath::kSse2:                                         \
        break;                                                               \
    }                                                                        \
    return name##Sse2 args;                                                  \
  }
#else
#define ETASIM_DISPATCH(ret, name, params, args, body) \
  ret name params {                                    \
    return body args;                                  \
  }
#endif
