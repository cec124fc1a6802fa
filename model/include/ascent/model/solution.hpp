#pragma once
// Everything the views show, computed once by solve(): plain numbers, curves and the broken rules.
#include "ascent/model/mass_budget.hpp"
#include "ascent/model/orbit.hpp"
#include "ascent/model/scenario.hpp"
#include "ascent/model/staging.hpp"
#include "ascent/model/trajectory.hpp"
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

/// The model the Solution's headline numbers come from.
enum class FlightModel {
    ClosedForm, ///< vertical, constant g, no air (4.96–4.110)
    Numerical,  ///< the integrated flight (trajectory.hpp)
};

/// The headline numbers of one model of the flight.
struct FlightSummary {
    std::optional<double> burnoutTime;     ///< final burnout [s]
    std::optional<double> burnoutVelocity; ///< [m/s]
    std::optional<double> burnoutAltitude; ///< [m]
    std::optional<double> apogeeAltitude;  ///< [m]
    std::optional<double> apogeeTime;      ///< [s]
    std::optional<Losses> losses;          ///< at the final burnout
    bool operator==(const FlightSummary&) const = default;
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

    /// What only the numerical model takes into account. The numerical model is the primary one when any
    /// of it is present and the flight is timed; otherwise the closed form is (the two agree there).
    ModelFeatures features;
    FlightModel primaryModel = FlightModel::ClosedForm;

    // The headline numbers, from the primary model: a copy of `closedForm` or of the numerical flight's.
    std::optional<double> burnoutTime;
    std::optional<double> burnoutVelocity;
    std::optional<double> burnoutAltitude;
    std::optional<double> apogeeAltitude; ///< closed form: energy method (4.110) from the final burnout
    std::optional<double> apogeeTime;     ///< closed form: t_f + V_f / g (4.108 for one stage)
    std::optional<double> apogeeAltitudeClosedForm; ///< (4.109), one stage only, whatever the primary model
    std::optional<Losses> losses;

    /// The closed form's numbers whichever model is primary: vertical, no air, constant g0 even where the
    /// scenario asks for inverse-square gravity. Empty where there are none (no mass flow, with gravity).
    std::optional<FlightSummary> closedForm;
    /// The integrated flight, whenever every stage has a mass flow.
    std::optional<NumericalFlight> numerical;

    std::optional<double> singleStageIdealVelocity; ///< the same masses as one stage (shared Isp and ε)
    std::optional<StagingOptimum> optimalStaging;   ///< two or more stages
    std::vector<StagingPoint> stagingCurve;         ///< two or more stages; upper ones in given proportions
    std::vector<StagingPoint> optimalUpperStagingCurve; ///< three or more: upper ones split optimally (≤ 250)

    /// The orbit of the numerical flight's final burnout state, with inverse-square gravity (orbit.hpp).
    std::optional<Orbit> orbit;

    FlightCurves curves; ///< closed form; stages[i] burnout values are closed form too (numerical->stages)
    bool operator==(const Solution&) const = default;
};

/// The numerical flight's numbers under the keys the closed form uses.
FlightSummary summaryOf(const NumericalFlight& flight);

/// Resolves the scenario to a vehicle, checking every rule; errors go to `issues`.
Vehicle resolve(const Scenario& scenario, Issues& issues);

/// What solve() computes besides the closed forms.
struct SolveOptions {
    /// Integrate the numerical trajectory when the flight is timed. Off, `numerical` stays empty and the
    /// closed form is the primary model whatever the scenario holds (for callers that need only it).
    bool numerical = true;
};

/// The one way from a scenario to everything shown. Pure; never throws; no NaN or inf in the result.
Solution solve(const Scenario& scenario, const SolveOptions& options = {});

} // namespace ascent::model
