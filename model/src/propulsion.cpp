#include "ascent/model/propulsion.hpp"

#include <algorithm>
#include <cstddef>

namespace ascent::model {

double reactiveThrust(const RocketEngine& engine)
{
    return engine.exhaustVelocity * engine.massFlow;
}

double pressureThrust(const RocketEngine& engine, double ambientPressure)
{
    return (engine.exitPressure - ambientPressure) * engine.nozzleExitArea;
}

double thrust(const RocketEngine& engine, double ambientPressure)
{
    return reactiveThrust(engine) + pressureThrust(engine, ambientPressure);
}

std::optional<double> effectiveExhaustVelocity(const RocketEngine& engine, double ambientPressure)
{
    if (!(engine.massFlow > 0.0))
        return std::nullopt;
    return engine.exhaustVelocity + pressureThrust(engine, ambientPressure) / engine.massFlow;
}

double thrustFromEffectiveExhaustVelocity(double effectiveExhaustVelocity, double massFlow)
{
    return effectiveExhaustVelocity * massFlow;
}

double seaLevelThrust(const RocketEngine& engine, double seaLevelPressure)
{
    return thrust(engine, seaLevelPressure);
}

double barometricThrustGain(double nozzleExitArea, double ambientPressure, double seaLevelPressure)
{
    // p0 Se (1 − pa/p0) multiplied out, so that p0 = 0 needs no division.
    return nozzleExitArea * (seaLevelPressure - ambientPressure);
}

double thrustAtAmbientPressure(double seaLevelThrust, double nozzleExitArea, double ambientPressure,
                               double seaLevelPressure)
{
    return seaLevelThrust + barometricThrustGain(nozzleExitArea, ambientPressure, seaLevelPressure);
}

double totalImpulse(double thrust, double duration)
{
    return thrust * duration;
}

double totalImpulse(std::span<const double> time, std::span<const double> thrust)
{
    const std::size_t count = std::min(time.size(), thrust.size());
    double impulse = 0.0;
    for (std::size_t i = 1; i < count; ++i)
        impulse += 0.5 * (thrust[i - 1] + thrust[i]) * (time[i] - time[i - 1]);
    return impulse;
}

std::optional<double> specificImpulseFromTotal(double totalImpulse, double propellantMass)
{
    if (!(propellantMass > 0.0))
        return std::nullopt;
    return totalImpulse / propellantMass;
}

std::optional<double> specificImpulseFromThrust(double thrust, double massFlow)
{
    if (!(massFlow > 0.0))
        return std::nullopt;
    return thrust / massFlow;
}

std::optional<double> burnTimeAtConstantThrust(double specificImpulse, double thrust, double launchMass,
                                               double burnoutMass)
{
    if (!(thrust > 0.0))
        return std::nullopt;
    return specificImpulse / thrust * (launchMass - burnoutMass);
}

} // namespace ascent::model
