// ScenarioEditor: the fields shown from the document's scenario, and the derived numbers and messages of
// its solution.
#include <ascent/widgets/scenario_editor.hpp>

#include "editor_support.hpp"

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
#include <QScopedValueRollback>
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
// From the document to the widgets

void ScenarioEditor::setFieldText(QLineEdit* edit, const std::optional<double>& value, bool force,
                                  int significant)
{
    // A text that already says the value stays as typed: no jump of the cursor, no rewriting of "0,50".
    double typed = 0.0;
    const bool parses = parseNumber(edit->text(), typed);
    if (!force && m_keepUnparsed && m_parseErrors.contains(edit))
        return;
    if (!force) {
        if (!value && edit->text().trimmed().isEmpty())
            return;
        if (value && parses &&
            (typed == *value ||
             (significant > 0 && rounded(typed, significant) == rounded(*value, significant))))
            return;
    }
    const QString text = value ? inputText(*value, significant) : QString();
    if (edit->text() != text) {
        edit->setText(text);
        // A cell too narrow for the number shows its leading digits, not its last ones ("205.087" read
        // for 143205.087): the cursor at the start where nobody is typing.
        if (!edit->hasFocus())
            edit->setCursorPosition(0);
    }
    m_parseErrors.remove(edit);
}

QString ScenarioEditor::notANumber(const QWidget* widget, const QString& field)
{
    const auto* edit = qobject_cast<const QLineEdit*>(widget);
    return Messages::notANumber(field, edit ? edit->text() : QString());
}

QStringList ScenarioEditor::unparsedFields() const
{
    QStringList messages;
    for (auto it = m_parseErrors.constBegin(); it != m_parseErrors.constEnd(); ++it)
        messages << notANumber(it.key(), it.value());
    messages.sort(); // QHash's order is no order
    return messages;
}

bool ScenarioEditor::launchMassDefinesScenario(const Scenario& s)
{
    // What the model accepts (Rule::LaunchMassNeedsSingleStage): one stage given by ε alone, whose stage
    // mass the launch mass then gives.
    if (s.stages.size() != 1)
        return false;
    const StageInput& in = s.stages[0];
    return in.structuralRatio && !in.stageMass && !in.emptyMass && !in.propellantMass;
}

void ScenarioEditor::updateLaunchMass(bool force)
{
    const Scenario& s = m_document->scenario();
    const bool typed = launchMassDefinesScenario(s) || s.launchMass;
    m_launch->setReadOnly(!typed);
    if (typed) {
        setFieldText(m_launch, s.launchMass, force);
        m_launch->setPlaceholderText(tr("optional"));
        m_baseToolTips[m_launch] =
            tr("Launch mass m_0 = m_E + m_P + m_PL in kg, (4.73). It defines the stage "
               "here: a single stage given by its structural ratio ε.");
    } else {
        // Derived from the stages and the payload, (4.74): shown, not typed; none while the input has an
        // error (the last valid one may be of other masses).
        const QString derived =
            m_document->solution().ok() ? inputText(m_document->solution().launchMass, 10) : QString();
        if (m_launch->text() != derived)
            m_launch->setText(derived);
        m_launch->setPlaceholderText(QString());
        m_baseToolTips[m_launch] = tr(
            "Launch mass m_0 = m_PL + Σ m_i in kg, (4.74), from the stages and the payload. It can be "
            "typed only for a single stage given by its structural ratio ε; change the masses of the stages "
            "instead.");
    }
    if (!isMarkedInvalid(m_launch))
        m_launch->setToolTip(m_baseToolTips.value(m_launch));
}

bool ScenarioEditor::fitsDimensionless(const Scenario& s) const
{
    if (s.stages.size() != 1 || s.launchMass || s.gravity != model::GravityModel::None)
        return false;
    const StageInput& in = s.stages[0];
    if (!in.stageMass || !in.structuralRatio || !in.isp || in.emptyMass || in.propellantMass ||
        in.ispSeconds || in.thrust || in.massFlow)
        return false;
    return std::abs(s.payloadMass + *in.stageMass - dimensionlessLaunchMass) <=
           1e-9 * dimensionlessLaunchMass;
}

