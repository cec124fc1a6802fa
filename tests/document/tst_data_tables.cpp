// The tables scripts read: CSV by RFC 4180 in its two dialects, the flight's samples in one tidy table
// (checked against the rocket equation and the numerical flight), and the sweep (checked against the single
// solves of its variants).
#include <ascent/document/data_table.hpp>
#include <ascent/document/flight_data.hpp>
#include <ascent/document/language.hpp>
#include <ascent/document/scenario_file.hpp>
#include <ascent/document/sweep.hpp>
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <cmath>

using namespace ascent;

class TestDataTables : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void csvQuotesByRfc4180();
    void machineNumbersReadBackExactly();
    void localCsvFollowsTheLanguage();
    void missingValuesAreEmptyCells();
    void closedFormRowsFollowTheRocketEquation();
    void numericalRowsAreTheFlightsSamples();
    void flightDataJsonHasNullForMissing();
    void sweepRangeIsParsedAndChecked_data();
    void sweepRangeIsParsedAndChecked();
    void sweepPathsThatDoNotExist();
    void sweepEqualsTheSingleSolves();
    void sweepKeepsGoingPastAnInvalidVariant();
    void sweepDoesNotDependOnOrder();
};

namespace {
ui::DataTable sample()
{
    ui::DataTable t;
    t.columns.push_back({QStringLiteral("name"), QStringLiteral("Name, \"quoted\"")});
    t.columns[0].texts = {QStringLiteral("plain"), QStringLiteral("a,b"), QStringLiteral("say \"hi\""),
                          QStringLiteral("two\nlines")};
    t.columns.push_back({QStringLiteral("x_m"), QStringLiteral("x [m]"), {1.5, NAN, 1e-7, 12345678.25}});
    return t;
}

model::Solution solved(const char* id)
{
    return model::solve(model::textbookExample(id)->scenario);
}
} // namespace

void TestDataTables::csvQuotesByRfc4180()
{
    const QString csv = ui::toCsv(sample(), ui::CsvDialect::Machine);
    QCOMPARE(csv, QStringLiteral("name,x_m\n"
                                 "plain,1.5\n"
                                 "\"a,b\",\n"
                                 "\"say \"\"hi\"\"\",1e-07\n"
                                 "\"two\nlines\",12345678.25\n"));
    // The header of the spreadsheet's dialect is the translated one, quoted where it has a quote.
    QVERIFY(ui::toCsv(sample(), ui::CsvDialect::Local, QLocale::c())
                .startsWith(QStringLiteral("\"Name, \"\"quoted\"\"\",x [m]\n")));
}

void TestDataTables::machineNumbersReadBackExactly()
{
    for (double x : {0.1, 1.0 / 3.0, 5373.343382505442, 6.02214076e23, -2.5e-300, 0.0, 100.0})
        QCOMPARE(QLocale::c().toDouble(ui::machineNumber(x)), x);
    QCOMPARE(ui::machineNumber(0.1), QStringLiteral("0.1"));
    QCOMPARE(ui::machineNumber(NAN), QString());
    QCOMPARE(ui::machineNumber(INFINITY), QString());
}

void TestDataTables::localCsvFollowsTheLanguage()
{
    const QLocale czech(QLocale::Czech, QLocale::CzechRepublic);
    const QString csv = ui::toCsv(sample(), ui::CsvDialect::Local, czech);
    QVERIFY2(csv.contains(QStringLiteral("plain;1,5\n")), qPrintable(csv));
    QVERIFY2(csv.contains(QStringLiteral("two\nlines\";12345678,25\n")), qPrintable(csv)); // no grouping
    // The machine dialect is the same whatever the locale.
    QCOMPARE(ui::toCsv(sample(), ui::CsvDialect::Machine, czech),
             ui::toCsv(sample(), ui::CsvDialect::Machine));
    ui::Language::apply(QStringLiteral("cs"));
    QCOMPARE(ui::toCsv(sample(), ui::CsvDialect::Machine),
             ui::toCsv(sample(), ui::CsvDialect::Machine, QLocale::c()));
    ui::Language::apply(QStringLiteral("en"));
}

