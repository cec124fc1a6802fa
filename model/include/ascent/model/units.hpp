#pragma once
// Physical constants of chapter 4. SI units throughout the model.

namespace ascent::model {
/// Standard gravity g0 [m/s²], the book's tíhové zrychlení.
inline constexpr double standardGravity = 9.80665;
/// Mean Earth radius r_z [m], the default for inverse-square gravity.
inline constexpr double earthMeanRadius = 6'371'000.0;
} // namespace ascent::model
