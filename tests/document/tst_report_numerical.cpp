// The report's numerical part: top-level values from the most complete model, the closed-form and numerical
// sub-reports side by side, the new keys, and their text lines; the example scenario files that use them.
#include <ascent/document/language.hpp>
#include <ascent/document/number_format.hpp>
#include <ascent/document/report.hpp>
#include <ascent/document/scenario_file.hpp>
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>

#include <QJsonArray>
#include <QTest>

using namespace ascent;

namespace {

model::Scenario fromFile(const char* name)
{
    const ui::ScenarioReadResult r = ui::ScenarioFile::read(
        QStringLiteral(ASCENT_SOURCE_DIR) + QStringLiteral("/examples/") + QLatin1String(name));
    return r.scenario.value_or(model::Scenario{});
}

} // namespace

class TestReportNumerical : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void exampleFilesUseTheNewKeys();
    void topLevelFromTheNumericalModel();
    void closedFormPrimaryKeepsItsValues();
    void textHasTheNewLines();
    void liftKeysRoundTrip();
    void liftInTheReport();
};

void TestReportNumerical::initTestCase()
{
    ui::Language::apply(QStringLiteral("en"));
}

void TestReportNumerical::exampleFilesUseTheNewKeys()
{
    const model::Scenario drag = fromFile("sounding-rocket-drag.ascent.json");
    QCOMPARE(drag.atmosphere, model::AtmosphereModel::Us1976);
    QCOMPARE(drag.stages.size(), std::size_t(1));
    QVERIFY(drag.stages[0].dragTable.size() > 2);
    QCOMPARE(drag.stages[0].referenceArea, std::optional<double>(0.2));
    const model::Scenario turn = fromFile("gravity-turn.ascent.json");
    QCOMPARE(turn.gravity, model::GravityModel::InverseSquare);
    QVERIFY(turn.pitchOver);
    QCOMPARE(turn.pitchOver->time, 10.0);
    QCOMPARE(turn.pitchOver->flightPathAngleDeg, 80.0);
    QCOMPARE(turn.stages[0].nozzleExitArea, std::optional<double>(0.3));
    const model::Scenario lifting = fromFile("lifting-ascent.ascent.json");
    QCOMPARE(lifting.angleOfAttackDeg, std::optional<double>(2.0));
    QCOMPARE(lifting.stages[0].liftCurveSlope, std::optional<double>(3.0));
    QCOMPARE(lifting.stages[0].inducedDragFactor, std::optional<double>(0.35));
    QCOMPARE(lifting.stages[1].optimalLiftCoefficient, std::optional<double>(0.8));
    QCOMPARE(lifting.stages[1].hypersonicLiftConstant, std::optional<double>(2.0));
    QCOMPARE(lifting.stages[1].hypersonicDragConstant, std::optional<double>(1.6));
    QVERIFY(!lifting.title.empty());
    for (const model::Scenario& s : {drag, turn, lifting}) {
        const model::Solution solution = model::solve(s);
        QVERIFY(solution.ok());
        QCOMPARE(solution.primaryModel, model::FlightModel::Numerical);
        QCOMPARE(solution.numerical->end, model::FlightEnd::Impact);
        // The file round-trips through the writer.
        QCOMPARE(*ui::ScenarioFile::parse(ui::ScenarioFile::serialize(s)).scenario, s);
    }
}

