#pragma once
// The ideal velocity of a rocket: Tsiolkovsky's equation for one and n stages, and Fig. 4-11.
#include <span>

namespace ascent::model {

/// Ideal velocity gain of one stage, Tsiolkovsky (4.8): ΔV = Isp · ln(m0 / mf).
double idealVelocity(double isp, double launchMass, double burnoutMass);

/// Ideal velocity of n stages, (4.9–4.13): V_f = Σ Isp_i · ln μ_i.
double idealVelocity(std::span<const double> isp, std::span<const double> massRatio);

/// Mass ratio from payload ratio λ and structural ratio ε, (4.86): μ = (1 + λ) / (ε + λ).
double massRatioFromRatios(double payloadRatio, double structuralRatio);

/// V_f / Isp for payload ratio λ and structural ratio ε, (4.87) and Fig. 4-11.
double finalVelocityPerIsp(double payloadRatio, double structuralRatio);

} // namespace ascent::model
