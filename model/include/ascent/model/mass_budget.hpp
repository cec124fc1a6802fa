#pragma once
// Mass structure and characteristic numbers of one stage, (4.73–4.95).

namespace ascent::model {

/// The masses of one (sub-)rocket: its stage (empty + propellant) and the payload it carries, which for a
/// lower stage is everything above it (4.88).
struct MassBudget {
    double emptyMass = 0.0;      ///< mE [kg]
    double propellantMass = 0.0; ///< mP [kg]
    double payloadMass = 0.0;    ///< mPL [kg]
    bool operator==(const MassBudget&) const = default;
};

/// Characteristic numbers of a mass budget.
struct MassRatios {
    double launchMass = 0.0;         ///< m0 = mE + mP + mPL (4.73)
    double burnoutMass = 0.0;        ///< mf = mE + mPL
    double stageMass = 0.0;          ///< m1 = mE + mP
    double emptyFraction = 0.0;      ///< m̂E = mE / m0 (4.75)
    double propellantFraction = 0.0; ///< m̂P = mP / m0 (4.75)
    double payloadFraction = 0.0;    ///< m̂PL = mPL / m0 (4.75)
    double massRatio = 0.0;          ///< μ = m0 / mf (4.76, 4.77)
    double payloadRatio = 0.0;       ///< λ = mPL / m1 (4.78–4.81)
    double structuralRatio = 0.0;    ///< ε = mE / m1 (4.82, 4.83)
    bool operator==(const MassRatios&) const = default;
};

/// All characteristic numbers of a budget; the caller guarantees positive stage mass.
MassRatios ratiosOf(const MassBudget& budget);

/// Empty mass from propellant mass and ε, (4.84): mE = ε / (1 − ε) · mP.
double emptyMassFromPropellant(double propellantMass, double structuralRatio);

/// Payload mass from propellant mass, λ and ε, (4.85): mPL = λ / (1 − ε) · mP.
double payloadMassFromPropellant(double propellantMass, double payloadRatio, double structuralRatio);

/// Payload ratio from the dimensionless payload, (4.81): λ = m̂PL / (1 − m̂PL).
double payloadRatioFromFraction(double payloadFraction);

} // namespace ascent::model