void ScenarioEditor::refresh(bool force)
{
    const Scenario& s = m_document->scenario();
    const QScopedValueRollback keep(m_keepUnparsed, m_document->isApplyingNewEdit());
    m_updating = true;
    if (m_dimensionless && !fitsDimensionless(s)) {
        // Undo past the switch, or a file opened: the scenario is no longer the dimensionless one.
        m_dimensionless = false;
        m_beforeDimensionless.reset();
        m_enteredDimensionless.reset();
        m_dimensionlessBox->setChecked(false);
        Q_EMIT dimensionlessChanged(false);
    }
    m_dimensionlessBox->setChecked(m_dimensionless);
    m_dimensionlessGroup->setVisible(m_dimensionless);
    m_vehicleGroup->setVisible(!m_dimensionless);
    m_stageGroup->setVisible(!m_dimensionless);
    m_airGroup->setVisible(!m_dimensionless);

    // A textbook example's stored title shows in the language of the window; typed, it is the person's.
    if (const QString title = Report::scenarioTitle(s); force || m_title->text() != title) {
        m_title->setText(title);
        // A long title from a file reads from its beginning (setText leaves its end in view).
        if (!m_title->hasFocus())
            m_title->setCursorPosition(0);
    }
    setFieldText(m_payload, s.payloadMass, force);
    updateLaunchMass(force);
    setFieldText(m_g0, s.g0, force);
    setFieldText(m_radius, s.earthRadius, force);
    setBlockedIndex(m_gravity, int(s.gravity));
    m_radius->setEnabled(s.roundEarth() || s.gravity == model::GravityModel::InverseSquare);
    {
        const QSignalBlocker blocker(m_roundEarth);
        m_roundEarth->setChecked(s.roundEarth());
    }
    setFieldText(m_latitude, s.launchSite ? std::optional(s.launchSite->latitudeDeg) : std::nullopt, force);
    setFieldText(m_azimuth, s.launchSite ? std::optional(s.launchSite->azimuthDeg) : std::nullopt, force);
    // The site matters only to the orbit, which inverse-square gravity has.
    const bool orbit = s.gravity == model::GravityModel::InverseSquare;
    m_latitude->setEnabled(orbit);
    m_azimuth->setEnabled(orbit);
    m_g0->setEnabled(s.gravity != model::GravityModel::None);

    setBlockedIndex(m_atmosphere, int(s.atmosphere));
    m_airNote->setVisible(s.atmosphere == model::AtmosphereModel::None);
    {
        const QSignalBlocker blocker(m_pitchOverBox);
        m_pitchOverBox->setChecked(s.pitchOver.has_value());
    }
    if (s.pitchOver) {
        m_lastPitchOver = *s.pitchOver;
        m_lastAngleOfAttack = s.angleOfAttackDeg;
    }
    // Switched off, the fields keep showing the turn that switching on would bring back.
    setFieldText(m_pitchTime, m_lastPitchOver.time, force || !s.pitchOver);
    setFieldText(m_pitchAngle, m_lastPitchOver.flightPathAngleDeg, force || !s.pitchOver);
    setFieldText(m_pitchDuration, m_lastPitchOver.duration, force || !s.pitchOver);
    setFieldText(m_angleOfAttack, m_lastAngleOfAttack, force || !s.pitchOver);
    for (QLineEdit* edit : {m_pitchTime, m_pitchAngle, m_pitchDuration, m_angleOfAttack})
        edit->setEnabled(s.pitchOver.has_value());
    if (!s.pitchOver) {
        setParseError(m_pitchTime, QStringLiteral("pitch_over.time"), false);
        setParseError(m_pitchAngle, QStringLiteral("pitch_over.flight_path_angle_deg"), false);
        setParseError(m_pitchDuration, QStringLiteral("pitch_over.duration"), false);
        setParseError(m_angleOfAttack, QStringLiteral("angle_of_attack_deg"), false);
    }

    if (m_dimensionless) {
        const StageInput& in = s.stages[0];
        const std::optional<double> payloadRatio =
            *in.stageMass != 0.0 ? std::optional<double>(s.payloadMass / *in.stageMass) : std::nullopt;
        setFieldText(m_lambda, payloadRatio, force, 12);
        setFieldText(m_epsilon, in.structuralRatio, force);
        setFieldText(m_isp, in.isp, force);
    }

    ensureRowCount(int(s.stages.size()));
    for (int row = 0; row < int(m_rows.size()); ++row)
        updateRow(row, force);
    m_remove->setEnabled(s.stages.size() > 1); // never the last stage
    const int selected = selectedStage();
    m_up->setEnabled(selected > 0);
    m_down->setEnabled(selected >= 0 && selected + 1 < int(s.stages.size()));
    m_add->setEnabled(int(s.stages.size()) < model::maxStages);
    // Their rows are as tall whatever the numbers: fitted when there are others (headers wrapped anew are
    // fitted by fitColumns).
    if (force || m_stageRowsFitted != int(m_rows.size())) {
        fitHeight(m_stageTable);
        fitHeight(m_airTable);
        fitHeight(m_liftTable);
        m_stageRowsFitted = int(m_rows.size());
    }
    m_updating = false;
}