void TestDataTables::missingValuesAreEmptyCells()
{
    // Example 4.1 flies in vacuum: no Mach number in any row; and a column shorter than the others ends.
    const ui::DataTable t = ui::FlightData::table(solved("4.1"));
    const QStringList keys = ui::FlightData::columnKeys();
    const auto mach = keys.indexOf(QStringLiteral("mach"));
    const QStringList lines = ui::toCsv(t, ui::CsvDialect::Machine).split(u'\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.front(), keys.join(u','));
    QCOMPARE(lines.size(), t.rows() + 1);
    for (qsizetype r = 1; r < lines.size(); ++r) {
        const QStringList cells = lines[r].split(u',');
        QCOMPARE(cells.size(), keys.size());
        QCOMPARE(cells[mach], QString());
    }
    ui::DataTable ragged = sample();
    ragged.columns[1].numbers.pop_back();
    QVERIFY(ui::toCsv(ragged, ui::CsvDialect::Machine).endsWith(QStringLiteral("lines\",\n")));
}

// The closed form's rows against Tsiolkovsky less gravity, V = I_sp ln(m0/m) − g t (4.8, 4.100), during
// each burn: the mass and the gravity loss columns are computed apart from the curve's velocity.
void TestDataTables::closedFormRowsFollowTheRocketEquation()
{
    for (const char* id : {"4.1", "4.2"}) {
        const model::Solution s = solved(id);
        const ui::DataTable t = ui::FlightData::table(s);
        const QStringList keys = ui::FlightData::columnKeys();
        const auto col = [&](const char* key) -> const ui::DataColumn& {
            return t.columns[std::size_t(keys.indexOf(QLatin1String(key)))];
        };
        int checked = 0;
        for (qsizetype r = 0; r < t.rows(); ++r) {
            if (col("model").texts[r] != u"closed_form")
                continue;
            const std::size_t k = std::size_t(r);
            const int stage = int(col("stage").numbers[k]);
            const double time = col("time_s").numbers[k], mass = col("mass_kg").numbers[k];
            if (stage == 0) {
                QCOMPARE(mass, s.finalMass);
                QCOMPARE(col("acceleration_m_s2").numbers[k], 0.0);
                continue;
            }
            // The velocity at the stage's ignition plus what it gains to here, less g over the same time.
            const model::StageResult& st = s.stages[std::size_t(stage - 1)];
            const double start = stage == 1 ? 0.0 : *s.stages[std::size_t(stage - 2)].burnoutVelocity;
            const double v = start + st.isp * std::log(st.ratios.launchMass / mass) -
                             (col("gravity_loss_m_s").numbers[k] - s.g0 * *st.ignitionTime);
            QVERIFY2(std::abs(v - col("velocity_m_s").numbers[k]) <= 1e-9 * std::max(1.0, v),
                     qPrintable(QStringLiteral("%1 at %2 s: %3 vs %4")
                                    .arg(id)
                                    .arg(time)
                                    .arg(v)
                                    .arg(col("velocity_m_s").numbers[k])));
            QCOMPARE(col("acceleration_m_s2").numbers[k], *st.massFlow * st.isp / mass);
            QCOMPARE(col("gravity_loss_m_s").numbers[k], s.g0 * time);
            ++checked;
        }
        QVERIFY2(checked > 50, qPrintable(QStringLiteral("%1: %2 rows").arg(id).arg(checked)));
    }
}

void TestDataTables::numericalRowsAreTheFlightsSamples()
{
    const auto read =
        ui::ScenarioFile::read(QStringLiteral(ASCENT_SOURCE_DIR "/examples/gravity-turn.ascent.json"));
    QVERIFY(read.scenario);
    const model::Solution s = model::solve(*read.scenario);
    const model::NumericalCurves& c = s.numerical->curves;
    const ui::DataTable t = ui::FlightData::table(s);
    QCOMPARE(t.rows(), qsizetype(c.time.size() + s.curves.time.size()));
    const QStringList keys = ui::FlightData::columnKeys();
    const auto col = [&](const char* key) {
        return t.columns[std::size_t(keys.indexOf(QLatin1String(key)))];
    };
    for (std::size_t k = 0; k < c.time.size(); k += 37) {
        QCOMPARE(col("model").texts[qsizetype(k)], QStringLiteral("numerical"));
        QCOMPARE(col("time_s").numbers[k], c.time[k]);
        QCOMPARE(col("downrange_m").numbers[k], c.downrange[k]);
        QCOMPARE(col("flight_path_angle_deg").numbers[k], c.flightPathAngleDeg[k]);
        QCOMPARE(col("drag_loss_m_s").numbers[k], c.dragLoss[k]);
        QCOMPARE(col("stage").numbers[k], c.phase[k] < 0 ? 0.0 : c.phase[k] + 1.0);
        QCOMPARE(std::isnan(col("mach").numbers[k]), !c.mach[k].has_value());
    }
}

void TestDataTables::flightDataJsonHasNullForMissing()
{
    const model::Solution s = solved("4.1");
    const model::Scenario scenario = model::textbookExample("4.1")->scenario;
    const QJsonObject o = QJsonDocument::fromJson(ui::FlightData::json({scenario, s, {"4.1"}, {}})).object();
    QCOMPARE(o.value("export_data_version").toInt(), ui::flightDataVersion);
    QCOMPARE(o.value("columns").toArray().size(), ui::FlightData::columnKeys().size());
    const QJsonArray samples = o.value("samples").toArray();
    QCOMPARE(samples.size(), ui::FlightData::table(s).rows());
    const QJsonObject first = samples.first().toObject();
    QVERIFY(first.value("mach").isNull());
    QCOMPARE(first.value("stage").toInt(), 1);
    QCOMPARE(first.value("mass_kg").toDouble(), 4000.0);
}

void TestDataTables::sweepRangeIsParsedAndChecked_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("problem"); // empty: valid
    QTest::addRow("valid") << "payload_mass=100:300:3"
                           << "";
    QTest::addRow("a path with an index") << "stages[1].isp=2000:3000:101"
                                          << "";
    QTest::addRow("no equals sign") << "payload_mass"
                                    << "PATH=FROM:TO:N";
    QTest::addRow("two parts") << "payload_mass=1:2"
                               << "PATH=FROM:TO:N";
    QTest::addRow("N = 1") << "payload_mass=1:2:1"
                           << "N must";
    QTest::addRow("N = 102") << "payload_mass=1:2:102"
                             << "N must";
    QTest::addRow("N not whole") << "payload_mass=1:2:2.5"
                                 << "N must";
    QTest::addRow("FROM = TO") << "payload_mass=5:5:3"
                               << "must differ";
    QTest::addRow("FROM not a number") << "payload_mass=x:5:3"
                                       << "FROM must";
    QTest::addRow("TO infinite") << "payload_mass=1:inf:3"
                                 << "TO must";
}

