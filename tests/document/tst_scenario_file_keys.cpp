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
