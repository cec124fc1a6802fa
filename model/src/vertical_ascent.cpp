#include "ascent/model/vertical_ascent.hpp"

#include <cmath>

namespace ascent::model {

AscentState burnState(const Burn& b, const AscentState& s, double tau)
{
    return burnStateGivenLog(b, s, tau, std::log(b.launchMass / (b.launchMass - b.massFlow * tau)));
}

double burnVelocity(const Burn& b, const AscentState& s, double tau)
{
    return burnState(b, s, tau).velocity;
}

double burnAltitude(const Burn& b, const AscentState& s, double tau)
{
    return burnState(b, s, tau).altitude;
}

double burnoutVelocity(double isp, double mu, double burnoutMass, double massFlow, double g)
{
    return isp * std::log(mu) - g * (burnoutMass / massFlow) * (mu - 1.0);
}

double burnoutAltitude(double isp, double mu, double burnoutMass, double massFlow, double g)
{
    const double k = burnoutMass / massFlow;
    return isp * k * (mu - 1.0 - std::log(mu)) - 0.5 * g * k * k * (mu - 1.0) * (mu - 1.0);
}

double apogeeAltitude(double isp, double mu, double burnoutMass, double massFlow, double g)
{
    const double lnMu = std::log(mu);
    return isp * (burnoutMass / massFlow) * (mu - 1.0 - mu * lnMu) + (isp * lnMu) * (isp * lnMu) / (2.0 * g);
}

double apogeeTime(double isp, double mu, double g)
{
    return isp / g * std::log(mu);
}

double apogeeByEnergy(const AscentState& b, double g)
{
    return b.velocity * b.velocity / (2.0 * g) + b.altitude;
}

} // namespace ascent::model
