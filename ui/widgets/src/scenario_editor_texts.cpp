// ScenarioEditor: the words of its headers, tooltips and accessible names, in the chosen language.
#include <ascent/widgets/scenario_editor.hpp>

#include "compact_combo_box.hpp"
#include "editor_support.hpp"

#include <ascent/document/stage_fields.hpp>

#include <ascent/document/messages.hpp>
#include <ascent/document/number_format.hpp>
#include <ascent/document/report.hpp>
#include <ascent/document/scenario_document.hpp>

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
#include <QVBoxLayout>

#include <cmath>
#include <tuple>

namespace ascent::ui {

using model::Scenario;
using model::StageInput;

using namespace editor;

// ---------------------------------------------------------------------------------------------------------
// Words

QString ScenarioEditor::headerForKey(const QString& key) const
{
    const StageField* field = stageField(key);
    return field ? field->header() : key;
}

QString ScenarioEditor::tooltipForKey(const QString& key) const
{
    const StageField* field = stageField(key);
    return field ? field->toolTip() : QString();
}

QString ScenarioEditor::accessibleNameForKey(const QString& key, int stage) const
{
    const StageField* field = stageField(key);
    return field ? field->accessibleName(stage) : key;
}

void ScenarioEditor::retranslateUi()
{
    auto describe = [this](QWidget* w, const QString& accessible, const QString& tip) {
        w->setAccessibleName(accessible);
        w->setToolTip(tip);
        m_baseToolTips[w] = tip;
    };
    m_vehicleGroup->setTitle(tr("Vehicle"));
    m_titleLabel->setText(tr("&Title"));
    describe(m_title, tr("Title"), tr("Title of the scenario, shown in reports"));
    m_payloadLabel->setText(tr("&Payload mass m_PL (kg)"));
    describe(m_payload, tr("Payload mass m_PL in kilograms"),
             tr("Payload mass m_PL in kg: what the last stage carries, (4.73)"));
    m_launchLabel->setText(tr("&Launch mass m_0 (kg)"));
    m_launch->setAccessibleName(tr("Launch mass m_0 in kilograms"));
    updateLaunchMass(true); // its tooltip and placeholder depend on the scenario
    m_gravityLabel->setText(tr("&Gravity"));
    describe(m_gravity, tr("Gravity model"),
             tr("Gravity model: none (ideal velocity only, as in Example 4.3), constant g = g_0 (the book's "
                "vertical "
                "ascent, 4.96), or inverse square g = g_0 (r_z / (r_z + h))²"));
    m_gravity->setItemText(0, tr("none"));
    m_gravity->setItemText(1, tr("constant g_0"));
    m_gravity->setItemText(2, tr("inverse square"));
    m_g0Label->setText(tr("&Standard gravity g_0 (m/s²)"));
    describe(m_g0, tr("Standard gravity g_0 in metres per second squared"),
             tr("Standard gravity g_0 in m/s², 9.80665 m/s² at sea level, (4.96)"));
    m_radiusLabel->setText(tr("Earth &radius r_z (m)"));
    describe(m_radius, tr("Earth radius r_z in metres"),
             tr("Earth radius r_z in m, used by inverse-square gravity and the round Earth, (4.57)"));
    m_roundEarth->setText(tr("Round &Earth: curvature in (4.56)"));
    describe(
        m_roundEarth, tr("Round Earth"),
        tr("Keeps the term V² cos γ / (r_z + h) in (4.56) and measures the downrange along the ground, so "
           "that a fast flight curves round the Earth; on by default with inverse-square gravity. It "
           "changes only a flight that is not vertical."));
    m_latitudeLabel->setText(tr("Launch site's &latitude φ (°)"));
    describe(m_latitude, tr("Latitude of the launch site in degrees"),
             tr("Latitude φ of the launch site in degrees, from −90 to 90 (empty: the equator). The Earth's "
                "rotation adds ω_E (r_z + h) cos φ eastward to the velocity of the orbit at burnout; with "
                "inverse-square gravity."));
    m_latitude->setPlaceholderText(QStringLiteral("0"));
    m_azimuthLabel->setText(tr("Launch a&zimuth A (°)"));
    describe(m_azimuth, tr("Launch azimuth in degrees from north"),
             tr("Azimuth A of the flight in degrees from north, clockwise, from 0 to 360 (empty: 90, due "
                "east): how much of the Earth's rotation lies in the flight's plane (sin A) and across it "
                "(cos A)."));
    m_azimuth->setPlaceholderText(QStringLiteral("90"));

    m_dimensionlessBox->setText(tr("&Dimensionless: λ, ε and I_sp only (Fig. 4-11)"));
    describe(m_dimensionlessBox, tr("Dimensionless mode"),
             tr("One stage given by its payload ratio λ, structural ratio ε and specific impulse I_sp, as in "
                "Fig. 4-11: V_f = I_sp ln((1 + λ) / (ε + λ)), (4.87)"));
    m_dimensionlessGroup->setTitle(tr("Dimensionless rocket"));
    m_lambdaLabel->setText(tr("Payload ratio &λ"));
    describe(m_lambda, tr("Payload ratio λ"), tr("Payload ratio λ = m_PL / (m_E + m_P), (4.78)"));
    m_epsilonLabel->setText(tr("Structural ratio &ε"));
    describe(m_epsilon, tr("Structural ratio ε"), tooltipForKey(QStringLiteral("structural_ratio")));
    m_ispLabel->setText(tr("Specific impulse &I_sp (m/s)"));
    describe(m_isp, tr("Specific impulse I_sp in metres per second"), tooltipForKey(QStringLiteral("isp")));

    m_stageGroup->setTitle(tr("Stages, from the first (lowest) up"));
    m_stageTable->setHorizontalHeaderLabels({tr("Mass given as"), tr("m_E or m_i (kg)"), tr("m_P (kg) or ε"),
                                             tr("Propulsion"), tr("I_sp or F"), tr("ṁ_P (kg/s)")});
    m_stageTable->setAccessibleName(tr("Stages"));
    const QString massFormTip =
        tr("How the stage's mass is given: empty and propellant mass (m_E, m_P), stage mass and "
           "structural "
           "ratio (m_i, ε = m_E / m_i, 4.82), or stage mass and propellant mass");
    const QString propulsionTip =
        tr("How the stage's propulsion is given: specific impulse I_sp in m/s (= W_ef, 4.66), in seconds "
           "(I_sp / g_0), or thrust F, which needs the mass flow (I_sp = F / ṁ_P, 4.65). With a nozzle "
           "exit area these are the sea-level figures; the “vac” ones are the vacuum figures, "
           "F = F_vac − p_a S_e. A switch between the two keeps the engine: F_vac = F_0 + p_0 S_e.");
    QStringList rowNames;
    for (int row = 0; row < int(m_rows.size()); ++row) {
        rowNames << QString::number(row + 1);
        const StageRow& r = m_rows[std::size_t(row)];
        auto* form = static_cast<CompactComboBox*>(r.massForm);
        form->setItemTexts(int(MassForm::EmptyAndPropellant), tr("empty + propellant"), tr("m_E, m_P"));
        form->setItemTexts(int(MassForm::StageMassAndRatio), tr("stage mass + ε"), tr("m_i, ε"));
        form->setItemTexts(int(MassForm::StageMassAndPropellant), tr("stage mass + propellant"),
                           tr("m_i, m_P"));
        describe(r.massForm, tr("Stage %1: how the mass is given").arg(row + 1), massFormTip);
        r.propulsion->setItemText(int(Propulsion::IspMetresPerSecond), tr("I_sp (m/s)"));
        r.propulsion->setItemText(int(Propulsion::IspSeconds), tr("I_sp (s)"));
        r.propulsion->setItemText(int(Propulsion::Thrust), tr("F (N)"));
        r.propulsion->setItemText(int(Propulsion::VacuumIspMetresPerSecond), tr("I_sp,vac (m/s)"));
        r.propulsion->setItemText(int(Propulsion::VacuumIspSeconds), tr("I_sp,vac (s)"));
        r.propulsion->setItemText(int(Propulsion::VacuumThrust), tr("F_vac (N)"));
        describe(r.propulsion, tr("Stage %1: how the propulsion is given").arg(row + 1), propulsionTip);
    }
    // A narrow column wraps its header (fitColumns): the tooltip has the whole text and what it means.
    auto describeHeaders = [this](QTableWidget* table, const std::vector<QStringList>& keysOrTips) {
        for (int c = 0; c < table->columnCount() && c < int(keysOrTips.size()); ++c)
            if (QTableWidgetItem* item = table->horizontalHeaderItem(c)) {
                QStringList tips;
                for (const QString& k : keysOrTips[std::size_t(c)])
                    tips << (stageMember(k) ? tooltipForKey(k) : k);
                item->setData(headerTextRole, item->text());
                item->setToolTip(item->text() + QStringLiteral("\n\n") + tips.join(u'\n'));
            }
    };
    describeHeaders(m_stageTable,
                    {{massFormTip},
                     {QStringLiteral("empty_mass"), QStringLiteral("stage_mass")},
                     {QStringLiteral("propellant_mass"), QStringLiteral("structural_ratio")},
                     {propulsionTip},
                     {QStringLiteral("isp"), QStringLiteral("isp_seconds"), QStringLiteral("thrust")},
                     {QStringLiteral("mass_flow")}});
    m_stageTable->setVerticalHeaderLabels(rowNames);
    m_add->setText(tr("&Add stage"));
    describe(m_add, tr("Add stage"), tr("Adds a stage on top, a copy of the highest one"));
    m_remove->setText(tr("Re&move stage"));
    describe(m_remove, tr("Remove stage"),
             tr("Removes the selected stage (the highest where none is selected)"));
    // The table lists the stages from the first (lowest) down: up the stack is down the table.
    m_up->setText(tr("Move do&wn the stack"));
    describe(
        m_up, tr("Move stage down the stack"),
        tr("Moves the selected stage one place lower, one row up in the table: it fires one stage earlier"));
    m_down->setText(tr("Move &up the stack"));
    describe(m_down, tr("Move stage up the stack"),
             tr("Moves the selected stage one place higher, one row down in the table: it fires one stage "
                "later"));

    m_airGroup->setTitle(tr("Air, drag and gravity turn (numerical flight)"));
    m_atmosphereLabel->setText(tr("A&tmosphere"));
    describe(
        m_atmosphere, tr("Atmosphere model"),
        tr("Atmosphere model: none (vacuum, as the closed forms assume) or the US Standard Atmosphere 1976 "
           "up to 1000 km, whose density, pressure and speed of sound give the drag (4.28), the altitude "
           "thrust (4.23) and the Mach number (4.30)"));
    m_atmosphere->setItemText(int(model::AtmosphereModel::None), tr("none (vacuum)"));
    m_atmosphere->setItemText(int(model::AtmosphereModel::Us1976), tr("US Standard Atmosphere 1976"));
    m_airNote->setText(
        tr("Without an atmosphere model the drag coefficients, reference areas and nozzle exit "
           "areas below have no effect."));
    m_pitchOverBox->setText(tr("Gravity &turn (pitch-over)"));
    describe(m_pitchOverBox, tr("Gravity turn"),
             tr("Gravity turn: vertical until the pitch-over time, then the flight-path angle γ is set and "
                "follows (4.56), with the thrust along the body at the angle of attack α to the velocity "
                "(α_F = α). Off: a vertical flight."));
    m_pitchTimeLabel->setText(tr("Pitch-over time t (s)"));
    describe(m_pitchTime, tr("Pitch-over time t in seconds"),
             tr("Pitch-over time t in s since lift-off: the flight is vertical until then"));
    m_pitchAngleLabel->setText(tr("Angle γ after the pitch-over (°)"));
    describe(m_pitchAngle, tr("Flight-path angle γ after the pitch-over in degrees"),
             tr("Flight-path angle γ in degrees set at the pitch-over, above 0 and at most 90 (90: the "
                "flight stays "
                "vertical), (4.56)"));
    m_pitchDurationLabel->setText(tr("Duration of the pitch-over (s)"));
    describe(m_pitchDuration, tr("Duration of the pitch-over in seconds, optional"),
             tr("Duration of the pitch-over in s, optional: γ is steered from 90° to the angle above at a "
                "constant rate over this time, the thrust tilted by the angle of attack (4.56) needs, and "
                "F (1 − cos α) is lost to steering. Empty: γ is set at once."));
    m_pitchDuration->setPlaceholderText(tr("at once"));
    m_angleOfAttackLabel->setText(tr("Angle of attack α (°)"));
    describe(m_angleOfAttack, tr("Angle of attack α after the pitch-over in degrees, optional"),
             tr("Angle of attack α in degrees, from −90 to 90, held from the pitch-over on between the body "
                "axis (and the thrust, α_F = α) and the velocity: F cos α in (4.55), F sin α and the lift L "
                "in (4.56), F (1 − cos α) lost to steering. Empty or 0: the thrust along the velocity."));
    m_angleOfAttack->setPlaceholderText(tr("0"));
    m_liftTableLabel->setText(
        tr("Lift of each stage: the analytic polar (4.35–4.39), the lift-curve slope and "
           "the hypersonic forms (4.45, 4.46); they act with the atmosphere and an angle "
           "of attack:"));
    {
        QStringList headers;
        for (const char* key : liftKeys())
            headers << headerForKey(QLatin1String(key));
        m_liftTable->setHorizontalHeaderLabels(headers);
    }
    m_liftTable->setAccessibleName(tr("Lift of the stages"));
    m_airTableLabel->setText(tr("Drag and nozzle of each stage, and its coast before ignition; the drag of "
                                "the stack is that of its lowest stage:"));
    m_airTable->setHorizontalHeaderLabels(
        {headerForKey(QStringLiteral("drag_coefficient")), headerForKey(QStringLiteral("reference_area")),
         headerForKey(QStringLiteral("nozzle_exit_area")), headerForKey(QStringLiteral("coast_before"))});
    m_airTable->setAccessibleName(tr("Drag, nozzle and coast of the stages"));
    QStringList airRowNames;
    for (int row = 0; row < int(m_rows.size()); ++row)
        airRowNames << QString::number(row + 1);
    m_airTable->setVerticalHeaderLabels(airRowNames);
    m_liftTable->setVerticalHeaderLabels(airRowNames);
    std::vector<QStringList> liftTips;
    for (const char* key : liftKeys())
        liftTips.push_back({QLatin1String(key)});
    describeHeaders(m_liftTable, liftTips);
    describeHeaders(m_airTable, {{QStringLiteral("drag_coefficient")},
                                 {QStringLiteral("reference_area")},
                                 {QStringLiteral("nozzle_exit_area")},
                                 {QStringLiteral("coast_before")}});
    for (QTableWidget* table : {m_stageTable, m_airTable, m_liftTable})
        fitColumns(table);
    placeStageButtons();

    m_derivedGroup->setTitle(tr("Derived from the input"));
    m_derivedTable->setAccessibleName(tr("Numbers derived from the input"));
    m_derivedTable->setToolTip(tr("Computed by the model from the input; read-only"));
    const std::pair<DerivedRow, QString> rows[] = {
        {LaunchMassRow, tr("launch mass m_0 (kg), (4.73)")},
        {BurnoutMassRow, tr("burnout mass m_f (kg)")},
        {PayloadMassRow, tr("payload m_PL (kg), (4.88)")},
        {MassRatioRow, tr("mass ratio μ = m_0 / m_f, (4.76)")},
        {PayloadRatioRow, tr("payload ratio λ, (4.78)")},
        {StructuralRatioRow, tr("structural ratio ε, (4.82)")},
        {EmptyFractionRow, tr("dimensionless empty mass m_E / m_0, (4.75)")},
        {PropellantFractionRow, tr("dimensionless propellant mass m_P / m_0")},
        {PayloadFractionRow, tr("dimensionless payload m_PL / m_0")},
        {ExistenceRow, tr("existence check: their sum is 1, (4.74)")},
        {IspRow, tr("specific impulse I_sp (m/s)")},
        {IspSecondsRow, tr("specific impulse I_sp (s)")},
        {ThrustRow, tr("thrust F (N), (4.65)")},
        {BurnTimeRow, tr("burn time t_f (s), (4.99)")},
        {ThrustToWeightRow, tr("thrust-to-weight F / (m_0 g_0)")},
        {IdealVelocityRow, tr("ideal velocity ΔV (m/s), (4.8, 4.13)")},
        {BurnoutVelocityRow, tr("burnout velocity V_f (m/s)")},
        {BurnoutAltitudeRow, tr("burnout altitude h_f (m)")},
        {ApogeeRow, tr("apogee h_max (m), (4.110)")},
        {ApogeeTimeRow, tr("time of apogee t_max (s)")},
    };
    QStringList derivedNames;
    for (const auto& [row, name] : rows)
        derivedNames << derivedRowName(m_derivedTable, name);
    m_derivedTable->setVerticalHeaderLabels(derivedNames);
    m_derivedTable->setProperty("ascentSized", QVariant()); // the rows fitted to the names again

    for (int row = 0; row < int(m_rows.size()); ++row)
        updateRow(row, true);
}

void ScenarioEditor::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        const bool wasUpdating = m_updating;
        m_updating = true;
        refresh(true); // numbers in the new language's format
        m_updating = wasUpdating;
        updateDerived();
        updateMessages();
    } else if ((event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange) &&
               m_derivedTable) {
        // Every table's rows and columns fitted again, in the new font.
        m_derivedTable->setProperty("ascentSized", QVariant());
        updateDerived();
        for (QTableWidget* table : {m_stageTable, m_airTable, m_liftTable})
            fitColumns(table);
    }
    QWidget::changeEvent(event);
}