void TestReportNumerical::topLevelFromTheNumericalModel()
{
    const model::Scenario scenario = fromFile("gravity-turn.ascent.json");
    const model::Solution s = model::solve(scenario);
    const QJsonObject o = ui::Report::json({scenario, s, std::nullopt, {}});
    const model::NumericalFlight& f = *s.numerical;
    QCOMPARE(o.value("primary_model").toString(), QStringLiteral("numerical"));
    QCOMPARE(o.value("atmosphere").toString(), QStringLiteral("us1976"));
    QCOMPARE(o.value("burnout_velocity").toDouble(), f.burnout->velocity);
    QCOMPARE(o.value("burnout_altitude").toDouble(), f.burnout->altitude);
    QCOMPARE(o.value("apogee_altitude").toDouble(), f.apogee->altitude);
    QCOMPARE(o.value("apogee_time").toDouble(), f.apogee->time);
    QCOMPARE(o.value("burnout_downrange").toDouble(), f.burnout->downrange);
    QCOMPARE(o.value("burnout_flight_path_angle_deg").toDouble(), f.burnout->flightPathAngleDeg);
    QCOMPARE(o.value("apogee_downrange").toDouble(), f.apogee->downrange);
    QCOMPARE(o.value("impact_time").toDouble(), f.impact->time);
    QCOMPARE(o.value("max_acceleration").toDouble(), f.maxAcceleration.value);
    const QJsonObject q = o.value("max_dynamic_pressure").toObject();
    QCOMPARE(q.value("value").toDouble(), f.maxDynamicPressure.value);
    QCOMPARE(q.value("time").toDouble(), f.maxDynamicPressure.time);
    QCOMPARE(q.value("altitude").toDouble(), f.maxDynamicPressure.altitude);
    const QJsonObject losses = o.value("losses").toObject();
    QCOMPARE(losses.value("gravity").toDouble(), f.losses->gravity);
    QCOMPARE(losses.value("drag").toDouble(), f.losses->drag);
    QCOMPARE(losses.value("steering").toDouble(), 0.0);
    QVERIFY(o.value("burnout_downrange").toDouble() > 0.0);
    QVERIFY(o.value("burnout_flight_path_angle_deg").toDouble() < 80.0);

    // Side by side, with the same keys.
    const QJsonObject closed = o.value("closed_form").toObject(), numerical = o.value("numerical").toObject();
    for (const char* key :
         {"burnout_velocity", "burnout_altitude", "apogee_altitude", "apogee_time", "losses"}) {
        QVERIFY2(closed.contains(key), key);
        QVERIFY2(numerical.contains(key), key);
    }
    QCOMPARE(closed.value("burnout_velocity").toDouble(), *s.closedForm->burnoutVelocity);
    QCOMPARE(closed.value("apogee_altitude").toDouble(), *s.closedForm->apogeeAltitude);
    QCOMPARE(numerical.value("burnout_velocity").toDouble(), f.burnout->velocity);
    QCOMPARE(numerical.value("end").toString(), QStringLiteral("impact"));
    QCOMPARE(numerical.value("stages").toArray().size(), 2);
    QVERIFY(numerical.value("events").toArray().size() >= 6);
    QCOMPARE(numerical.value("events").toArray().first().toObject().value("kind").toString(),
             QStringLiteral("pitch_over"));
    // The closed form's own keys keep their meaning.
    QCOMPARE(o.value("ideal_velocity").toDouble(), s.idealVelocity);
    QCOMPARE(o.value("stages").toArray().first().toObject().value("burnout_velocity").toDouble(),
             *s.stages[0].burnoutVelocity);
}

void TestReportNumerical::closedFormPrimaryKeepsItsValues()
{
    const model::Scenario scenario = model::textbookExample("4.1")->scenario;
    const model::Solution s = model::solve(scenario);
    const QJsonObject o = ui::Report::json({scenario, s, std::string("4.1"), {}});
    QCOMPARE(o.value("primary_model").toString(), QStringLiteral("closed_form"));
    QCOMPARE(o.value("burnout_velocity").toDouble(), *s.closedForm->burnoutVelocity);
    QCOMPARE(o.value("apogee_altitude").toDouble(), *s.closedForm->apogeeAltitude);
    QVERIFY(o.contains("closed_form") && o.contains("numerical"));
    QCOMPARE(o.value("burnout_downrange").toDouble(), 0.0);
    QCOMPARE(o.value("burnout_flight_path_angle_deg").toDouble(), 90.0);
    QCOMPARE(o.value("max_dynamic_pressure").toObject().value("value").toDouble(), 0.0);
    const double numerical = o.value("numerical").toObject().value("apogee_altitude").toDouble();
    QVERIFY(std::abs(numerical / o.value("apogee_altitude").toDouble() - 1.0) < 1e-10);
    // Without mass flows there is no flight to integrate: neither sub-report nor the trajectory keys.
    const model::Scenario untimed = model::textbookExample("4.3")->scenario;
    const QJsonObject u = ui::Report::json({untimed, model::solve(untimed), std::nullopt, {}});
    for (const char* key : {"closed_form", "numerical", "max_dynamic_pressure", "impact_time"})
        QVERIFY2(!u.contains(key), key);
    QVERIFY(u.contains("losses"));
}

