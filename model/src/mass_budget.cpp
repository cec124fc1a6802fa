#include "ascent/model/mass_budget.hpp"

namespace ascent::model {

MassRatios ratiosOf(const MassBudget& b)
{
    MassRatios r;
    r.stageMass = b.emptyMass + b.propellantMass;
    r.launchMass = r.stageMass + b.payloadMass;
    r.burnoutMass = b.emptyMass + b.payloadMass;
    r.emptyFraction = b.emptyMass / r.launchMass;
    r.propellantFraction = b.propellantMass / r.launchMass;
    r.payloadFraction = b.payloadMass / r.launchMass;
    r.massRatio = r.launchMass / r.burnoutMass;
    r.payloadRatio = b.payloadMass / r.stageMass;
    r.structuralRatio = b.emptyMass / r.stageMass;
    return r;
}

double emptyMassFromPropellant(double propellantMass, double structuralRatio)
{
    return structuralRatio / (1.0 - structuralRatio) * propellantMass;
}

double payloadMassFromPropellant(double propellantMass, double payloadRatio, double structuralRatio)
{
    return payloadRatio / (1.0 - structuralRatio) * propellantMass;
}

double payloadRatioFromFraction(double payloadFraction)
{
    return payloadFraction / (1.0 - payloadFraction);
}

} // namespace ascent::model
