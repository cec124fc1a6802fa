#include "ascent/model/aerodynamics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace ascent::model {

namespace {
constexpr double continuumLimit = 0.01;        // Kn_δ up to which the gas is a continuum
constexpr double slipLimit = 1.0;              // Kn_δ up to which the gas slips at the wall
constexpr double stronglyRarefiedLimit = 10.0; // Kn_δ beyond which molecular flow is strongly rarefied
} // namespace

double dynamicPressure(double density, double speed)
{
    return 0.5 * density * speed * speed;
}

double aerodynamicForce(double coefficient, double density, double speed, double referenceArea)
{
    return coefficient * dynamicPressure(density, speed) * referenceArea;
}

double aerodynamicMoment(double momentCoefficient, double density, double speed, double referenceArea,
                         double referenceLength)
{
    return momentCoefficient * dynamicPressure(density, speed) * referenceArea * referenceLength;
}

std::optional<double> machNumber(double speed, double speedOfSound)
{
    if (!(speedOfSound > 0.0))
        return std::nullopt;
    return std::abs(speed) / speedOfSound;
}

std::optional<double> reynoldsNumber(double speed, double referenceLength, double kinematicViscosity)
{
    if (!(kinematicViscosity > 0.0))
        return std::nullopt;
    return std::abs(speed) * std::abs(referenceLength) / kinematicViscosity;
}

std::optional<double> knudsenNumber(double meanFreePath, double referenceLength)
{
    if (!(referenceLength > 0.0))
        return std::nullopt;
    return meanFreePath / referenceLength;
}

std::optional<double> knudsenNumberFromMachReynolds(double mach, double reynolds, double heatCapacityRatio)
{
    if (!(reynolds > 0.0))
        return std::nullopt;
    return std::sqrt(std::numbers::pi * std::max(heatCapacityRatio, 0.0) / 2.0) * mach / reynolds;
}

std::optional<double> boundaryLayerKnudsenNumber(double knudsen, double referenceLength,
                                                 double boundaryLayerThickness)
{
    if (!(boundaryLayerThickness > 0.0))
        return std::nullopt;
    return knudsen * referenceLength / boundaryLayerThickness;
}

FlowRegime flowRegime(double boundaryLayerKnudsen)
{
    if (boundaryLayerKnudsen <= continuumLimit)
        return FlowRegime::Continuum;
    if (boundaryLayerKnudsen <= slipLimit)
        return FlowRegime::Slip;
    return FlowRegime::Molecular;
}

FlowRegime flowRegime(std::optional<double> boundaryLayerKnudsen)
{
    return boundaryLayerKnudsen ? flowRegime(*boundaryLayerKnudsen) : FlowRegime::Molecular;
}

bool isStronglyRarefied(std::optional<double> boundaryLayerKnudsen)
{
    return !boundaryLayerKnudsen || *boundaryLayerKnudsen > stronglyRarefiedLimit;
}

SpeedBand speedBand(double mach)
{
    const double magnitude = std::abs(mach);
    if (magnitude < 0.5)
        return SpeedBand::Incompressible;
    if (magnitude < 0.8)
        return SpeedBand::Subsonic;
    if (magnitude < 1.2)
        return SpeedBand::Transonic;
    if (magnitude < 5.0)
        return SpeedBand::Supersonic;
    return SpeedBand::Hypersonic;
}

double polarDragCoefficient(double zeroLiftDragCoefficient, double inducedDragFactor, double liftCoefficient)
{
    return zeroLiftDragCoefficient + inducedDragFactor * liftCoefficient * liftCoefficient;
}

std::optional<double> liftToDragRatio(double liftCoefficient, double dragCoefficient)
{
    if (!(dragCoefficient > 0.0))
        return std::nullopt;
    return liftCoefficient / dragCoefficient;
}

std::optional<double> optimalLiftCoefficient(double zeroLiftDragCoefficient, double inducedDragFactor)
{
    if (!(zeroLiftDragCoefficient >= 0.0) || !(inducedDragFactor > 0.0))
        return std::nullopt;
    return std::sqrt(zeroLiftDragCoefficient / inducedDragFactor);
}

std::optional<double> inducedDragFactorFromOptimum(double zeroLiftDragCoefficient, double optimalLift)
{
    if (optimalLift == 0.0 || !std::isfinite(optimalLift))
        return std::nullopt;
    return zeroLiftDragCoefficient / (optimalLift * optimalLift);
}

std::optional<double> polarDragCoefficientFromOptimum(double zeroLiftDragCoefficient, double optimalLift,
                                                      double liftCoefficient)
{
    if (optimalLift == 0.0 || !std::isfinite(optimalLift))
        return std::nullopt;
    const double relativeLift = liftCoefficient / optimalLift;
    return zeroLiftDragCoefficient * (1.0 + relativeLift * relativeLift);
}

double dragCoefficientAtOptimum(double zeroLiftDragCoefficient)
{
    return 2.0 * zeroLiftDragCoefficient;
}

