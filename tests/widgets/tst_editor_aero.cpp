// The editor's inputs for the numerical flight driven as a person would: the atmosphere combo, the drag
// coefficient, reference area and nozzle exit area of each stage, the gravity turn; what the document holds,
// what is marked, and what the charts and the derived numbers then show.
#include "editor_test_support.hpp"
#include "tolerance.hpp"

#include <ascent/charts/aerodynamics_chart.hpp>
#include <ascent/charts/flight_conditions_chart.hpp>
#include <ascent/charts/trajectory_chart.hpp>
#include <ascent/charts/velocity_altitude_chart.hpp>
#include <ascent/document/language.hpp>
#include <ascent/document/number_format.hpp>
#include <ascent/document/scenario_document.hpp>
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>
#include <ascent/widgets/scenario_editor.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QLineEdit>
#include <QTableWidget>
#include <QUndoStack>
#include <QtTest>

#include <memory>

using namespace ascent;
using ascent::test::derived;
using ascent::ui::ScenarioDocument;
using ascent::ui::ScenarioEditor;

namespace {

void typeInto(QLineEdit* edit, const QString& text)
{
    QVERIFY(edit);
    edit->setFocus();
    edit->selectAll();
    if (text.isEmpty())
        QTest::keyClick(edit, Qt::Key_Backspace); // emptied, as a person empties a field
    else
        QTest::keyClicks(edit, text);
    QMetaObject::invokeMethod(edit, "editingFinished"); // leaving the field ends the undo step
}

} // namespace

class TestEditorAero : public QObject {
    Q_OBJECT
    std::unique_ptr<ScenarioDocument> doc;
    std::unique_ptr<ScenarioEditor> editor;
    std::unique_ptr<ui::TrajectoryChart> chart;

    void open(const QString& example)
    {
        doc = std::make_unique<ScenarioDocument>();
        if (example.endsWith(u".json"))
            QVERIFY(doc->open(QStringLiteral(ASCENT_SOURCE_DIR "/examples/") + example));
        else
            QVERIFY(doc->openExample(example));
        editor = std::make_unique<ScenarioEditor>(doc.get());
        editor->resize(720, 1200);
        editor->show();
        QVERIFY(QTest::qWaitForWindowExposed(editor.get()));
        // A chart bound to the document as the window binds it.
        chart = std::make_unique<ui::TrajectoryChart>();
        chart->setSolution(doc->solution());
        connect(doc.get(), &ScenarioDocument::solutionChanged, chart.get(),
                [this](const model::Solution& s) { chart->setSolution(s); });
    }