void TestDataTables::sweepRangeIsParsedAndChecked()
{
    QFETCH(QString, text);
    QFETCH(QString, problem);
    QString error;
    const auto range = ui::Sweep::parseRange(text, &error);
    QCOMPARE(range.has_value(), problem.isEmpty());
    if (range) {
        const std::vector<double> values = range->values();
        QCOMPARE(int(values.size()), range->count);
        QCOMPARE(values.front(), range->from);
        QCOMPARE(values.back(), range->to);
    } else {
        QVERIFY2(error.contains(problem), qPrintable(error));
    }
}

void TestDataTables::sweepPathsThatDoNotExist()
{
    const model::Scenario s = model::textbookExample("4.2")->scenario;
    QString error;
    QVERIFY(ui::Sweep::checkPath(s, QStringLiteral("stages[1].mass_flow"), &error));
    QVERIFY(ui::Sweep::checkPath(s, QStringLiteral("g0"), &error));
    for (const char* path : {"nothing", "stages[2].isp", "stages.isp", "stages[0]", "pitch_over.time", "",
                             "stages[0].structural_ratio", "payload_mass.x", "stages[-1].isp"}) {
        QVERIFY2(!ui::Sweep::checkPath(s, QLatin1String(path), &error), path);
        QVERIFY2(error.contains(QLatin1String(path)), qPrintable(error));
    }
    QVERIFY(!ui::Sweep::checkPath(s, QStringLiteral("title"), &error));
    QVERIFY2(error.contains(QStringLiteral("not a number")), qPrintable(error));
}

