#pragma once
// Aerodynamic forces and the numbers that classify the flow, (4.26–4.46): coefficients times dynamic
// pressure, the similarity numbers M, Re, Kn, the flow regimes and speed bands, the analytic polar and its
// hypersonic variants, and C_D from a Mach table.
//
// A formula that divides by one of its inputs returns std::optional, empty where that input is outside the
// documented domain; nothing here returns NaN or inf for finite inputs.
#include "ascent/model/atmosphere.hpp"
#include "ascent/model/scenario.hpp"

#include <optional>
#include <vector>

namespace ascent::model {

/// Dynamic pressure q = ½ ρ V² [Pa], the common factor of (4.26–4.29).
double dynamicPressure(double density, double speed);

/// Aerodynamic force from its coefficient, (4.26–4.28): R^A, L or D = C · ½ ρ V² S [N].
double aerodynamicForce(double coefficient, double density, double speed, double referenceArea);

/// Pitching moment, (4.29): M = C_m · ½ ρ V² S l [N·m].
double aerodynamicMoment(double momentCoefficient, double density, double speed, double referenceArea,
                         double referenceLength);

/// Mach number, (4.30): M = V / a; the magnitude of V is used. Empty for a ≤ 0.
std::optional<double> machNumber(double speed, double speedOfSound);

/// Reynolds number, (4.31): Re = V l / ν; magnitudes of V and l. Empty for ν ≤ 0, which is how us1976
/// reports the vacuum above 1000 km.
std::optional<double> reynoldsNumber(double speed, double referenceLength, double kinematicViscosity);

/// Knudsen number, (4.32): Kn = λm / l. Empty for l ≤ 0.
std::optional<double> knudsenNumber(double meanFreePath, double referenceLength);

/// Knudsen number from Mach and Reynolds numbers, (4.33): Kn = √(πκ/2) · M / Re. Empty for Re ≤ 0 (no gas,
/// or the body at rest: the free-molecular limit has no finite Kn).
std::optional<double> knudsenNumberFromMachReynolds(double mach, double reynolds,
                                                    double heatCapacityRatio = airHeatCapacityRatio);

/// Knudsen number on the boundary-layer thickness, (4.34): Kn_δ = Kn · l / δ. Empty for δ ≤ 0.
std::optional<double> boundaryLayerKnudsenNumber(double knudsen, double referenceLength,
                                                 double boundaryLayerThickness);

/// Flow regimes by Kn_δ after (4.34).
enum class FlowRegime {
    Continuum, ///< Kn_δ ≤ 0.01: no slip at the wall
    Slip,      ///< 0.01 < Kn_δ ≤ 1: the gas slips along the wall
    Molecular, ///< Kn_δ > 1: free-molecular flow, no boundary layer to speak of
};

/// The regime of a boundary-layer Knudsen number (4.34).
FlowRegime flowRegime(double boundaryLayerKnudsen);

/// The regime where Kn_δ could not be formed (an empty optional: no gas) is molecular.
FlowRegime flowRegime(std::optional<double> boundaryLayerKnudsen);

/// Strongly rarefied molecular flow, Kn_δ > 10; an empty optional counts as strongly rarefied.
bool isStronglyRarefied(std::optional<double> boundaryLayerKnudsen);

/// Speed bands by Mach number, each band including its lower bound.
enum class SpeedBand {
    Incompressible, ///< M < 0.5: subsonic, compressibility negligible
    Subsonic,       ///< 0.5 ≤ M < 0.8: subsonic with compressibility
    Transonic,      ///< 0.8 ≤ M < 1.2
    Supersonic,     ///< 1.2 ≤ M < 5
    Hypersonic,     ///< M ≥ 5
};

/// The speed band of a Mach number (its magnitude).
SpeedBand speedBand(double mach);

/// Drag coefficient of the analytic polar, (4.35): C_D = C_D0 + k C_L².
double polarDragCoefficient(double zeroLiftDragCoefficient, double inducedDragFactor, double liftCoefficient);

/// Lift-to-drag ratio (aerodynamic efficiency), (4.36): K = C_L / C_D. Empty for C_D ≤ 0.
std::optional<double> liftToDragRatio(double liftCoefficient, double dragCoefficient);

/// Lift coefficient of maximum L/D, (4.38): C_L* = √(C_D0 / k). Empty unless C_D0 ≥ 0 and k > 0.
std::optional<double> optimalLiftCoefficient(double zeroLiftDragCoefficient, double inducedDragFactor);

/// Induced-drag factor from the optimum, (4.39): k = C_D0 / C_L*². Empty for C_L* = 0.
std::optional<double> inducedDragFactorFromOptimum(double zeroLiftDragCoefficient, double optimalLift);

/// Drag coefficient of the polar written with the optimum, (4.40): C_D = C_D0 [1 + (C_L / C_L*)²].
/// Empty for C_L* = 0.
std::optional<double> polarDragCoefficientFromOptimum(double zeroLiftDragCoefficient, double optimalLift,
                                                      double liftCoefficient);

/// Drag coefficient at maximum L/D, (4.41): C_D* = 2 C_D0.
double dragCoefficientAtOptimum(double zeroLiftDragCoefficient);

/// Maximum lift-to-drag ratio, (4.43): (C_L/C_D)max = C_L* / (2 C_D0). Empty unless C_D0 > 0 and k > 0.
std::optional<double> maxLiftToDragRatio(double zeroLiftDragCoefficient, double inducedDragFactor);

/// Exponent of the hypersonic induced drag, (4.44): n = 2.235 − 0.09567 (C_L/C_D)max. An empirical fit for
/// (C_L/C_D)max of a few units; kept at 0 or above, the bound of its meaning.
double hypersonicInducedDragExponent(double maxLiftToDrag);

/// Hypersonic induced drag, (4.44): C_Di = k |C_L|^n; an exponent below 0 is taken as 0.
double hypersonicInducedDragCoefficient(double inducedDragFactor, double liftCoefficient, double exponent);

/// Hypersonic lift coefficient against angle of attack α [rad], (4.45) as the book prints it:
/// C_L = A sin²α cos²α for 0 ≤ α ≤ π/2, extended as odd in α (a symmetric body) for α < 0. Newtonian impact
/// theory gives sin²α cos α (one power of the cosine); the book's form is kept so the app matches the book.
double hypersonicLiftCoefficient(double liftConstant, double angleOfAttack);

/// Hypersonic drag coefficient against angle of attack α [rad], (4.46): C_D = C_D0 + B |sin α|³.
double hypersonicDragCoefficient(double zeroLiftDragCoefficient, double dragConstant, double angleOfAttack);

/// C_D at a Mach number from a table sorted by increasing Mach: linear between rows, the end value beyond
/// either end. An empty table gives 0; a single row gives its value everywhere.
double dragCoefficientAt(const std::vector<MachDrag>& table, double mach);

/// Lift and drag coefficients at one instant of the flight.
struct AerodynamicCoefficients {
    double lift = 0.0; ///< C_L
    double drag = 0.0; ///< C_D
    bool operator==(const AerodynamicCoefficients&) const = default;
};

/// The Mach number from which a stage with A and B uses the hypersonic forms (4.45, 4.46): the lower bound
/// of the hypersonic band.
inline constexpr double hypersonicMach = 5.0;

/// Whether the stage can produce lift: a lift-curve slope C_L^α, or the hypersonic constant A.
bool hasLift(const Stage& stage);

/// Whether the stage gives the analytic polar: k or C_L*.
bool hasPolar(const Stage& stage);

/// C_D0 of a stage at a Mach number: its Mach table or its single number; 0 without either.
double zeroLiftDragCoefficientOf(const Stage& stage, double mach);

/// The stage's induced-drag factor k at a Mach number: as given, or from C_L* by (4.39), k = C_D0(M)/C_L*²,
/// so that a Mach table of C_D0 keeps C_L* and scales k; 0 without either.
double inducedDragFactorOf(const Stage& stage, double mach);

/// C_L and C_D of a stage at Mach number M and angle of attack α [rad]. At M ≥ hypersonicMach, where the
/// stage gives A and B: C_L = A sin²α cos²α (4.45, odd in α) and C_D = C_D0 + B |sin α|³ (4.46). Otherwise
/// C_L = C_L^α α (0 without a slope) and the polar C_D = C_D0 + k C_L² (4.35) at every speed: the book
/// names the hypersonic exponent (4.44) but goes on with (4.35), and so does the flight.
AerodynamicCoefficients stageCoefficients(const Stage& stage, double mach, double angleOfAttack);

/// The analytic polar (4.35) sampled for the charts (Figs. 4-5 to 4-7), with its optimum.
struct PolarCurve {
    std::vector<double> liftCoefficient; ///< C_L, evenly from 0 to the maximum asked for
    std::vector<double> dragCoefficient; ///< C_D (4.35)
    std::vector<double> liftToDrag;      ///< K = C_L / C_D (4.36)
    double optimalLiftCoefficient = 0.0; ///< C_L* (4.38)
    double optimalDragCoefficient = 0.0; ///< C_D* = 2 C_D0 (4.41)
    double maxLiftToDrag = 0.0;          ///< (C_L/C_D)max (4.43)
    bool operator==(const PolarCurve&) const = default;
};

/// The largest number of points samplePolar gives.
inline constexpr int maxPolarSamples = 1'000'000;

/// Samples C_L from 0 to |maxLift| in `samples` points (at least 2, at most maxPolarSamples). Needs C_D0 > 0
/// and k > 0; otherwise the curve is empty (no points, optimum 0).
PolarCurve samplePolar(double zeroLiftDrag, double inducedDragFactor, double maxLift, int samples);

} // namespace ascent::model