void ScenarioEditor::updateRow(int row, bool force)
{
    StageRow& r = m_rows[std::size_t(row)];
    const StageInput& in = m_document->scenario().stages[std::size_t(row)];
    const MassForm form = massFormOf(in, r.form);
    const Propulsion propulsion = propulsionOf(in, r.propulsionKind);
    const bool changed = force || int(form) != r.shownForm || int(propulsion) != r.shownPropulsion;
    r.form = form;
    r.propulsionKind = propulsion;
    r.shownForm = int(form);
    r.shownPropulsion = int(propulsion);
    setBlockedIndex(r.massForm, int(form));
    setBlockedIndex(r.propulsion, int(propulsion));
    const auto keys = massKeys(form);
    setFieldText(r.firstMass, in.*stageMember(QLatin1String(keys.first)), changed);
    setFieldText(r.secondMass, in.*stageMember(QLatin1String(keys.second)), changed);
    setFieldText(r.propulsionValue, in.*stageMember(QLatin1String(propulsionKey(propulsion))), changed);
    setFieldText(r.massFlow, in.massFlow, force);
    setFieldText(r.referenceArea, in.referenceArea, force);
    setFieldText(r.nozzleExitArea, in.nozzleExitArea, force);
    setFieldText(r.coastBefore, in.coastBefore, force);
    // The first stage ignites on the pad; a coast typed there before stays visible, and refused, until
    // cleared.
    r.coastBefore->setEnabled(row > 0 || in.coastBefore.value_or(0.0) != 0.0);
    for (std::size_t c = 0; c < r.lift.size(); ++c)
        setFieldText(r.lift[c], in.*stageMember(QLatin1String(liftKeys()[c])), force);
    // A C_D(M) table comes from the file and stays as it is: the cell says so and cannot be edited.
    const bool table = !in.dragTable.empty();
    if (table) {
        const QString text = tr("table (%n row(s))", nullptr, int(in.dragTable.size()));
        if (r.dragCoefficient->text() != text)
            r.dragCoefficient->setText(text);
        m_parseErrors.remove(r.dragCoefficient);
    } else {
        setFieldText(r.dragCoefficient, in.dragCoefficient, force || r.shownDragTable);
    }
    r.dragCoefficient->setReadOnly(table);
    if (force || table != r.shownDragTable) {
        const QString tip = table
                                ? tooltipForKey(QStringLiteral("drag_coefficient")) + QStringLiteral("\n\n") +
                                      tr("This stage's C_D is a table over the Mach number from the scenario "
                                         "file; it is kept as it is and edited in the file.")
                                : tooltipForKey(QStringLiteral("drag_coefficient"));
        m_baseToolTips[r.dragCoefficient] = tip;
        r.dragCoefficient->setToolTip(tip);
        r.shownDragTable = table;
    }
    if (force) {
        const std::pair<QLineEdit*, const char*> air[] = {{r.dragCoefficient, "drag_coefficient"},
                                                          {r.referenceArea, "reference_area"},
                                                          {r.nozzleExitArea, "nozzle_exit_area"},
                                                          {r.coastBefore, "coast_before"}};
        for (const auto& [edit, key] : air) {
            const QString k = QLatin1String(key);
            if (edit != r.dragCoefficient) {
                m_baseToolTips[edit] = tooltipForKey(k);
                edit->setToolTip(tooltipForKey(k));
            }
            edit->setAccessibleName(accessibleNameForKey(k, row + 1));
            edit->setPlaceholderText(tr("none"));
        }
        for (std::size_t c = 0; c < r.lift.size(); ++c) {
            const QString k = QLatin1String(liftKeys()[c]);
            m_baseToolTips[r.lift[c]] = tooltipForKey(k);
            r.lift[c]->setToolTip(tooltipForKey(k));
            r.lift[c]->setAccessibleName(accessibleNameForKey(k, row + 1));
            r.lift[c]->setPlaceholderText(tr("none"));
        }
    }
    if (changed) {
        const QString keyList[] = {QLatin1String(keys.first), QLatin1String(keys.second),
                                   QLatin1String(propulsionKey(propulsion)), QStringLiteral("mass_flow")};
        QLineEdit* editList[] = {r.firstMass, r.secondMass, r.propulsionValue, r.massFlow};
        for (int k = 0; k < 4; ++k) {
            m_baseToolTips[editList[k]] = tooltipForKey(keyList[k]);
            editList[k]->setToolTip(tooltipForKey(keyList[k]));
            editList[k]->setAccessibleName(accessibleNameForKey(keyList[k], row + 1));
            // Short enough for the narrowest cell: the quantity's symbol, or a dash where it may stay empty
            // (the tooltip says so).
            editList[k]->setPlaceholderText(
                k == 3 ? QStringLiteral("–") : headerForKey(keyList[k]).section(QStringLiteral(" ("), 0, 0));
        }
    }
}