void TestReportNumerical::textHasTheNewLines()
{
    const model::Scenario scenario = fromFile("gravity-turn.ascent.json");
    const model::Solution s = model::solve(scenario);
    const QString text = ui::Report::text({scenario, s, std::nullopt, {}});
    for (const char* label :
         {"Values from the numerical trajectory", "max dynamic pressure q_max", "max acceleration (F − D)/m",
          "burnout downrange", "burnout flight-path angle", "apogee downrange", "impact time",
          "steering loss", "Closed form / numerical", "Atmosphere: US Standard Atmosphere 1976"})
        QVERIFY2(text.contains(QString::fromUtf8(label)), label);
    QVERIFY(text.contains(ui::formatNumber(s.numerical->impact->time, 3) + QStringLiteral(" s")));
    // In a vacuum (the Saturn V's vertical ascent without air) the text names no dynamic pressure, rather
    // than 0 Pa at 0 s.
    const model::Scenario vacuum = fromFile("saturn-v.ascent.json");
    const model::Solution sv = model::solve(vacuum);
    QVERIFY(sv.ok() && sv.numerical);
    QVERIFY(!ui::Report::text({vacuum, sv, std::nullopt, {}}).contains(QStringLiteral("dynamic pressure")));
    QVERIFY(text.contains(ui::formatNumber(*s.closedForm->burnoutVelocity, 3) + QStringLiteral(" / ") +
                          ui::formatNumber(s.numerical->burnout->velocity, 3)));
}

void TestReportNumerical::liftKeysRoundTrip()
{
    // Every lift key is read, written back and read again as the same number; an unknown key beside them
    // is still a warning, and a wrong type an error naming the key's path.
    const QByteArray text = R"({"payload_mass": 200, "angle_of_attack_deg": -3.5,
        "pitch_over": {"time": 8, "flight_path_angle_deg": 75},
        "stages": [{"empty_mass": 1568, "propellant_mass": 6272, "thrust": 600000, "mass_flow": 200,
                    "drag_coefficient": [[0, 0.3], [2, 0.4]], "reference_area": 0.8,
                    "induced_drag_factor": 0.25, "lift_curve_slope": 3.5, "lift_slope": 1},
                   {"empty_mass": 392, "propellant_mass": 1568, "thrust": 138000, "mass_flow": 60,
                    "drag_coefficient": 0.25, "reference_area": 0.4, "optimal_lift_coefficient": 0.7,
                    "hypersonic_lift_constant": 1.9, "hypersonic_drag_constant": 1.4}]})";
    const ui::ScenarioReadResult r = ui::ScenarioFile::parse(text);
    QVERIFY2(r.scenario, qPrintable(r.error));
    const model::Scenario& s = *r.scenario;
    QCOMPARE(s.angleOfAttackDeg, std::optional<double>(-3.5));
    QCOMPARE(s.stages[0].inducedDragFactor, std::optional<double>(0.25));
    QCOMPARE(s.stages[0].liftCurveSlope, std::optional<double>(3.5));
    QCOMPARE(s.stages[1].optimalLiftCoefficient, std::optional<double>(0.7));
    QCOMPARE(s.stages[1].hypersonicLiftConstant, std::optional<double>(1.9));
    QCOMPARE(s.stages[1].hypersonicDragConstant, std::optional<double>(1.4));
    QCOMPARE(r.warnings, QStringList{QStringLiteral("stages[0].lift_slope: unknown key, ignored")});
    const QByteArray written = ui::ScenarioFile::serialize(s);
    for (const char* key :
         {"angle_of_attack_deg", "induced_drag_factor", "lift_curve_slope", "optimal_lift_coefficient",
          "hypersonic_lift_constant", "hypersonic_drag_constant"})
        QVERIFY2(written.contains(key), key);
    const ui::ScenarioReadResult again = ui::ScenarioFile::parse(written);
    QVERIFY(again.scenario && again.warnings.isEmpty());
    QCOMPARE(*again.scenario, s);
    QVERIFY(model::solve(s).ok());
    // Without the keys nothing of them is written.
    const QByteArray plain = ui::ScenarioFile::serialize(model::textbookExample("4.2")->scenario);
    QVERIFY(!plain.contains("angle_of_attack") && !plain.contains("lift"));
    const ui::ScenarioReadResult bad =
        ui::ScenarioFile::parse(R"({"payload_mass": 1, "stages": [{"lift_curve_slope": "3"}]})");
    QVERIFY(!bad.scenario);
    QVERIFY2(bad.error.contains(QStringLiteral("stages[0].lift_curve_slope")), qPrintable(bad.error));
}

