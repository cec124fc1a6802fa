#pragma once
// Vertical ascent in closed form, constant g (the book's model) or no gravity, (4.96–4.110).

namespace ascent::model {

/// State at the start of a burn.
struct AscentState {
    double time = 0.0;
    double velocity = 0.0;
    double altitude = 0.0;
};

/// One burn: a rocket of launch mass m0 burning at ṁP with Isp, under gravity g (0 for none).
struct Burn {
    double launchMass = 0.0;
    double massFlow = 0.0;
    double isp = 0.0;
    double gravity = 0.0;
};

/// V(τ) = V0 + Isp ln(m0 / (m0 − ṁP τ)) − g τ, τ the time since ignition, (4.96, 4.97).
double burnVelocity(const Burn& burn, const AscentState& start, double tau);

/// h(τ) = h0 + V0 τ + (Isp/ṁP)[m ln(m/m0) + ṁP τ] − ½ g τ², m = m0 − ṁP τ, (4.102, 4.103).
/// The V0 τ term is the height gained from the velocity the burn starts with (the book omits it in
/// Example 4.2 l; see the erratum).
double burnAltitude(const Burn& burn, const AscentState& start, double tau);

/// The state τ after ignition: time, burnVelocity and burnAltitude at once, from one logarithm
/// ln(m0 / m) for both. The two above are its parts.
AscentState burnState(const Burn& burn, const AscentState& start, double tau);

/// burnState with its logarithm given, taken with others at once: burnState(b, s, τ) is
/// burnStateGivenLog(b, s, τ, ln(m0 / (m0 − ṁP τ))).
/// (Inline, with the coasting flight below: the closed form's curves call them once a sample.)
inline AscentState burnStateGivenLog(const Burn& b, const AscentState& s, double tau, double ln)
{
    const double mass = b.launchMass - b.massFlow * tau;
    // ln = ln(m0 / m) in (4.96) and −ln(m / m0) in (4.102)
    const double thrustTerm = b.isp / b.massFlow * (b.massFlow * tau - mass * ln);
    return {s.time + tau, s.velocity + b.isp * ln - b.gravity * tau,
            s.altitude + s.velocity * tau + thrustTerm - 0.5 * b.gravity * tau * tau};
}

/// Burnout velocity of one stage from rest, (4.100): V_f = Isp ln μ − g (mf/ṁP)(μ − 1).
double burnoutVelocity(double isp, double massRatio, double burnoutMass, double massFlow, double gravity);

/// Burnout altitude of one stage from rest, (4.104).
double burnoutAltitude(double isp, double massRatio, double burnoutMass, double massFlow, double gravity);

/// Apogee of one stage from rest, closed form (4.109):
/// h_max = Isp (mf/ṁP)(μ − 1 − μ ln μ) + (Isp ln μ)² / (2 g).
double apogeeAltitude(double isp, double massRatio, double burnoutMass, double massFlow, double gravity);

/// Time of apogee of one stage from rest, (4.108): t_max = (Isp / g) ln μ.
double apogeeTime(double isp, double massRatio, double gravity);

/// Coasting flight after burnout, (4.105–4.107).
inline double coastVelocity(const AscentState& b, double g, double dt)
{
    return b.velocity - g * dt;
}
inline double coastAltitude(const AscentState& b, double g, double dt)
{
    return b.altitude + b.velocity * dt - 0.5 * g * dt * dt;
}

/// Apogee by the energy method, (4.110): h_max = V_f² / (2 g) + h_f.
double apogeeByEnergy(const AscentState& burnout, double gravity);

} // namespace ascent::model