    double shownApogee() const { return chart->apogeeMarker()->points().value(0).y() * 1000.0; }

private Q_SLOTS:
    void initTestCase() { ui::Language::apply(QStringLiteral("en")); } // English plurals
    void init() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }
    void cleanup()
    {
        chart.reset();
        editor.reset();
        doc.reset();
        QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    }

    void typedDragLowersTheApogee()
    {
        open(QStringLiteral("4.1"));
        QComboBox* air = editor->atmosphereBox();
        QCOMPARE(editor->fieldWidget(QStringLiteral("atmosphere")), air);
        QCOMPARE(air->currentIndex(), int(model::AtmosphereModel::None));
        air->setCurrentIndex(int(model::AtmosphereModel::Us1976));
        QCOMPARE(doc->scenario().atmosphere, model::AtmosphereModel::Us1976);
        typeInto(editor->fieldEdit(QStringLiteral("stages[0].reference_area")), QStringLiteral("0.2"));
        QCOMPARE(doc->scenario().stages[0].referenceArea, std::optional<double>(0.2));
        // Air and an area, but no drag coefficient yet: the vacuum apogee of Example 4.1.
        const double vacuum = *doc->solution().apogeeAltitude;
        ASCENT_COMPARE_NEAR(vacuum, *doc->solution().closedForm->apogeeAltitude, 1e-9);
        ASCENT_COMPARE_NEAR(shownApogee(), vacuum, 1e-9);
        const int steps = doc->undoStack()->count();

        QLineEdit* cd = editor->fieldEdit(QStringLiteral("stages[0].drag_coefficient"));
        QVERIFY(cd && !cd->isReadOnly());
        typeInto(cd, QStringLiteral("0.35"));
        QCOMPARE(doc->scenario().stages[0].dragCoefficient, std::optional<double>(0.35));
        QCOMPARE(doc->undoStack()->count(), steps + 1); // four keystrokes, one undo step
        const model::Solution& s = doc->solution();
        QCOMPARE(s.primaryModel, model::FlightModel::Numerical);
        QVERIFY(s.features.drag);
        const double withDrag = s.numerical->apogee->altitude;
        QVERIFY2(withDrag < vacuum - 5000.0, qPrintable(QString::number(withDrag)));
        // What the person sees: the chart's apogee and the derived number.
        ASCENT_COMPARE_NEAR(shownApogee(), withDrag, 1e-12);
        QCOMPARE(derived(*editor, QStringLiteral("apogee"), 0), ui::formatNumber(withDrag, 1));
        // Against the model fed the same scenario directly.
        model::Scenario expected = model::textbookExample("4.1")->scenario;
        expected.atmosphere = model::AtmosphereModel::Us1976;
        expected.stages[0].referenceArea = 0.2;
        expected.stages[0].dragCoefficient = 0.35;
        QCOMPARE(doc->scenario(), expected);
        ASCENT_COMPARE_NEAR(model::solve(expected).numerical->apogee->altitude, withDrag, 1e-12);

        doc->undoStack()->undo();
        QVERIFY(!doc->scenario().stages[0].dragCoefficient);
        QVERIFY(cd->text().isEmpty());
        ASCENT_COMPARE_NEAR(shownApogee(), vacuum, 1e-9);
    }

    void invalidReferenceAreaIsMarked()
    {
        open(QStringLiteral("4.1"));
        editor->atmosphereBox()->setCurrentIndex(int(model::AtmosphereModel::Us1976));
        QLineEdit* area = editor->fieldEdit(QStringLiteral("stages[0].reference_area"));
        typeInto(area, QStringLiteral("-0.5"));
        QVERIFY(!doc->solution().ok());
        QVERIFY(ScenarioEditor::isMarkedInvalid(area));
        QVERIFY(area->accessibleDescription().startsWith(QStringLiteral("Reference area S of stage 1 ")));
        QVERIFY2(editor->messageText().contains(QStringLiteral("Reference area S of stage 1 ")),
                 qPrintable(editor->messageText()));
        QVERIFY(!ScenarioEditor::isMarkedInvalid(
            editor->fieldEdit(QStringLiteral("stages[0].drag_coefficient"))));
        QVERIFY(chart->isStale());
        typeInto(area, QStringLiteral("0"));
        QVERIFY(ScenarioEditor::isMarkedInvalid(area)); // must be greater than zero
        typeInto(area, QStringLiteral("abc"));
        QVERIFY(ScenarioEditor::isMarkedInvalid(area)); // not a number
        typeInto(area, QStringLiteral("0.2"));
        QVERIFY(doc->solution().ok());
        QVERIFY(!ScenarioEditor::isMarkedInvalid(area));
        QVERIFY(editor->messageText().isEmpty());
        // A negative drag coefficient and nozzle area mark their own fields.
        typeInto(editor->fieldEdit(QStringLiteral("stages[0].drag_coefficient")), QStringLiteral("-1"));
        QVERIFY(
            ScenarioEditor::isMarkedInvalid(editor->fieldEdit(QStringLiteral("stages[0].drag_coefficient"))));
        typeInto(editor->fieldEdit(QStringLiteral("stages[0].nozzle_exit_area")), QStringLiteral("-1"));
        QVERIFY(
            ScenarioEditor::isMarkedInvalid(editor->fieldEdit(QStringLiteral("stages[0].nozzle_exit_area"))));
        QVERIFY(!ScenarioEditor::isMarkedInvalid(area));
    }

    void nozzleExitAreaGivesAltitudeThrust()
    {
        open(QStringLiteral("4.1"));
        editor->atmosphereBox()->setCurrentIndex(int(model::AtmosphereModel::Us1976));
        const double before = *doc->solution().burnoutVelocity;
        typeInto(editor->fieldEdit(QStringLiteral("stages[0].nozzle_exit_area")), QStringLiteral("0.05"));
        QCOMPARE(doc->scenario().stages[0].nozzleExitArea, std::optional<double>(0.05));
        QVERIFY(doc->solution().features.altitudeThrust);
        QVERIFY(doc->solution().numerical->pressureThrustGain > 1.0);
        QVERIFY(*doc->solution().burnoutVelocity > before + 1.0);
    }

    void dragTableFromTheFileIsKept()
    {
        open(QStringLiteral("sounding-rocket-drag.ascent.json"));
        QCOMPARE(editor->atmosphereBox()->currentIndex(), int(model::AtmosphereModel::Us1976));
        QLineEdit* cd = editor->fieldEdit(QStringLiteral("stages[0].drag_coefficient"));
        QCOMPARE(cd->text(), QStringLiteral("table (6 rows)"));
        QVERIFY(cd->isReadOnly());
        QVERIFY(cd->toolTip().contains(QStringLiteral("table")));
        QCOMPARE(editor->fieldWidget(QStringLiteral("stages[0].drag_coefficient[3][1]")), cd);
        QCOMPARE(editor->fieldEdit(QStringLiteral("stages[0].reference_area"))->text(),
                 QStringLiteral("0.2"));
        const std::vector<model::MachDrag> table = doc->scenario().stages[0].dragTable;
        typeInto(editor->fieldEdit(QStringLiteral("stages[0].reference_area")), QStringLiteral("0.25"));
        QCOMPARE(doc->scenario().stages[0].referenceArea, std::optional<double>(0.25));
        QCOMPARE(doc->scenario().stages[0].dragTable, table);
        QVERIFY(!doc->scenario().stages[0].dragCoefficient);
        // Typing into the read-only cell changes nothing.
        QTest::keyClicks(cd, QStringLiteral("0.5"));
        QCOMPARE(doc->scenario().stages[0].dragTable, table);
        QCOMPARE(cd->text(), QStringLiteral("table (6 rows)"));
    }

    void gravityTurnSwitchesOnAndOff()
    {
        open(QStringLiteral("4.2"));
        QCheckBox* turn = editor->pitchOverBox();
        QCOMPARE(editor->fieldWidget(QStringLiteral("pitch_over")), turn);
        QLineEdit* time = editor->fieldEdit(QStringLiteral("pitch_over.time"));
        QLineEdit* angle = editor->fieldEdit(QStringLiteral("pitch_over.flight_path_angle_deg"));
        QVERIFY(time && angle);
        QVERIFY(!turn->isChecked() && !time->isEnabled() && !angle->isEnabled());
        QVERIFY(chart->isVertical());
        turn->setChecked(true);
        QVERIFY(doc->scenario().pitchOver);
        QVERIFY(time->isEnabled() && angle->isEnabled());
        typeInto(time, QStringLiteral("12"));
        typeInto(angle, QStringLiteral("70"));
        QCOMPARE(doc->scenario().pitchOver, std::optional<model::PitchOver>({12.0, 70.0}));
        QCOMPARE(*doc->solution().numerical->pitchOverTime, 12.0);
        QVERIFY(!chart->isVertical());
        QVERIFY(doc->solution().numerical->impact->downrange > 10'000.0);
        // Out of range: the angle's field is marked, nothing else.
        typeInto(angle, QStringLiteral("95"));
        QVERIFY(ScenarioEditor::isMarkedInvalid(angle));
        QVERIFY(!ScenarioEditor::isMarkedInvalid(time));
        QVERIFY2(editor->messageText().contains(QStringLiteral("Flight-path angle γ ")),
                 qPrintable(editor->messageText()));
        typeInto(angle, QStringLiteral("70"));
        QVERIFY(!ScenarioEditor::isMarkedInvalid(angle));
        typeInto(time, QStringLiteral("-3"));
        QVERIFY(ScenarioEditor::isMarkedInvalid(time));
        typeInto(time, QStringLiteral("12"));
        // Off: vertical again; on again: the same turn.
        turn->setChecked(false);
        QVERIFY(!doc->scenario().pitchOver);
        QVERIFY(chart->isVertical());
        QCOMPARE(time->text(), QStringLiteral("12"));
        turn->setChecked(true);
        QCOMPARE(doc->scenario().pitchOver, std::optional<model::PitchOver>({12.0, 70.0}));
        doc->undoStack()->undo();
        QVERIFY(!doc->scenario().pitchOver);
        QVERIFY(!turn->isChecked());
    }

    void velocityChartTitleSaysWhatItDraws()
    {
        // The V(t), h(t) chart draws the closed form, vertical whatever the scenario: with a gravity turn
        // switched on its title says so, and where the turned flight is.
        open(QStringLiteral("4.2"));
        ui::VelocityAltitudeChart velocity;
        velocity.setSolution(doc->solution());
        const QString vertical = velocity.chart()->title();
        QVERIFY(vertical.contains(QStringLiteral("vertical ascent")));
        QVERIFY(!vertical.contains(QStringLiteral("gravity turn")));
        editor->pitchOverBox()->setChecked(true);
        QCOMPARE(doc->solution().primaryModel, model::FlightModel::Numerical);
        velocity.setSolution(doc->solution());
        const QString turned = velocity.chart()->title();
        QVERIFY2(turned.contains(QStringLiteral("closed form")) &&
                     turned.contains(QStringLiteral("vertical")),
                 qPrintable(turned));
        QVERIFY2(turned.contains(QStringLiteral("gravity turn")) &&
                     turned.contains(QStringLiteral("Flight history")),
                 qPrintable(turned));
        // Drag without a turn: the closed form's assumptions, no turn mentioned.
        editor->pitchOverBox()->setChecked(false);
        editor->atmosphereBox()->setCurrentIndex(int(model::AtmosphereModel::Us1976));
        typeInto(editor->fieldEdit(QStringLiteral("stages[0].drag_coefficient")), QStringLiteral("0.3"));
        typeInto(editor->fieldEdit(QStringLiteral("stages[0].reference_area")), QStringLiteral("0.8"));
        QVERIFY(doc->solution().features.drag && !doc->solution().features.pitchOver);
        velocity.setSolution(doc->solution());
        QVERIFY(velocity.chart()->title().contains(QStringLiteral("no air")));
        QVERIFY(!velocity.chart()->title().contains(QStringLiteral("gravity turn")));
    }

    void derivedApogeeCitesItsModel()
    {
        open(QStringLiteral("4.2"));
        const QTableWidget* table = editor->derivedTable();
        auto apogeeRow = [&] {
            for (int row = 0; row < table->rowCount(); ++row)
                if (table->verticalHeaderItem(row)->text().contains(QStringLiteral("h_max")))
                    return table->verticalHeaderItem(row)->text().simplified(); // read across its lines
            return QString();
        };
        QVERIFY2(apogeeRow().contains(QStringLiteral("(4.110)")), qPrintable(apogeeRow()));
        // A gravity turn makes the numerical flight primary: its apogee is shown, and cited as such.
        editor->pitchOverBox()->setChecked(true);
        const model::Solution& turned = doc->solution();
        QCOMPARE(turned.primaryModel, model::FlightModel::Numerical);
        QVERIFY(*turned.apogeeAltitude < *turned.closedForm->apogeeAltitude - 1000.0);
        QCOMPARE(derived(*editor, QStringLiteral("h_max"), 0), ui::formatNumber(*turned.apogeeAltitude, 1));
        QVERIFY2(!apogeeRow().contains(QStringLiteral("4.110")), qPrintable(apogeeRow()));
        QVERIFY2(apogeeRow().contains(QStringLiteral("numerical")) &&
                     apogeeRow().contains(QStringLiteral("4.55")),
                 qPrintable(apogeeRow()));
        // Invalid input keeps the last valid numbers, and their source.
        typeInto(editor->fieldEdit(QStringLiteral("pitch_over.flight_path_angle_deg")), QStringLiteral("95"));
        QVERIFY(!doc->solution().ok());
        QVERIFY(apogeeRow().contains(QStringLiteral("numerical")));
        typeInto(editor->fieldEdit(QStringLiteral("pitch_over.flight_path_angle_deg")), QStringLiteral("80"));
        editor->pitchOverBox()->setChecked(false);
        QVERIFY(apogeeRow().contains(QStringLiteral("(4.110)")));
    }

    void gravityTurnFileIsShown()
    {
        open(QStringLiteral("gravity-turn.ascent.json"));
        QVERIFY(editor->pitchOverBox()->isChecked());
        QCOMPARE(editor->fieldEdit(QStringLiteral("pitch_over.time"))->text(), QStringLiteral("10"));
        QCOMPARE(editor->fieldEdit(QStringLiteral("pitch_over.flight_path_angle_deg"))->text(),
                 QStringLiteral("80"));
        QCOMPARE(editor->airTable()->rowCount(), 2);
        QCOMPARE(editor->fieldEdit(QStringLiteral("stages[1].drag_coefficient"))->text(),
                 QStringLiteral("0.25"));
        QCOMPARE(editor->fieldEdit(QStringLiteral("stages[0].nozzle_exit_area"))->text(),
                 QStringLiteral("0.3"));
        QVERIFY(editor->fieldEdit(QStringLiteral("stages[1].nozzle_exit_area"))->text().isEmpty());
        // Removing a stage removes its row; undo brings it back with its numbers.
        editor->removeStage();
        QCOMPARE(editor->airTable()->rowCount(), 1);
        doc->undoStack()->undo();
        QCOMPARE(editor->airTable()->rowCount(), 2);
        QCOMPARE(editor->fieldEdit(QStringLiteral("stages[1].reference_area"))->text(),
                 QStringLiteral("0.4"));
    }

    void czechNumbers()
    {
        QLocale::setDefault(QLocale(QLocale::Czech, QLocale::CzechRepublic));
        open(QStringLiteral("4.1"));
        editor->atmosphereBox()->setCurrentIndex(int(model::AtmosphereModel::Us1976));
        typeInto(editor->fieldEdit(QStringLiteral("stages[0].drag_coefficient")), QStringLiteral("0,3"));
        QCOMPARE(doc->scenario().stages[0].dragCoefficient, std::optional<double>(0.3));
        editor->pitchOverBox()->setChecked(true);
        typeInto(editor->fieldEdit(QStringLiteral("pitch_over.time")), QStringLiteral("7,5"));
        QCOMPARE(doc->scenario().pitchOver->time, 7.5);
    }

    void everyNewControlIsDescribed()
    {
        open(QStringLiteral("gravity-turn.ascent.json"));
        QList<QWidget*> controls{editor->atmosphereBox(), editor->pitchOverBox(),
                                 editor->fieldWidget(QStringLiteral("pitch_over.time")),
                                 editor->fieldWidget(QStringLiteral("pitch_over.flight_path_angle_deg"))};
        for (int stage = 0; stage < 2; ++stage)
            for (const char* key : {"drag_coefficient", "reference_area", "nozzle_exit_area"})
                controls << editor->fieldWidget(
                    QStringLiteral("stages[%1].%2").arg(stage).arg(QLatin1String(key)));
        for (QWidget* w : controls) {
            QVERIFY(w);
            QVERIFY2(!w->accessibleName().isEmpty(), qPrintable(w->metaObject()->className()));
            QVERIFY2(!w->toolTip().isEmpty(), qPrintable(w->accessibleName()));
        }
        QVERIFY(editor->fieldWidget(QStringLiteral("stages[1].drag_coefficient"))
                    ->accessibleName()
                    .contains(u"Stage 2"));
        QVERIFY(
            editor->fieldWidget(QStringLiteral("stages[0].drag_coefficient"))->toolTip().contains(u"(4.28)"));
        QVERIFY(
            editor->fieldWidget(QStringLiteral("stages[0].nozzle_exit_area"))->toolTip().contains(u"(4.23"));
        QVERIFY(editor->atmosphereBox()->toolTip().contains(u"1976"));
        QVERIFY(editor->fieldWidget(QStringLiteral("pitch_over.flight_path_angle_deg"))
                    ->toolTip()
                    .contains(u"(4.56)"));
    }

    void typedLiftBendsThePath()
    {
        // The polar, the slope and α typed into the editor: the scenario holds them, one undo step each,
        // and the flight climbs steeper than at α = 0.
        open(QStringLiteral("gravity-turn.ascent.json"));
        const double burnoutAngle = doc->solution().numerical->burnout->flightPathAngleDeg;
        QCOMPARE(editor->liftTable()->rowCount(), 2);
        QLineEdit* k = editor->fieldEdit(QStringLiteral("stages[0].induced_drag_factor"));
        QLineEdit* slope = editor->fieldEdit(QStringLiteral("stages[0].lift_curve_slope"));
        QLineEdit* alpha = editor->fieldEdit(QStringLiteral("angle_of_attack_deg"));
        QVERIFY(k && slope && alpha && alpha->isEnabled());
        const int steps = doc->undoStack()->count();
        typeInto(k, QStringLiteral("0.4"));
        typeInto(slope, QStringLiteral("3"));
        QCOMPARE(doc->scenario().stages[0].inducedDragFactor, std::optional<double>(0.4));
        QCOMPARE(doc->scenario().stages[0].liftCurveSlope, std::optional<double>(3.0));
        QVERIFY(doc->solution().ok());
        // Lift keys without α change nothing of the flight.
        QCOMPARE(doc->solution().numerical->burnout->flightPathAngleDeg, burnoutAngle);
        typeInto(alpha, QStringLiteral("2.5"));
        QCOMPARE(doc->scenario().angleOfAttackDeg, std::optional<double>(2.5));
        QCOMPARE(doc->undoStack()->count(), steps + 3);
        const model::Solution& s = doc->solution();
        QVERIFY(s.ok() && s.features.lift);
        QVERIFY(s.numerical->burnout->flightPathAngleDeg > burnoutAngle + 1.0);
        QVERIFY(s.numerical->maxLift.value > 0.0);
        // What the charts show: the lift line, and the polar of stage 1 on the Aerodynamics tab.
        ui::FlightConditionsChart conditions;
        conditions.setSolution(s);
        QVERIFY(conditions.liftSeries()->isVisible());
        QVERIFY(conditions.chart()->title().contains(QStringLiteral("α = 2.5°")));
        ui::AerodynamicsChart polar;
        polar.setSolution(s);
        QCOMPARE(polar.sourceStage(), 0);
        QCOMPARE(polar.zeroLiftDrag(), 0.3);
        QCOMPARE(polar.inducedDragFactor(), 0.4);
        QVERIFY(polar.chart()->title().contains(QStringLiteral("stage 1")));
        QCOMPARE(polar.zeroLiftDragEdit()->text(), QStringLiteral("0.3"));
        // Typed in the tab, the polar is the person's until the scenario's changes.
        polar.inducedDragFactorEdit()->selectAll();
        QTest::keyClicks(polar.inducedDragFactorEdit(), QStringLiteral("0.1"));
        QCOMPARE(polar.inducedDragFactor(), 0.1);
        polar.setSolution(s);
        QCOMPARE(polar.inducedDragFactor(), 0.1);
        typeInto(editor->fieldEdit(QStringLiteral("stages[0].induced_drag_factor")), QStringLiteral("0.5"));
        polar.setSolution(doc->solution());
        QCOMPARE(polar.inducedDragFactor(), 0.5);
        // The turn switched off takes α with it (a vertical flight has none), on again brings it back.
        editor->pitchOverBox()->setChecked(false);
        QVERIFY(!doc->scenario().angleOfAttackDeg && doc->solution().ok());
        QVERIFY(!alpha->isEnabled());
        QCOMPARE(alpha->text(), QStringLiteral("2.5"));
        editor->pitchOverBox()->setChecked(true);
        QCOMPARE(doc->scenario().angleOfAttackDeg, std::optional<double>(2.5));
        // Emptied, α is gone from the scenario.
        typeInto(alpha, QString());
        QVERIFY(!doc->scenario().angleOfAttackDeg);
    }

    void invalidLiftIsMarked()
    {
        open(QStringLiteral("lifting-ascent.ascent.json"));
        QVERIFY(doc->solution().ok());
        QCOMPARE(editor->fieldEdit(QStringLiteral("stages[1].optimal_lift_coefficient"))->text(),
                 QStringLiteral("0.8"));
        QCOMPARE(editor->fieldEdit(QStringLiteral("angle_of_attack_deg"))->text(), QStringLiteral("2"));
        // k and C_L* both: the second is marked.
        QLineEdit* k2 = editor->fieldEdit(QStringLiteral("stages[1].induced_drag_factor"));
        QLineEdit* optimum2 = editor->fieldEdit(QStringLiteral("stages[1].optimal_lift_coefficient"));
        typeInto(k2, QStringLiteral("0.3"));
        QVERIFY(!doc->solution().ok());
        QVERIFY(ScenarioEditor::isMarkedInvalid(optimum2));
        QVERIFY(editor->messageText().contains(QStringLiteral("not both")));
        typeInto(k2, QString());
        QVERIFY(doc->solution().ok() && !ScenarioEditor::isMarkedInvalid(optimum2));
        // α beyond 90°, a negative slope, a hypersonic constant alone: each marks its own field.
        QLineEdit* alpha = editor->fieldEdit(QStringLiteral("angle_of_attack_deg"));
        typeInto(alpha, QStringLiteral("-120"));
        QVERIFY(ScenarioEditor::isMarkedInvalid(alpha));
        QVERIFY2(
            editor->messageText().contains(QStringLiteral("Angle of attack α must lie between −90 and 90")),
            qPrintable(editor->messageText()));
        typeInto(alpha, QStringLiteral("2"));
        QLineEdit* slope = editor->fieldEdit(QStringLiteral("stages[0].lift_curve_slope"));
        typeInto(slope, QStringLiteral("-3"));
        QVERIFY(ScenarioEditor::isMarkedInvalid(slope));
        typeInto(slope, QStringLiteral("3"));
        typeInto(editor->fieldEdit(QStringLiteral("stages[1].hypersonic_drag_constant")), QString());
        QVERIFY(ScenarioEditor::isMarkedInvalid(
            editor->fieldEdit(QStringLiteral("stages[1].hypersonic_drag_constant"))));
        QVERIFY2(editor->messageText().contains(QStringLiteral("required by the other lift values")),
                 qPrintable(editor->messageText()));
    }

    void everyLiftControlIsDescribed()
    {
        open(QStringLiteral("lifting-ascent.ascent.json"));
        QWidget* alpha = editor->fieldWidget(QStringLiteral("angle_of_attack_deg"));
        QVERIFY(alpha && alpha->toolTip().contains(u"(4.56)") && !alpha->accessibleName().isEmpty());
        const std::pair<const char*, const char*> keys[] = {{"induced_drag_factor", "(4.35)"},
                                                            {"optimal_lift_coefficient", "(4.38, 4.39)"},
                                                            {"lift_curve_slope", "(4.27)"},
                                                            {"hypersonic_lift_constant", "(4.45)"},
                                                            {"hypersonic_drag_constant", "(4.46)"}};
        for (int stage = 0; stage < 2; ++stage)
            for (const auto& [key, equation] : keys) {
                QWidget* w =
                    editor->fieldWidget(QStringLiteral("stages[%1].%2").arg(stage).arg(QLatin1String(key)));
                QVERIFY2(w, key);
                QVERIFY2(w->toolTip().contains(QLatin1String(equation)), key);
                QVERIFY2(w->accessibleName().contains(QStringLiteral("Stage %1").arg(stage + 1)), key);
            }
        // In Czech too.
        ui::Language::apply(QStringLiteral("cs"));
        QCoreApplication::processEvents(); // the widgets hear of the new language
        const QString tip = editor->fieldWidget(QStringLiteral("stages[0].induced_drag_factor"))->toolTip();
        const QString alphaTip = alpha->toolTip();
        ui::Language::apply(QStringLiteral("en"));
        QCoreApplication::processEvents();
        QVERIFY2(tip.contains(QStringLiteral("indukovaného odporu")), qPrintable(tip));
        QVERIFY2(alphaTip.contains(QStringLiteral("náběhu")), qPrintable(alphaTip));
    }
};

QTEST_MAIN(TestEditorAero)
#include "tst_editor_aero.moc"
