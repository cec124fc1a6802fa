// Export of every chart as PNG, SVG and CSV, as the window and `--export-charts` write them.
// Set ASCENT_TEST_OUTPUT to a folder to keep the files for a look.
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>
#include <ascent/ui/chart_export.hpp>
#include <ascent/ui/charts/solution_chart.hpp>
#include <ascent/ui/charts/velocity_altitude_chart.hpp>
#include <ascent/ui/language.hpp>
#include <ascent/ui/scenario_file.hpp>

#include "charts/chart_support.hpp"
#include "png_encoder.hpp"
#include "scenario_test_support.hpp"

#include <QAbstractAxis>
#include <QChart>
#include <QDir>
#include <QDomDocument>
#include <QFontMetricsF>
#include <QGraphicsScene>
#include <QImage>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QPicture>
#include <QRandomGenerator>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>

using namespace ascent;

class TestChartExport : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void png_data();
    void png();
    void svgParses();
    void longTextsBreakBetweenQuantities();
    void csvRoundTrips_data();
    void csvRoundTrips();
    void pngEncoderRoundTrips_data();
    void pngEncoderRoundTrips();
    void pngKeepsTheResolution();
    void exportAllWritesWhatApplies_data();
    void exportAllWritesWhatApplies();
    void exportAllWritesNamedCharts();
    void batchWritesWhatEachExampleAloneWrites();
    void exportedTitleIsTheCurrentOne();
    void gridFollowsThePaletteOpaquely();
    void gridLinesArePixelsOnTheTicks();
    void gridFilledAsItsLinesDraw();
    void backdropAsQtChartsBackground_data();
    void redrawnAsDrawnAnew_data() { backdropAsQtChartsBackground_data(); }
    void redrawnAsDrawnAnew();
    void backdropAsQtChartsBackground();
    void dashedLinesDrawnInTheirPen_data();
    void dashedLinesDrawnInTheirPen();
    void dashedLinesZoomedInFar();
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
    // The SVG's title is the chart's, on one line even where the chart shows it on several (a narrow one).
    const QString narrow = QDir(outputDir()).filePath(QStringLiteral("4.2-velocity-altitude-narrow.svg"));
    QVERIFY(ui::exportChart(chart, narrow, {QSize(320, 400), QStringLiteral("svg")}, nullptr));
    QVERIFY(chart.chart()->title().contains(QStringLiteral("<br>")));
    QFile narrowFile(narrow);
    QVERIFY(narrowFile.open(QIODevice::ReadOnly));
    QDomDocument narrowDoc;
    QVERIFY(narrowDoc.setContent(&narrowFile));
    QCOMPARE(narrowDoc.documentElement().firstChildElement(QStringLiteral("title")).text(),
             chart.wholeTitle());
    QVERIFY(!chart.wholeTitle().contains(u'<'));
}