void TestDataTables::sweepEqualsTheSingleSolves()
{
    const model::Scenario base = model::textbookExample("4.2")->scenario;
    const std::vector<double> values{4000.0, 6272.0, 9000.0};
    const ui::SweepResult r = ui::Sweep::run(base, QStringLiteral("stages[0].propellant_mass"), values);
    QCOMPARE(r.variants.size(), values.size());
    for (std::size_t k = 0; k < values.size(); ++k) {
        model::Scenario variant = base;
        variant.stages[0].propellantMass = values[k];
        QVERIFY(r.variants[k].solution);
        QCOMPARE(*r.variants[k].solution, model::solve(variant));
    }
    // The given value is the example itself.
    QCOMPARE(*r.variants[1].solution, model::solve(base));
    const QJsonObject json = ui::Sweep::json(r);
    QCOMPARE(json.value("parameter").toString(), QStringLiteral("stages[0].propellant_mass"));
    QCOMPARE(json.value("results").toArray().at(2).toObject().value("burnout_velocity").toDouble(),
             *r.variants[2].solution->burnoutVelocity);
}

void TestDataTables::sweepKeepsGoingPastAnInvalidVariant()
{
    const model::Scenario base = model::textbookExample("4.1")->scenario;
    const ui::SweepResult r =
        ui::Sweep::run(base, QStringLiteral("stages[0].structural_ratio"), {0.2, 1.2, -1.0, 0.3});
    QVERIFY(r.variants[0].solution && r.variants[3].solution);
    QVERIFY(!r.variants[1].solution && !r.variants[2].solution);
    QVERIFY2(r.variants[1].error.contains(QStringLiteral("stages[0].structural_ratio")),
             qPrintable(r.variants[1].error));
    const ui::DataTable t = ui::Sweep::table(r);
    QCOMPARE(t.rows(), 4);
    QCOMPARE(t.columns.back().texts[1], r.variants[1].error);
    QVERIFY(std::isnan(t.columns[2].numbers[1]));
    QCOMPARE(t.columns[2].numbers[3], r.variants[3].solution->idealVelocity);
    const QJsonArray results = ui::Sweep::json(r).value("results").toArray();
    QCOMPARE(results.at(1).toObject().keys(), QStringList{"error"});
}

void TestDataTables::sweepDoesNotDependOnOrder()
{
    const model::Scenario base = model::textbookExample("4.2")->scenario;
    std::vector<double> values;
    for (int k = 0; k < 25; ++k)
        values.push_back(3000.0 + 250.0 * k);
    const ui::SweepResult forward = ui::Sweep::run(base, QStringLiteral("stages[0].propellant_mass"), values);
    std::vector<double> backward(values.rbegin(), values.rend());
    const ui::SweepResult reverse =
        ui::Sweep::run(base, QStringLiteral("stages[0].propellant_mass"), backward);
    for (std::size_t k = 0; k < values.size(); ++k)
        QCOMPARE(*forward.variants[k].solution, *reverse.variants[values.size() - 1 - k].solution);
}

QTEST_GUILESS_MAIN(TestDataTables)
#include "tst_data_tables.moc"
