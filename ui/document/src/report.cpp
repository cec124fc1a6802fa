#include <ascent/document/report.hpp>

#include "report_support.hpp"

#include <ascent/document/language.hpp>
#include <ascent/document/messages.hpp>
#include <ascent/document/number_format.hpp>

#include <QJsonArray>
#include <QTextStream>

namespace ascent::ui {

using namespace ascent::model;

QStringList detail::allWarnings(const ReportInput& in)
{
    QStringList out = in.warnings;
    for (const model::Issue& issue : in.solution.warnings)
        out << Messages::describe(issue);
    return out;
}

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
    // The short titles the book's examples were saved with before they had their own, Czech ones too.
    for (const model::TextbookExample& e : model::textbookExamples())
        if (title == "Example " + e.id)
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

} // namespace ascent::ui
