#pragma once
// Everything the views show, computed once by solve(): plain numbers, curves and the broken rules.
#include "ascent/model/mass_budget.hpp"
#include "ascent/model/scenario.hpp"
#include "ascent/model/staging.hpp"
#include "ascent/model/validation.hpp"

#include <optional>
#include <vector>

namespace ascent::model {

/// One stage as flown: the sub-rocket it drives (4.88–4.95) and its burn.
struct StageResult {
    MassBudget budget;                     ///< this stage's mE, mP and the payload it carries (all above it)
    MassRatios ratios;                     ///< m0_i, mf_i, μ_i, λ_i, ε_i and the dimensionless masses
    double isp = 0.0;                      ///< [m/s]
    double idealVelocity = 0.0;            ///< Isp_i ln μ_i (4.8)
    std::optional<double> thrust;          ///< F_i [N]
    std::optional<double> massFlow;        ///< ṁP_i [kg/s]
    std::optional<double> burnTime;        ///< t_f,i = mP_i / ṁP_i (4.99) [s]
    std::optional<double> ignitionTime;    ///< [s] since lift-off
    std::optional<double> burnoutTime;     ///< [s] since lift-off
    std::optional<double> thrustToWeight;  ///< F_i / (m0_i g0) at ignition
    std::optional<double> burnoutVelocity; ///< [m/s]
    std::optional<double> burnoutAltitude; ///< [m]
    bool operator==(const StageResult&) const = default;
};

enum class FlightEventKind { Burnout, Apogee };

struct FlightEvent {
    FlightEventKind kind = FlightEventKind::Burnout;
    int stage = -1; ///< the stage that burns out; -1 for the apogee
    double time = 0.0;
    double velocity = 0.0;
    double altitude = 0.0;
    bool operator==(const FlightEvent&) const = default;
};

/// V(t) and h(t) sampled from lift-off to apogee (or to final burnout where there is none), including the
/// exact burnout and apogee instants. phase[k] is the burning stage, or -1 while coasting.
struct FlightCurves {
    std::vector<double> time;
    std::vector<double> velocity;
    std::vector<double> altitude;
    std::vector<int> phase;
    std::vector<FlightEvent> events;
    bool operator==(const FlightCurves&) const = default;
};

/// Velocity losses (4.70–4.72) [m/s]: ideal velocity − burnout velocity = gravity + drag + steering.
struct Losses {
    double gravity = 0.0;
    double drag = 0.0;
    double steering = 0.0;
    bool operator==(const Losses&) const = default;
};

struct Solution {
    Issues errors;   ///< broken rules; when not empty nothing else is meaningful
    Issues warnings; ///< things worth saying that do not stop the solve
    bool ok() const { return errors.empty(); }

    Vehicle vehicle;
    GravityModel gravity = GravityModel::Constant;
    double g0 = standardGravity;
    double launchMass = 0.0;    ///< m0 [kg]
    double finalMass = 0.0;     ///< mass at final burnout: payload + last empty stage [kg]
    double idealVelocity = 0.0; ///< Σ Isp_i ln μ_i (4.13) [m/s]
    std::vector<StageResult> stages;

    bool timed = false; ///< every stage has a mass flow: times, altitudes and curves exist
    std::optional<double> burnoutTime;
    std::optional<double> burnoutVelocity;
    std::optional<double> burnoutAltitude;
    std::optional<double> apogeeAltitude;           ///< energy method (4.110) from the final burnout
    std::optional<double> apogeeTime;               ///< t_f + V_f / g (4.108 for one stage)
    std::optional<double> apogeeAltitudeClosedForm; ///< (4.109), one stage only
    std::optional<Losses> losses;

    std::optional<double> singleStageIdealVelocity; ///< the same masses as one stage (shared Isp and ε)
    std::optional<StagingOptimum> optimalStaging;   ///< two or more stages
    std::vector<StagingPoint> stagingCurve;         ///< two or more stages

    FlightCurves curves; ///< closed form
    bool operator==(const Solution&) const = default;
};

/// Resolves the scenario to a vehicle, checking every rule; errors go to `issues`.
Vehicle resolve(const Scenario& scenario, Issues& issues);

/// The one way from a scenario to everything shown. Pure; never throws; no NaN or inf in the result.
Solution solve(const Scenario& scenario);

} // namespace ascent::model
