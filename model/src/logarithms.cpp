#include "ascent/model/logarithms.hpp"

#include <cmath>
#include <cstddef>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define ASCENT_LOG_AVX2 1
#endif

namespace ascent::model {

namespace {

void logEach(double* x, std::size_t n)
{
    for (std::size_t i = 0; i < n; ++i)
        x[i] = std::log(x[i]);
}

#ifdef ASCENT_LOG_AVX2
// fdlibm's logarithm (e_log.c, general case), four lanes at a time. Its coefficients and method:
//   Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//   Developed at SunPro, a Sun Microsystems, Inc. business.
//   Permission to use, copy, modify, and distribute this software is freely granted, provided that this
//   notice is preserved.
// x = 2^k (1 + f) with 1 + f in [√2/2, √2); s = f / (2 + f); ln(1 + f) = 2 atanh s = f − ½f² + s(½f² +
// R(s²)), R a minimax polynomial; ln x = k ln 2 + ln(1 + f), ln 2 in two parts. Within an ulp for positive
// normal x; any other lane (0, negative, subnormal, ∞, NaN) is taken again by std::log.
__attribute__((target("avx2,fma"))) void logFourAtATime(double* x, std::size_t n)
{
    const __m256d lg1 = _mm256_set1_pd(6.666666666666735130e-01),
                  lg2 = _mm256_set1_pd(3.999999999940941908e-01),
                  lg3 = _mm256_set1_pd(2.857142874366239149e-01),
                  lg4 = _mm256_set1_pd(2.222219843214978396e-01),
                  lg5 = _mm256_set1_pd(1.818357216161805012e-01),
                  lg6 = _mm256_set1_pd(1.531383769920937332e-01),
                  lg7 = _mm256_set1_pd(1.479819860511658591e-01);
    const __m256d ln2Hi = _mm256_set1_pd(6.93147180369123816490e-01),
                  ln2Lo = _mm256_set1_pd(1.90821492927058770002e-10);
    const __m256i mantissa = _mm256_set1_epi64x(0x000fffffffffffffLL);
    // Adding this to the mantissa carries into bit 52 when 1 + f ≥ √2 (fdlibm's 0x95f64 in the high word).
    const __m256i toSqrt2 = _mm256_set1_epi64x(0x00095f6400000000LL), bit52 = _mm256_set1_epi64x(1LL << 52);
    const __m256i oneBits = _mm256_set1_epi64x(0x3ff0000000000000LL),
                  twoTo52Bits = _mm256_set1_epi64x(0x4330000000000000LL);
    const __m256d twoTo52PlusBias = _mm256_set1_pd(4503599627370496.0 + 1023.0);
    const __m256d smallest = _mm256_set1_pd(0x1p-1022), largest = _mm256_set1_pd(0x1.fffffffffffffp1023);
    const __m256d one = _mm256_set1_pd(1.0), two = _mm256_set1_pd(2.0), half = _mm256_set1_pd(0.5);
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        const __m256d v = _mm256_loadu_pd(x + i);
        const __m256i u = _mm256_castpd_si256(v);
        const __m256i m = _mm256_and_si256(u, mantissa);
        const __m256i up = _mm256_and_si256(_mm256_add_epi64(m, toSqrt2), bit52); // 1 + f in [1, √2)? 0
        // 1 + f: the mantissa with the exponent of 1, or of ½ where it would pass √2.
        const __m256d f =
            _mm256_sub_pd(_mm256_castsi256_pd(_mm256_or_si256(m, _mm256_xor_si256(up, oneBits))), one);
        // k: the biased exponent (plus one where halved) as a double, through the bits of 2^52 + e.
        const __m256i e = _mm256_add_epi64(_mm256_srli_epi64(u, 52), _mm256_srli_epi64(up, 52));
        const __m256d k =
            _mm256_sub_pd(_mm256_castsi256_pd(_mm256_or_si256(e, twoTo52Bits)), twoTo52PlusBias);
        const __m256d s = _mm256_div_pd(f, _mm256_add_pd(two, f));
        const __m256d z = _mm256_mul_pd(s, s), w = _mm256_mul_pd(z, z);
        const __m256d t1 = _mm256_mul_pd(w, _mm256_fmadd_pd(w, _mm256_fmadd_pd(w, lg6, lg4), lg2));
        const __m256d t2 =
            _mm256_mul_pd(z, _mm256_fmadd_pd(w, _mm256_fmadd_pd(w, _mm256_fmadd_pd(w, lg7, lg5), lg3), lg1));
        const __m256d r = _mm256_add_pd(t2, t1);
        const __m256d hfsq = _mm256_mul_pd(_mm256_mul_pd(half, f), f);
        // k ln2hi − ((hfsq − (s (hfsq + R) + k ln2lo)) − f)
        const __m256d inner = _mm256_fmadd_pd(s, _mm256_add_pd(hfsq, r), _mm256_mul_pd(k, ln2Lo));
        const __m256d ln =
            _mm256_sub_pd(_mm256_mul_pd(k, ln2Hi), _mm256_sub_pd(_mm256_sub_pd(hfsq, inner), f));
        _mm256_storeu_pd(x + i, ln);
        const __m256d normal =
            _mm256_and_pd(_mm256_cmp_pd(v, smallest, _CMP_GE_OQ), _mm256_cmp_pd(v, largest, _CMP_LE_OQ));
        if (const int bad = ~_mm256_movemask_pd(normal) & 0xf) {
            alignas(32) double original[4];
            _mm256_store_pd(original, v);
            for (int lane = 0; lane < 4; ++lane)
                if (bad & (1 << lane))
                    x[i + std::size_t(lane)] = std::log(original[lane]);
        }
    }
    logEach(x + i, n - i);
}
#endif

using Kernel = void (*)(double*, std::size_t);

Kernel bestKernel()
{
#ifdef ASCENT_LOG_AVX2
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
        return logFourAtATime;
#endif
    return logEach;
}

} // namespace

void logInPlace(std::span<double> values)
{
    static const Kernel kernel = bestKernel();
    kernel(values.data(), values.size());
}

} // namespace ascent::model