// ---------------------------------------------------------------------------------------------------------
// Derived numbers and messages

void ScenarioEditor::updateDerived()
{
    const model::Solution& current = m_document->solution();
    const bool stale = !current.ok();
    const model::Solution* shown =
        stale ? (m_document->hasValidSolution() ? &m_document->lastValidSolution() : nullptr) : &current;
    m_staleLabel->setVisible(stale);
    m_staleLabel->setText(shown ? tr("The input has errors: these numbers belong to the last valid input.")
                                : tr("The input has errors: nothing to show yet."));
    // The apogee is the primary model's: the energy method (4.110) of the closed form, or the numerical
    // flight's, integrated from (4.55, 4.56); the row says which.
    const bool numerical = shown && shown->primaryModel == model::FlightModel::Numerical;
    if (QTableWidgetItem* apogee = m_derivedTable->verticalHeaderItem(ApogeeRow)) {
        const QString name =
            derivedRowName(m_derivedTable, numerical ? tr("apogee h_max (m), numerical flight (4.55, 4.56)")
                                                     : tr("apogee h_max (m), (4.110)"));
        if (apogee->text() != name) {
            apogee->setText(name);
            m_derivedTable->setProperty("ascentSized", QVariant()); // its row may take another line
        }
    }
    const int columns = 1 + (shown ? int(shown->stages.size()) : 0);
    m_derivedTable->setColumnCount(columns);
    QStringList headers{tr("Vehicle")};
    for (int i = 1; i < columns; ++i)
        headers << tr("Stage %1").arg(i);
    m_derivedTable->setHorizontalHeaderLabels(headers);

    // The texts are collected first and written only where they changed, then the table is sized once.
    std::vector<QString> texts(std::size_t(derivedRows * columns));
    auto put = [&](int row, int column, const std::optional<double>& value, int decimals) {
        texts[std::size_t(row * columns + column)] = value ? formatNumber(*value, decimals) : QString();
    };
    // A new cell, another font or new row names change the table's shape: its rows are fitted again. New
    // numbers change at most the widths of the columns: sized again where a column's widest number is
    // another width (fitting the rows measured every row name and cell, 0.3 ms of each edit).
    bool reshaped =
        m_derivedTable->property("ascentSized").isNull() || m_derivedWidths.size() != std::size_t(columns);
    auto apply = [&] {
        const QBrush brush = stale ? palette().brush(QPalette::Disabled, QPalette::Text)
                                   : palette().brush(QPalette::Active, QPalette::Text);
        for (int row = 0; row < derivedRows; ++row)
            for (int column = 0; column < columns; ++column) {
                auto* item = m_derivedTable->item(row, column);
                if (!item) {
                    item = new QTableWidgetItem;
                    item->setFlags(Qt::ItemIsEnabled);
                    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
                    m_derivedTable->setItem(row, column, item);
                    reshaped = true;
                }
                const QString& text = texts[std::size_t(row * columns + column)];
                if (item->text() != text)
                    item->setText(text);
                if (item->font().italic() != stale) {
                    QFont font = item->font();
                    font.setItalic(stale);
                    item->setFont(font);
                    item->setForeground(brush);
                    reshaped = true;
                }
            }
        QFont font = m_derivedTable->font();
        font.setItalic(stale);
        const QFontMetricsF metrics(font);
        std::vector<double> widths(std::size_t(columns), 0.0);
        for (int row = 0; row < derivedRows; ++row)
            for (int column = 0; column < columns; ++column) {
                double& widest = widths[std::size_t(column)];
                widest =
                    std::max(widest, metrics.horizontalAdvance(texts[std::size_t(row * columns + column)]));
            }
        if (reshaped || widths != m_derivedWidths)
            m_derivedTable->resizeColumnsToContents();
        m_derivedWidths = std::move(widths);
        if (reshaped) {
            m_derivedTable->setProperty("ascentSized", true);
            fitHeight(m_derivedTable);
        }
    };
    if (!shown) {
        apply();
        return;
    }
    const model::Solution& s = *shown;
    put(LaunchMassRow, 0, s.launchMass, 1);
    put(BurnoutMassRow, 0, s.finalMass, 1);
    put(PayloadMassRow, 0, s.vehicle.payloadMass, 1);
    put(BurnTimeRow, 0, s.burnoutTime, 3);
    put(IdealVelocityRow, 0, s.idealVelocity, 2);
    put(BurnoutVelocityRow, 0, s.burnoutVelocity, 2);
    put(BurnoutAltitudeRow, 0, s.burnoutAltitude, 1);
    put(ApogeeRow, 0, s.apogeeAltitude, 1);
    put(ApogeeTimeRow, 0, s.apogeeTime, 2);
    for (int i = 0; i < int(s.stages.size()); ++i) {
        const model::StageResult& r = s.stages[std::size_t(i)];
        const int c = i + 1;
        put(LaunchMassRow, c, r.ratios.launchMass, 1);
        put(BurnoutMassRow, c, r.ratios.burnoutMass, 1);
        put(PayloadMassRow, c, r.budget.payloadMass, 1);
        put(MassRatioRow, c, r.ratios.massRatio, 5);
        put(PayloadRatioRow, c, r.ratios.payloadRatio, 5);
        put(StructuralRatioRow, c, r.ratios.structuralRatio, 5);
        put(EmptyFractionRow, c, r.ratios.emptyFraction, 5);
        put(PropellantFractionRow, c, r.ratios.propellantFraction, 5);
        put(PayloadFractionRow, c, r.ratios.payloadFraction, 5);
        // The check of (4.74) is shown, not relied on: the three fractions the model gives, added up.
        put(ExistenceRow, c, r.ratios.emptyFraction + r.ratios.propellantFraction + r.ratios.payloadFraction,
            6);
        put(IspRow, c, r.isp, 1);
        put(IspSecondsRow, c, r.isp / model::standardGravity, 2);
        put(ThrustRow, c, r.thrust, 0);
        put(BurnTimeRow, c, r.burnTime, 3);
        put(ThrustToWeightRow, c, r.thrustToWeight, 3);
        put(IdealVelocityRow, c, r.idealVelocity, 2);
        put(BurnoutVelocityRow, c, r.burnoutVelocity, 2);
        put(BurnoutAltitudeRow, c, r.burnoutAltitude, 1);
    }
    apply();
}