const std::array<const char*, 5>& ScenarioEditor::liftKeys()
{
    static const std::array<const char*, liftColumns> keys{"induced_drag_factor", "optimal_lift_coefficient",
                                                           "lift_curve_slope", "hypersonic_lift_constant",
                                                           "hypersonic_drag_constant"};
    return keys;
}

bool ScenarioEditor::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::Resize && watched == m_scroll->viewport()) {
        placeStageButtons();
        return false;
    }
    if (event->type() == QEvent::Resize &&
        (watched == m_stageTable || watched == m_airTable || watched == m_liftTable)) {
        auto* table = static_cast<QTableWidget*>(watched);
        // The new width is the table's already; its viewport follows when the table handles the event.
        fitColumns(table);
        return false;
    }
    if (event->type() == QEvent::FocusOut)
        if (auto* edit = qobject_cast<QLineEdit*>(watched))
            edit->setCursorPosition(0); // left, a number too long for its cell shows its leading digits
    if (event->type() == QEvent::FocusIn) {
        // The cell whose widget has the focus becomes current, and its row the selected stage.
        const QVariant row = watched->property(rowProperty);
        const QVariant column = watched->property(columnProperty);
        if (row.isValid() && column.isValid() && row.toInt() < m_stageTable->rowCount())
            m_stageTable->setCurrentCell(row.toInt(), column.toInt());
        const QVariant air = watched->property(airColumnProperty);
        if (row.isValid() && air.isValid() && row.toInt() < m_airTable->rowCount())
            m_airTable->setCurrentCell(row.toInt(), air.toInt());
        const QVariant lift = watched->property(liftColumnProperty);
        if (row.isValid() && lift.isValid() && row.toInt() < m_liftTable->rowCount())
            m_liftTable->setCurrentCell(row.toInt(), lift.toInt());
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace ascent::ui
