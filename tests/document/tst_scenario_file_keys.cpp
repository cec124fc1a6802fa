// The scenario file's top-level keys beyond the book's: "$schema", "earth_curvature" and "launch_site" read
// into the scenario, written back as they were, refused with the field's path where they are malformed.
#include <ascent/document/language.hpp>
#include <ascent/document/messages.hpp>
#include <ascent/document/scenario_file.hpp>
#include <ascent/model/solution.hpp>

#include <QTest>

using namespace ascent;

class TestScenarioFileKeys : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void readAndWrittenBack();
    void pinnedRunsReadAndWrittenBack();
    void malformed_data();
    void malformed();
    void outOfRangeSiteIsAnError();
};

namespace {
const QByteArray base = R"({"payload_mass": 200, "gravity": "inverse_square",
    "stages": [{"empty_mass": 1568, "propellant_mass": 6272, "thrust": 600000, "mass_flow": 200}]})";

QByteArray with(const QByteArray& keys)
{
    return QByteArray(base).replace("{\"payload_mass\"", "{" + keys + ", \"payload_mass\"");
}
} // namespace

void TestScenarioFileKeys::readAndWrittenBack()
{
    const auto r = ui::ScenarioFile::parse(
        with(R"("$schema": "https://example.org/ascent/schema/scenario.schema.json", "earth_curvature": false,
                "launch_site": {"latitude_deg": 28.5, "azimuth_deg": 95})"));
    QVERIFY2(r.scenario, qPrintable(r.error));
    QVERIFY(r.warnings.isEmpty()); // none of them is an unknown key
    const model::Scenario& s = *r.scenario;
    QCOMPARE(s.schema, std::string("https://example.org/ascent/schema/scenario.schema.json"));
    QCOMPARE(s.earthCurvature, std::optional<bool>(false));
    QVERIFY(!s.roundEarth()); // the key wins over the inverse-square default
    QCOMPARE(s.launchSite, std::optional<model::LaunchSite>(model::LaunchSite{28.5, 95.0}));
    const auto again = ui::ScenarioFile::parse(ui::ScenarioFile::serialize(s));
    QVERIFY(again.scenario);
    QCOMPARE(*again.scenario, s);
    // Without the keys: the defaults, and nothing written for them.
    const auto plain = ui::ScenarioFile::parse(base);
    QVERIFY(plain.scenario && plain.scenario->roundEarth() && !plain.scenario->launchSite);
    const QByteArray written = ui::ScenarioFile::serialize(*plain.scenario);
    QVERIFY(!written.contains("earth_curvature") && !written.contains("launch_site") &&
            !written.contains("$schema"));
}

// Pinned runs: read in order with their names and whether they are shown, written back the same, and a
// run's unknown key warned of with its path.
void TestScenarioFileKeys::pinnedRunsReadAndWrittenBack()
{
    const auto r = ui::ScenarioFile::parse(with(R"("pinned_runs": [
        {"name": "light", "scenario": {"payload_mass": 100, "stages": [{"empty_mass": 1568,
            "propellant_mass": 6272, "thrust": 600000, "mass_flow": 200}]}},
        {"name": "hidden", "visible": false, "colour": "red", "scenario": {"payload_mass": 300, "wings": 2,
            "stages": [{"empty_mass": 1568, "propellant_mass": 6272, "thrust": 600000, "mass_flow": 200}]}}])"));
    QVERIFY2(r.scenario, qPrintable(r.error));
    QCOMPARE(r.pinned.size(), std::size_t(2));
    QCOMPARE(r.pinned[0].name, QStringLiteral("light"));
    QVERIFY(r.pinned[0].visible);
    QCOMPARE(r.pinned[0].scenario.payloadMass, 100.0);
    QCOMPARE(r.pinned[1].scenario.payloadMass, 300.0);
    QVERIFY(!r.pinned[1].visible);
    QCOMPARE(r.warnings,
             QStringList({QStringLiteral("pinned_runs[1].colour: unknown key, ignored"),
                          QStringLiteral("pinned_runs[1].scenario.wings: unknown key, ignored")}));
    const auto again = ui::ScenarioFile::parse(ui::ScenarioFile::serialize(*r.scenario, r.pinned));
    QVERIFY(again.scenario);
    QCOMPARE(*again.scenario, *r.scenario);
    QCOMPARE(again.pinned, r.pinned);
    QVERIFY(again.warnings.isEmpty());
    QVERIFY(!ui::ScenarioFile::serialize(*r.scenario).contains("pinned_runs")); // none pinned: no key
}

void TestScenarioFileKeys::malformed_data()
{
    QTest::addColumn<QByteArray>("keys");
    QTest::addColumn<QString>("error");
    QTest::addRow("curvature a word") << QByteArray(R"("earth_curvature": "yes")")
                                      << "earth_curvature: must be true or false, not a string";
    QTest::addRow("site a number") << QByteArray(R"("launch_site": 28.5)")
                                   << "launch_site: must be an object, not a number";
    QTest::addRow("no azimuth") << QByteArray(R"("launch_site": {"latitude_deg": 28.5})")
                                << "launch_site.azimuth_deg: is missing";
    QTest::addRow("latitude a string")
        << QByteArray(R"("launch_site": {"latitude_deg": "N", "azimuth_deg": 90})")
        << "launch_site.latitude_deg: must be a number, not a string";
    QTest::addRow("schema a number") << QByteArray(R"("$schema": 1)") << "$schema: must be a string";
    // The runs pinned beside the scenario: each error with the path into the run.
    const QByteArray run =
        R"({"payload_mass": 10, "stages": [{"empty_mass": 10, "propellant_mass": 40, "isp": 2000}]})";
    QTest::addRow("runs an object") << QByteArray(R"("pinned_runs": {})")
                                    << "pinned_runs: must be an array, not an object";
    QTest::addRow("nine runs") << "\"pinned_runs\": [" + QByteArrayList(9, "{}").join(',') + "]"
                               << "pinned_runs: holds 9 runs; at most 8 can be pinned";
    QTest::addRow("run a number") << QByteArray(R"("pinned_runs": [1])")
                                  << "pinned_runs[0]: must be an object, not a number";
    QTest::addRow("run without a name") << "\"pinned_runs\": [{\"scenario\": " + run + "}]"
                                        << "pinned_runs[0].name: is missing";
    QTest::addRow("visible a word")
        << "\"pinned_runs\": [{\"name\": \"a\", \"visible\": \"no\", \"scenario\": " + run + "}]"
        << "pinned_runs[0].visible: must be true or false, not a string";
    QTest::addRow("run without a scenario")
        << QByteArray(R"("pinned_runs": [{"name": "a"}])") << "pinned_runs[0].scenario: is missing";
    QTest::addRow("run's stage malformed")
        << "\"pinned_runs\": [{\"name\": \"a\", \"scenario\": " + run +
               "}, {\"name\": \"b\", \"scenario\": " + QByteArray(run).replace("2000", "\"fast\"") + "}]"
        << "pinned_runs[1].scenario.stages[0].isp: must be a number, not a string";
    QTest::addRow("runs in a run")
        << "\"pinned_runs\": [{\"name\": \"a\", \"scenario\": " +
               QByteArray(run).replace("{\"payload_mass\"", "{\"pinned_runs\": [], \"payload_mass\"") + "}]"
        << "pinned_runs[0].scenario.pinned_runs: a pinned run cannot hold pinned runs of its own";
}

void TestScenarioFileKeys::malformed()
{
    QFETCH(QByteArray, keys);
    QFETCH(QString, error);
    const auto r = ui::ScenarioFile::parse(with(keys));
    QVERIFY(!r.scenario);
    QVERIFY2(r.error.startsWith(error), qPrintable(r.error));
}

void TestScenarioFileKeys::outOfRangeSiteIsAnError()
{
    ui::Language::apply(QStringLiteral("en"));
    for (const char* site :
         {R"({"latitude_deg": 95, "azimuth_deg": 90})", R"({"latitude_deg": 0, "azimuth_deg": -5})",
          R"({"latitude_deg": 0, "azimuth_deg": 361})"}) {
        const auto r = ui::ScenarioFile::parse(with(QByteArray("\"launch_site\": ") + site));
        QVERIFY(r.scenario);
        const model::Solution s = model::solve(*r.scenario);
        QVERIFY2(!s.ok(), site);
        const QString message = ui::Messages::explain(s.errors.front());
        QVERIFY2(message.contains(QStringLiteral("launch"), Qt::CaseInsensitive), qPrintable(message));
    }
}

QTEST_GUILESS_MAIN(TestScenarioFileKeys)
#include "tst_scenario_file_keys.moc"