std::optional<double> maxLiftToDragRatio(double zeroLiftDragCoefficient, double inducedDragFactor)
{
    if (!(zeroLiftDragCoefficient > 0.0) || !(inducedDragFactor > 0.0))
        return std::nullopt;
    return std::sqrt(zeroLiftDragCoefficient / inducedDragFactor) /
           dragCoefficientAtOptimum(zeroLiftDragCoefficient);
}

double hypersonicInducedDragExponent(double maxLiftToDrag)
{
    return std::max(0.0, 2.235 - 0.09567 * maxLiftToDrag);
}

double hypersonicInducedDragCoefficient(double inducedDragFactor, double liftCoefficient, double exponent)
{
    const double magnitude = std::abs(liftCoefficient);
    if (magnitude == 0.0)
        return 0.0;
    return inducedDragFactor * std::pow(magnitude, std::max(exponent, 0.0));
}

double hypersonicLiftCoefficient(double liftConstant, double angleOfAttack)
{
    const double sine = std::sin(angleOfAttack);
    const double cosine = std::cos(angleOfAttack);
    return liftConstant * sine * std::abs(sine) * cosine * cosine;
}

double hypersonicDragCoefficient(double zeroLiftDragCoefficient, double dragConstant, double angleOfAttack)
{
    const double sine = std::abs(std::sin(angleOfAttack));
    return zeroLiftDragCoefficient + dragConstant * sine * sine * sine;
}

double dragCoefficientAt(const std::vector<MachDrag>& table, double mach)
{
    if (table.empty())
        return 0.0;
    if (!(mach > table.front().mach))
        return table.front().dragCoefficient;
    if (mach >= table.back().mach)
        return table.back().dragCoefficient;
    const auto upper = std::upper_bound(table.begin(), table.end(), mach,
                                        [](double value, const MachDrag& row) { return value < row.mach; });
    if (upper == table.begin() || upper == table.end())
        return upper == table.end() ? table.back().dragCoefficient : table.front().dragCoefficient;
    const MachDrag& below = *(upper - 1);
    const double span = upper->mach - below.mach;
    if (!(span > 0.0))
        return upper->dragCoefficient;
    const double fraction = (mach - below.mach) / span;
    return below.dragCoefficient + fraction * (upper->dragCoefficient - below.dragCoefficient);
}

bool hasLift(const Stage& stage)
{
    return stage.liftCurveSlope || stage.hypersonicLiftConstant;
}

bool hasPolar(const Stage& stage)
{
    return stage.inducedDragFactor || stage.optimalLiftCoefficient;
}

double zeroLiftDragCoefficientOf(const Stage& stage, double mach)
{
    return stage.dragTable.empty() ? stage.dragCoefficient.value_or(0.0)
                                   : dragCoefficientAt(stage.dragTable, mach);
}

double inducedDragFactorOf(const Stage& stage, double mach)
{
    if (stage.inducedDragFactor)
        return *stage.inducedDragFactor;
    if (stage.optimalLiftCoefficient)
        return inducedDragFactorFromOptimum(zeroLiftDragCoefficientOf(stage, mach),
                                            *stage.optimalLiftCoefficient)
            .value_or(0.0);
    return 0.0;
}

AerodynamicCoefficients stageCoefficients(const Stage& stage, double mach, double angleOfAttack)
{
    const double zeroLift = zeroLiftDragCoefficientOf(stage, mach);
    if (std::abs(mach) >= hypersonicMach && stage.hypersonicLiftConstant && stage.hypersonicDragConstant)
        return {hypersonicLiftCoefficient(*stage.hypersonicLiftConstant, angleOfAttack),
                hypersonicDragCoefficient(zeroLift, *stage.hypersonicDragConstant, angleOfAttack)};
    const double lift = stage.liftCurveSlope ? *stage.liftCurveSlope * angleOfAttack : 0.0;
    return {lift, polarDragCoefficient(zeroLift, inducedDragFactorOf(stage, mach), lift)};
}

PolarCurve samplePolar(double zeroLiftDrag, double inducedDragFactor, double maxLift, int samples)
{
    PolarCurve curve;
    const auto optimum = optimalLiftCoefficient(zeroLiftDrag, inducedDragFactor);
    const auto best = maxLiftToDragRatio(zeroLiftDrag, inducedDragFactor);
    if (!optimum || !best)
        return curve;
    curve.optimalLiftCoefficient = *optimum;
    curve.optimalDragCoefficient = dragCoefficientAtOptimum(zeroLiftDrag);
    curve.maxLiftToDrag = *best;

    const double top = std::isfinite(maxLift) ? std::abs(maxLift) : 0.0;
    const auto count = static_cast<std::size_t>(std::clamp(samples, 2, maxPolarSamples));
    curve.liftCoefficient.reserve(count);
    curve.dragCoefficient.reserve(count);
    curve.liftToDrag.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const double lift = top * static_cast<double>(i) / static_cast<double>(count - 1);
        const double drag = polarDragCoefficient(zeroLiftDrag, inducedDragFactor, lift);
        curve.liftCoefficient.push_back(lift);
        curve.dragCoefficient.push_back(drag);
        curve.liftToDrag.push_back(lift / drag); // drag ≥ C_D0 > 0
    }
    return curve;
}

} // namespace ascent::model
