#pragma once
// Rules the physics imposes on a scenario. The model reports a broken rule as a code with the field it
// concerns; ui/ and app/ turn it into translated words.
#include <string>
#include <vector>

namespace ascent::model {

enum class Rule {
    Finite,                   ///< the value is a finite number (not NaN, not inf)
    Positive,                 ///< the value is > 0
    NonNegative,              ///< the value is >= 0
    AtMost,                   ///< the value is <= limit (a documented maximum)
    OpenUnitInterval,         ///< 0 < value < 1 (ε)
    PropellantBelowStageMass, ///< propellant mass < stage mass (empty mass > 0)
    PayloadBelowLaunchMass,   ///< payload mass < launch mass
    MassFlowRequired,         ///< thrust needs a mass flow to give Isp
    LiftOff,                  ///< thrust >= weight at lift-off (value = thrust, limit = weight)
    AtLeastOneStage,          ///< the vehicle has a stage
    TooManyStages,            ///< more stages than maxStages
    MassMissing,              ///< a stage needs (empty, propellant) or (stage mass, ε)
    MassConflict,             ///< both forms of the stage mass were given
    PropulsionMissing,        ///< a stage needs isp, isp_seconds or thrust (or a vacuum one of them)
    PropulsionConflict,       ///< more than one of isp, isp_seconds, thrust, isp_vacuum, isp_vacuum_seconds,
                              ///< vacuum_thrust
    LaunchMassNeedsSingleStage, ///< launch_mass only with one stage given by ε
    Increasing,                 ///< table rows in increasing order (value after limit)
    WithinPlusMinus,            ///< −limit <= value <= limit (an angle)
    PolarConflict,              ///< both induced_drag_factor and optimal_lift_coefficient were given
    LiftKeyMissing,             ///< a key the stage's other lift or polar keys need (the field names it)
    NeedsPitchOver,             ///< an angle of attack needs a gravity turn: the vertical flight has none
    PitchOverNotFlown,    ///< a warning: at the pitch-over time the rocket does not climb (value = time)
    DerivedIspAtMost,     ///< thrust / mass flow = Isp (value) above maxExhaustVelocity (limit)
    DerivedThrustAtMost,  ///< Isp · mass flow = thrust (value) above maxThrust (limit)
    CoastNeedsStageBelow, ///< coast_before on the first stage: nothing burns out before it (value = coast)
    /// coast_before: in the closed form the vehicle is back on the ground before the final burnout, during
    /// the coast or the burn after it (value = the coast, limit = the landing's time after the burnout below)
    CoastEndsOnGround,
    /// pitch_over.duration: at `value` seconds the thrust (with the lift) cannot turn the flight as fast as
    /// the steered pitch-over asks, even at an angle of attack of 90°; limit 1 where the turn ran into a
    /// coast (no thrust at all), 0 where the thrust is too weak
    TurnNotFeasible,
    /// a warning on nozzle_exit_area: the stage's propulsion is a vacuum figure and the flight has air, but
    /// without S_e the thrust stays the vacuum thrust at every altitude (F = F_vac − p_a S_e)
    VacuumFigureWithoutNozzle,
};

/// One broken rule: the field path (JSON-style, e.g. "stages[1].structural_ratio"), the rule, the offending
/// value and the limit it broke where there is one.
struct Issue {
    std::string field;
    Rule rule = Rule::Finite;
    double value = 0.0;
    double limit = 0.0;
    bool operator==(const Issue&) const = default;
};

using Issues = std::vector<Issue>;

/// The documented maximum number of stages.
inline constexpr int maxStages = 8;
/// The documented maximum of any mass [kg] and of Isp [m/s]; larger numbers are typing errors.
inline constexpr double maxMass = 1e9;
inline constexpr double maxExhaustVelocity = 1e5;
inline constexpr double maxThrust = 1e10;
/// The documented maximum of the aerodynamic coefficients C_D, k, C_L*, C_L^α [1/rad], A and B.
inline constexpr double maxAerodynamicCoefficient = 100.0;
/// The largest angle of attack [°] in either direction.
inline constexpr double maxAngleOfAttackDeg = 90.0;

} // namespace ascent::model
