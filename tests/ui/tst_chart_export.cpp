// Export of every chart as PNG, SVG and CSV, as the window and `--export-charts` write them.
// Set ASCENT_TEST_OUTPUT to a folder to keep the files for a look.
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>
#include <ascent/ui/chart_export.hpp>
#include <ascent/ui/charts/solution_chart.hpp>
#include <ascent/ui/charts/velocity_altitude_chart.hpp>
#include <ascent/ui/language.hpp>

#include <QDir>
#include <QDomDocument>
#include <QImage>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

using namespace ascent;

class TestChartExport : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void png_data();
    void png();
    void svgParses();
    void csvRoundTrips_data();
    void csvRoundTrips();
    void exportAllWritesEverything();
    void unwritableFolderFails();

private:
    QString outputDir();
    QTemporaryDir m_temp;
};

void TestChartExport::initTestCase()
{
    ui::Language::apply(QStringLiteral("en"));
    QVERIFY(m_temp.isValid());
}

QString TestChartExport::outputDir()
{
    const QString keep = qEnvironmentVariable("ASCENT_TEST_OUTPUT");
    return keep.isEmpty() ? m_temp.path() : keep;
}

void TestChartExport::png_data()
{
    QTest::addColumn<QString>("example");
    QTest::addColumn<int>("kind");
    for (const char* id : {"4.1", "4.2", "4.3"})
        for (ui::ChartKind kind : ui::allChartKinds())
            QTest::addRow("%s %s", id, qPrintable(ui::chartFileName(kind))) << QString(id) << int(kind);
}

void TestChartExport::png()
{
    QFETCH(QString, example);
    QFETCH(int, kind);
    const model::Solution s = model::solve(model::textbookExample(example.toStdString())->scenario);
    auto chart = ui::makeChart(ui::ChartKind(kind));
    chart->setSolution(s);
    const QString path =
        QDir(outputDir())
            .filePath(QStringLiteral("%1-%2.png").arg(example, ui::chartFileName(ui::ChartKind(kind))));
    QString error;
    QVERIFY2(ui::exportChart(*chart, path, {QSize(1000, 700), QStringLiteral("png")}, &error),
             qPrintable(error));
    QImage image(path);
    QCOMPARE(image.size(), QSize(1000, 700));
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3)
            colours.insert(image.pixel(x, y));
    QVERIFY2(colours.size() > 50, qPrintable(QString::number(colours.size())));
}

void TestChartExport::svgParses()
{
    const model::Solution s = model::solve(model::textbookExample("4.2")->scenario);
    ui::VelocityAltitudeChart chart;
    chart.setSolution(s);
    const QString path = QDir(outputDir()).filePath(QStringLiteral("4.2-velocity-altitude.svg"));
    QVERIFY(ui::exportChart(chart, path, {QSize(1200, 800), QStringLiteral("svg")}, nullptr));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QDomDocument doc;
    QVERIFY(doc.setContent(&file));
    QCOMPARE(doc.documentElement().tagName(), QStringLiteral("svg"));
    QVERIFY(doc.elementsByTagName(QStringLiteral("polyline")).size() > 10); // the curves
    QVERIFY(doc.elementsByTagName(QStringLiteral("text")).size() > 10);     // titles, ticks, labels
}

void TestChartExport::csvRoundTrips_data()
{
    QTest::addColumn<QString>("language");
    QTest::addRow("English") << "en";
    QTest::addRow("Czech") << "cs";
}

void TestChartExport::csvRoundTrips()
{
    QFETCH(QString, language);
    ui::Language::apply(language);
    const model::Solution s = model::solve(model::textbookExample("4.1")->scenario);
    ui::VelocityAltitudeChart chart;
    chart.setSolution(s);
    const QStringList lines = ui::chartCsv(chart).split(u'\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), qsizetype(s.curves.time.size() + 1));
    const QChar separator = language == u"cs" ? u';' : u',';
    const QLocale locale;
    for (std::size_t k = 0; k < s.curves.time.size(); ++k) {
        const QStringList fields = lines[qsizetype(k + 1)].split(separator);
        QCOMPARE(fields.size(), 4);
        bool ok = false;
        const double t = locale.toDouble(fields[0], &ok);
        QVERIFY(ok);
        const double v = locale.toDouble(fields[1], &ok);
        QVERIFY(ok);
        const double h = locale.toDouble(fields[2], &ok);
        QVERIFY(ok);
        QVERIFY(std::abs(t - s.curves.time[k]) <= 1e-12 * std::max(1.0, std::abs(t)));
        QVERIFY(std::abs(v - s.curves.velocity[k]) <= 1e-12 * std::max(1.0, std::abs(v)));
        QVERIFY(std::abs(h - s.curves.altitude[k]) <= 1e-12 * std::max(1.0, std::abs(h)));
    }
    ui::Language::apply(QStringLiteral("en"));
}

void TestChartExport::exportAllWritesEverything()
{
    const auto example = model::textbookExample("4.3");
    const model::Solution s = model::solve(example->scenario);
    QTemporaryDir dir;
    QString error;
    QVERIFY2(ui::exportAll({example->scenario, s, example->id, {}}, dir.path(), {}, &error),
             qPrintable(error));
    for (ui::ChartKind kind : ui::allChartKinds())
        QVERIFY(QFileInfo::exists(dir.filePath(ui::chartFileName(kind) + ".png")));
    QVERIFY(QFileInfo(dir.filePath("report.json")).size() > 100);
    QVERIFY(QFileInfo(dir.filePath("report.txt")).size() > 100);
}

void TestChartExport::unwritableFolderFails()
{
    QTemporaryDir dir;
    const QString file = dir.filePath("plain-file");
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.close();
    QString error;
    QVERIFY(!ui::prepareOutputFolder(file, &error));
    QVERIFY(error.contains("plain-file"));
}

QTEST_MAIN(TestChartExport)
#include "tst_chart_export.moc"