void ScenarioEditor::markInvalid(QWidget* widget, const QString& message)
{
    if (!widget)
        return;
    if (!widget->property(invalidProperty).toBool()) {
        widget->setProperty(invalidProperty, true);
        const char* type = qobject_cast<QComboBox*>(widget)   ? "QComboBox"
                           : qobject_cast<QCheckBox*>(widget) ? "QCheckBox"
                                                              : "QLineEdit";
        widget->setStyleSheet(
            QStringLiteral("%1 { border: 2px solid #c62828; background-color: #fdecea; color: #000000; }")
                .arg(QLatin1String(type)));
        m_marked.emplace_back(widget);
    }
    const QString base = m_baseToolTips.value(widget, widget->toolTip());
    widget->setToolTip(base.isEmpty() ? message : base + QStringLiteral("\n\n") + message);
    widget->setAccessibleDescription(message);
}

void ScenarioEditor::updateMessages()
{
    for (const QPointer<QWidget>& w : m_marked) {
        if (!w)
            continue;
        w->setProperty(invalidProperty, false);
        w->setStyleSheet(QString());
        w->setToolTip(m_baseToolTips.value(w.data()));
        w->setAccessibleDescription(QString());
    }
    m_marked.clear();

    // Every problem in plain words, next to its field (its tooltip, and read out as its description) and in
    // the list under the form, where a click on a problem moves the focus to its field.
    QStringList lines, links;
    const auto add = [&](const QString& field, QWidget* widget, const QString& message) {
        lines << message;
        links << (widget ? QStringLiteral("<a href=\"%1\">%2</a>").arg(field, message.toHtmlEscaped())
                         : message.toHtmlEscaped());
        markInvalid(widget, message);
    };
    for (auto it = m_parseErrors.constBegin(); it != m_parseErrors.constEnd(); ++it)
        add(it.value(), it.key(), notANumber(it.key(), it.value()));
    const model::Solution& s = m_document->solution();
    for (const model::Issue& issue : s.errors) {
        const QString field = QString::fromStdString(issue.field);
        add(field, fieldWidget(field), Messages::explain(issue));
    }
    QStringList warnings;
    for (const model::Issue& issue : s.warnings)
        warnings << Messages::explain(issue);
    m_messagesPlain = (lines + warnings).join(QLatin1Char('\n'));
    QStringList shown = links;
    for (const QString& w : warnings)
        shown << w.toHtmlEscaped();
    m_messages->setText(shown.join(QStringLiteral("<br/>")));
    m_messages->setVisible(!lines.isEmpty() || !warnings.isEmpty());
    m_messages->setAccessibleName(tr("Messages about the input"));
    // The first problem, else the first warning (a vacuum figure without S_e, a pitch-over never flown): in
    // the status bar, where it is seen without scrolling to the list under the form.
    Q_EMIT statusMessage(!lines.isEmpty()      ? lines.front()
                         : !warnings.isEmpty() ? warnings.front()
                                               : QString());
}

