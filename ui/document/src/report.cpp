#include <ascent/document/report.hpp>

#include <ascent/document/language.hpp>
#include <ascent/document/messages.hpp>
#include <ascent/document/number_format.hpp>

#include <QJsonArray>
#include <QTextStream>

namespace ascent::ui {

using namespace ascent::model;

namespace {

void put(QJsonObject& o, const char* key, const std::optional<double>& x)
{
    if (x)
        o.insert(QLatin1String(key), *x);
}

/// What reading the file and solving the scenario found worth saying: a key ignored, a pitch-over that
/// could not turn the flight.
QStringList allWarnings(const ReportInput& in)
{
    QStringList out = in.warnings;
    for (const model::Issue& issue : in.solution.warnings)
        out << Messages::describe(issue);
    return out;
}

/// " (4.88)", or nothing for a value the book gives without an equation.
QString equationInBrackets(const std::string& equation)
{
    return equation.empty() ? QString() : QStringLiteral(" (%1)").arg(QString::fromStdString(equation));
}

/// " kg", or nothing for a pure number.
QString withUnit(const std::string& unit)
{
    return unit.empty() ? QString() : u' ' + QString::fromStdString(unit);
}

QJsonArray array(const std::vector<double>& xs)
{
    QJsonArray a;
    for (double x : xs)
        a.append(x);
    return a;
}

QString gravityKey(GravityModel g)
{
    return g == GravityModel::None       ? QStringLiteral("none")
           : g == GravityModel::Constant ? QStringLiteral("constant")
                                         : QStringLiteral("inverse_square");
}

QString modelKey(FlightModel m)
{
    return m == FlightModel::Numerical ? QStringLiteral("numerical") : QStringLiteral("closed_form");
}

QString endKey(FlightEnd e)
{
    switch (e) {
    case FlightEnd::Impact:
        return QStringLiteral("impact");
    case FlightEnd::NoGravity:
        return QStringLiteral("no_gravity");
    case FlightEnd::Escape:
        return QStringLiteral("escape");
    case FlightEnd::TimeLimit:
        return QStringLiteral("time_limit");
    case FlightEnd::StepLimit:
        return QStringLiteral("step_limit");
    case FlightEnd::Failure:
        return QStringLiteral("failure");
    }
    return {};
}

QString eventKey(TrajectoryEventKind k)
{
    switch (k) {
    case TrajectoryEventKind::Burnout:
        return QStringLiteral("burnout");
    case TrajectoryEventKind::PitchOver:
        return QStringLiteral("pitch_over");
    case TrajectoryEventKind::Apogee:
        return QStringLiteral("apogee");
    case TrajectoryEventKind::KarmanLineUp:
        return QStringLiteral("karman_line_up");
    case TrajectoryEventKind::KarmanLineDown:
        return QStringLiteral("karman_line_down");
    case TrajectoryEventKind::Impact:
        return QStringLiteral("impact");
    case TrajectoryEventKind::End:
        return QStringLiteral("end");
    }
    return {};
}

QJsonObject lossesJson(const Losses& l)
{
    return QJsonObject{{QStringLiteral("gravity"), l.gravity},
                       {QStringLiteral("drag"), l.drag},
                       {QStringLiteral("steering"), l.steering}};
}

QJsonObject peakJson(const FlightPeak& p)
{
    return QJsonObject{{QStringLiteral("value"), p.value},
                       {QStringLiteral("time"), p.time},
                       {QStringLiteral("altitude"), p.altitude}};
}

QJsonObject pointJson(const FlightPoint& p)
{
    return QJsonObject{{QStringLiteral("time"), p.time},
                       {QStringLiteral("velocity"), p.velocity},
                       {QStringLiteral("altitude"), p.altitude},
                       {QStringLiteral("flight_path_angle_deg"), p.flightPathAngleDeg},
                       {QStringLiteral("downrange"), p.downrange},
                       {QStringLiteral("mass"), p.mass}};
}

/// The keys both models share, so that `closed_form` and `numerical` read side by side.
QJsonObject summaryJson(const FlightSummary& f)
{
    QJsonObject o;
    put(o, "burnout_time", f.burnoutTime);
    put(o, "burnout_velocity", f.burnoutVelocity);
    put(o, "burnout_altitude", f.burnoutAltitude);
    put(o, "apogee_altitude", f.apogeeAltitude);
    put(o, "apogee_time", f.apogeeTime);
    if (f.losses)
        o.insert(QLatin1String("losses"), lossesJson(*f.losses));
    return o;
}

QJsonObject numericalJson(const NumericalFlight& f)
{
    QJsonObject o = summaryJson(summaryOf(f));
    if (f.burnout) {
        o.insert(QLatin1String("burnout_downrange"), f.burnout->downrange);
        o.insert(QLatin1String("burnout_flight_path_angle_deg"), f.burnout->flightPathAngleDeg);
    }
    if (f.apogee)
        o.insert(QLatin1String("apogee_downrange"), f.apogee->downrange);
    if (f.impact) {
        o.insert(QLatin1String("impact_time"), f.impact->time);
        o.insert(QLatin1String("impact_downrange"), f.impact->downrange);
        o.insert(QLatin1String("impact_velocity"), f.impact->velocity);
    }
    o.insert(QLatin1String("ideal_velocity"), f.idealVelocity);
    o.insert(QLatin1String("pressure_thrust_gain"), f.pressureThrustGain);
    if (f.pitchOverTime)
        o.insert(QLatin1String("pitch_over_time"), *f.pitchOverTime);
    o.insert(QLatin1String("max_dynamic_pressure"), peakJson(f.maxDynamicPressure));
    o.insert(QLatin1String("max_acceleration"), peakJson(f.maxAcceleration));
    o.insert(QLatin1String("max_lift"), peakJson(f.maxLift));
    o.insert(QLatin1String("descent_max_dynamic_pressure"), peakJson(f.descentMaxDynamicPressure));
    o.insert(QLatin1String("descent_max_acceleration"), peakJson(f.descentMaxAcceleration));
    o.insert(QLatin1String("descent_max_lift"), peakJson(f.descentMaxLift));
    put(o, "burnout_lift_to_drag", f.burnoutLiftToDrag);
    o.insert(QLatin1String("end"), endKey(f.end));
    o.insert(QLatin1String("end_time"), f.last.time);
    o.insert(QLatin1String("steps"), f.steps);
    QJsonArray stages;
    for (const StageBurnout& b : f.stages) {
        QJsonObject stage = pointJson(b.point);
        stage.insert(QLatin1String("stage"), b.stage);
        stage.insert(QLatin1String("ideal_velocity"), b.idealVelocity);
        stage.insert(QLatin1String("losses"), lossesJson(b.losses));
        stages.append(stage);
    }
    o.insert(QLatin1String("stages"), stages);
    QJsonArray events;
    for (const TrajectoryEvent& e : f.events) {
        QJsonObject event = pointJson(e.point);
        event.insert(QLatin1String("kind"), eventKey(e.kind));
        if (e.stage >= 0)
            event.insert(QLatin1String("stage"), e.stage);
        events.append(event);
    }
    o.insert(QLatin1String("events"), events);
    return o;
}

QJsonObject stageJson(const StageResult& r)
{
    QJsonObject o;
    o.insert(QLatin1String("launch_mass"), r.ratios.launchMass);
    o.insert(QLatin1String("burnout_mass"), r.ratios.burnoutMass);
    o.insert(QLatin1String("stage_mass"), r.ratios.stageMass);
    o.insert(QLatin1String("empty_mass"), r.budget.emptyMass);
    o.insert(QLatin1String("propellant_mass"), r.budget.propellantMass);
    o.insert(QLatin1String("payload_mass"), r.budget.payloadMass);
    o.insert(QLatin1String("empty_fraction"), r.ratios.emptyFraction);
    o.insert(QLatin1String("propellant_fraction"), r.ratios.propellantFraction);
    o.insert(QLatin1String("payload_fraction"), r.ratios.payloadFraction);
    o.insert(QLatin1String("isp"), r.isp);
    o.insert(QLatin1String("isp_seconds"), r.isp / standardGravity);
    put(o, "thrust", r.thrust);
    put(o, "mass_flow", r.massFlow);
    put(o, "burn_time", r.burnTime);
    put(o, "ignition_time", r.ignitionTime);
    put(o, "burnout_time", r.burnoutTime);
    put(o, "thrust_to_weight", r.thrustToWeight);
    o.insert(QLatin1String("mass_ratio"), r.ratios.massRatio);
    o.insert(QLatin1String("payload_ratio"), r.ratios.payloadRatio);
    o.insert(QLatin1String("structural_ratio"), r.ratios.structuralRatio);
    o.insert(QLatin1String("ideal_velocity"), r.idealVelocity);
    put(o, "burnout_velocity", r.burnoutVelocity);
    put(o, "burnout_altitude", r.burnoutAltitude);
    return o;
}

QString erratumKey(Erratum e)
{
    switch (e) {
    case Erratum::None:
        return {};
    case Erratum::WrongDigit:
        return QStringLiteral("wrong_digit");
    case Erratum::MissingInitialVelocityTerm:
        return QStringLiteral("missing_initial_velocity_term");
    }
    return {};
}

/// Decimals to show a computed value beside a printed one: one more than printed.
int decimalsOf(const std::string& printed)
{
    const auto dot = printed.find('.');
    return dot == std::string::npos ? 0 : int(printed.size() - dot - 1);
}

} // namespace

QString Report::exampleTitle(const std::string& id)
{
    if (id == "4.1")
        return tr("Example 4.1: single-stage sounding rocket, vertical ascent");
    if (id == "4.2")
        return tr("Example 4.2: two-stage sounding rocket, vertical ascent");
    if (id == "4.3")
        return tr("Example 4.3: one stage versus two stages");
    return QString::fromStdString(id);
}

QString Report::scenarioTitle(const std::string& title)
{
    for (const model::TextbookExample& e : model::textbookExamples())
        if (title == e.scenario.title)
            return tr("Example %1").arg(QString::fromStdString(e.id));
    return QString::fromStdString(title);
}

QString Report::scenarioTitle(const model::Scenario& scenario)
{
    const auto translated = scenario.titles.find(Language::current().toStdString());
    if (translated != scenario.titles.end() && !translated->second.empty())
        return QString::fromStdString(translated->second);
    return scenarioTitle(scenario.title);
}

QString Report::quantityName(const std::string& key)
{
    static const std::pair<const char*, const char*> names[] = {
        {"propellant_mass", QT_TR_NOOP("propellant mass")},
        {"burn_time", QT_TR_NOOP("burn time")},
        {"burnout_velocity", QT_TR_NOOP("burnout velocity")},
        {"burnout_mass", QT_TR_NOOP("burnout mass")},
        {"mass_ratio", QT_TR_NOOP("mass ratio")},
        {"burnout_altitude", QT_TR_NOOP("burnout altitude")},
        {"apogee_altitude", QT_TR_NOOP("apogee (absolute ceiling)")},
        {"apogee_altitude_energy", QT_TR_NOOP("apogee by the energy method")},
        {"apogee_time", QT_TR_NOOP("time of apogee")},
        {"velocity_during_burn", QT_TR_NOOP("velocity during the burn")},
        {"stage_isp", QT_TR_NOOP("specific impulse of the stage")},
        {"stage_burn_time", QT_TR_NOOP("burn time of the stage")},
        {"stage_payload_mass", QT_TR_NOOP("payload of the sub-rocket")},
        {"stage_launch_mass", QT_TR_NOOP("launch mass of the sub-rocket")},
        {"stage_burnout_velocity", QT_TR_NOOP("burnout velocity of the stage")},
        {"stage_burnout_altitude", QT_TR_NOOP("burnout altitude of the stage")},
        {"single_stage_ideal_velocity", QT_TR_NOOP("burnout velocity of the single stage")},
        {"launch_mass", QT_TR_NOOP("launch mass")},
        {"empty_mass", QT_TR_NOOP("empty mass")},
        {"empty_fraction", QT_TR_NOOP("dimensionless empty mass")},
        {"propellant_fraction", QT_TR_NOOP("dimensionless propellant mass")},
        {"existence_sum", QT_TR_NOOP("existence equation")},
        {"payload_ratio", QT_TR_NOOP("payload ratio")},
        {"stage_mass", QT_TR_NOOP("stage mass")},
        {"stages_mass", QT_TR_NOOP("mass of the stages without the payload")},
        {"stage_empty_mass", QT_TR_NOOP("empty mass of the stage")},
        {"stage_propellant_mass", QT_TR_NOOP("propellant mass of the stage")},
        {"stage_mass_ratio", QT_TR_NOOP("mass ratio of the stage")},
        {"stage_payload_ratio", QT_TR_NOOP("payload ratio of the stage")},
        {"ideal_velocity", QT_TR_NOOP("ideal velocity of the two stages")},
        {"staging_gain", QT_TR_NOOP("gain of two stages over one")},
        {"optimal_stage_mass", QT_TR_NOOP("optimal mass of the second stage")},
        {"optimal_ideal_velocity", QT_TR_NOOP("ideal velocity of the optimal split")},
    };
    for (const auto& [k, name] : names)
        if (key == k)
            return tr(name);
    return QString::fromStdString(key);
}

QString Report::erratumText(Erratum e)
{
    switch (e) {
    case Erratum::None:
        return {};
    case Erratum::WrongDigit:
        return tr("Erratum: the book prints %1 m, one digit wrong; the energy method gives exactly the "
                  "%2 m of (4.109).")
            .arg(formatNumber(80255.0, 0), formatNumber(80225.0, 0));
    case Erratum::MissingInitialVelocityTerm:
        return tr("Erratum: the book's h₂(t) leaves out V_f1·(t − t_f1), the height the second stage gains "
                  "from the velocity it starts with, and misplaces a bracket in step m); %1 m is what that "
                  "flawed formula gives.")
            .arg(formatNumber(61465.0, 0));
    }
    return {};
}

QString Report::miscitedText(const model::MiscitedEquation& m)
{
    return tr("Erratum: step %1) computes the %2 %3 by (%4), which is another equation; it is (%5).")
        .arg(QString::fromStdString(m.step), quantityName(m.quantity), QString::fromStdString(m.symbol),
             QString::fromStdString(m.cited), QString::fromStdString(m.equation));
}

QJsonObject Report::json(const ReportInput& in)
{
    const Solution& s = in.solution;
    QJsonObject o;
    o.insert(QLatin1String("title"), QString::fromStdString(in.scenario.title));
    if (!in.scenario.titles.empty()) { // as the scenario file gives them
        QJsonObject titles;
        for (const auto& [language, title] : in.scenario.titles)
            titles.insert(QString::fromStdString(language), QString::fromStdString(title));
        o.insert(QLatin1String("titles"), titles);
    }
    if (in.exampleId)
        o.insert(QLatin1String("example"), QString::fromStdString(*in.exampleId));
    o.insert(QLatin1String("gravity"), gravityKey(s.gravity));
    o.insert(QLatin1String("g0"), s.g0);
    o.insert(QLatin1String("payload_mass"), s.vehicle.payloadMass);
    o.insert(QLatin1String("launch_mass"), s.launchMass);
    o.insert(QLatin1String("final_mass"), s.finalMass);
    o.insert(QLatin1String("ideal_velocity"), s.idealVelocity);
    put(o, "burnout_velocity", s.burnoutVelocity);
    put(o, "burnout_altitude", s.burnoutAltitude);
    put(o, "burnout_time", s.burnoutTime);
    put(o, "apogee_altitude", s.apogeeAltitude);
    put(o, "apogee_time", s.apogeeTime);
    put(o, "apogee_altitude_closed_form", s.apogeeAltitudeClosedForm);
    QJsonArray stages;
    for (const StageResult& r : s.stages)
        stages.append(stageJson(r));
    o.insert(QLatin1String("stages"), stages);
    if (s.losses)
        o.insert(QLatin1String("losses"), lossesJson(*s.losses));
    o.insert(QLatin1String("atmosphere"), in.scenario.atmosphere == AtmosphereModel::Us1976
                                              ? QStringLiteral("us1976")
                                              : QStringLiteral("none"));
    o.insert(QLatin1String("primary_model"), modelKey(s.primaryModel));
    put(o, "angle_of_attack_deg", in.scenario.angleOfAttackDeg);
    if (s.numerical) {
        // Only the numerical model has these; for a vertical flight in vacuum they are what the closed form
        // implies (no downrange, 90°, no dynamic pressure).
        const NumericalFlight& f = *s.numerical;
        o.insert(QLatin1String("max_dynamic_pressure"), peakJson(f.maxDynamicPressure));
        o.insert(QLatin1String("max_acceleration"), f.maxAcceleration.value);
        o.insert(QLatin1String("max_lift"), peakJson(f.maxLift));
        put(o, "burnout_lift_to_drag", f.burnoutLiftToDrag);
        if (f.burnout) {
            o.insert(QLatin1String("burnout_downrange"), f.burnout->downrange);
            o.insert(QLatin1String("burnout_flight_path_angle_deg"), f.burnout->flightPathAngleDeg);
        }
        if (f.apogee)
            o.insert(QLatin1String("apogee_downrange"), f.apogee->downrange);
        if (f.impact)
            o.insert(QLatin1String("impact_time"), f.impact->time);
        if (s.closedForm)
            o.insert(QLatin1String("closed_form"), summaryJson(*s.closedForm));
        o.insert(QLatin1String("numerical"), numericalJson(f));
    }
    if (s.singleStageIdealVelocity)
        o.insert(QLatin1String("single_stage_equivalent"),
                 QJsonObject{{QStringLiteral("ideal_velocity"), *s.singleStageIdealVelocity}});
    if (s.optimalStaging)
        o.insert(QLatin1String("optimal_staging"),
                 QJsonObject{{QStringLiteral("ideal_velocity"), s.optimalStaging->idealVelocity},
                             {QStringLiteral("stage_masses"), array(s.optimalStaging->stageMasses)},
                             {QStringLiteral("mass_ratios"), array(s.optimalStaging->massRatios)},
                             {QStringLiteral("payload_ratios"), array(s.optimalStaging->payloadRatios)}});
    if (in.exampleId) {
        const TextbookCheck check = checkTextbook(*in.exampleId, s);
        QJsonArray printed;
        for (const PrintedValue& p : check.printed) {
            QJsonObject row{{QStringLiteral("quantity"), QString::fromStdString(p.quantity)},
                            {QStringLiteral("symbol"), QString::fromStdString(p.symbol)},
                            {QStringLiteral("equation"), QString::fromStdString(p.equation)},
                            {QStringLiteral("step"), QString::fromStdString(p.step)},
                            {QStringLiteral("unit"), QString::fromStdString(p.unit)},
                            {QStringLiteral("printed"), QString::fromStdString(p.printed).toDouble()},
                            {QStringLiteral("printed_text"), QString::fromStdString(p.printed)},
                            {QStringLiteral("computed"), p.computed},
                            {QStringLiteral("agrees"), p.agrees}};
            // Every row has every key: null where the book is right.
            row.insert(QLatin1String("erratum"),
                       p.erratum != Erratum::None ? QJsonValue(erratumKey(p.erratum)) : QJsonValue());
            printed.append(row);
        }
        o.insert(QLatin1String("textbook"), printed);
        QJsonArray completed;
        for (const CompletedValue& c : check.completed)
            completed.append(QJsonObject{{QStringLiteral("quantity"), QString::fromStdString(c.quantity)},
                                         {QStringLiteral("symbol"), QString::fromStdString(c.symbol)},
                                         {QStringLiteral("equation"), QString::fromStdString(c.equation)},
                                         {QStringLiteral("unit"), QString::fromStdString(c.unit)},
                                         {QStringLiteral("computed"), c.computed}});
        if (!completed.isEmpty())
            o.insert(QLatin1String("textbook_completion"), completed);
        QJsonArray miscited;
        for (const MiscitedEquation& m : check.miscited)
            miscited.append(QJsonObject{{QStringLiteral("step"), QString::fromStdString(m.step)},
                                        {QStringLiteral("quantity"), QString::fromStdString(m.quantity)},
                                        {QStringLiteral("symbol"), QString::fromStdString(m.symbol)},
                                        {QStringLiteral("cited"), QString::fromStdString(m.cited)},
                                        {QStringLiteral("equation"), QString::fromStdString(m.equation)}});
        if (!miscited.isEmpty())
            o.insert(QLatin1String("textbook_miscited_equations"), miscited);
    }
    if (const QStringList warnings = allWarnings(in); !warnings.isEmpty())
        o.insert(QLatin1String("warnings"), QJsonArray::fromStringList(warnings));
    return o;
}

QStringList Report::numericalReasons(const model::ModelFeatures& f, std::optional<double> angleOfAttackDeg)
{
    QStringList why;
    if (f.drag)
        why << tr("drag");
    if (f.inverseSquareGravity)
        why << tr("inverse-square gravity");
    if (f.altitudeThrust)
        why << tr("thrust with altitude");
    if (f.pitchOver)
        why << tr("gravity turn");
    if (f.angleOfAttack)
        why << (angleOfAttackDeg ? tr("angle of attack α = %1°").arg(formatNumber(*angleOfAttackDeg, 2))
                                 : tr("angle of attack α"));
    if (f.lift)
        why << tr("lift");
    return why;
}

QString Report::text(const ReportInput& in)
{
    const Solution& s = in.solution;
    QString out;
    QTextStream t(&out);
    auto line = [&](const QString& label, double value, int decimals, const QString& unit) {
        t << "  " << label << ": " << formatNumber(value, decimals)
          << (unit.isEmpty() ? QString() : u' ' + unit) << '\n';
    };
    auto optLine = [&](const QString& label, const std::optional<double>& value, int decimals,
                       const QString& unit) {
        if (value)
            line(label, *value, decimals, unit);
    };
    const QString title = in.exampleId ? exampleTitle(*in.exampleId) : scenarioTitle(in.scenario);
    t << (title.isEmpty() ? tr("Ascent report") : title) << '\n';
    t << tr("Gravity: %1")
             .arg(s.gravity == GravityModel::None ? tr("none")
                  : s.gravity == GravityModel::Constant
                      ? tr("constant, g0 = %1 m/s²").arg(formatNumber(s.g0, 5))
                      : tr("inverse square"))
      << '\n';
    t << tr("Atmosphere: %1")
             .arg(in.scenario.atmosphere == AtmosphereModel::Us1976 ? tr("US Standard Atmosphere 1976")
                                                                    : tr("none"))
      << '\n';
    if (s.primaryModel == FlightModel::Numerical) {
        const QStringList why = numericalReasons(s.features, in.scenario.angleOfAttackDeg);
        t << tr("Values from the numerical trajectory (%1)").arg(why.join(QStringLiteral(", "))) << '\n';
    } else if (s.timed) {
        t << tr("Values from the closed form: vertical flight, constant g, no air") << '\n';
    }
    t << '\n';
    const bool numericalFirst = s.primaryModel == FlightModel::Numerical;
    t << tr("Vehicle") << '\n';
    line(tr("launch mass m_0"), s.launchMass, 1, QStringLiteral("kg"));
    line(tr("payload mass m_PL"), s.vehicle.payloadMass, 1, QStringLiteral("kg"));
    line(tr("final mass"), s.finalMass, 1, QStringLiteral("kg"));
    line(tr("ideal velocity ΔV (4.13)"), s.idealVelocity, 3, QStringLiteral("m/s"));
    optLine(tr("burnout time t_f"), s.burnoutTime, 4, QStringLiteral("s"));
    optLine(tr("burnout velocity V_f"), s.burnoutVelocity, 3, QStringLiteral("m/s"));
    optLine(tr("burnout altitude h_f"), s.burnoutAltitude, 2, QStringLiteral("m"));
    if (numericalFirst) {
        optLine(tr("apogee h_max, numerical"), s.apogeeAltitude, 2, QStringLiteral("m"));
    } else {
        optLine(tr("apogee h_max, closed form (4.109)"), s.apogeeAltitudeClosedForm, 2, QStringLiteral("m"));
        optLine(tr("apogee h_max, energy method (4.110)"), s.apogeeAltitude, 2, QStringLiteral("m"));
    }
    optLine(tr("time of apogee t_max"), s.apogeeTime, 3, QStringLiteral("s"));
    if (s.losses) {
        line(tr("gravity loss ΔV_G (4.72)"), s.losses->gravity, 3, QStringLiteral("m/s"));
        line(tr("drag loss ΔV_D (4.71)"), s.losses->drag, 3, QStringLiteral("m/s"));
        line(tr("steering loss ΔV_C"), s.losses->steering, 3, QStringLiteral("m/s"));
    }
    if (s.numerical) {
        const NumericalFlight& f = *s.numerical;
        t << '\n' << tr("Trajectory (numerical)") << '\n';
        line(tr("max dynamic pressure q_max"), f.maxDynamicPressure.value, 0, QStringLiteral("Pa"));
        line(tr("time of max dynamic pressure"), f.maxDynamicPressure.time, 3, QStringLiteral("s"));
        line(tr("altitude of max dynamic pressure"), f.maxDynamicPressure.altitude, 1, QStringLiteral("m"));
        line(s.features.angleOfAttack ? tr("max acceleration |F + L + D|/m (4.60, 4.61)")
                                      : tr("max acceleration (F − D)/m"),
             f.maxAcceleration.value, 3, QStringLiteral("m/s²"));
        line(tr("max acceleration in multiples of g0"), f.maxAcceleration.value / standardGravity, 2, {});
        if (s.features.lift) {
            line(tr("max lift L_max (4.27)"), f.maxLift.value, 0, QStringLiteral("N"));
            line(tr("time of max lift"), f.maxLift.time, 3, QStringLiteral("s"));
            line(tr("altitude of max lift"), f.maxLift.altitude, 1, QStringLiteral("m"));
            optLine(tr("lift-to-drag ratio at burnout L/D (4.36)"), f.burnoutLiftToDrag, 3, {});
        }
        if (f.burnout) {
            line(tr("burnout downrange"), f.burnout->downrange, 1, QStringLiteral("m"));
            line(tr("burnout flight-path angle γ_f"), f.burnout->flightPathAngleDeg, 3, QStringLiteral("°"));
        }
        if (f.apogee)
            line(tr("apogee downrange"), f.apogee->downrange, 1, QStringLiteral("m"));
        if (f.impact) {
            line(tr("impact time"), f.impact->time, 3, QStringLiteral("s"));
            line(tr("impact downrange"), f.impact->downrange, 1, QStringLiteral("m"));
        } else {
            t << "  "
              << (f.end == FlightEnd::Escape      ? tr("no impact: the rocket escapes")
                  : f.end == FlightEnd::NoGravity ? tr("no impact: without gravity nothing brings it back")
                  : f.end == FlightEnd::TimeLimit
                      ? tr("no impact within %1 h of coasting")
                            .arg(formatNumber(TrajectoryOptions{}.maxCoastTime / 3600.0, 0))
                      : tr("the integration stopped early"))
              << '\n';
        }
        if (f.pressureThrustGain != 0.0)
            line(tr("velocity gained from the thrust at altitude (4.25)"), f.pressureThrustGain, 3,
                 QStringLiteral("m/s"));
        if (s.closedForm) {
            const FlightSummary& c = *s.closedForm;
            t << '\n' << tr("Closed form / numerical") << '\n';
            auto both = [&](const QString& label, const std::optional<double>& closed,
                            const std::optional<double>& numerical, int decimals, const QString& unit) {
                if (!closed && !numerical)
                    return;
                auto value = [&](const std::optional<double>& x) {
                    return x ? formatNumber(*x, decimals) : QStringLiteral("—");
                };
                t << "  " << label << ": " << value(closed) << " / " << value(numerical) << ' ' << unit
                  << '\n';
            };
            auto of = [](const std::optional<FlightPoint>& p, double FlightPoint::*member) {
                return p ? std::optional<double>((*p).*member) : std::nullopt;
            };
            both(tr("burnout velocity V_f"), c.burnoutVelocity, of(f.burnout, &FlightPoint::velocity), 3,
                 QStringLiteral("m/s"));
            both(tr("burnout altitude h_f"), c.burnoutAltitude, of(f.burnout, &FlightPoint::altitude), 2,
                 QStringLiteral("m"));
            both(tr("apogee h_max"), c.apogeeAltitude, of(f.apogee, &FlightPoint::altitude), 2,
                 QStringLiteral("m"));
            both(tr("time of apogee t_max"), c.apogeeTime, of(f.apogee, &FlightPoint::time), 3,
                 QStringLiteral("s"));
            if (c.losses && f.losses) {
                both(tr("gravity loss ΔV_G (4.72)"), c.losses->gravity, f.losses->gravity, 3,
                     QStringLiteral("m/s"));
                both(tr("drag loss ΔV_D (4.71)"), c.losses->drag, f.losses->drag, 3, QStringLiteral("m/s"));
                if (f.losses->steering != 0.0)
                    both(tr("steering loss ΔV_C"), c.losses->steering, f.losses->steering, 3,
                         QStringLiteral("m/s"));
            }
        }
    }
    for (std::size_t i = 0; i < s.stages.size(); ++i) {
        const StageResult& r = s.stages[i];
        t << '\n' << tr("Stage %1").arg(i + 1) << '\n';
        line(tr("launch mass of the sub-rocket m_0%1").arg(i + 1), r.ratios.launchMass, 1,
             QStringLiteral("kg"));
        line(tr("empty mass m_E"), r.budget.emptyMass, 1, QStringLiteral("kg"));
        line(tr("propellant mass m_P"), r.budget.propellantMass, 1, QStringLiteral("kg"));
        line(tr("payload of the sub-rocket m_PL (4.88)"), r.budget.payloadMass, 1, QStringLiteral("kg"));
        line(tr("burnout mass m_f"), r.ratios.burnoutMass, 1, QStringLiteral("kg"));
        line(tr("mass ratio μ (4.76)"), r.ratios.massRatio, 5, {});
        line(tr("payload ratio λ (4.78)"), r.ratios.payloadRatio, 5, {});
        line(tr("structural ratio ε (4.82)"), r.ratios.structuralRatio, 5, {});
        line(tr("specific impulse I_sp"), r.isp, 1, QStringLiteral("m/s"));
        line(tr("specific impulse I_sp"), r.isp / standardGravity, 2, QStringLiteral("s"));
        optLine(tr("thrust F"), r.thrust, 0, QStringLiteral("N"));
        optLine(tr("mass flow ṁ_P"), r.massFlow, 3, QStringLiteral("kg/s"));
        optLine(tr("burn time t_f (4.99)"), r.burnTime, 4, QStringLiteral("s"));
        optLine(tr("thrust-to-weight at ignition"), r.thrustToWeight, 3, {});
        line(tr("ideal velocity (4.8)"), r.idealVelocity, 3, QStringLiteral("m/s"));
        if (numericalFirst) {
            optLine(tr("burnout velocity, closed form"), r.burnoutVelocity, 3, QStringLiteral("m/s"));
            optLine(tr("burnout altitude, closed form"), r.burnoutAltitude, 2, QStringLiteral("m"));
            if (i < s.numerical->stages.size()) {
                const StageBurnout& b = s.numerical->stages[i];
                line(tr("burnout velocity, numerical"), b.point.velocity, 3, QStringLiteral("m/s"));
                line(tr("burnout altitude, numerical"), b.point.altitude, 2, QStringLiteral("m"));
                line(tr("burnout flight-path angle, numerical"), b.point.flightPathAngleDeg, 3,
                     QStringLiteral("°"));
            }
        } else {
            optLine(tr("burnout velocity"), r.burnoutVelocity, 3, QStringLiteral("m/s"));
            optLine(tr("burnout altitude"), r.burnoutAltitude, 2, QStringLiteral("m"));
        }
    }
    if (s.stages.size() > 1 && (s.singleStageIdealVelocity || s.optimalStaging)) {
        t << '\n' << tr("Staging") << '\n';
        optLine(tr("the same masses as one stage"), s.singleStageIdealVelocity, 3, QStringLiteral("m/s"));
        if (s.optimalStaging) {
            line(tr("optimal split"), s.optimalStaging->idealVelocity, 3, QStringLiteral("m/s"));
            for (std::size_t i = 0; i < s.optimalStaging->stageMasses.size(); ++i)
                line(tr("optimal mass of stage %1").arg(i + 1), s.optimalStaging->stageMasses[i], 2,
                     QStringLiteral("kg"));
        }
    }
    if (in.exampleId) {
        const TextbookCheck check = checkTextbook(*in.exampleId, s);
        t << '\n' << tr("Textbook check (printed / computed)") << '\n';
        for (const PrintedValue& p : check.printed) {
            double printedValue = 0.0;
            parseNumber(QString::fromStdString(p.printed), printedValue, QLocale::c());
            const int decimals = decimalsOf(p.printed);
            t << "  " << QString::fromStdString(p.step) << ") " << QString::fromStdString(p.symbol)
              << equationInBrackets(p.equation) << ' ' << quantityName(p.quantity) << ": "
              << formatNumber(printedValue, decimals) << " / " << formatNumber(p.computed, decimals + 3)
              << withUnit(p.unit) << "  " << (p.agrees ? tr("agrees") : tr("DISAGREES")) << '\n';
            if (p.erratum != Erratum::None)
                t << "    " << erratumText(p.erratum) << '\n';
        }
        for (const MiscitedEquation& m : check.miscited)
            t << "  " << miscitedText(m) << '\n';
        if (!check.completed.empty()) {
            t << '\n' << tr("Not printed in the book, computed here") << '\n';
            for (const CompletedValue& c : check.completed)
                t << "  " << QString::fromStdString(c.symbol) << equationInBrackets(c.equation) << ' '
                  << quantityName(c.quantity) << ": " << formatSignificant(c.computed, 8) << withUnit(c.unit)
                  << '\n';
        }
    }
    for (const QString& w : allWarnings(in))
        t << '\n' << tr("Warning: %1").arg(w);
    return out;
}

} // namespace ascent::ui
