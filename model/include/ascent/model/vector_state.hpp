#pragma once
// The upper halves of the processor's vector registers, cleared before the model's arithmetic.
//
// Why: while the upper 128 bits of any of ymm0-15 are in use, every legacy-SSE instruction (what the model
// is compiled to for the x86-64 baseline) merges with them and waits on them. The window's painting leaves
// them in use: with xgetbv(1), XINUSE's AVX bit was set before the paint of nearly every widget (something
// in the painting, most likely the AVX2 routines of Qt's raster engine, returns without VZEROUPPER). A
// solve that follows a paint, as each live edit's does, ran at half speed: the three-stage closed form took
// 218 us instead of 98 us (ascent-bench, the closed form after the live edit and alone). One VZEROUPPER at
// the start of a solve costs a cycle.
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

namespace ascent::model::detail {

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx"))) inline void zeroUpperWithAvx()
{
    _mm256_zeroupper();
}
#endif

/// VZEROUPPER where the processor has AVX; nothing otherwise.
inline void clearUpperVectorState()
{
#if defined(__x86_64__) && defined(__GNUC__)
    static const bool avx = __builtin_cpu_supports("avx");
    if (avx)
        zeroUpperWithAvx();
#endif
}

} // namespace ascent::model::detail
