#pragma once
// Thrust and impulse of a rocket engine, (4.15–4.25) and (4.62–4.69): the reactive and pressure parts of the
// thrust, the effective exhaust velocity, thrust against ambient pressure, total and specific impulse and
// burn time.
//
// A formula that divides by one of its inputs returns std::optional, empty where that input is outside the
// documented domain; nothing here returns NaN or inf for finite inputs.
#include "ascent/model/atmosphere.hpp"

#include <optional>
#include <span>

namespace ascent::model {

/// An engine at its operating point: what sets its thrust apart from the ambient pressure.
struct RocketEngine {
    double exhaustVelocity = 0.0; ///< W [m/s], at the nozzle exit
    double massFlow = 0.0;        ///< ṁP [kg/s]
    double exitPressure = 0.0;    ///< pe [Pa], of the exhaust in the exit plane
    double nozzleExitArea = 0.0;  ///< Se [m²]
    bool operator==(const RocketEngine&) const = default;
};

/// Reactive (momentum) thrust, (4.15): F_R = W ṁP [N].
double reactiveThrust(const RocketEngine& engine);

/// Pressure thrust, (4.17): F_p = (pe − pa) Se [N].
double pressureThrust(const RocketEngine& engine, double ambientPressure);

/// Thrust with the pressure term, (4.16, 4.18): F = W ṁP + (pe − pa) Se [N].
double thrust(const RocketEngine& engine, double ambientPressure);

/// Effective exhaust velocity, (4.20): W_ef = W + (pe − pa) Se / ṁP [m/s]; equal to Isp (4.66, 4.67).
/// Empty for ṁP ≤ 0.
std::optional<double> effectiveExhaustVelocity(const RocketEngine& engine, double ambientPressure);

/// Thrust from the effective exhaust velocity, (4.21): F = W_ef ṁP [N].
double thrustFromEffectiveExhaustVelocity(double effectiveExhaustVelocity, double massFlow);

/// Sea-level (pad) thrust, (4.24): F0 = W ṁP + (pe − p0) Se [N].
double seaLevelThrust(const RocketEngine& engine, double seaLevelPressure = standardSeaLevelPressure);

/// Barometric thrust gain, (4.25): ΔF = p0 Se (1 − pa/p0) = Se (p0 − pa) [N]; negative below sea level.
double barometricThrustGain(double nozzleExitArea, double ambientPressure,
                            double seaLevelPressure = standardSeaLevelPressure);

/// Thrust at an ambient pressure from the sea-level thrust, (4.23): F = F0 + ΔF [N].
double thrustAtAmbientPressure(double seaLevelThrust, double nozzleExitArea, double ambientPressure,
                               double seaLevelPressure = standardSeaLevelPressure);

/// Total impulse of a constant thrust, (4.63): I = F Δt [N·s].
double totalImpulse(double thrust, double duration);

/// Total impulse of a sampled thrust curve, (4.62): I = ∫F dt by the trapezoid rule [N·s]. The times
/// increase; only the pairs both spans have are used; fewer than two give 0.
double totalImpulse(std::span<const double> time, std::span<const double> thrust);

/// Specific impulse from total impulse, (4.64): Isp = I / mP [m/s]. Empty for mP ≤ 0.
std::optional<double> specificImpulseFromTotal(double totalImpulse, double propellantMass);

/// Specific impulse of constant thrust and mass flow, (4.65): Isp = F / ṁP [m/s]. Empty for ṁP ≤ 0.
std::optional<double> specificImpulseFromThrust(double thrust, double massFlow);

/// Burn time at constant thrust and Isp, (4.69): Δt = (Isp / F)(m0 − mf) [s]. Empty for F ≤ 0.
std::optional<double> burnTimeAtConstantThrust(double specificImpulse, double thrust, double launchMass,
                                               double burnoutMass);

} // namespace ascent::model