// Titles and labels too wide for a chart go on lines (wrapped, chart_support.hpp): broken after ", " or "; "
// outside brackets, before the whole left side of an equation, never inside it; each line as wide as allowed.
void TestChartExport::longTextsBreakBetweenQuantities()
{
    const QFontMetricsF metrics{QFont()};
    // Wrapped as wide as the widest of the lines expected.
    const auto lines = [&](const QString& text, const QStringList& expected) {
        double width = 0.0;
        for (const QString& line : expected)
            width = std::max(width, metrics.horizontalAdvance(line));
        return ui::wrapped(text, metrics, width + 1.0).split(u'\n');
    };
    // The title of Fig. 4-11 on a narrow chart: the equation whole on its line.
    const QString figure =
        QStringLiteral("Ideal velocity per specific impulse V_f / I_sp = ln((1 + λ) / (ε + λ)), (4.87)");
    const QStringList figureLines{QStringLiteral("Ideal velocity per specific impulse"),
                                  QStringLiteral("V_f / I_sp = ln((1 + λ) / (ε + λ)),"),
                                  QStringLiteral("(4.87)")};
    QCOMPARE(lines(figure, figureLines), figureLines);
    // Even where the line before would have room for the symbol before the equation's operator.
    const double roomy =
        metrics.horizontalAdvance(QStringLiteral("Ideal velocity per specific impulse V_f /")) + 1.0;
    QCOMPARE(ui::wrapped(figure, metrics, roomy).split(u'\n'),
             (QStringList{QStringLiteral("Ideal velocity per specific impulse"),
                          QStringLiteral("V_f / I_sp = ln((1 + λ) / (ε + λ)), (4.87)")}));
    // A marked point's label: before the equation of the time, not inside the altitude's.
    const QStringList pointLines{QStringLiteral("h_max = 1 602,89 km při"), QStringLiteral("t = 605,4 s")};
    QCOMPARE(lines(QStringLiteral("h_max = 1 602,89 km při t = 605,4 s"), pointLines), pointLines);
    // After "; " and ", " between quantities, none inside the brackets of equation numbers.
    const QStringList partLines{QStringLiteral("closed form (4.55, 4.56);"),
                                QStringLiteral("the flight is a gravity turn,"),
                                QStringLiteral("see the tab")};
    QCOMPARE(lines(QStringLiteral("closed form (4.55, 4.56); the flight is a gravity turn, see the tab"),
                   partLines),
             partLines);
    // A text that fits stays on one line.
    QCOMPARE(lines(figure, {figure}), QStringList{figure});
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

void TestChartExport::pngEncoderRoundTrips_data()
{
    QTest::addColumn<int>("format");
    QTest::addColumn<QSize>("size");
    QTest::addRow("opaque chart") << int(QImage::Format_RGB32) << QSize(1200, 800);
    QTest::addRow("with alpha") << int(QImage::Format_ARGB32) << QSize(333, 77);
    QTest::addRow("premultiplied") << int(QImage::Format_ARGB32_Premultiplied) << QSize(64, 65);
    QTest::addRow("one pixel") << int(QImage::Format_RGB32) << QSize(1, 1);
    QTest::addRow("width not a multiple of four") << int(QImage::Format_RGB32) << QSize(1203, 5);
    QTest::addRow("alpha, width 4k + 1") << int(QImage::Format_ARGB32) << QSize(9, 300);
    QTest::addRow("RGB888 source") << int(QImage::Format_RGB888) << QSize(97, 31);
}

// The encoder's output read back by Qt's own PNG reader (libpng): every pixel as it went in.
void TestChartExport::pngEncoderRoundTrips()
{
    QFETCH(int, format);
    QFETCH(QSize, size);
    QImage image(size, QImage::Format(format));
    // Every byte value in every channel, including alpha 0 and partial alpha, plus flat runs and steps.
    // In the lower half every other row repeats the one above (the Up filter).
    for (int row = 0; row < size.height(); ++row)
        for (int x = 0; x < size.width(); ++x) {
            const int h = size.height() / 2;
            const int y = row > h && (row - h) % 2 ? row - 1 : row;
            const int a = image.hasAlphaChannel() ? (x * 7 + y * 3) % 256 : 255;
            const int r = x < size.width() / 3 ? 255 : (x * 13 + y) % 256;
            image.setPixelColor(x, row, QColor(r, (y * 11) % 256, (x ^ y) % 256, a));
        }
    const QByteArray png = ui::encodeChartPng(image);
    QVERIFY(png.startsWith("\x89PNG\r\n\x1a\n"));
    QImage back;
    QVERIFY(back.loadFromData(png, "PNG"));
    QCOMPARE(back.size(), size);
    QCOMPARE(back.hasAlphaChannel(), image.hasAlphaChannel());
    const QImage::Format compareAs = image.hasAlphaChannel() ? QImage::Format_ARGB32 : QImage::Format_RGB32;
    QCOMPARE(back.convertToFormat(compareAs), image.convertToFormat(compareAs));
    QVERIFY(ui::encodeChartPng(QImage()).isEmpty());
}

// The image's resolution goes into the PNG's pHYs chunk, which Qt's reader gives back.
void TestChartExport::pngKeepsTheResolution()
{
    QImage image(40, 30, QImage::Format_RGB32);
    image.fill(Qt::white);
    image.setDotsPerMeterX(11811); // 300 dpi
    image.setDotsPerMeterY(5906);
    QImage back;
    QVERIFY(back.loadFromData(ui::encodeChartPng(image), "PNG"));
    QCOMPARE(back.dotsPerMeterX(), 11811);
    QCOMPARE(back.dotsPerMeterY(), 5906);
}

void TestChartExport::exportAllWritesWhatApplies_data()
{
    QTest::addColumn<QString>("source");
    QTest::addColumn<QStringList>("charts");
    const QStringList timed{"velocity-altitude", "payload-ratio-map", "mass-budget",
                            "trajectory",        "flight-history",    "losses"};
    // One stage, vertical, no air: no staging, no flight conditions, flow regime or polar to speak of.
    QTest::addRow("4.1") << "4.1" << timed;
    QTest::addRow("4.2") << "4.2" << (QStringList(timed) << "staging");
    // No mass flows: nothing over time.
    QTest::addRow("4.3") << "4.3" << QStringList{"payload-ratio-map", "staging", "mass-budget"};
    // Drag in the US 1976 atmosphere: everything along the flight as well; a C_D alone is no polar.
    QTest::addRow("sounding rocket") << "sounding-rocket-drag.json"
                                     << (QStringList(timed) << "flight-conditions"
                                                            << "flow-regime");
    // Two stages with a polar each: staging and the polar too.
    QTest::addRow("lifting ascent") << "lifting-ascent.json"
                                    << (QStringList(timed) << "staging"
                                                           << "flight-conditions"
                                                           << "flow-regime"
                                                           << "aerodynamics");
}

void TestChartExport::exportAllWritesWhatApplies()
{
    QFETCH(QString, source);
    QFETCH(QStringList, charts);
    model::Scenario scenario;
    std::optional<std::string> id;
    if (source.endsWith(".json")) {
        const auto read = ui::ScenarioFile::read(QStringLiteral(ASCENT_SOURCE_DIR "/examples/") + source);
        QVERIFY2(read.scenario, qPrintable(read.error));
        scenario = *read.scenario;
    } else {
        const auto example = model::textbookExample(source.toStdString());
        scenario = example->scenario;
        id = example->id;
    }
    const model::Solution s = model::solve(scenario);
    QVERIFY(s.ok());
    QTemporaryDir dir;
    QString error;
    QVERIFY2(ui::exportAll({scenario, s, id, {}}, dir.path(), {}, &error), qPrintable(error));
    QStringList expected;
    for (const QString& c : charts)
        expected << c + ".png";
    expected << "report.json"
             << "report.txt";
    expected.sort();
    QStringList written = QDir(dir.path()).entryList(QDir::Files);
    written.sort();
    QCOMPARE(written, expected);
    for (const QString& c : charts) {
        const QImage image(dir.filePath(c + ".png"));
        QCOMPARE(image.size(), QSize(1200, 800));
    }
    QVERIFY(QFileInfo(dir.filePath("report.json")).size() > 100);
    QVERIFY(QFileInfo(dir.filePath("report.txt")).size() > 100);
}

// A chart asked for by name is written even where it only says why it has nothing to show.
void TestChartExport::exportAllWritesNamedCharts()
{
    const auto example = model::textbookExample("4.1");
    const model::Solution s = model::solve(example->scenario);
    QVERIFY(!ui::chartApplies(ui::ChartKind::FlowRegime, s));
    QTemporaryDir dir;
    QString error;
    ui::ExportOptions options;
    options.charts = QStringList{"flow-regime", "staging"};
    QVERIFY2(ui::exportAll({example->scenario, s, example->id, {}}, dir.path(), options, &error),
             qPrintable(error));
    QStringList written = QDir(dir.path()).entryList(QDir::Files);
    written.sort();
    QCOMPARE(written, (QStringList{"flow-regime.png", "report.json", "report.txt", "staging.png"}));
}

// A batch draws every example with one chart of each kind (--example all); the files must be those of each
// example exported alone, byte for byte, every chart named so that all ten kinds are drawn three times.
void TestChartExport::batchWritesWhatEachExampleAloneWrites()
{
    ui::ExportOptions options;
    for (ui::ChartKind kind : ui::allChartKinds())
        options.charts << ui::chartFileName(kind);
    QTemporaryDir batchDir, aloneDir;
    std::vector<std::pair<model::Scenario, model::Solution>> solved;
    for (const model::TextbookExample& e : model::textbookExamples())
        solved.emplace_back(e.scenario, model::solve(e.scenario));
    QString error;
    {
        ui::ChartBatch batch;
        for (std::size_t k = 0; k < solved.size(); ++k)
            QVERIFY(batch.add({solved[k].first, solved[k].second, model::textbookExamples()[k].id, {}},
                              QDir(batchDir.path()).filePath(QString::number(k)), options));
        QVERIFY2(batch.finish(&error), qPrintable(error));
    }
    for (std::size_t k = 0; k < solved.size(); ++k) {
        const QString alone = QDir(aloneDir.path()).filePath(QString::number(k));
        QVERIFY2(ui::exportAll({solved[k].first, solved[k].second, model::textbookExamples()[k].id, {}},
                               alone, options, &error),
                 qPrintable(error));
        const QStringList files = QDir(alone).entryList(QDir::Files);
        QCOMPARE(files.size(), 12); // ten charts and two reports
        for (const QString& name : files) {
            QFile a(QDir(alone).filePath(name)),
                b(QDir(QDir(batchDir.path()).filePath(QString::number(k))).filePath(name));
            QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
            QVERIFY2(a.readAll() == b.readAll(),
                     qPrintable(QStringLiteral("example %1: %2").arg(k).arg(name)));
        }
    }
}

// Export all draws each chart after its solution: the title a fresh chart starts with (no flight yet) must
// not be what the file shows.
void TestChartExport::exportedTitleIsTheCurrentOne()
{
    const auto read = ui::ScenarioFile::read(QStringLiteral(ASCENT_SOURCE_DIR "/examples/gravity-turn.json"));
    QVERIFY2(read.scenario, qPrintable(read.error));
    const model::Solution s = model::solve(*read.scenario);
    const auto fresh = ui::makeChart(ui::ChartKind::FlightConditions);
    const QString placeholder = fresh->chart()->title();
    const auto shown = ui::makeChart(ui::ChartKind::FlightConditions);
    shown->setSolution(s);
    QVERIFY(shown->chart()->title() != placeholder);
    QTemporaryDir dir;
    QString error;
    ui::ExportOptions options;
    options.format = QStringLiteral("svg");
    options.charts = QStringList{"flight-conditions"};
    QVERIFY2(ui::exportAll({*read.scenario, s, std::nullopt, {}}, dir.path(), options, &error),
             qPrintable(error));
    QFile svg(dir.filePath("flight-conditions.svg"));
    QVERIFY(svg.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(svg.readAll());
    // The SVG writer may split a line into runs where the font changes; the first words are one run.
    QVERIFY(text.contains(shown->chart()->title().left(16).toHtmlEscaped()));
    QVERIFY2(!text.contains(placeholder.left(24).toHtmlEscaped()), qPrintable(placeholder));
}

// Light and dark palettes: the grid lies between the background and Mid, and it is opaque (a translucent
// line is the slow path of Qt's raster engine, see SolutionChart::applyPalette).
void TestChartExport::gridFollowsThePaletteOpaquely()
{
    for (const bool dark : {false, true}) {
        const auto chart = ui::makeChart(ui::ChartKind::VelocityAltitude);
        chart->setSolution(model::solve(model::textbookExample("4.1")->scenario));
        QPalette palette = chart->palette();
        palette.setColor(QPalette::Base, dark ? QColor(30, 30, 30) : QColor(255, 255, 255));
        palette.setColor(QPalette::Mid, dark ? QColor(120, 120, 120) : QColor(160, 160, 160));
        chart->setPalette(palette);
        QCOMPARE(chart->chart()->backgroundBrush().color(), palette.color(QPalette::Base));
        int gridded = 0;
        for (QAbstractAxis* axis : chart->chart()->axes()) {
            if (!axis->isGridLineVisible() && !axis->property("ascentOwnGrid").toBool())
                continue;
            ++gridded;
            const QColor grid = axis->gridLineColor();
            QCOMPARE(grid.alpha(), 255);
            const auto between = [](int value, int a, int b) {
                return value > std::min(a, b) && value < std::max(a, b);
            };
            QVERIFY2(
                between(grid.red(), palette.color(QPalette::Base).red(), palette.color(QPalette::Mid).red()),
                qPrintable(grid.name()));
        }
        QVERIFY(gridded > 0);
    }
}

// The grid of the value axes (GridItem): a line one pixel wide at every tick of the time axis and of the
// velocity axis, where the axis maps the tick (through its series), before and after a zoom.
// On a raster image unscaled the grid's lines are filled as rectangles of their pixels; recorded into a
// picture and played back (SVG, printers) they are drawn as lines. The pixels are the same, faded or not.
void TestChartExport::gridFilledAsItsLinesDraw()
{
    const auto chart = ui::makeChart(ui::ChartKind::VelocityAltitude);
    chart->setSolution(model::solve(model::textbookExample("4.2")->scenario));
    (void)ui::renderChart(*chart, QSize(1200, 800));
    ui::GridItem* grid = nullptr;
    for (QGraphicsItem* item : chart->scene()->items())
        if (auto* g = dynamic_cast<ui::GridItem*>(item))
            grid = g;
    QVERIFY(grid);
    for (const double opacity : {1.0, 0.35}) {
        QImage filled(1200, 800, QImage::Format_RGB32), drawn = filled;
        filled.fill(Qt::white);
        drawn.fill(Qt::white);
        {
            QPainter painter(&filled);
            painter.setOpacity(opacity);
            grid->paint(&painter, nullptr, nullptr);
        }
        QPicture picture;
        {
            QPainter recorder(&picture);
            grid->paint(&recorder, nullptr, nullptr);
        }
        {
            QPainter painter(&drawn);
            painter.setOpacity(opacity);
            painter.drawPicture(0, 0, picture);
        }
        int gridPixels = 0;
        for (int y = 0; y < filled.height(); ++y)
            for (int x = 0; x < filled.width(); ++x)
                gridPixels += filled.pixel(x, y) != QColor(Qt::white).rgb();
        QVERIFY2(gridPixels > 5000, qPrintable(QString::number(gridPixels))); // some ten lines across
        QCOMPARE(filled, drawn);
    }
}

void TestChartExport::backdropAsQtChartsBackground_data()
{
    QTest::addColumn<int>("kind");
    for (ui::ChartKind kind : ui::allChartKinds())
        QTest::addRow("%s", qPrintable(ui::chartFileName(kind))) << int(kind);
}

// The chart's background is drawn by the backdrop item, Qt Charts' own hidden: the same pixels, drawn alone
// (an export) and in a window, where the backdrop also writes the viewport's margin and the viewport does not
// fill itself; in a light and a dark palette, faded (stale) or not.
void TestChartExport::backdropAsQtChartsBackground()
{
    QFETCH(int, kind);
    const model::Solution s = model::solve(model::textbookExample("4.2")->scenario);
    QWidget window;
    auto* layout = new QVBoxLayout(&window);
    layout->setContentsMargins(5, 5, 5, 5);
    auto inWindow = ui::makeChart(ui::ChartKind(kind));
    auto alone = ui::makeChart(ui::ChartKind(kind));
    layout->addWidget(inWindow.get());
    window.resize(900, 600);
    window.setAttribute(Qt::WA_DontShowOnScreen);
    window.show();
    const auto backdropOf = [](ui::SolutionChart& chart) {
        ui::BackdropItem* found = nullptr;
        for (QGraphicsItem* item : chart.scene()->items())
            if (auto* b = dynamic_cast<ui::BackdropItem*>(item))
                found = b;
        return found;
    };
    // The picture Qt Charts' background gives: the viewport filled, the rounded rectangle over it.
    const auto asQtCharts = [&](ui::SolutionChart& chart, const std::function<QImage()>& render) {
        ui::BackdropItem* backdrop = backdropOf(chart);
        const bool opaque = chart.viewport()->testAttribute(Qt::WA_OpaquePaintEvent);
        backdrop->setVisible(false);
        chart.chart()->setBackgroundVisible(true);
        chart.viewport()->setAttribute(Qt::WA_OpaquePaintEvent, false);
        const QImage image = render();
        chart.viewport()->setAttribute(Qt::WA_OpaquePaintEvent, opaque);
        chart.chart()->setBackgroundVisible(false);
        backdrop->setVisible(true);
        return image;
    };
    const auto renderWindow = [&window] {
        QImage image(window.size(), QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::magenta); // whatever a pixel not drawn would show
        QPainter painter(&image);
        window.render(&painter);
        return image;
    };
    const auto renderAlone = [&alone] { return ui::renderChart(*alone, QSize(800, 500)); };
    QPalette dark = window.palette();
    dark.setColor(QPalette::Window, QColor(50, 50, 52));
    dark.setColor(QPalette::Base, QColor(30, 30, 30));
    for (const bool darkPalette : {false, true}) {
        if (darkPalette) {
            window.setPalette(dark);
            alone->setPalette(dark);
        }
        for (const bool stale : {false, true}) {
            model::Solution shown = s;
            if (stale)
                shown.errors.push_back({"payload_mass", model::Rule::Finite, 0.0, 0.0}); // as a bad input's
            inWindow->setSolution(shown);
            alone->setSolution(shown);
            QCOMPARE(inWindow->isStale(), stale);
            QVERIFY(!inWindow->chart()->isBackgroundVisible());
            ui::BackdropItem* backdrop = backdropOf(*inWindow);
            QVERIFY(backdrop);
            // In the window the backdrop writes the whole viewport, unless the fade must show its fill.
            QCOMPARE(backdrop->coversViewport(), !stale);
            QCOMPARE(inWindow->viewport()->testAttribute(Qt::WA_OpaquePaintEvent), !stale);
            const QImage ours = renderWindow();
            QCOMPARE(ours, asQtCharts(*inWindow, renderWindow));
            const QRect chartArea(inWindow->mapTo(&window, QPoint(0, 0)), inWindow->size());
            for (int y = chartArea.top(); y <= chartArea.bottom(); ++y)
                for (int x = chartArea.left(); x <= chartArea.right(); ++x)
                    QVERIFY(ours.pixel(x, y) != QColor(Qt::magenta).rgba());
            const QImage aloneImage = renderAlone();
            QCOMPARE(aloneImage, asQtCharts(*alone, renderAlone));
            // Drawn alone (an export) it writes every pixel too, its margin white, and so the image is not
            // filled first (renderChart keeps an image of the size: one filled with magenta shows what is
            // left), unless faded.
            QCOMPARE(backdropOf(*alone)->coversViewport(), !stale);
            QImage onMagenta(QSize(800, 500), QImage::Format_RGB32);
            onMagenta.fill(Qt::magenta);
            ui::renderChart(*alone, QSize(800, 500), onMagenta);
            QCOMPARE(onMagenta, aloneImage);
            QCOMPARE(aloneImage.pixel(0, 0), QColor(Qt::white).rgb());
            // At a device pixel ratio of 2, as laid out just now.
            const auto renderTwice = [&alone] {
                QImage image(QSize(1600, 1000), QImage::Format_RGB32);
                image.setDevicePixelRatio(2.0);
                image.fill(Qt::white);
                QPainter painter(&image);
                painter.setRenderHint(QPainter::Antialiasing);
                alone->render(&painter);
                return image;
            };
            QCOMPARE(renderTwice(), asQtCharts(*alone, renderTwice));
        }
    }
}

// A chart that showed other solutions first (its labels and their leaders kept and used again) draws a
// solution as a chart that shows only it.
void TestChartExport::redrawnAsDrawnAnew()
{
    QFETCH(int, kind);
    const auto solved = [](const char* id) { return model::solve(model::textbookExample(id)->scenario); };
    auto fresh = ui::makeChart(ui::ChartKind(kind));
    fresh->setSolution(solved("4.2"));
    auto edited = ui::makeChart(ui::ChartKind(kind));
    for (const char* id : {"4.2", "4.1", "4.3", "4.2"})
        edited->setSolution(solved(id));
    QCOMPARE(ui::renderChart(*edited, QSize(900, 600)), ui::renderChart(*fresh, QSize(900, 600)));
    // As a batch export draws them: each example after the one before, at the export size.
    auto batch = ui::makeChart(ui::ChartKind(kind));
    for (const char* id : {"4.1", "4.2", "4.3"}) {
        const model::Solution s = solved(id);
        if (!ui::chartApplies(ui::ChartKind(kind), s))
            continue;
        batch->setSolution(s);
        auto alone = ui::makeChart(ui::ChartKind(kind));
        alone->setSolution(s);
        QVERIFY2(ui::renderChart(*batch, QSize(1200, 800)) == ui::renderChart(*alone, QSize(1200, 800)), id);
    }
}

void TestChartExport::gridLinesArePixelsOnTheTicks()
{
    const auto chart = ui::makeChart(ui::ChartKind::VelocityAltitude);
    chart->setSolution(model::solve(model::textbookExample("4.1")->scenario));
    QChart* c = chart->chart();
    for (const bool zoomed : {false, true}) {
        if (zoomed)
            c->zoomIn(c->plotArea().adjusted(100, 50, -300, -150));
        const QImage image = ui::renderChart(*chart, QSize(1200, 800));
        const QRectF plot = c->plotArea();
        int checked = 0;
        for (QAbstractAxis* a : c->axes()) {
            auto* axis = qobject_cast<QValueAxis*>(a);
            if (!axis || !axis->property("ascentOwnGrid").toBool())
                continue;
            QVERIFY(!axis->isGridLineVisible()); // Qt Charts' own lines are not drawn as well
            QAbstractSeries* series = nullptr;
            for (QAbstractSeries* s : c->series())
                if (s->attachedAxes().contains(axis) && s->isVisible())
                    series = s;
            QVERIFY(series);
            const QRgb grid = axis->gridLineColor().rgb();
            const bool vertical = axis->orientation() == Qt::Vertical;
            const double step = axis->tickInterval();
            QVERIFY(step > 0);
            for (double v = std::ceil(axis->min() / step) * step; v <= axis->max(); v += step) {
                const QPointF at = c->mapToPosition(vertical ? QPointF(0, v) : QPointF(v, 0), series);
                const int place = int(std::floor(vertical ? at.y() : at.x()));
                if (place <= int(vertical ? plot.top() : plot.left()) + 1 ||
                    place >= int(vertical ? plot.bottom() : plot.right()) - 2)
                    continue; // on the plot's edge, under the axis line
                // Along the line most pixels are the grid's (curves, marks and labels cross it); beside it
                // few.
                const auto share = [&](int line) {
                    int same = 0, all = 0;
                    const int from = int(vertical ? plot.left() : plot.top()) + 2;
                    const int to = int(vertical ? plot.right() : plot.bottom()) - 2;
                    for (int k = from; k < to; ++k, ++all)
                        same += (vertical ? image.pixel(k, line) : image.pixel(line, k)) == grid;
                    return double(same) / all;
                };
                QVERIFY2(share(place) > 0.8 && share(place - 1) < 0.2 && share(place + 1) < 0.2,
                         qPrintable(QStringLiteral("%1 axis, tick %2 at %3: %4 %5 %6")
                                        .arg(vertical ? u'y' : u'x')
                                        .arg(v)
                                        .arg(place)
                                        .arg(share(place - 1))
                                        .arg(share(place))
                                        .arg(share(place + 1))));
                ++checked;
            }
        }
        QVERIFY2(checked >= 8, qPrintable(QString::number(checked)));
    }
}

// A dashed line is drawn by the chart's DashedLines, not by Qt Charts (chart_support.hpp): in its pen's
// colour where the series runs, with gaps between the dashes, also after a zoom; a solid line of the same
// chart, drawn by Qt Charts, is inked all along. The series keeps a pen of no style as wide, its legend
// marker the colour.
void TestChartExport::dashedLinesDrawnInTheirPen_data()
{
    QTest::addColumn<int>("kind");
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<int>("solidLines");   // drawn by Qt Charts, in view unzoomed
    QTest::addColumn<int>("zoomedDashed"); // dashed lines in view zoomed in
    QTest::addRow("V(t), h(t): coasting") << int(ui::ChartKind::VelocityAltitude) << "4.2" << 2 << 2;
    QTest::addRow("flight history: closed form")
        << int(ui::ChartKind::FlightHistory) << "sounding-rocket-drag" << 2 << 1;
    QTest::addRow("trajectory: closed form, h = 100 km dotted")
        << int(ui::ChartKind::Trajectory) << "sounding-rocket-drag" << 1 << 1;
    // Dashed lines over opaque areas: the events over the flow regime's bands (none in the zoomed view).
    QTest::addRow("flow regime: events") << int(ui::ChartKind::FlowRegime) << "gravity-turn" << 0 << 0;
}

void TestChartExport::dashedLinesDrawnInTheirPen()
{
    QFETCH(int, kind);
    QFETCH(QString, scenario);
    QFETCH(int, solidLines);
    QFETCH(int, zoomedDashed);
    const auto chart = ui::makeChart(ui::ChartKind(kind));
    chart->setSolution(model::solve(test::scenarioNamed(scenario)));
    QChart* c = chart->chart();
    // The share of points along the middle of a line whose pixel is its pen's colour.
    const auto inked = [c](const QImage& image, QLineSeries* line, const QColor& colour) {
        const QList<QPointF> points = line->points();
        std::vector<QPointF> at;
        for (const QPointF& v : points)
            at.push_back(c->mapToPosition(v, line));
        std::vector<double> along{0.0};
        for (std::size_t k = 1; k < at.size(); ++k)
            along.push_back(along.back() + QLineF(at[k - 1], at[k]).length());
        int on = 0, all = 0;
        const QRectF plot = c->plotArea().adjusted(4, 4, -4, -4);
        for (int n = 0; n < 600; ++n) {
            const double s = along.back() * (0.1 + 0.8 * n / 599.0); // clear of the marks at its ends
            const std::size_t k =
                std::size_t(std::upper_bound(along.begin(), along.end(), s) - along.begin());
            if (k == 0 || k >= at.size())
                continue;
            const double f = (s - along[k - 1]) / std::max(1e-9, along[k] - along[k - 1]);
            const QPointF p = at[k - 1] + (at[k] - at[k - 1]) * f;
            if (!plot.contains(p))
                continue;
            const QColor px = image.pixelColor(int(std::floor(p.x())), int(std::floor(p.y())));
            on += std::abs(px.red() - colour.red()) + std::abs(px.green() - colour.green()) +
                      std::abs(px.blue() - colour.blue()) <
                  90;
            ++all;
        }
        return all > 100 ? double(on) / all : -1.0;
    };
    // The lengths of the dashes along the middle of a line, in pixels, but the first and the last (cut by
    // where the look starts and ends): every half pixel, whether its pixel is the pen's colour.
    const auto dashLengths = [c](const QImage& image, QLineSeries* line, const QColor& colour) {
        std::vector<QPointF> at;
        for (const QPointF& v : line->points())
            at.push_back(c->mapToPosition(v, line));
        const QRectF plot = c->plotArea().adjusted(4, 4, -4, -4);
        std::vector<double> runs;
        double run = 0.0;
        bool started = false; // the first run is cut
        for (std::size_t k = 1; k < at.size(); ++k) {
            const QLineF segment(at[k - 1], at[k]);
            for (double s = 0.0; s < segment.length(); s += 0.5) {
                const QPointF p = segment.pointAt(s / segment.length());
                if (!plot.contains(p)) {
                    run = 0.0, started = false;
                    continue;
                }
                const QColor px = image.pixelColor(int(std::floor(p.x())), int(std::floor(p.y())));
                const bool on = std::abs(px.red() - colour.red()) + std::abs(px.green() - colour.green()) +
                                    std::abs(px.blue() - colour.blue()) <
                                90;
                if (on) {
                    run += 0.5;
                } else if (run > 0.0) {
                    if (started)
                        runs.push_back(run);
                    started = true;
                    run = 0.0;
                }
            }
        }
        return runs; // the last, still open, left out
    };
    for (const bool zoomed : {false, true}) {
        if (zoomed)
            c->zoomIn(c->plotArea().adjusted(200, 50, -100, -150));
        const QImage image = ui::renderChart(*chart, QSize(1200, 800));
        int dashed = 0, solid = 0;
        for (QAbstractSeries* s : c->series()) {
            auto* line = qobject_cast<QLineSeries*>(s);
            if (!line || !line->isVisible() || line->points().size() < 2)
                continue;
            const QPen drawn = ui::drawnPen(line);
            const double share = inked(image, line, drawn.color());
            if (share < 0.0)
                continue; // too little of it in the plot
            const QString what = QStringLiteral("%1%2: %3 inked")
                                     .arg(line->name(), zoomed ? QStringLiteral(" (zoomed)") : QString())
                                     .arg(share);
            if (drawn.style() == Qt::SolidLine) {
                QVERIFY2(share > 0.97, qPrintable(what));
                ++solid;
                continue;
            }
            QCOMPARE(line->pen().style(), Qt::NoPen);
            QCOMPARE(line->pen().widthF(), drawn.widthF());
            for (QLegendMarker* m : c->legend()->markers(line))
                QCOMPARE(m->brush().color(), drawn.color());
            QVERIFY2(share > 0.5 && share < 0.95, qPrintable(what)); // dashes, and gaps between them
            // Of one length all along, as the pattern runs on from segment to segment (Qt's raster engine
            // starts it anew every sixteen lines of a dashed pen: uneven dashes on a long curve).
            std::vector<double> lengths = dashLengths(image, line, drawn.color());
            ++dashed;
            if (lengths.size() < 10)
                continue; // short lines (the events' marks)
            std::sort(lengths.begin(), lengths.end());
            const double median = lengths[lengths.size() / 2];
            // None longer than a dash, to the look's half pixel (shorter ones where another line or a
            // label crosses it).
            QVERIFY2(lengths.back() <= 1.5 * median + 0.5,
                     qPrintable(QStringLiteral("%1; dashes %2 to %3 px, median %4")
                                    .arg(what)
                                    .arg(lengths.front())
                                    .arg(lengths.back())
                                    .arg(median)));
        }
        QVERIFY(zoomed ? dashed >= zoomedDashed : dashed >= 1 && solid >= solidLines);
    }
}

// Zoomed in as far as Qt Charts goes on a dashed line, its segment starts and ends 1.7e16 px from the plot:
// its dashes are walked from where it comes within reach of the plot, in the part's own length (from a
// start 1e17 px away a step of a few pixels no longer adds), and drawn there.
void TestChartExport::dashedLinesZoomedInFar()
{
    const auto chart = ui::makeChart(ui::ChartKind::VelocityAltitude);
    chart->setSolution(model::solve(model::textbookExample("4.2")->scenario));
    QChart* c = chart->chart();
    ui::renderChart(*chart, QSize(1200, 800));
    QLineSeries* coast = nullptr;
    for (QAbstractSeries* s : c->series())
        if (auto* line = qobject_cast<QLineSeries*>(s);
            line && line->isVisible() && ui::drawnPen(line).style() != Qt::SolidLine)
            coast = line;
    QVERIFY(coast && coast->points().size() >= 2);
    const QPointF middle = coast->points().at(coast->points().size() / 2); // on the line
    const double span = c->axes(Qt::Horizontal).front()->property("max").toDouble() -
                        c->axes(Qt::Horizontal).front()->property("min").toDouble();
    for (int k = 0; k < 6; ++k) { // as far as Qt Charts zooms here: the line's ends 1.7e16 px away
        const QPointF at = c->mapToPosition(middle, coast);
        c->zoomIn(QRectF(at - QPointF(1.0, 1.0), QSizeF(2.0, 2.0)));
    }
    QVERIFY(std::abs(c->mapToPosition(coast->points().front(), coast).x()) > 1e15);
    auto* time = qobject_cast<QValueAxis*>(c->axes(Qt::Horizontal).front());
    QVERIFY(time && time->max() - time->min() < 1e-9 * span); // zoomed in that far
    const QImage image = ui::renderChart(*chart, QSize(1200, 800));
    QCOMPARE(image.size(), QSize(1200, 800));
    // The line runs through the plot's middle, where the zoom went: its dashes are there.
    const QRgb ink = ui::drawnPen(coast).color().rgb();
    const QRect plot = c->plotArea().toRect().adjusted(4, 4, -4, -4);
    int inked = 0;
    for (int y = plot.top(); y <= plot.bottom(); ++y)
        for (int x = plot.left(); x <= plot.right(); ++x)
            inked += image.pixel(x, y) == ink;
    QVERIFY2(inked > 100, qPrintable(QString::number(inked)));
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
