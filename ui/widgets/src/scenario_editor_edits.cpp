// ScenarioEditor: what typing, choosing and the stage buttons do to the document's scenario.
#include <ascent/widgets/scenario_editor.hpp>

#include "editor_support.hpp"

#include <ascent/document/messages.hpp>
#include <ascent/document/number_format.hpp>
#include <ascent/document/report.hpp>
#include <ascent/document/scenario_document.hpp>

#include <ascent/model/atmosphere.hpp>
#include <ascent/model/units.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QStyle>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>
#include <tuple>
#include <utility>

namespace ascent::ui {

using model::Scenario;
using model::StageInput;

using namespace editor;

// ---------------------------------------------------------------------------------------------------------
// From the widgets to the document

void ScenarioEditor::setParseError(QWidget* widget, const QString& field, bool bad)
{
    const bool had = m_parseErrors.contains(widget);
    if (bad)
        m_parseErrors.insert(widget, field);
    else
        m_parseErrors.remove(widget);
    // Again for each text that is still no number: the message quotes what the field shows.
    if (had != bad || bad)
        updateMessages();
}

void ScenarioEditor::topFieldEdited(QLineEdit* edit, const QString& field, const QString& text)
{
    const bool optional = field == u"launch_mass" || field == u"angle_of_attack_deg" ||
                          field == u"pitch_over.duration" || field.startsWith(u"launch_site.");
    double value = 0.0;
    const bool empty = text.trimmed().isEmpty();
    if (empty ? !optional : !parseNumber(text, value)) {
        setParseError(edit, field, true);
        return;
    }
    setParseError(edit, field, false);
    const std::optional<double> v = empty ? std::nullopt : std::optional<double>(value);
    m_document->editField(
        field,
        [&](Scenario& s) {
            if (field == u"payload_mass")
                s.payloadMass = *v;
            else if (field == u"launch_mass")
                s.launchMass = v;
            else if (field == u"g0")
                s.g0 = *v;
            else if (field == u"earth_radius")
                s.earthRadius = *v;
            else if (field == u"pitch_over.time" && s.pitchOver)
                s.pitchOver->time = *v;
            else if (field == u"pitch_over.flight_path_angle_deg" && s.pitchOver)
                s.pitchOver->flightPathAngleDeg = *v;
            else if (field == u"pitch_over.duration" && s.pitchOver)
                s.pitchOver->duration = v;
            else if (field == u"angle_of_attack_deg" && s.pitchOver)
                s.angleOfAttackDeg = v;
            else if (field.startsWith(u"launch_site.")) {
                // The site needs both; one given alone keeps the other's default (the equator, due east),
                // and both emptied take the site away.
                model::LaunchSite site = s.launchSite.value_or(model::LaunchSite{});
                (field.endsWith(u"latitude_deg") ? site.latitudeDeg : site.azimuthDeg) =
                    v.value_or(field.endsWith(u"latitude_deg") ? model::LaunchSite{}.latitudeDeg
                                                               : model::LaunchSite{}.azimuthDeg);
                const bool otherEmpty =
                    (field.endsWith(u"latitude_deg") ? m_azimuth : m_latitude)->text().trimmed().isEmpty();
                s.launchSite = !v && otherEmpty ? std::nullopt : std::optional(site);
            }
        },
        tr("Edit %1").arg(Messages::fieldName(field)));
}

QString ScenarioEditor::stageKey(int row, Slot slot) const
{
    const StageRow& r = m_rows[std::size_t(row)];
    switch (slot) {
    case Slot::FirstMass:
        return QLatin1String(massKeys(r.form).first);
    case Slot::SecondMass:
        return QLatin1String(massKeys(r.form).second);
    case Slot::PropulsionValue:
        return QLatin1String(propulsionKey(r.propulsionKind));
    case Slot::MassFlow:
        return QStringLiteral("mass_flow");
    case Slot::DragCoefficient:
        return QStringLiteral("drag_coefficient");
    case Slot::ReferenceArea:
        return QStringLiteral("reference_area");
    case Slot::NozzleExitArea:
        return QStringLiteral("nozzle_exit_area");
    case Slot::CoastBefore:
        return QStringLiteral("coast_before");
    case Slot::Lift:
        break;
    }
    const int lift = int(slot) - int(Slot::Lift);
    if (lift >= 0 && lift < liftColumns)
        return QLatin1String(liftKeys()[std::size_t(lift)]);
    return {};
}

void ScenarioEditor::stageFieldEdited(int row, Slot slot, const QString& text)
{
    if (row >= int(m_rows.size()) || row >= int(m_document->scenario().stages.size()))
        return;
    const StageRow& r = m_rows[std::size_t(row)];
    QLineEdit* edit = slot == Slot::FirstMass         ? r.firstMass
                      : slot == Slot::SecondMass      ? r.secondMass
                      : slot == Slot::PropulsionValue ? r.propulsionValue
                      : slot == Slot::MassFlow        ? r.massFlow
                      : slot == Slot::DragCoefficient ? r.dragCoefficient
                      : slot == Slot::ReferenceArea   ? r.referenceArea
                      : slot == Slot::NozzleExitArea  ? r.nozzleExitArea
                      : slot == Slot::CoastBefore     ? r.coastBefore
                                                      : r.lift[std::size_t(int(slot) - int(Slot::Lift))];
    if (edit->isReadOnly())
        return;
    const QString key = stageKey(row, slot);
    const QString field = fieldPath(row, key);
    double value = 0.0;
    const bool empty = text.trimmed().isEmpty();
    if (!empty && !parseNumber(text, value)) {
        setParseError(edit, field, true);
        return;
    }
    setParseError(edit, field, false);
    const std::optional<double> v = empty ? std::nullopt : std::optional<double>(value);
    const auto member = stageMember(key);
    m_document->editField(
        field, [&](Scenario& s) { s.stages[std::size_t(row)].*member = v; },
        tr("Edit %1").arg(Messages::fieldName(field)));
}

void ScenarioEditor::dimensionlessFieldEdited(const QString& field, const QString& text)
{
    QLineEdit* edit = field == u"payload_ratio" ? m_lambda : field.endsWith(u"isp") ? m_isp : m_epsilon;
    double value = 0.0;
    if (!parseNumber(text, value)) {
        setParseError(edit, field, true);
        return;
    }
    setParseError(edit, field, false);
    if (m_document->scenario().stages.size() != 1)
        return;
    const QString what = field == u"payload_ratio" ? tr("payload ratio λ") : Messages::fieldName(field);
    m_document->editField(
        field,
        [&](Scenario& s) {
            if (field == u"payload_ratio")
                setPayloadRatio(s, value);
            else if (field.endsWith(u"isp"))
                s.stages[0].isp = value;
            else
                s.stages[0].structuralRatio = value;
        },
        tr("Edit %1").arg(what));
}

void ScenarioEditor::massFormChosen(int row, int index)
{
    if (m_updating || row >= int(m_document->scenario().stages.size()))
        return;
    const auto form = MassForm(index);
    m_rows[std::size_t(row)].form = form;
    Scenario s = m_document->scenario();
    StageInput& in = s.stages[std::size_t(row)];
    const StageInput old = in;
    in.emptyMass = in.propellantMass = in.stageMass = in.structuralRatio = std::nullopt;
    if (form != MassForm::StageMassAndRatio)
        s.launchMass.reset(); // m0 goes only with a stage given by ε
    // The same stage in the new form, from the solved budget where there is one; otherwise keep what fits.
    const model::Solution& solution = m_document->solution();
    const bool known = solution.ok() && row < int(solution.stages.size());
    const auto keys = massKeys(form);
    for (const char* key : {keys.first, keys.second}) {
        const auto member = stageMember(QLatin1String(key));
        if (!known) {
            in.*member = old.*member;
            continue;
        }
        const model::StageResult& r = solution.stages[std::size_t(row)];
        const QLatin1String k(key);
        const double value = k == u"empty_mass"        ? r.budget.emptyMass
                             : k == u"propellant_mass" ? r.budget.propellantMass
                             : k == u"stage_mass"      ? r.ratios.stageMass
                                                       : r.ratios.structuralRatio;
        in.*member = rounded(value, 12);
    }
    m_document->setScenario(s, tr("Change how stage %1's mass is given").arg(row + 1));
    refresh();
}

void ScenarioEditor::propulsionChosen(int row, int index)
{
    if (m_updating || row >= int(m_document->scenario().stages.size()))
        return;
    const auto kind = Propulsion(index);
    m_rows[std::size_t(row)].propulsionKind = kind;
    Scenario s = m_document->scenario();
    StageInput& in = s.stages[std::size_t(row)];
    const model::Solution& solution = m_document->solution();
    const bool known = solution.ok() && row < int(solution.stages.size());
    std::optional<double> isp;
    std::optional<double> thrust;
    const bool wasVacuum = in.ispVacuum || in.ispVacuumSeconds || in.vacuumThrust;
    if (known) {
        isp = solution.stages[std::size_t(row)].isp;
        thrust = solution.stages[std::size_t(row)].thrust;
    } else if (in.isp || in.ispVacuum) {
        isp = in.isp ? in.isp : in.ispVacuum;
    } else if (in.ispSeconds || in.ispVacuumSeconds) {
        // a change of unit only, as the model does
        isp = *(in.ispSeconds ? in.ispSeconds : in.ispVacuumSeconds) * model::standardGravity;
    }
    const bool vacuum = kind == Propulsion::VacuumIspMetresPerSecond ||
                        kind == Propulsion::VacuumIspSeconds || kind == Propulsion::VacuumThrust;
    // The same engine between its sea-level and its vacuum figure: F_vac = F_0 + p_0 S_e (4.23), where the
    // stage has a nozzle exit area (without one the two are the same number).
    if (vacuum != wasVacuum && in.nozzleExitArea) {
        const double pressureThrust =
            model::standardSeaLevelPressure * *in.nozzleExitArea * (vacuum ? 1 : -1);
        if (thrust)
            thrust = *thrust + pressureThrust;
        if (isp && in.massFlow)
            isp = *isp + pressureThrust / *in.massFlow;
    }
    in.isp = in.ispSeconds = in.thrust = in.ispVacuum = in.ispVacuumSeconds = in.vacuumThrust = std::nullopt;
    const bool seconds = kind == Propulsion::IspSeconds || kind == Propulsion::VacuumIspSeconds;
    const bool byThrust = kind == Propulsion::Thrust || kind == Propulsion::VacuumThrust;
    const std::optional<double> value = byThrust ? thrust
                                        : !isp
                                            ? std::nullopt
                                            : std::optional(seconds ? *isp / model::standardGravity : *isp);
    if (value)
        in.*stageMember(QLatin1String(propulsionKey(kind))) = rounded(*value);
    m_document->setScenario(s, tr("Change how stage %1's propulsion is given").arg(row + 1));
    refresh();
}

void ScenarioEditor::gravityChosen(int index)
{
    if (m_updating)
        return;
    Scenario s = m_document->scenario();
    s.gravity = model::GravityModel(index);
    m_document->setScenario(s, tr("Change gravity model"));
}

void ScenarioEditor::roundEarthToggled(bool on)
{
    if (m_updating)
        return;
    Scenario s = m_document->scenario();
    // The default (round with inverse-square gravity, flat otherwise) is kept as no key at all.
    s.earthCurvature =
        on == (s.gravity == model::GravityModel::InverseSquare) ? std::nullopt : std::optional(on);
    m_document->setScenario(s, on ? tr("Fly over a round Earth") : tr("Fly over a flat Earth"));
}

void ScenarioEditor::atmosphereChosen(int index)
{
    if (m_updating)
        return;
    Scenario s = m_document->scenario();
    s.atmosphere = model::AtmosphereModel(index);
    m_document->setScenario(s, tr("Change atmosphere model"));
}

void ScenarioEditor::pitchOverToggled(bool on)
{
    if (m_updating)
        return;
    Scenario s = m_document->scenario();
    // The angle of attack goes with the turn (a vertical flight keeps α = 0) and comes back with it.
    if (on) {
        s.pitchOver = m_lastPitchOver;
        s.angleOfAttackDeg = m_lastAngleOfAttack;
    } else {
        s.pitchOver.reset();
        s.angleOfAttackDeg.reset();
    }
    m_document->setScenario(s, on ? tr("Switch the gravity turn on") : tr("Switch the gravity turn off"));
}

void ScenarioEditor::setDimensionless(bool on)
{
    if (on == m_dimensionless) {
        const QSignalBlocker blocker(m_dimensionlessBox);
        m_dimensionlessBox->setChecked(on);
        return;
    }
    m_dimensionless = on;
    if (on && !fitsDimensionless(m_document->scenario())) {
        // Start from the first stage's numbers, or from the point the book marks in Fig. 4-11.
        double payloadRatio = 0.05, structuralRatio = 0.1, isp = 3000.0;
        const model::Solution& solution = m_document->solution();
        if (solution.ok() && !solution.stages.empty()) {
            payloadRatio = rounded(solution.stages[0].ratios.payloadRatio, 6);
            structuralRatio = rounded(solution.stages[0].ratios.structuralRatio, 6);
            isp = rounded(solution.stages[0].isp, 6);
        }
        Scenario s = m_document->scenario();
        // Fig. 4-11 shows the ideal velocity: no gravity, no mass flow, one stage.
        s.gravity = model::GravityModel::None;
        s.launchMass.reset();
        s.pitchOver.reset();
        s.angleOfAttackDeg.reset();
        StageInput stage;
        stage.structuralRatio = structuralRatio;
        stage.isp = isp;
        s.stages = {stage};
        setPayloadRatio(s, payloadRatio);
        m_beforeDimensionless = m_document->scenario();
        m_document->setScenario(s, tr("Dimensionless mode"));
        m_enteredDimensionless = s;
        m_undoIndexAfterEntry = m_document->undoStack()->index();
    } else if (!on && m_beforeDimensionless) {
        // Back to exactly the rocket that was there: by undoing the switch where nothing was edited since,
        // else as a step of its own (the dimensionless edits stay in the undo history).
        const Scenario before = *std::exchange(m_beforeDimensionless, std::nullopt);
        const bool untouched = m_document->scenario() == *m_enteredDimensionless &&
                               m_document->undoStack()->index() == m_undoIndexAfterEntry;
        m_enteredDimensionless.reset();
        if (untouched)
            m_document->undoStack()->undo();
        else
            m_document->setScenario(before, tr("Leave dimensionless mode"));
    }
    refresh(true);
    Q_EMIT dimensionlessChanged(on);
}

// ---------------------------------------------------------------------------------------------------------
// Stages

int ScenarioEditor::selectedStage() const
{
    const auto rows = m_stageTable->selectionModel()->selectedRows();
    return rows.isEmpty() ? -1 : rows.front().row();
}

void ScenarioEditor::selectStage(int row)
{
    // Not selectRow(): making a cell current gives its widget the focus, which would take it from the
    // button just pressed.
    if (row >= 0 && row < m_stageTable->rowCount())
        m_stageTable->selectionModel()->select(m_stageTable->model()->index(row, 0),
                                               QItemSelectionModel::ClearAndSelect |
                                                   QItemSelectionModel::Rows);
    else
        m_stageTable->clearSelection();
}

void ScenarioEditor::addStage()
{
    Scenario s = m_document->scenario();
    if (int(s.stages.size()) >= model::maxStages)
        return;
    const model::Solution& solution = m_document->solution();
    if (s.launchMass && s.stages.size() == 1) {
        // m0 goes only with one stage; the first stage keeps its solved mass instead.
        if (solution.ok() && !solution.stages.empty())
            s.stages[0].stageMass = rounded(solution.stages[0].ratios.stageMass, 12);
        s.launchMass.reset();
    }
    const StageInput stage =
        s.stages.empty() ? ScenarioDocument::defaultScenario().stages.front() : s.stages.back();
    s.stages.push_back(stage);
    m_document->setScenario(s, tr("Add stage"));
    selectStage(int(s.stages.size()) - 1);
}

void ScenarioEditor::removeStage()
{
    Scenario s = m_document->scenario();
    if (s.stages.size() <= 1)
        return; // a rocket has at least one stage
    int row = selectedStage();
    if (row < 0 || row >= int(s.stages.size()))
        row = int(s.stages.size()) - 1;
    s.stages.erase(s.stages.begin() + row);
    // The row widgets stay where they are; the forms chosen for the stages above move down with them.
    for (int i = row; i + 1 < int(m_rows.size()); ++i) {
        m_rows[std::size_t(i)].form = m_rows[std::size_t(i + 1)].form;
        m_rows[std::size_t(i)].propulsionKind = m_rows[std::size_t(i + 1)].propulsionKind;
    }
    m_document->setScenario(s, tr("Remove stage %1").arg(row + 1));
    selectStage(std::min(row, int(s.stages.size()) - 1));
}

void ScenarioEditor::moveStageUp()
{
    Scenario s = m_document->scenario();
    const int row = selectedStage();
    if (row <= 0 || row >= int(s.stages.size()))
        return;
    std::swap(s.stages[std::size_t(row)], s.stages[std::size_t(row - 1)]);
    std::swap(m_rows[std::size_t(row)].form, m_rows[std::size_t(row - 1)].form);
    std::swap(m_rows[std::size_t(row)].propulsionKind, m_rows[std::size_t(row - 1)].propulsionKind);
    m_document->setScenario(s, tr("Move stage %1 down the stack").arg(row + 1));
    selectStage(row - 1);
}

void ScenarioEditor::moveStageDown()
{
    Scenario s = m_document->scenario();
    const int row = selectedStage();
    if (row < 0 || row + 1 >= int(s.stages.size()))
        return;
    std::swap(s.stages[std::size_t(row)], s.stages[std::size_t(row + 1)]);
    std::swap(m_rows[std::size_t(row)].form, m_rows[std::size_t(row + 1)].form);
    std::swap(m_rows[std::size_t(row)].propulsionKind, m_rows[std::size_t(row + 1)].propulsionKind);
    m_document->setScenario(s, tr("Move stage %1 up the stack").arg(row + 1));
    selectStage(row + 1);
}

} // namespace ascent::ui