QString ScenarioEditor::messageText() const
{
    return m_messagesPlain;
}

void ScenarioEditor::focusField(const QString& field)
{
    if (QWidget* w = fieldWidget(field)) {
        w->setFocus(Qt::OtherFocusReason);
        if (auto* edit = qobject_cast<QLineEdit*>(w))
            edit->selectAll();
        if (m_scroll)
            m_scroll->ensureWidgetVisible(w);
    }
}

bool ScenarioEditor::isMarkedInvalid(const QWidget* widget)
{
    return widget && widget->property(invalidProperty).toBool();
}

QComboBox* ScenarioEditor::massFormBox(int stage) const
{
    return stage >= 0 && stage < int(m_rows.size()) ? m_rows[std::size_t(stage)].massForm : nullptr;
}

QComboBox* ScenarioEditor::propulsionBox(int stage) const
{
    return stage >= 0 && stage < int(m_rows.size()) ? m_rows[std::size_t(stage)].propulsion : nullptr;
}

QWidget* ScenarioEditor::fieldWidget(const QString& field) const
{
    if (m_dimensionless) {
        if (field == u"payload_ratio" || field == u"payload_mass" || field == u"launch_mass" ||
            field == u"stages[0].stage_mass")
            return m_lambda;
        if (field == u"stages[0].structural_ratio")
            return m_epsilon;
        if (field == u"stages[0].isp")
            return m_isp;
        return nullptr;
    }
    if (field == u"title")
        return m_title;
    if (field == u"payload_mass")
        return m_payload;
    if (field == u"launch_mass")
        return m_launch;
    if (field == u"gravity")
        return m_gravity;
    if (field == u"g0")
        return m_g0;
    if (field == u"earth_radius")
        return m_radius;
    if (field == u"earth_curvature")
        return m_roundEarth;
    if (field == u"launch_site.latitude_deg" || field == u"launch_site")
        return m_latitude;
    if (field == u"launch_site.azimuth_deg")
        return m_azimuth;
    if (field == u"atmosphere")
        return m_atmosphere;
    if (field == u"pitch_over")
        return m_pitchOverBox;
    if (field == u"pitch_over.time")
        return m_pitchTime;
    if (field == u"pitch_over.flight_path_angle_deg")
        return m_pitchAngle;
    if (field == u"pitch_over.duration")
        return m_pitchDuration;
    if (field == u"angle_of_attack_deg")
        return m_angleOfAttack;
    static const QRegularExpression stagePath(QStringLiteral(R"(^stages\[(\d+)\](?:\.([a-z_0-9]+))?)"));
    const auto m = stagePath.match(field);
    if (!m.hasMatch())
        return nullptr;
    const int row = m.captured(1).toInt();
    if (row >= int(m_rows.size()))
        return nullptr;
    const StageRow& r = m_rows[std::size_t(row)];
    const QString key = m.captured(2);
    const auto keys = massKeys(r.form);
    if (key == QLatin1String(keys.first))
        return r.firstMass;
    if (key == QLatin1String(keys.second))
        return r.secondMass;
    if (key == QLatin1String(propulsionKey(r.propulsionKind)))
        return r.propulsionValue;
    if (key == u"mass_flow")
        return r.massFlow;
    if (key == u"drag_coefficient") // the number, or a row of the table: "drag_coefficient[2][1]"
        return r.dragCoefficient;
    if (key == u"reference_area")
        return r.referenceArea;
    if (key == u"nozzle_exit_area")
        return r.nozzleExitArea;
    if (key == u"coast_before")
        return r.coastBefore;
    for (std::size_t c = 0; c < r.lift.size(); ++c)
        if (key == QLatin1String(liftKeys()[c]))
            return r.lift[c];
    if (isPropulsionKey(key))
        return r.propulsion;
    if (key.isEmpty() || isMassKey(key))
        return r.massForm;
    return nullptr;
}

QLineEdit* ScenarioEditor::fieldEdit(const QString& field) const
{
    return qobject_cast<QLineEdit*>(fieldWidget(field));
}

} // namespace ascent::ui
