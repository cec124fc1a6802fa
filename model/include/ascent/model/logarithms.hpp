#pragma once
// Natural logarithms of many numbers at once, for the closed-form curves (a solve takes about 4800: the
// rocket equation (4.8) per stage and sample of the staging sweeps, ln(m0/m) per sample of V(t), h(t)).
//
// One std::log at a time waits on the division before it and the sum after it. Here, where the processor
// has AVX2 and FMA, four at a time with fdlibm's method (logarithms.cpp), within an ulp of std::log on
// every value tested (tests/model/tst_logarithms.cpp); without them each value goes to std::log. Why not a
// library: glibc's vector math library (libmvec, _ZGVdN4v_log) took 21 µs for 3000 mass ratios where this
// takes 11.5 and std::log 40 (side by side, Intel Xeon at 2.0 GHz); Eigen 3.4's array log took 18.
#include <span>

namespace ascent::model {

/// Replaces each value x by ln x, as std::log (0 → −∞, negative or NaN → NaN, +∞ → +∞).
void logInPlace(std::span<double> values);

} // namespace ascent::model