void TestReportNumerical::liftInTheReport()
{
    const model::Scenario scenario = fromFile("lifting-ascent.ascent.json");
    const model::Solution s = model::solve(scenario);
    QVERIFY(s.ok() && s.features.lift && s.features.angleOfAttack);
    const model::NumericalFlight& f = *s.numerical;
    const QJsonObject o = ui::Report::json({scenario, s, std::nullopt, {}});
    QCOMPARE(o.value("angle_of_attack_deg").toDouble(), 2.0);
    const QJsonObject lift = o.value("max_lift").toObject();
    QCOMPARE(lift.value("value").toDouble(), f.maxLift.value);
    QCOMPARE(lift.value("time").toDouble(), f.maxLift.time);
    QCOMPARE(lift.value("altitude").toDouble(), f.maxLift.altitude);
    QVERIFY(f.maxLift.value > 1000.0);
    const QJsonObject losses = o.value("losses").toObject();
    QCOMPARE(losses.value("steering").toDouble(), f.losses->steering);
    QVERIFY(f.losses->steering > 0.0);
    const QJsonObject numerical = o.value("numerical").toObject();
    QVERIFY(numerical.contains("max_lift") && numerical.contains("descent_max_lift"));
    // Burnout is high in the thin air of US 1976, where the ratio L/D is that of the polar at α.
    QVERIFY(f.burnoutLiftToDrag && o.contains("burnout_lift_to_drag"));
    QCOMPARE(o.value("burnout_lift_to_drag").toDouble(), *f.burnoutLiftToDrag);
    const QString text = ui::Report::text({scenario, s, std::nullopt, {}});
    for (const char* label : {"angle of attack α = 2", "lift)", "max lift L_max (4.27)", "time of max lift",
                              "max acceleration |F + L + D|/m", "steering loss ΔV_C"})
        QVERIFY2(text.contains(QString::fromUtf8(label)), label);
    QVERIFY(text.contains(ui::formatNumber(f.maxLift.value, 0) + QStringLiteral(" N")));
    // A flight without lift keeps its old lines.
    const model::Scenario turn = fromFile("gravity-turn.ascent.json");
    const QString plain = ui::Report::text({turn, model::solve(turn), std::nullopt, {}});
    QVERIFY(!plain.contains(QStringLiteral("max lift")) && plain.contains(QStringLiteral("(F − D)/m")));
}

QTEST_MAIN(TestReportNumerical)
#include "tst_report_numerical.moc"
