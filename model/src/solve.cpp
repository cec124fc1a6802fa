#include "ascent/model/solution.hpp"

#include "ascent/model/atmosphere.hpp"
#include "ascent/model/propulsion.hpp"
#include "ascent/model/rocket_equation.hpp"
#include "ascent/model/trajectory.hpp"
#include "ascent/model/vertical_ascent.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>

namespace ascent::model {

namespace {

std::string stageField(std::size_t i, const char* key)
{
    return "stages[" + std::to_string(i) + "]." + key;
}

/// A field's name, spelt out only for an issue (a solve checks some thirty fields on every keystroke).
struct FieldName {
    FieldName(const char* key)
        : key(key)
    {
    }
    FieldName(const std::string& name)
        : key(name.c_str())
    {
    }
    FieldName(std::size_t stage, const char* key)
        : key(key)
        , stage(stage)
    {
    }
    std::string spelt() const { return stage ? stageField(*stage, key) : std::string(key); }
    const char* key;
    std::optional<std::size_t> stage;
};

/// Checks an optional number: finite, in range. Returns whether it is usable.
bool checkNumber(Issues& issues, const FieldName& field, const std::optional<double>& value, Rule rule,
                 double maximum)
{
    if (!value)
        return true;
    const double x = *value;
    if (!std::isfinite(x)) {
        issues.push_back({field.spelt(), Rule::Finite, 0.0, 0.0});
        return false;
    }
    const bool ok = rule == Rule::Positive           ? x > 0.0
                    : rule == Rule::NonNegative      ? x >= 0.0
                    : rule == Rule::OpenUnitInterval ? (x > 0.0 && x < 1.0)
                                                     : true;
    if (!ok) {
        issues.push_back({field.spelt(), rule, x, 0.0});
        return false;
    }
    if (x > maximum) {
        issues.push_back({field.spelt(), Rule::AtMost, x, maximum});
        return false;
    }
    return true;
}

bool checkNumber(Issues& issues, const FieldName& field, double value, Rule rule, double maximum)
{
    return checkNumber(issues, field, std::optional<double>(value), rule, maximum);
}

/// The masses of stage i, from whichever form was given.
bool resolveMasses(const Scenario& sc, std::size_t i, Stage& out, Issues& issues)
{
    const StageInput& in = sc.stages[i];
    bool ok = checkNumber(issues, {i, "empty_mass"}, in.emptyMass, Rule::Positive, maxMass);
    ok &= checkNumber(issues, {i, "propellant_mass"}, in.propellantMass, Rule::Positive, maxMass);
    ok &= checkNumber(issues, {i, "stage_mass"}, in.stageMass, Rule::Positive, maxMass);
    ok &= checkNumber(issues, {i, "structural_ratio"}, in.structuralRatio, Rule::OpenUnitInterval, 1.0);
    if (!ok)
        return false;

    if (sc.launchMass) {
        const bool single = sc.stages.size() == 1 && in.structuralRatio && !in.stageMass && !in.emptyMass &&
                            !in.propellantMass;
        if (!single) {
            issues.push_back({"launch_mass", Rule::LaunchMassNeedsSingleStage, *sc.launchMass, 0.0});
            return false;
        }
        if (!(*sc.launchMass > sc.payloadMass)) {
            issues.push_back({"launch_mass", Rule::PayloadBelowLaunchMass, *sc.launchMass, sc.payloadMass});
            return false;
        }
        const double stage = *sc.launchMass - sc.payloadMass;
        out.emptyMass = *in.structuralRatio * stage; // (4.82)
        out.propellantMass = stage - out.emptyMass;  // (4.73); Example 4.1 a)
        return true;
    }
    if (in.emptyMass && in.propellantMass) {
        if (in.stageMass || in.structuralRatio) {
            issues.push_back({stageField(i, in.stageMass ? "stage_mass" : "structural_ratio"),
                              Rule::MassConflict, 0.0, 0.0});
            return false;
        }
        out.emptyMass = *in.emptyMass;
        out.propellantMass = *in.propellantMass;
        return true;
    }
    if (in.stageMass && in.structuralRatio && !in.emptyMass && !in.propellantMass) {
        out.emptyMass = *in.structuralRatio * *in.stageMass; // (4.82)
        out.propellantMass = *in.stageMass - out.emptyMass;
        return true;
    }
    if (in.stageMass && in.propellantMass && !in.emptyMass && !in.structuralRatio) {
        if (!(*in.propellantMass < *in.stageMass)) {
            issues.push_back({stageField(i, "propellant_mass"), Rule::PropellantBelowStageMass,
                              *in.propellantMass, *in.stageMass});
            return false;
        }
        out.propellantMass = *in.propellantMass;
        out.emptyMass = *in.stageMass - *in.propellantMass;
        return true;
    }
    const bool any = in.emptyMass || in.propellantMass || in.stageMass || in.structuralRatio;
    const char* missing = !any                                                  ? "stage_mass"
                          : in.emptyMass && !in.propellantMass                  ? "propellant_mass"
                          : in.propellantMass && !in.emptyMass && !in.stageMass ? "empty_mass"
                          : in.stageMass && !in.structuralRatio                 ? "structural_ratio"
                                                                                : "stage_mass";
    issues.push_back({stageField(i, missing),
                      (in.emptyMass && in.stageMass) ? Rule::MassConflict : Rule::MassMissing, 0.0, 0.0});
    return false;
}

/// Isp and mass flow of stage i: Isp in m/s, in seconds (× g0), or thrust / mass flow (4.65), each the
/// sea-level figure or the vacuum one.
bool resolvePropulsion(const Scenario& sc, std::size_t i, Stage& out, Issues& issues)
{
    const StageInput& in = sc.stages[i];
    constexpr double maxIspSeconds = maxExhaustVelocity / standardGravity;
    bool ok = checkNumber(issues, {i, "isp"}, in.isp, Rule::Positive, maxExhaustVelocity);
    ok &= checkNumber(issues, {i, "isp_seconds"}, in.ispSeconds, Rule::Positive, maxIspSeconds);
    ok &= checkNumber(issues, {i, "thrust"}, in.thrust, Rule::Positive, maxThrust);
    ok &= checkNumber(issues, {i, "isp_vacuum"}, in.ispVacuum, Rule::Positive, maxExhaustVelocity);
    ok &= checkNumber(issues, {i, "isp_vacuum_seconds"}, in.ispVacuumSeconds, Rule::Positive, maxIspSeconds);
    ok &= checkNumber(issues, {i, "vacuum_thrust"}, in.vacuumThrust, Rule::Positive, maxThrust);
    ok &= checkNumber(issues, {i, "mass_flow"}, in.massFlow, Rule::Positive, maxMass);
    if (!ok)
        return false;
    // The keys in the file's order: the second one given is the one that conflicts.
    const std::pair<const char*, const std::optional<double>*> keys[] = {
        {"isp", &in.isp},
        {"isp_seconds", &in.ispSeconds},
        {"thrust", &in.thrust},
        {"isp_vacuum", &in.ispVacuum},
        {"isp_vacuum_seconds", &in.ispVacuumSeconds},
        {"vacuum_thrust", &in.vacuumThrust}};
    int given = 0;
    for (const auto& [key, value] : keys) {
        if (!value->has_value())
            continue;
        if (++given == 2) {
            issues.push_back({stageField(i, key), Rule::PropulsionConflict, 0.0, 0.0});
            return false;
        }
    }
    if (given == 0) {
        issues.push_back({stageField(i, "isp"), Rule::PropulsionMissing, 0.0, 0.0});
        return false;
    }
    out.massFlow = in.massFlow;
    out.vacuumRated = in.ispVacuum || in.ispVacuumSeconds || in.vacuumThrust;
    const std::optional<double> isp = in.isp ? in.isp : in.ispVacuum;
    const std::optional<double> ispSeconds = in.ispSeconds ? in.ispSeconds : in.ispVacuumSeconds;
    const std::optional<double> thrust = in.thrust ? in.thrust : in.vacuumThrust;
    const char* thrustKey = in.thrust ? "thrust" : "vacuum_thrust";
    if (isp || ispSeconds) {
        out.isp = isp ? *isp : *ispSeconds * standardGravity;    // Isp[m/s] = Isp[s] · g0
        if (in.massFlow && out.isp * *in.massFlow > maxThrust) { // F = Isp · ṁ (4.65)
            issues.push_back(
                {stageField(i, "mass_flow"), Rule::DerivedThrustAtMost, out.isp * *in.massFlow, maxThrust});
            return false;
        }
    } else {
        if (!in.massFlow) {
            issues.push_back({stageField(i, "mass_flow"), Rule::MassFlowRequired, 0.0, 0.0});
            return false;
        }
        out.isp = *thrust / *in.massFlow; // (4.65)
        if (out.isp > maxExhaustVelocity) {
            issues.push_back({stageField(i, thrustKey), Rule::DerivedIspAtMost, out.isp, maxExhaustVelocity});
            return false;
        }
    }
    return true;
}

/// The lift and polar keys of stage i: each in range, k and C_L* not both, and what they need beside them.
bool checkLift(const StageInput& in, std::size_t i, Issues& issues)
{
    constexpr double top = maxAerodynamicCoefficient;
    bool ok = checkNumber(issues, {i, "induced_drag_factor"}, in.inducedDragFactor, Rule::NonNegative, top);
    ok &=
        checkNumber(issues, {i, "optimal_lift_coefficient"}, in.optimalLiftCoefficient, Rule::Positive, top);
    ok &= checkNumber(issues, {i, "lift_curve_slope"}, in.liftCurveSlope, Rule::NonNegative, top);
    ok &= checkNumber(issues, {i, "hypersonic_lift_constant"}, in.hypersonicLiftConstant, Rule::NonNegative,
                      top);
    ok &= checkNumber(issues, {i, "hypersonic_drag_constant"}, in.hypersonicDragConstant, Rule::NonNegative,
                      top);
    if (!ok)
        return false;
    auto missing = [&](const char* key) {
        issues.push_back({stageField(i, key), Rule::LiftKeyMissing, 0.0, 0.0});
        ok = false;
    };
    if (in.inducedDragFactor && in.optimalLiftCoefficient) {
        issues.push_back({stageField(i, "optimal_lift_coefficient"), Rule::PolarConflict, 0.0, 0.0});
        ok = false;
    }
    // The hypersonic constants act together (4.45, 4.46); a slope below M = 5 needs the polar's k (0
    // allowed).
    if (in.hypersonicLiftConstant && !in.hypersonicDragConstant)
        missing("hypersonic_drag_constant");
    if (in.hypersonicDragConstant && !in.hypersonicLiftConstant)
        missing("hypersonic_lift_constant");
    if (in.liftCurveSlope && !in.inducedDragFactor && !in.optimalLiftCoefficient)
        missing("induced_drag_factor");
    const bool any = in.inducedDragFactor || in.optimalLiftCoefficient || in.liftCurveSlope ||
                     in.hypersonicLiftConstant || in.hypersonicDragConstant;
    if (any && !in.dragCoefficient && in.dragTable.empty())
        missing("drag_coefficient"); // C_D0 of (4.35, 4.46)
    if (any && !in.referenceArea)
        missing("reference_area"); // S of (4.27, 4.28)
    return ok;
}

bool resolveAerodynamics(const Scenario& sc, std::size_t i, Stage& out, Issues& issues)
{
    const StageInput& in = sc.stages[i];
    bool ok = checkNumber(issues, {i, "drag_coefficient"}, in.dragCoefficient, Rule::NonNegative,
                          maxAerodynamicCoefficient);
    ok &= checkNumber(issues, {i, "reference_area"}, in.referenceArea, Rule::Positive, 1e4);
    ok &= checkNumber(issues, {i, "nozzle_exit_area"}, in.nozzleExitArea, Rule::Positive, 1e4);
    for (std::size_t k = 0; k < in.dragTable.size(); ++k) {
        const std::string row = stageField(i, "drag_coefficient") + "[" + std::to_string(k) + "]";
        ok &= checkNumber(issues, row + "[0]", in.dragTable[k].mach, Rule::NonNegative, 100.0);
        ok &= checkNumber(issues, row + "[1]", in.dragTable[k].dragCoefficient, Rule::NonNegative,
                          maxAerodynamicCoefficient);
        if (k > 0 && !(in.dragTable[k].mach > in.dragTable[k - 1].mach)) {
            issues.push_back({row + "[0]", Rule::Increasing, in.dragTable[k].mach, in.dragTable[k - 1].mach});
            ok = false;
        }
    }
    out.dragCoefficient = in.dragCoefficient;
    out.dragTable = in.dragTable;
    out.referenceArea = in.referenceArea;
    out.nozzleExitArea = in.nozzleExitArea;
    ok &= checkLift(in, i, issues);
    out.inducedDragFactor = in.inducedDragFactor;
    out.optimalLiftCoefficient = in.optimalLiftCoefficient;
    out.liftCurveSlope = in.liftCurveSlope;
    out.hypersonicLiftConstant = in.hypersonicLiftConstant;
    out.hypersonicDragConstant = in.hypersonicDragConstant;
    return ok;
}

/// The thrust on the pad where the stage's mass flow is known: F_vac − p0 S_e for a vacuum figure with a
/// nozzle exit area in the air (4.23 with p_a = p0), the given figure otherwise.
double padThrust(const Scenario& sc, const Stage& stage)
{
    const double thrust = stage.thrust().value_or(0.0);
    if (stage.vacuumRated && stage.nozzleExitArea && sc.atmosphere == AtmosphereModel::Us1976)
        return std::max(0.0, thrustAtAmbientPressure(thrust, *stage.nozzleExitArea, standardSeaLevelPressure,
                                                     0.0)); // as the flight's forces take it
    return thrust;
}

double gravityOf(const Scenario& sc)
{
    return sc.gravity == GravityModel::None ? 0.0 : sc.g0;
}

/// Closed-form vertical flight: burnout states per stage, then the curves with the exact events.
void flyClosedForm(const Scenario& sc, Solution& s)
{
    const double g = gravityOf(sc);
    const std::size_t n = s.stages.size();
    AscentState state;
    std::vector<AscentState> ignitions(n); // the state each burn starts from
    for (std::size_t i = 0; i < n; ++i) {
        StageResult& st = s.stages[i];
        const Burn burn{st.ratios.launchMass, *st.massFlow, st.isp, g};
        if (const double coast = s.vehicle.stages[i].coastBefore; coast > 0.0) // (4.105, 4.106)
            state = {state.time + coast, coastVelocity(state, g, coast), coastAltitude(state, g, coast)};
        ignitions[i] = state;
        st.ignitionTime = state.time;
        const double tau = *st.burnTime;
        const AscentState next = burnState(burn, state, tau);
        st.burnoutTime = next.time;
        st.burnoutVelocity = next.velocity;
        st.burnoutAltitude = next.altitude;
        s.curves.events.push_back(
            {FlightEventKind::Burnout, int(i), next.time, next.velocity, next.altitude});
        state = next;
    }
    s.burnoutTime = state.time;
    s.burnoutVelocity = state.velocity;
    s.burnoutAltitude = state.altitude;
    s.losses = Losses{s.idealVelocity - state.velocity, 0.0, 0.0}; // (4.70, 4.72) with sin γ = 1

    double end = state.time;
    if (g > 0.0 && state.velocity > 0.0) {
        s.apogeeTime = state.time + state.velocity / g; // (4.105) at V = 0
        s.apogeeAltitude = apogeeByEnergy(state, g);    // (4.110)
        end = *s.apogeeTime;
        s.curves.events.push_back({FlightEventKind::Apogee, -1, end, 0.0, *s.apogeeAltitude});
        if (n == 1)
            s.apogeeAltitudeClosedForm =
                apogeeAltitude(s.stages[0].isp, s.stages[0].ratios.massRatio, s.stages[0].ratios.burnoutMass,
                               *s.stages[0].massFlow, g); // (4.109)
    } else if (g == 0.0) {
        end = state.time * 1.25; // no apogee without gravity: show a stretch of coasting
    }

    const int samples = std::clamp(sc.samples, 2, 1'000'000);
    std::vector<double> times;
    times.reserve(std::size_t(samples) + n + 1);
    times.resize(std::size_t(samples));
    double index = 0.0; // k as a double, counted: the loop is then vectorised
    for (double& t : times) {
        t = end * index / (samples - 1);
        index += 1.0;
    }
    // The samples are in order: the events' few times are sorted and merged in (a sort of the whole was 6 %
    // of the solve).
    const auto eventsAt = std::ptrdiff_t(times.size());
    for (const FlightEvent& e : s.curves.events)
        times.push_back(e.time);
    for (std::size_t i = 1; i < n; ++i) // where a coast between stages ends, the curves bend
        if (ignitions[i].time > *s.stages[i - 1].burnoutTime)
            times.push_back(ignitions[i].time);
    std::sort(times.begin() + eventsAt, times.end());
    std::inplace_merge(times.begin(), times.begin() + eventsAt, times.end());
    const double apart = 1e-12 * end;
    times.erase(
        std::unique(times.begin(), times.end(), [apart](double a, double b) { return b - a <= apart; }),
        times.end());

    // Which phase each sample is in and its time since ignition; then the logarithms ln(m0 / m) of all the
    // burning samples as one array (Eigen vectorises them); then V and h.
    const std::size_t count = times.size();
    auto& c = s.curves;
    c.time = std::move(times);
    c.phase.resize(count);
    c.velocity.resize(count);
    c.altitude.resize(count);
    // Each sample's phase: the burn of a stage, or a coast from the burnout before it (`from`: the stage that
    // burnt out last). Then the logarithms ln(m0 / m) of all the burning samples
    // as one array (Eigen vectorises them); then V and h.
    std::vector<AscentState> burnouts(n);
    for (std::size_t i = 0; i < n; ++i)
        burnouts[i] = {*s.stages[i].burnoutTime, *s.stages[i].burnoutVelocity, *s.stages[i].burnoutAltitude};
    const double tolerance = 1e-12 * end;
    std::vector<double> since(count);
    std::vector<std::size_t> from(count, n);
    Eigen::ArrayXd ln(Eigen::Index(count), 1);
    std::size_t stage = 0, burning = 0; // the samples in order: those of the burns come first
    for (std::size_t k = 0; k < count; ++k) {
        const double t = c.time[k];
        while (stage < n && t > *s.stages[stage].burnoutTime + tolerance)
            ++stage;
        const bool coasting = stage == n || t < ignitions[stage].time - tolerance;
        c.phase[k] = coasting ? -1 : int(stage);
        ln[Eigen::Index(k)] = 1.0;
        if (!coasting) {
            const StageResult& st = s.stages[stage];
            since[k] = std::clamp(t - ignitions[stage].time, 0.0, *st.burnTime);
            ln[Eigen::Index(k)] = st.ratios.launchMass / (st.ratios.launchMass - *st.massFlow * since[k]);
            burning = k + 1;
        } else {
            from[k] = stage - 1; // stage ≥ 1 here: the first burn starts at t = 0
            since[k] = t - burnouts[from[k]].time;
        }
    }
    ln.head(Eigen::Index(burning)) = ln.head(Eigen::Index(burning)).log();
    for (std::size_t k = 0; k < count; ++k) {
        const int phase = c.phase[k];
        if (phase >= 0) {
            const StageResult& st = s.stages[std::size_t(phase)];
            const Burn burn{st.ratios.launchMass, *st.massFlow, st.isp, g};
            const AscentState now =
                burnStateGivenLog(burn, ignitions[std::size_t(phase)], since[k], ln[Eigen::Index(k)]);
            c.velocity[k] = now.velocity;
            c.altitude[k] = now.altitude;
        } else {
            c.velocity[k] = coastVelocity(burnouts[from[k]], g, since[k]);
            c.altitude[k] = coastAltitude(burnouts[from[k]], g, since[k]);
        }
    }
}

FlightSummary summaryOf(const Solution& s)
{
    return {s.burnoutTime, s.burnoutVelocity, s.burnoutAltitude, s.apogeeAltitude, s.apogeeTime, s.losses};
}

bool finite(const std::optional<double>& x)
{
    return !x || std::isfinite(*x);
}

bool allFinite(const Solution& s)
{
    bool ok = std::isfinite(s.idealVelocity) && std::isfinite(s.launchMass) && finite(s.burnoutVelocity) &&
              finite(s.burnoutAltitude) && finite(s.apogeeAltitude) && finite(s.apogeeTime) &&
              finite(s.apogeeAltitudeClosedForm) && finite(s.singleStageIdealVelocity);
    for (const StageResult& r : s.stages)
        ok = ok && std::isfinite(r.idealVelocity) && std::isfinite(r.ratios.massRatio) &&
             finite(r.burnTime) && finite(r.burnoutVelocity) && finite(r.burnoutAltitude) &&
             finite(r.thrustToWeight);
    for (double x : s.curves.velocity)
        ok = ok && std::isfinite(x);
    for (double x : s.curves.altitude)
        ok = ok && std::isfinite(x);
    for (const auto* curve : {&s.stagingCurve, &s.optimalUpperStagingCurve})
        for (const StagingPoint& p : *curve)
            ok = ok && std::isfinite(p.idealVelocity) && std::isfinite(p.upperStagesMass);
    if (s.optimalStaging)
        ok = ok && std::isfinite(s.optimalStaging->idealVelocity);
    if (s.orbit)
        ok = ok && std::isfinite(s.orbit->inertialVelocity) && std::isfinite(s.orbit->eccentricity) &&
             std::isfinite(s.orbit->perigeeAltitude) && finite(s.orbit->apogeeAltitude) &&
             finite(s.orbit->period) && finite(s.orbit->semiMajorAxis);
    if (s.losses)
        ok = ok && std::isfinite(s.losses->gravity) && std::isfinite(s.losses->drag) &&
             std::isfinite(s.losses->steering);
    if (s.numerical) {
        const NumericalCurves& c = s.numerical->curves;
        for (const auto* v :
             {&c.time, &c.velocity, &c.altitude, &c.flightPathAngleDeg, &c.downrange, &c.mass, &c.thrust,
              &c.drag, &c.lift, &c.liftCoefficient, &c.dragCoefficient, &c.dynamicPressure, &c.acceleration,
              &c.normalAcceleration, &c.gravityLoss, &c.dragLoss, &c.steeringLoss})
            ok = ok && std::all_of(v->begin(), v->end(), [](double x) { return std::isfinite(x); });
        ok = ok && std::isfinite(s.numerical->maxDynamicPressure.value) &&
             std::isfinite(s.numerical->maxAcceleration.value) && std::isfinite(s.numerical->idealVelocity) &&
             std::isfinite(s.numerical->maxLift.value) && std::isfinite(s.numerical->descentMaxLift.value) &&
             finite(s.numerical->burnoutLiftToDrag);
    }
    return ok;
}

} // namespace

FlightSummary summaryOf(const NumericalFlight& f)
{
    FlightSummary out;
    if (f.burnout) {
        out.burnoutTime = f.burnout->time;
        out.burnoutVelocity = f.burnout->velocity;
        out.burnoutAltitude = f.burnout->altitude;
    }
    if (f.apogee) {
        out.apogeeAltitude = f.apogee->altitude;
        out.apogeeTime = f.apogee->time;
    }
    out.losses = f.losses;
    return out;
}

Vehicle resolve(const Scenario& sc, Issues& issues)
{
    Vehicle v;
    checkNumber(issues, "payload_mass", sc.payloadMass, Rule::NonNegative, maxMass);
    checkNumber(issues, "launch_mass", sc.launchMass, Rule::Positive, maxMass);
    if (sc.gravity != GravityModel::None)
        checkNumber(issues, "g0", sc.g0, Rule::Positive, 1e3);
    if (sc.gravity == GravityModel::InverseSquare || sc.roundEarth()) // R is in g(h) and in the curvature
        checkNumber(issues, "earth_radius", sc.earthRadius, Rule::Positive, 1e9);
    if (sc.launchSite) {
        const double latitude = sc.launchSite->latitudeDeg, azimuth = sc.launchSite->azimuthDeg;
        if (!std::isfinite(latitude))
            issues.push_back({"launch_site.latitude_deg", Rule::Finite, 0.0, 0.0});
        else if (std::abs(latitude) > 90.0)
            issues.push_back({"launch_site.latitude_deg", Rule::WithinPlusMinus, latitude, 90.0});
        checkNumber(issues, "launch_site.azimuth_deg", azimuth, Rule::NonNegative, 360.0);
    }
    if (sc.pitchOver) {
        // At rest on the pad there is no velocity to turn (and dγ/dt = −g cos γ / V has no value there).
        checkNumber(issues, "pitch_over.time", sc.pitchOver->time, Rule::Positive, 1e7);
        checkNumber(issues, "pitch_over.flight_path_angle_deg", sc.pitchOver->flightPathAngleDeg,
                    Rule::Positive, 90.0);
        checkNumber(issues, "pitch_over.duration", sc.pitchOver->duration, Rule::Positive, 1e7);
    }
    if (sc.angleOfAttackDeg) {
        const double alpha = *sc.angleOfAttackDeg;
        if (!std::isfinite(alpha))
            issues.push_back({"angle_of_attack_deg", Rule::Finite, 0.0, 0.0});
        else if (std::abs(alpha) > maxAngleOfAttackDeg)
            issues.push_back({"angle_of_attack_deg", Rule::WithinPlusMinus, alpha, maxAngleOfAttackDeg});
        else if (alpha != 0.0 && !sc.pitchOver) // the vertical flight is held along the velocity
            issues.push_back({"angle_of_attack_deg", Rule::NeedsPitchOver, alpha, 0.0});
    }
    if (sc.stages.empty())
        issues.push_back({"stages", Rule::AtLeastOneStage, 0.0, 1.0});
    if (sc.stages.size() > std::size_t(maxStages))
        issues.push_back({"stages", Rule::TooManyStages, double(sc.stages.size()), double(maxStages)});
    if (!issues.empty())
        return v;
    v.payloadMass = sc.payloadMass;
    for (std::size_t i = 0; i < sc.stages.size(); ++i) {
        Stage stage;
        bool ok = resolveMasses(sc, i, stage, issues);
        ok &= resolvePropulsion(sc, i, stage, issues);
        ok &= resolveAerodynamics(sc, i, stage, issues);
        const std::optional<double>& coast = sc.stages[i].coastBefore;
        if (checkNumber(issues, {i, "coast_before"}, coast, Rule::NonNegative, 1e7) && coast) {
            if (i == 0 && *coast > 0.0) { // the first stage ignites on the pad: nothing burns out before it
                issues.push_back({stageField(i, "coast_before"), Rule::CoastNeedsStageBelow, *coast, 0.0});
                ok = false;
            }
            stage.coastBefore = *coast;
        } else if (coast) {
            ok = false;
        }
        if (ok)
            v.stages.push_back(stage);
    }
    // A vehicle of nothing but propellant never burns out: mf = 0 makes μ infinite.
    if (issues.empty() && v.payloadMass + v.stages.back().emptyMass <= 0.0)
        issues.push_back({"payload_mass", Rule::Positive, 0.0, 0.0});
    return v;
}

Solution solve(const Scenario& sc, const SolveOptions& options)
{
    Solution s;
    s.gravity = sc.gravity;
    s.g0 = sc.g0;
    s.vehicle = resolve(sc, s.errors);
    if (!s.ok())
        return s;
    const Vehicle& v = s.vehicle;
    const std::size_t n = v.stages.size();
    const auto m0 = subRocketLaunchMasses(v);

    s.timed = true;
    for (std::size_t i = 0; i < n; ++i) {
        const Stage& stage = v.stages[i];
        StageResult r;
        r.budget = {stage.emptyMass, stage.propellantMass, m0[i] - stage.stageMass()}; // (4.88)
        r.ratios = ratiosOf(r.budget);
        r.isp = stage.isp;
        r.idealVelocity = idealVelocity(stage.isp, r.ratios.launchMass, r.ratios.burnoutMass); // (4.8)
        r.massFlow = stage.massFlow;
        r.thrust = stage.thrust();
        if (stage.massFlow) {
            r.burnTime = stage.propellantMass / *stage.massFlow; // (4.99)
            // At ignition: on the pad the first stage's vacuum thrust loses p0 S_e to the air.
            r.thrustToWeight = (i == 0 ? padThrust(sc, stage) : *r.thrust) / (r.ratios.launchMass * sc.g0);
        } else {
            s.timed = false;
        }
        s.idealVelocity += r.idealVelocity; // (4.13)
        s.stages.push_back(r);
    }
    s.launchMass = m0.front();
    s.finalMass = s.stages.back().ratios.burnoutMass;

    if (sc.gravity != GravityModel::None && s.stages.front().thrust) {
        const double weight = s.launchMass * sc.g0;
        const double thrust = padThrust(sc, v.stages.front());
        if (thrust < weight) {
            const StageInput& first = sc.stages.front();
            const char* field = first.thrust         ? "stages[0].thrust"
                                : first.vacuumThrust ? "stages[0].vacuum_thrust"
                                                     : "stages[0].mass_flow";
            s.errors.push_back({field, Rule::LiftOff, thrust, weight});
            return s;
        }
    }

    if (auto one = singleStageEquivalent(v))
        s.singleStageIdealVelocity = idealVelocity(*one);
    if (n >= 2) {
        s.optimalStaging = optimalStaging(v);
        s.stagingCurve = stagingSweep(v, std::clamp(sc.samples, 2, 100'000));
        // A smooth curve whose samples crowd where it rises steeply: 250 draw it within half a pixel at
        // the export size and cost a quarter of what the samples of the other curves would (it doubled
        // the closed-form solve of three stages).
        s.optimalUpperStagingCurve = optimalUpperStagingSweep(v, std::clamp(sc.samples, 2, 250));
    }

    if (s.timed) {
        flyClosedForm(sc, s);
        // A coast the vehicle cannot come back from: in the closed form (vertical, constant g) it is below
        // the ground again before the final burnout, during the coast (4.106) or the burn after it that
        // starts falling. The coast of the last stage ignited before that instant is the cause.
        const bool coasts = std::any_of(v.stages.begin(), v.stages.end(),
                                        [](const Stage& stage) { return stage.coastBefore > 0.0; });
        for (std::size_t k = 1; coasts && k < s.curves.time.size(); ++k) {
            const double t = s.curves.time[k];
            if (t > *s.burnoutTime)
                break;
            if (!(s.curves.altitude[k] < 0.0))
                continue;
            const double h0 = s.curves.altitude[k - 1], h1 = s.curves.altitude[k], t0 = s.curves.time[k - 1];
            const double landing = h0 > 0.0 ? t0 + (t - t0) * h0 / (h0 - h1) : t0; // between the samples
            for (std::size_t i = std::min(n, s.stages.size()); i-- > 1;)
                if (v.stages[i].coastBefore > 0.0 && *s.stages[i - 1].burnoutTime < landing) {
                    // limit: how long after the burnout below it lands, to compare with the coast typed
                    s.errors.push_back({stageField(i, "coast_before"), Rule::CoastEndsOnGround,
                                        v.stages[i].coastBefore, landing - *s.stages[i - 1].burnoutTime});
                    return s;
                }
            break;
        }
    } else if (sc.gravity == GravityModel::None) {
        s.burnoutVelocity = s.idealVelocity; // no losses without gravity and drag (4.70)
        s.losses = Losses{};
    }
    if (s.burnoutVelocity)
        s.closedForm = summaryOf(s);

    s.features = modelFeatures(sc);
    if (s.timed && options.numerical)
        s.numerical = flyNumerically(sc, v);
    if (s.numerical && s.numerical->infeasibleTurnTime) { // the steered pitch-over cannot be flown
        s.errors.push_back({"pitch_over.duration", Rule::TurnNotFeasible, *s.numerical->infeasibleTurnTime,
                            s.numerical->infeasibleTurnUnpowered ? 1.0 : 0.0});
        return s;
    }
    if (s.numerical && s.features.any()) {
        s.primaryModel = FlightModel::Numerical;
        const FlightSummary numerical = summaryOf(*s.numerical);
        s.burnoutTime = numerical.burnoutTime;
        s.burnoutVelocity = numerical.burnoutVelocity;
        s.burnoutAltitude = numerical.burnoutAltitude;
        s.apogeeAltitude = numerical.apogeeAltitude;
        s.apogeeTime = numerical.apogeeTime;
        s.losses = numerical.losses;
    }
    if (sc.gravity == GravityModel::InverseSquare && s.numerical && s.numerical->burnout) {
        const FlightPoint& b = *s.numerical->burnout;
        s.orbit = orbitAtBurnout({b.velocity, b.flightPathAngleDeg, b.altitude}, sc.g0, sc.earthRadius,
                                 sc.launchSite.value_or(LaunchSite{}));
    }
    // A vacuum figure means the thrust in air is smaller by p_a S_e; without S_e it is not, and a student who
    // chose the vacuum figure for that sees nothing change. Said for a stage that ignites in air of at least
    // a hundredth of the sea-level pressure (below about 31 km): higher up p_a S_e is no matter.
    if (sc.atmosphere != AtmosphereModel::None)
        for (std::size_t i = 0; i < sc.stages.size(); ++i) {
            const StageInput& st = sc.stages[i];
            const bool vacuum = st.vacuumThrust || st.ispVacuum || st.ispVacuumSeconds;
            std::optional<double> ignition; // the altitude where the stage ignites, as far as it is known
            if (i == 0)
                ignition = 0.0;
            else if (s.numerical && s.numerical->stages.size() >= i)
                ignition = s.numerical->stages[i - 1].point.altitude; // its coast before, if any, ignored
            const bool inAir = ignition && us1976(*ignition).pressure >= 0.01 * standardSeaLevelPressure;
            if (vacuum && inAir && !(st.nozzleExitArea.value_or(0.0) > 0.0))
                s.warnings.push_back({"stages[" + std::to_string(i) + "].nozzle_exit_area",
                                      Rule::VacuumFigureWithoutNozzle, 0.0, 0.0});
        }
    if (sc.pitchOver && s.numerical && !s.numerical->pitchOverTime)
        s.warnings.push_back({"pitch_over.time", Rule::PitchOverNotFlown, sc.pitchOver->time, 0.0});
    if (!allFinite(s)) // a safety net: extreme but valid inputs must still never show NaN or inf
        s.errors.push_back({"stages", Rule::Finite, 0.0, 0.0});
    return s;
}

} // namespace ascent::model
