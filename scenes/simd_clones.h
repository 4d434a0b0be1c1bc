#pragma once
// ETASIM_CLONES compiles a function twice from the same source: for CPUs with AVX-512
// (x86-64-v4), where GCC vectorises its loops 16 floats wide, and for the baseline ISA; the
// loader picks one per CPU. The project builds with -ffp-contract=off and without
// reassociation, so both clones round every operation alike: the same floats, whichever runs.
// Only for hot loops measured to gain (the clone doubles the function's code).

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define ETASIM_CLONES __attribute__((target_clones("arch=x86-64-v4", "default")))
#else
#define ETASIM_CLONES
#endif
