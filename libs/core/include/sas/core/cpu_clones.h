// SAS_CPU_CLONES before a function definition compiles it twice, for x86-64-v3 (AVX2 and FMA)
// and for the baseline x86-64, and the dynamic loader picks one by the CPU (GCC's
// target_clones, an ifunc). For the two hot loops of a roll-risk member, the hull pressure
// model's force evaluation and the section clip: a 600 s member 20 % faster on this machine
// (44-47 against 54-73 ms, interleaved runs). FMA rounds differently: results agree across CPUs
// to rounding (20 C11 members' maximum roll to 1e-9 deg), and are bit-identical on one machine.
// Other compilers and architectures get a plain function.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SAS_CPU_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define SAS_CPU_CLONES
#endif
