#include <ascent/document/messages.hpp>

#include <ascent/document/number_format.hpp>
#include <ascent/document/stage_fields.hpp>

#include <QRegularExpression>

#include <cmath>

namespace ascent::ui {

using model::Rule;

namespace {
QString keyName(const QString& key)
{
    if (const StageField* field = stageField(key))
        return field->name();
    if (key == u"payload_mass")
        return Messages::tr("payload mass m_PL");
    if (key == u"payload_ratio")
        return Messages::tr("payload ratio λ");
    if (key == u"launch_mass")
        return Messages::tr("launch mass m_0");
    if (key == u"g0")
        return Messages::tr("standard gravity g_0");
    if (key == u"earth_radius")
        return Messages::tr("Earth radius r_z");
    if (key == u"gravity")
        return Messages::tr("gravity model");
    if (key == u"atmosphere")
        return Messages::tr("atmosphere model");
    if (key == u"title")
        return Messages::tr("title");
    if (key == u"stages")
        return Messages::tr("stages");
    if (key == u"format_version")
        return Messages::tr("format version");
    if (key == u"samples")
        return Messages::tr("samples per curve");
    if (key == u"pitch_over")
        return Messages::tr("pitch-over");
    if (key == u"time")
        return Messages::tr("time t");
    if (key == u"flight_path_angle_deg")
        return Messages::tr("flight-path angle γ");
    if (key == u"duration")
        return Messages::tr("duration of the pitch-over");
    if (key == u"angle_of_attack_deg")
        return Messages::tr("angle of attack α");
    if (key == u"earth_curvature")
        return Messages::tr("Earth's curvature");
    if (key == u"launch_site")
        return Messages::tr("launch site");
    if (key == u"latitude_deg")
        return Messages::tr("launch site's latitude φ");
    if (key == u"azimuth_deg")
        return Messages::tr("launch azimuth A");
    return key;
}

/// Six significant digits at most, and no trailing zeros: "36,000", "39,226.6", "0.2".
QString number(double x)
{
    if (!std::isfinite(x))
        return formatSignificant(x, 6);
    const double rounded = QLocale::c().toDouble(QLocale::c().toString(x, 'g', 6));
    if (std::abs(rounded) >= 1e15 || (rounded != 0 && std::abs(rounded) < 1e-6))
        return QLocale().toString(rounded, 'g', 6);
    return QLocale().toString(rounded, 'f', QLocale::FloatingPointShortest);
}
} // namespace

QString Messages::fieldName(const QString& field)
{
    static const QRegularExpression stagePath(QStringLiteral(R"(^stages\[(\d+)\]\.?([a-z_0-9]*)(.*)$)"));
    const auto m = stagePath.match(field);
    if (m.hasMatch()) {
        const int stage = m.captured(1).toInt() + 1;
        if (m.captured(2).isEmpty())
            return tr("stage %1").arg(stage);
        return tr("%1 of stage %2").arg(keyName(m.captured(2))).arg(stage);
    }
    const int dot = field.lastIndexOf(QLatin1Char('.'));
    return keyName(dot >= 0 ? field.mid(dot + 1) : field);
}

QString Messages::rule(const model::Issue& i)
{
    switch (i.rule) {
    case Rule::Finite:
        return tr("must be a finite number");
    case Rule::Positive:
        return tr("must be greater than zero (got %1)").arg(number(i.value));
    case Rule::NonNegative:
        return tr("must not be negative (got %1)").arg(number(i.value));
    case Rule::AtMost:
        return tr("must be at most %1 (got %2)").arg(number(i.limit), number(i.value));
    case Rule::OpenUnitInterval:
        return tr("must lie strictly between 0 and 1 (got %1)").arg(number(i.value));
    case Rule::PropellantBelowStageMass:
        return tr("must be less than the stage mass %1 kg (got %2 kg)").arg(number(i.limit), number(i.value));
    case Rule::PayloadBelowLaunchMass:
        return tr("must be greater than the payload mass %1 kg (got %2 kg)")
            .arg(number(i.limit), number(i.value));
    case Rule::MassFlowRequired:
        return tr("is needed when the stage is given by its thrust");
    case Rule::LiftOff:
        return tr("does not lift off: thrust %1 N < weight %2 N").arg(number(i.value), number(i.limit));
    case Rule::AtLeastOneStage:
        return tr("the vehicle needs at least one stage");
    case Rule::TooManyStages:
        return tr("at most %n stage(s) are supported", nullptr, int(i.limit));
    case Rule::MassMissing:
        return tr(
            "is missing: give a stage as empty and propellant mass, or as stage mass and structural ratio");
    case Rule::MassConflict:
        return tr(
            "conflicts with the other mass keys: give either empty and propellant mass, or stage mass and "
            "structural ratio");
    case Rule::PropulsionMissing:
        return tr("is missing: give one of isp, isp_seconds or thrust (or isp_vacuum, isp_vacuum_seconds or "
                  "vacuum_thrust)");
    case Rule::PropulsionConflict:
        return tr("conflicts: give only one of isp, isp_seconds, thrust, isp_vacuum, isp_vacuum_seconds or "
                  "vacuum_thrust");
    case Rule::LaunchMassNeedsSingleStage:
        return tr("goes only with a single stage given by its structural ratio");
    case Rule::Increasing:
        return tr("must increase from row to row (got %1 after %2)").arg(number(i.value), number(i.limit));
    case Rule::WithinPlusMinus:
        return tr("must lie between −%1 and %1 (got %2)").arg(number(i.limit), number(i.value));
    case Rule::PolarConflict:
        return tr("conflicts: give the polar by induced_drag_factor k or by optimal_lift_coefficient C_L*, "
                  "not both (4.39)");
    case Rule::LiftKeyMissing:
        return tr("is needed with the stage's lift and polar keys");
    case Rule::NeedsPitchOver:
        return tr("needs a gravity turn (pitch_over): the vertical flight keeps α = 0");
    case Rule::DerivedIspAtMost:
        return tr("gives I_sp = F / ṁ_P = %1 m/s, more than the largest %2 m/s: the thrust is too large for "
                  "the mass flow, or the mass flow too small")
            .arg(number(i.value), number(i.limit));
    case Rule::DerivedThrustAtMost:
        return tr("gives the thrust F = I_sp · ṁ_P = %1 N, more than the largest %2 N: the mass flow is too "
                  "large")
            .arg(number(i.value), number(i.limit));
    case Rule::PitchOverNotFlown:
        return tr("has no effect: at t = %1 s the rocket is not climbing (it falls back or has landed), so "
                  "the flight stays vertical")
            .arg(number(i.value));
    case Rule::VacuumFigureWithoutNozzle:
        return tr("is not given, yet the stage's propulsion is a vacuum figure: without it the thrust stays "
                  "the vacuum thrust at every altitude (F = F_vac − p_a S_e)");
    case Rule::CoastNeedsStageBelow:
        return tr("goes only with an upper stage: the first stage ignites on the pad (got %1 s)")
            .arg(number(i.value));
    case Rule::TurnNotFeasible:
        if (i.limit > 0.0)
            return tr("is too long: the steered turn runs into a coast at t = %1 s, where no thrust can turn "
                      "the flight")
                .arg(number(i.value));
        return tr("is too short: at t = %1 s the thrust cannot turn the flight that fast, even at an angle "
                  "of attack of 90°")
            .arg(number(i.value));
    case Rule::CoastEndsOnGround:
        return tr("is too long: after a coast of %2 s the vehicle is back on the ground %1 s after the stage "
                  "below burns out (closed form)")
            .arg(number(i.limit), number(i.value));
    }
    return {};
}

QString Messages::explain(const model::Issue& i)
{
    QString text = explainedRule(i);
    if (!text.isEmpty())
        text[0] = text[0].toUpper(); // a sentence of its own in the list of problems
    return text;
}

QString Messages::explainedRule(const model::Issue& i)
{
    const QString field = QString::fromStdString(i.field);
    const QString name = fieldName(field);
    switch (i.rule) {
    case Rule::Finite:
        return tr("%1 must be a finite number").arg(name);
    case Rule::Positive:
        return tr("%1 must be greater than zero; you entered %2").arg(name, number(i.value));
    case Rule::NonNegative:
        return tr("%1 must not be negative; you entered %2").arg(name, number(i.value));
    case Rule::AtMost:
        return tr("%1 must be at most %2; you entered %3").arg(name, number(i.limit), number(i.value));
    case Rule::OpenUnitInterval:
        return tr("%1 must lie between 0 and 1; you entered %2").arg(name, number(i.value));
    case Rule::PropellantBelowStageMass:
        return tr("%1 must be less than the stage mass, %2 kg; you entered %3 kg")
            .arg(name, number(i.limit), number(i.value));
    case Rule::PayloadBelowLaunchMass:
        return tr("%1 must be greater than the payload mass, %2 kg; you entered %3 kg")
            .arg(name, number(i.limit), number(i.value));
    case Rule::MassFlowRequired:
        return tr("%1 is required when the stage is given by its thrust").arg(name);
    case Rule::LiftOff:
        return tr("The rocket does not lift off: the thrust of stage 1, %1 N, is less than its weight, %2 N")
            .arg(number(i.value), number(i.limit));
    case Rule::AtLeastOneStage:
        return tr("The rocket needs at least one stage");
    case Rule::TooManyStages:
        return tr("The rocket can have at most %n stage(s)", nullptr, int(i.limit));
    case Rule::MassMissing:
        return tr("%1 is missing: give the empty mass m_E and the propellant mass m_P, or the stage mass "
                  "m_i and the structural ratio ε")
            .arg(name);
    case Rule::MassConflict:
        return tr("%1 conflicts with the other masses of the stage: give either m_E and m_P, or m_i and ε")
            .arg(name);
    case Rule::PropulsionMissing:
        return tr("%1 is missing: give the specific impulse I_sp (in m/s or in s) or the thrust F").arg(name);
    case Rule::PropulsionConflict:
        return tr("%1: give only one of I_sp in m/s, I_sp in s or the thrust F, at sea level or in vacuum")
            .arg(name);
    case Rule::LaunchMassNeedsSingleStage:
        return tr("%1 can be given only for a single stage given by its structural ratio ε").arg(name);
    case Rule::Increasing:
        return tr("%1 must increase from row to row; you entered %2 after %3")
            .arg(name, number(i.value), number(i.limit));
    case Rule::WithinPlusMinus:
        return tr("%1 must lie between −%2 and %2; you entered %3")
            .arg(name, number(i.limit), number(i.value));
    case Rule::PolarConflict:
        return tr("%1: give the polar either by k or by C_L*, not both (4.39)").arg(name);
    case Rule::LiftKeyMissing:
        return tr("%1 is required by the other lift values of the stage").arg(name);
    case Rule::NeedsPitchOver:
        return tr("%1 needs a gravity turn: a vertical flight keeps α = 0").arg(name);
    case Rule::DerivedIspAtMost:
        return tr("%1 gives I_sp = F / ṁ_P = %2 m/s, more than the largest %3 m/s: the thrust is too large "
                  "for the mass flow, or the mass flow too small")
            .arg(name, number(i.value), number(i.limit));
    case Rule::DerivedThrustAtMost:
        return tr("%1 gives the thrust F = I_sp · ṁ_P = %2 N, more than the largest %3 N: the mass flow is "
                  "too large")
            .arg(name, number(i.value), number(i.limit));
    case Rule::PitchOverNotFlown:
        return tr("%1 has no effect: at t = %2 s the rocket is not climbing, so the flight stays vertical")
            .arg(name, number(i.value));
    case Rule::VacuumFigureWithoutNozzle:
        return tr("%1 is not given, yet the stage's propulsion is a vacuum figure: its thrust stays the "
                  "vacuum "
                  "thrust at every altitude. Give S_e for the thrust to fall with the air's pressure "
                  "(F = F_vac − p_a S_e).")
            .arg(name);
    case Rule::CoastNeedsStageBelow:
        return tr("%1 can be given only for an upper stage: the first stage ignites on the pad; you entered "
                  "%2 s")
            .arg(name, number(i.value));
    case Rule::TurnNotFeasible:
        if (i.limit > 0.0)
            return tr("The steered pitch-over lasts into a coast: at t = %1 s no engine burns to turn the "
                      "flight; give a shorter duration of the pitch-over, ending before then")
                .arg(number(i.value));
        return tr("The pitch-over is too fast for the rocket: at t = %1 s its thrust cannot turn the flight "
                  "at that rate even at an angle of attack of 90°; give a longer duration of the pitch-over")
            .arg(number(i.value));
    case Rule::CoastEndsOnGround:
        return tr("%1 is too long: after a coast of %3 s the vehicle falls back to the ground %2 s after the "
                  "stage below burns out, before this stage can lift it again; give a shorter coast")
            .arg(name, number(i.limit), number(i.value));
    }
    return describe(i);
}

QString Messages::notANumber(const QString& field, const QString& typed)
{
    const QString name = fieldName(field);
    QString text = typed.trimmed().isEmpty()
                       ? tr("%1 is required").arg(name)
                       : tr("%1 must be a number; you entered “%2”").arg(name, typed.trimmed());
    text[0] = text[0].toUpper();
    return text;
}

QString Messages::describe(const model::Issue& i)
{
    const QString field = QString::fromStdString(i.field);
    const QString name = fieldName(field);
    if (name == field) // a key that is its own name ("stages"): said once
        return tr("%1: %2").arg(field, rule(i));
    return tr("%1 (%2): %3").arg(field, name, rule(i));
}

} // namespace ascent::ui
