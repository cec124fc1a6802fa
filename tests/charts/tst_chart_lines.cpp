// Lines are drawn with fewer points than they have samples (see setPoints in chart_support.hpp): what is
// drawn must be a subsequence of the samples that passes within half a pixel of every one of them, measured
// here in the chart's own pixels, at the export size and after a zoom, for every chart of every example.
#include "scenario_test_support.hpp"
#include "tolerance.hpp"

#include <ascent/charts/chart_export.hpp>
#include <ascent/charts/losses_chart.hpp>
#include <ascent/charts/mass_budget_chart.hpp>
#include <ascent/charts/payload_ratio_map_chart.hpp>
#include <ascent/charts/staging_chart.hpp>
#include <ascent/document/language.hpp>
#include <ascent/document/scenario_file.hpp>
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>

#include <QAbstractAxis>
#include <QAreaSeries>
#include <QBarCategoryAxis>
#include <QBarSet>
#include <QDir>
#include <QGraphicsLayout>
#include <QGraphicsLineItem>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QRegularExpression>
#include <QScatterSeries>
#include <QScopeGuard>
#include <QTextDocument>
#include <QValueAxis>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

using namespace ascent;

namespace {

double distanceToSegment(QPointF p, QPointF a, QPointF b)
{
    const QPointF d = b - a;
    const double length2 = QPointF::dotProduct(d, d);
    const double t = length2 > 0.0 ? std::clamp(QPointF::dotProduct(p - a, d) / length2, 0.0, 1.0) : 0.0;
    const QPointF e = p - (a + t * d);
    return std::hypot(e.x(), e.y());
}

struct Check {
    qsizetype samples = 0;
    qsizetype drawn = 0;
    double worstPixels = 0.0;
    bool subsequence = true;
};

/// Whether the drawn points are samples in their order, first and last included, and how far the farthest
/// sample lies from the drawn polyline in pixels.
Check check(QChart* chart, QLineSeries* series)
{
    const QList<QPointF> samples = ui::sampledPoints(series);
    const QList<QPointF> drawn = series->points();
    Check c{samples.size(), drawn.size(), 0.0,
            !drawn.isEmpty() && drawn.front() == samples.front() && drawn.back() == samples.back()};
    qsizetype next = 0; // the first drawn point not yet matched
    for (const QPointF& s : samples) {
        if (next < drawn.size() && s == drawn[next]) {
            ++next;
            continue;
        }
        if (next == 0 || next == drawn.size()) {
            c.subsequence = false;
            continue;
        }
        const QPointF p = chart->mapToPosition(s, series);
        const QPointF a = chart->mapToPosition(drawn[next - 1], series);
        const QPointF b = chart->mapToPosition(drawn[next], series);
        c.worstPixels = std::max(c.worstPixels, distanceToSegment(p, a, b));
    }
    c.subsequence = c.subsequence && next == drawn.size();
    return c;
}

/// The chart of that kind drawing the named scenario's solution; none where the scenario has no solution.
std::unique_ptr<ui::SolutionChart> solvedChart(const QString& name, int kind)
{
    const model::Solution solution = model::solve(test::scenarioNamed(name));
    if (!solution.ok())
        return nullptr;
    auto chart = ui::makeChart(ui::ChartKind(kind));
    chart->setSolution(solution);
    return chart;
}

/// solvedChart with its texts in that language; the tests' own, English, again after.
std::unique_ptr<ui::SolutionChart> solvedChartIn(const QString& language, const QString& name, int kind)
{
    ui::Language::apply(language);
    auto chart = solvedChart(name, kind);
    ui::Language::apply(QStringLiteral("en"));
    return chart;
}

} // namespace

class TestChartLines : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { ui::Language::apply(QStringLiteral("en")); }

    /// A row for every chart kind of each scenario named.
    static void everyChartOf(std::initializer_list<const char*> names)
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("kind");
        for (const char* name : names)
            for (ui::ChartKind kind : ui::allChartKinds())
                QTest::addRow("%s %s", name, qPrintable(ui::chartFileName(kind)))
                    << QString(name) << int(kind);
    }
    /// A row for each scenario named.
    static void scenarios(std::initializer_list<const char*> names)
    {
        QTest::addColumn<QString>("name");
        for (const char* name : names)
            QTest::addRow("%s", name) << QString(name);
    }
    void drawnWithinHalfAPixel_data()
    {
        everyChartOf({"4.1", "4.2", "4.3", "sounding-rocket-drag", "gravity-turn", "lifting-ascent"});
    }
    void drawnWithinHalfAPixel()
    {
        QFETCH(QString, name);
        QFETCH(int, kind);
        const model::Solution solution = model::solve(test::scenarioNamed(name));
        QVERIFY(solution.ok());
        auto chart = ui::makeChart(ui::ChartKind(kind));
        chart->setSolution(solution);
        (void)ui::renderChart(*chart, QSize(1200, 800)); // laid out at the export size
        for (const bool zoomed : {false, true}) {
            if (zoomed)
                chart->chart()->zoom(25.0); // a close look: the lines are drawn again from their samples
            for (QAbstractSeries* s : chart->chart()->series()) {
                auto* line = qobject_cast<QLineSeries*>(s);
                if (!line || !line->isVisible() || ui::sampledPoints(line).size() < 2)
                    continue;
                const Check c = check(chart->chart(), line);
                const QString what = QStringLiteral("%1%2: %3 of %4 samples drawn, %5 px off")
                                         .arg(line->name(), zoomed ? QStringLiteral(" (zoomed)") : QString())
                                         .arg(c.drawn)
                                         .arg(c.samples)
                                         .arg(c.worstPixels);
                QVERIFY2(c.subsequence, qPrintable(what));
                QVERIFY2(c.worstPixels <= 0.5, qPrintable(what));
                // A smooth curve of a thousand samples needs far fewer at this size: the point of it all.
                if (!zoomed && c.samples >= 1000 && line->pen().style() == Qt::SolidLine)
                    QVERIFY2(c.drawn * 3 < c.samples, qPrintable(what));
            }
        }
    }

    // Two value axes along one edge whose ranges hold zero put it at the same place: Flight history put
    // h = 0 at V = -6 000 m/s (Example 4.2's fall). Measured on the plot, as drawn at the export size. The
    // flight conditions' q and M, never negative, are not levelled with γ where that would number them
    // below zero: their zero stays at the bottom of the plot, and γ and the lift are levelled alone.
    void zerosLevelled_data() { drawnWithinHalfAPixel_data(); }
    void zerosLevelled()
    {
        QFETCH(QString, name);
        QFETCH(int, kind);
        auto chart = solvedChart(name, kind);
        QVERIFY(chart);
        (void)ui::renderChart(*chart, QSize(1200, 800));
        const QRectF plot = chart->chart()->plotArea();
        for (const Qt::Orientation o : {Qt::Horizontal, Qt::Vertical}) {
            QStringList at;
            double first = NAN;
            for (QAbstractAxis* a : chart->chart()->axes(o)) {
                auto* axis = qobject_cast<QValueAxis*>(a);
                if (!axis || !axis->isVisible() || axis->min() > 0.0 || axis->max() < 0.0)
                    continue;
                if (ui::ChartKind(kind) == ui::ChartKind::FlightConditions &&
                    (axis->titleText().contains(QStringLiteral("q [")) ||
                     axis->titleText().contains(QStringLiteral("Mach")))) {
                    QCOMPARE(axis->min(), 0.0);
                    continue;
                }
                const double f = -axis->min() / (axis->max() - axis->min());
                const double pixel =
                    o == Qt::Horizontal ? plot.left() + f * plot.width() : plot.bottom() - f * plot.height();
                at << QStringLiteral("%1 at %2 px").arg(axis->titleText()).arg(pixel);
                if (std::isnan(first))
                    first = pixel;
                QVERIFY2(std::abs(pixel - first) < 0.5, qPrintable(at.join(QStringLiteral("; "))));
            }
        }
    }

    // The Flow tab's events are upright lines only: between them the line runs below the plot, where it is
    // clipped (along the bottom edge it read as a dashed axis); the legend names the kinds the flight has
    // (no pitch-over for the vertical sounding rocket, one for the gravity turn).
    void flowEventsUpright_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("legend");
        QTest::addRow("sounding-rocket-drag")
            << QStringLiteral("sounding-rocket-drag") << QStringLiteral("events: burnout, apogee");
        QTest::addRow("gravity-turn")
            << QStringLiteral("gravity-turn") << QStringLiteral("events: burnout, pitch-over, apogee");
    }
    void flowEventsUpright()
    {
        QFETCH(QString, name);
        QFETCH(QString, legend);
        auto chart = solvedChart(name, int(ui::ChartKind::FlowRegime));
        QVERIFY(chart);
        (void)ui::renderChart(*chart, QSize(1200, 800));
        QLineSeries* events = nullptr;
        for (QAbstractSeries* s : chart->chart()->series())
            if (s->name().startsWith(QStringLiteral("events:")))
                events = qobject_cast<QLineSeries*>(s);
        QVERIFY(events);
        QCOMPARE(events->name(), legend);
        QValueAxis* strips = nullptr;
        for (QAbstractAxis* a : events->attachedAxes())
            if (a->orientation() == Qt::Vertical)
                strips = qobject_cast<QValueAxis*>(a);
        QVERIFY(strips);
        const QList<QPointF> points = ui::sampledPoints(events);
        QVERIFY(points.size() >= 6);
        for (qsizetype k = 1; k < points.size(); ++k)
            if (points[k].x() != points[k - 1].x())
                QVERIFY2(points[k].y() < strips->min() && points[k - 1].y() < strips->min(),
                         qPrintable(QStringLiteral("from t = %1 to %2 at %3")
                                        .arg(points[k - 1].x())
                                        .arg(points[k].x())
                                        .arg(points[k].y())));
    }

    // Every area named in the legend has its colour in the legend's swatch: the Flow tab's bands (Qt 6.4 drew
    // an area's marker from its series as an empty box), in both languages.
    void areaSwatchesInTheirColours_data() { scenarios({"gravity-turn", "sounding-rocket-drag"}); }
    void areaSwatchesInTheirColours()
    {
        QFETCH(QString, name);
        for (const char* language : {"en", "cs"}) {
            auto chart = solvedChartIn(QString::fromLatin1(language), name, int(ui::ChartKind::FlowRegime));
            QVERIFY(chart);
            const QImage image = ui::renderChart(*chart, QSize(1200, 800));
            const QRectF legend = chart->chart()->legend()->sceneBoundingRect();
            int checked = 0;
            for (QAbstractSeries* s : chart->chart()->series()) {
                auto* area = qobject_cast<QAreaSeries*>(s);
                if (!area || !area->isVisible())
                    continue;
                const QList<QLegendMarker*> markers = chart->chart()->legend()->markers(area);
                if (markers.isEmpty() || !markers.front()->isVisible())
                    continue;
                const QColor want = area->brush().color();
                int matching = 0;
                for (int y = int(legend.top()); y < int(legend.bottom()); ++y)
                    for (int x = int(legend.left()); x < int(legend.right()); ++x) {
                        const QColor c = image.pixelColor(x, y);
                        matching += std::abs(c.red() - want.red()) + std::abs(c.green() - want.green()) +
                                        std::abs(c.blue() - want.blue()) <
                                    12;
                    }
                QVERIFY2(matching >= 20, qPrintable(QStringLiteral("%1 (%2): %3 pixels of its colour")
                                                        .arg(area->name(), QLatin1String(language))
                                                        .arg(matching)));
                ++checked;
            }
            QVERIFY(checked >= 2);
        }
    }

    // The numbers along an axis keep at least half a line apart, in the narrowest chart the window allows
    // (its minimum size) as at the export size, in English and in Czech (1 000,0: wider). Read from the
    // label items Qt Charts draws, grouped by their axis.
    void tickLabelsKeepApart_data() { drawnWithinHalfAPixel_data(); }
    void tickLabelsKeepApart()
    {
        QFETCH(QString, name);
        QFETCH(int, kind);
        const model::Solution solution = model::solve(test::scenarioNamed(name));
        QVERIFY(solution.ok());
        const QRegularExpression number(QStringLiteral("^[−\\-]?[0-9][0-9 \u00a0.,]*$"));
        for (const char* language : {"en", "cs"}) {
            ui::Language::apply(QString::fromLatin1(language));
            for (const QSize size : {QSize(1200, 800), QSize(320, 240)}) {
                auto chart = ui::makeChart(ui::ChartKind(kind));
                chart->setSolution(solution);
                (void)ui::renderChart(*chart, size);
                std::map<QGraphicsItem*, std::vector<QRectF>> axes; // the labels of each axis
                for (QGraphicsItem* item : chart->scene()->items()) {
                    auto* text = dynamic_cast<QGraphicsTextItem*>(item);
                    if (!text || !text->isVisible() ||
                        !number.match(text->toPlainText().trimmed()).hasMatch())
                        continue;
                    if (dynamic_cast<QGraphicsObject*>(text->parentItem()))
                        continue; // a value inside a bar, not a tick label

                    const double margin = text->document()->documentMargin();
                    axes[text->parentItem()].push_back(
                        text->sceneBoundingRect().adjusted(margin, margin, -margin, -margin));
                }
                const double line = QFontMetricsF(chart->chart()->axes().value(0)->labelsFont()).height();
                for (auto& entry : axes) {
                    std::vector<QRectF>& labels = entry.second;
                    if (labels.size() < 2)
                        continue;
                    const bool horizontal = std::all_of(labels.begin(), labels.end(), [&](const QRectF& r) {
                        return std::abs(r.center().y() - labels.front().center().y()) < 1.0;
                    });
                    std::sort(labels.begin(), labels.end(), [&](const QRectF& a, const QRectF& b) {
                        return horizontal ? a.left() < b.left() : a.top() < b.top();
                    });
                    for (std::size_t k = 1; k < labels.size(); ++k) {
                        const double gap = horizontal ? labels[k].left() - labels[k - 1].right()
                                                      : labels[k].top() - labels[k - 1].bottom();
                        QVERIFY2(gap >= 0.5 * line,
                                 qPrintable(QStringLiteral("%1 at %2 x %3, %5: %4 px between two labels")
                                                .arg(QString::fromLatin1(language))
                                                .arg(size.width())
                                                .arg(size.height())
                                                .arg(gap)
                                                .arg(horizontal ? QStringLiteral("horizontal")
                                                                : QStringLiteral("vertical"))));
                    }
                }
            }
        }
        ui::Language::apply(QStringLiteral("en"));
    }

    // In a narrow chart the legend elides its names; every chart shows them whole as tooltips.
    void legendNamesAsTooltips()
    {
        const model::Solution solution = model::solve(model::textbookExample("4.2")->scenario);
        for (ui::ChartKind kind : ui::allChartKinds()) {
            auto chart = ui::makeChart(kind);
            chart->setSolution(solution);
            QVERIFY2(chart->chart()->legend()->showToolTips(), qPrintable(ui::chartFileName(kind)));
        }
    }

    // Nine names do not fit in a row below a narrow V(t), h(t) chart: they go in rows there, none shortened,
    // the plot as wide as the chart allows (beside it, one name a line, they took it a third of the width),
    // and in a row again when the chart is wide; read from the label items Qt Charts draws.
    void legendMovesWhenNamesDoNotFit()
    {
        const auto shortened = [](const QGraphicsItem* legend) {
            QStringList names;
            std::function<void(const QGraphicsItem*)> walk = [&](const QGraphicsItem* item) {
                for (const QGraphicsItem* child : item->childItems()) {
                    if (const auto* text = dynamic_cast<const QGraphicsTextItem*>(child);
                        text && text->isVisible())
                        if (text->toPlainText().isEmpty() ||
                            text->toPlainText().endsWith(QStringLiteral("...")))
                            names << text->toPlainText();
                    walk(child);
                }
            };
            walk(legend);
            return names;
        };
        const model::Solution solution = model::solve(model::textbookExample("4.2")->scenario);
        auto chart = ui::makeChart(ui::ChartKind::VelocityAltitude);
        chart->setSolution(solution);
        QLegend* legend = chart->chart()->legend();
        // Nine shown: the circular velocity's line (inverse-square gravity only) is hidden, its marker too.
        const QList<QLegendMarker*> markers = legend->markers();
        QCOMPARE(std::count_if(markers.begin(), markers.end(),
                               [](QLegendMarker* m) { return m->series()->isVisible(); }),
                 9);
        for (const auto& [size, inRows] :
             {std::pair{QSize(1200, 800), false}, std::pair{QSize(480, 520), true},
              std::pair{QSize(1200, 800), false}}) {
            (void)ui::renderChart(*chart, size);
            const QString at = QStringLiteral("%1 x %2").arg(size.width()).arg(size.height());
            QVERIFY2(legend->isAttachedToChart() == !inRows, qPrintable(at));
            if (!inRows)
                QVERIFY2(legend->alignment() == Qt::AlignBottom, qPrintable(at));
            QVERIFY2(shortened(legend).isEmpty(),
                     qPrintable(at + QStringLiteral(": ") + shortened(legend).join(QStringLiteral(", "))));
            QVERIFY2(chart->chart()->plotArea().width() > size.width() / 2, qPrintable(at));
        }

        // The other way: the masses' legend is beside the plot by the chart's own choice; in a narrow chart
        // (a tab on a 1024 x 768 projector) the Czech name of the payload was shortened there, and goes
        // below.
        ui::Language::apply(QStringLiteral("cs"));
        auto masses = ui::makeChart(ui::ChartKind::MassBudget);
        masses->setSolution(solution);
        QLegend* massLegend = masses->chart()->legend();
        for (const auto& [size, alignment] :
             {std::pair{QSize(1200, 800), Qt::AlignRight}, std::pair{QSize(700, 560), Qt::AlignBottom},
              std::pair{QSize(1200, 800), Qt::AlignRight}}) {
            (void)ui::renderChart(*masses, size);
            const QString at = QStringLiteral("%1 x %2").arg(size.width()).arg(size.height());
            QVERIFY2(massLegend->isAttachedToChart() && massLegend->alignment() == alignment, qPrintable(at));
            QVERIFY2(
                shortened(massLegend).isEmpty(),
                qPrintable(at + QStringLiteral(": ") + shortened(massLegend).join(QStringLiteral(", "))));
        }
        ui::Language::apply(QStringLiteral("en"));
    }

    // A label of an axis at the right starts a few pixels after the end of its tick mark: read off the
    // picture along the tick's row, ink (the tick), then paper, then ink (the number). Flush with the tick,
    // "80" read as "-80" beside a real "-20".
    void rightAxisLabelsClearOfTheirTicks_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("kind");
        QTest::addRow("flight conditions")
            << QStringLiteral("gravity-turn") << int(ui::ChartKind::FlightConditions);
        QTest::addRow("V(t), h(t)") << QStringLiteral("4.2") << int(ui::ChartKind::VelocityAltitude);
    }
    void rightAxisLabelsClearOfTheirTicks()
    {
        QFETCH(QString, name);
        QFETCH(int, kind);
        const auto chart = solvedChart(name, kind);
        QVERIFY(chart);
        const QImage image = ui::renderChart(*chart, QSize(1200, 800));
        const QRegularExpression number(QStringLiteral("^[−\\-]?[0-9][0-9 \u00a0.,]*$"));
        const double right = chart->chart()->plotArea().right();
        const QRgb paper = image.pixel(image.width() - 2, 2);
        auto ink = [&](int x, int y) { return qGray(image.pixel(x, y)) < qGray(paper) - 60; };
        int checked = 0;
        for (QGraphicsItem* item : chart->scene()->items()) {
            auto* text = dynamic_cast<QGraphicsTextItem*>(item);
            if (!text || !text->isVisible() || !number.match(text->toPlainText().trimmed()).hasMatch())
                continue;
            const QRectF box = text->sceneBoundingRect();
            if (box.left() < right || box.height() > 40)
                continue; // not a label of a right-hand axis
            const int y = int(std::lround(box.center().y()));
            // Along the row from 12 px before the label: the tick's ink, then at least 2 px of paper.
            int x = int(box.left()) - 12;
            while (x < box.right() && !ink(x, y))
                ++x;
            QVERIFY2(x < box.left(),
                     qPrintable(QStringLiteral("no tick before \"%1\"").arg(text->toPlainText())));
            while (x < box.right() && ink(x, y))
                ++x;
            int gap = 0;
            while (x < box.right() && !ink(x, y))
                ++x, ++gap;
            QVERIFY2(
                gap >= 2,
                qPrintable(QStringLiteral("\"%1\": %2 px after its tick").arg(text->toPlainText()).arg(gap)));
            ++checked;
        }
        QVERIFY(checked >= 5);
    }

    // A legend moved beside the plot must not cost the axes their numbers: in a chart as narrow as on a
    // 1024 x 768 screen no number along an axis is shortened ("6 ..." for 6 000), in Czech, whose names are
    // the longer. Where beside would shorten them, or the names too, the legend stays below.
    void axisNumbersNeverShortened_data() { drawnWithinHalfAPixel_data(); }
    void axisNumbersNeverShortened()
    {
        QFETCH(QString, name);
        QFETCH(int, kind);
        ui::Language::apply(QStringLiteral("cs"));
        const auto chart = solvedChart(name, kind);
        QVERIFY(chart);
        (void)ui::renderChart(*chart, QSize(450, 610));
        ui::Language::apply(QStringLiteral("en"));
        const QRegularExpression shortenedNumber(QStringLiteral("^[−\\-]?[0-9][0-9 \u00a0.,]*\\.\\.\\.$"));
        QStringList shortened;
        for (QGraphicsItem* item : chart->scene()->items()) {
            const auto* text = dynamic_cast<QGraphicsTextItem*>(item);
            if (text && text->isVisible() && shortenedNumber.match(text->toPlainText().trimmed()).hasMatch())
                shortened << text->toPlainText();
        }
        QVERIFY2(shortened.isEmpty(), qPrintable(shortened.join(QStringLiteral(", "))));
    }

    // A marked point (burnout, apogee, impact, optimum) is drawn whole: one on the edge of the plot had half
    // its marker cut off by the axis (the closed form's apogee on x = 0, an impact on h = 0, the zero-lift
    // drag on C_L = 0, q_max early in the flight), at the export size and as narrow as a tab on a 1024 x 768
    // screen.
    void marksDrawnWhole_data() { drawnWithinHalfAPixel_data(); }
    void marksDrawnWhole()
    {
        QFETCH(QString, name);
        QFETCH(int, kind);
        const auto chart = solvedChart(name, kind);
        QVERIFY(chart);
        for (const QSize size : {QSize(1200, 800), QSize(450, 610)}) {
            (void)ui::renderChart(*chart, size);
            const QRectF plot = chart->chart()->plotArea();
            for (QAbstractSeries* series : chart->chart()->series()) {
                const auto* marks = qobject_cast<QScatterSeries*>(series);
                if (!marks || !marks->isVisible())
                    continue;
                const double r = marks->markerSize() / 2.0 - 1.0; // its outline may touch the edge
                for (const QPointF& v : marks->points()) {
                    const QPointF at = chart->chart()->mapToPosition(v, series);
                    QVERIFY2(plot.adjusted(r, r, -r, -r).contains(at),
                             qPrintable(QStringLiteral("%1 x %2: %3 at (%4, %5) px, plot %6..%7 x %8..%9")
                                            .arg(size.width())
                                            .arg(size.height())
                                            .arg(marks->name())
                                            .arg(at.x())
                                            .arg(at.y())
                                            .arg(plot.left())
                                            .arg(plot.right())
                                            .arg(plot.top())
                                            .arg(plot.bottom())));
                }
            }
        }
    }

    // Every text of a chart is laid out without OpenType shaping (unshaped() in chart_support.hpp: a tenth
    // of an export was HarfBuzz), which is right only for texts with no combining mark, and changes their
    // width by a kerning pair's at most. In Czech, with the longer texts and their diacritics.
    void everyTextUnshaped_data() { drawnWithinHalfAPixel_data(); }
    void everyTextUnshaped()
    {
        QFETCH(QString, name);
        QFETCH(int, kind);
        const auto chart = solvedChartIn(QStringLiteral("cs"), name, kind);
        QVERIFY(chart);
        (void)ui::renderChart(*chart, QSize(1200, 800));
        int texts = 0;
        for (QGraphicsItem* item : chart->scene()->items()) {
            QString text;
            QFont font;
            if (const auto* simple = dynamic_cast<const QGraphicsSimpleTextItem*>(item)) {
                text = simple->text();
                font = simple->font();
            } else if (const auto* rich = dynamic_cast<const QGraphicsTextItem*>(item)) {
                text = rich->toPlainText();
                font = rich->font();
            } else {
                continue;
            }
            if (!item->isVisible() || text.trimmed().isEmpty())
                continue;
            ++texts;
            QVERIFY2(font.styleStrategy() & QFont::PreferNoShaping, qPrintable(text));
            for (const QChar c : text)
                QVERIFY2(!c.isMark(),
                         qPrintable(QStringLiteral("%1: U+%2").arg(text).arg(c.unicode(), 4, 16)));
            QFont shaped = font;
            shaped.setStyleStrategy(QFont::PreferDefault);
            for (const QString& line : text.split(u'\n')) {
                const double plain = QFontMetricsF(font).horizontalAdvance(line);
                const double full = QFontMetricsF(shaped).horizontalAdvance(line);
                QVERIFY2(std::abs(plain - full) <= 0.02 * full + 1.0,
                         qPrintable(QStringLiteral("%1: %2 against %3 px").arg(line).arg(plain).arg(full)));
            }
        }
        QVERIFY(texts >= 3); // a title and an axis's numbers at least
    }

    // The labels beside marked points (burnouts, q_max, the optimum) stay inside the plot, at the export size
    // and as narrow as a tab on a 1024 x 768 screen, in Czech, whose labels are the longer: a label wider
    // than the plot goes on two lines.
    void annotationsStayInThePlot_data() { drawnWithinHalfAPixel_data(); }
    void annotationsStayInThePlot()
    {
        QFETCH(QString, name);
        QFETCH(int, kind);
        ui::Language::apply(QStringLiteral("cs"));
        const auto chart = solvedChart(name, kind);
        QVERIFY(chart);
        for (const QSize size : {QSize(1200, 800), QSize(450, 610)}) {
            (void)ui::renderChart(*chart, size);
            const QRectF plot = chart->chart()->plotArea().adjusted(-1, -1, 1, 1);
            for (QGraphicsItem* child : chart->chart()->childItems()) {
                const auto* label = dynamic_cast<const QGraphicsSimpleTextItem*>(child);
                if (!label || !label->isVisible())
                    continue;
                const QRectF box = label->mapRectToParent(label->boundingRect());
                QVERIFY2(plot.contains(box), qPrintable(QStringLiteral("%1 x %2: \"%3\" at %4, %5 %6 x %7")
                                                            .arg(size.width())
                                                            .arg(size.height())
                                                            .arg(label->text())
                                                            .arg(box.x())
                                                            .arg(box.y())
                                                            .arg(box.width())
                                                            .arg(box.height())));
            }
        }
        ui::Language::apply(QStringLiteral("en"));
    }

    // The labels of marked points keep clear of each other, of every marked point and of the lines from the
    // other labels to their points (the label of one design point of Fig. 4-11 ran over the next one's
    // cross, Saturn V's burnout labels over its points, and the line of its first burnout's label under the
    // second's), at the export size and as narrow as a tab on a 1024 x 768 screen, in Czech, whose labels
    // are the longer. Any other text in the plot (the masses, the velocities, the flow regimes' names) too.
    void labelsKeepClear_data()
    {
        everyChartOf({"4.1", "4.2", "4.3", "sounding-rocket-drag", "gravity-turn", "lifting-ascent",
                      "saturn-v", "v2-vertical"});
    }
    void labelsKeepClear()
    {
        QFETCH(QString, name);
        QFETCH(int, kind);
        ui::Language::apply(QStringLiteral("cs"));
        const auto english = qScopeGuard([] { ui::Language::apply(QStringLiteral("en")); });
        const auto chart = solvedChart(name, kind);
        QVERIFY(chart);
        // Every chart that applies labels something (its marked points, its masses or velocities): a chart
        // whose labels were never placed shows none and would pass the rest.
        const bool applies = ui::chartApplies(ui::ChartKind(kind), model::solve(test::scenarioNamed(name)));
        QStringList faults;
        // Laid out at each size, and zoomed in at the export size: the labels follow the axes.
        for (const auto& [size, zoomed] :
             {std::pair{QSize(1200, 800), false}, std::pair{QSize(450, 610), false},
              std::pair{QSize(1200, 800), true}}) {
            (void)ui::renderChart(*chart, size);
            if (zoomed)
                chart->chart()->zoom(1.6);
            const QString at = QStringLiteral("%1 x %2%3: ")
                                   .arg(size.width())
                                   .arg(size.height())
                                   .arg(zoomed ? " zoomed" : "");
            std::vector<std::pair<QString, QRectF>> labels;
            for (QGraphicsItem* child : chart->chart()->childItems())
                if (const auto* label = dynamic_cast<const QGraphicsSimpleTextItem*>(child);
                    label && label->isVisible() && !label->text().isEmpty())
                    labels.emplace_back(label->text().simplified(),
                                        label->mapRectToParent(label->boundingRect()));
            if (applies && !zoomed && labels.empty())
                faults << at + QStringLiteral("no label shown");
            for (std::size_t a = 0; a < labels.size(); ++a)
                for (std::size_t b = a + 1; b < labels.size(); ++b)
                    if (labels[a]
                            .second.adjusted(1, 1, -1, -1)
                            .intersects(labels[b].second.adjusted(1, 1, -1, -1)))
                        faults << at + QStringLiteral("\"%1\" over \"%2\"")
                                           .arg(labels[a].first, labels[b].first);
            // A label's line to its point (where it found room only farther away) runs past the other labels.
            for (QGraphicsItem* child : chart->chart()->childItems()) {
                const auto* leader = dynamic_cast<const QGraphicsLineItem*>(child);
                if (!leader || !leader->isVisible())
                    continue;
                const QLineF line(leader->mapToParent(leader->line().p1()),
                                  leader->mapToParent(leader->line().p2()));
                for (const auto& [text, box] : labels) {
                    if (box.adjusted(-1, -1, 1, 1).contains(line.p2()))
                        continue; // its own label, where it ends
                    const QRectF inside = box.adjusted(1, 1, -1, -1);
                    bool crosses = false;
                    for (int k = 0; k <= 64 && !crosses; ++k)
                        crosses = inside.contains(line.pointAt(k / 64.0));
                    if (crosses)
                        faults << at + QStringLiteral("a label's line through \"%1\"").arg(text);
                }
            }
            const QRectF plot = chart->chart()->plotArea();
            for (QAbstractSeries* s : chart->chart()->series()) {
                const auto* marks = qobject_cast<const QScatterSeries*>(s);
                if (!marks || !marks->isVisible())
                    continue;
                for (const QPointF& v : marks->points()) {
                    const QPointF mark = chart->chart()->mapToPosition(v, s);
                    if (!plot.contains(mark))
                        continue;
                    for (const auto& [text, box] : labels)
                        if (box.adjusted(-2, -2, 2, 2).contains(mark))
                            faults << at + QStringLiteral("\"%1\" over the mark of %2 at %3, %4")
                                               .arg(text, s->name())
                                               .arg(v.x())
                                               .arg(v.y());
                }
            }
        }
        QVERIFY2(faults.isEmpty(), qPrintable(faults.join(QStringLiteral("; "))));
    }

    // Every name in a legend reads whole, inside the chart, clear of the plot and of the axes' texts: at the
    // export size and as narrow as a tab on a 1024 x 768 screen, in both languages. Where neither below nor
    // beside the plot fits them in one row or column (ten flow regimes, nine curves of V(t), h(t) in English,
    // the polar's long names) they go in rows below the plot.
    void legendNamesReadWhole_data()
    {
        QTest::addColumn<QString>("language");
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("kind");
        for (const char* language : {"en", "cs"})
            for (const char* name :
                 {"4.1", "4.2", "4.3", "sounding-rocket-drag", "gravity-turn", "lifting-ascent"})
                for (ui::ChartKind kind : ui::allChartKinds())
                    QTest::addRow("%s %s %s", language, name, qPrintable(ui::chartFileName(kind)))
                        << QString(language) << QString(name) << int(kind);
    }
    void legendNamesReadWhole()
    {
        QFETCH(QString, language);
        QFETCH(QString, name);
        QFETCH(int, kind);
        const auto chart = solvedChartIn(language, name, kind);
        QVERIFY(chart);
        QLegend* legend = chart->chart()->legend();
        for (const QSize size : {QSize(1200, 800), QSize(450, 610), QSize(1200, 800)}) {
            (void)ui::renderChart(*chart, size);
            int names = 0;
            for (const QLegendMarker* m : legend->markers())
                names += m->isVisible() && !m->label().isEmpty();
            const QString at = QStringLiteral("%1 x %2: ").arg(size.width()).arg(size.height());
            QList<const QGraphicsTextItem*> inLegend;
            std::function<void(const QGraphicsItem*)> walk = [&](const QGraphicsItem* item) {
                for (const QGraphicsItem* child : item->childItems()) {
                    if (const auto* text = dynamic_cast<const QGraphicsTextItem*>(child);
                        text && text->isVisible())
                        inLegend << text;
                    walk(child);
                }
            };
            if (legend->isVisible())
                walk(legend);
            QStringList shown;
            for (const QGraphicsTextItem* text : inLegend)
                shown << text->toPlainText();
            QCOMPARE(inLegend.size(), legend->isVisible() ? names : 0);
            for (const QString& s : shown)
                QVERIFY2(!s.isEmpty() && !s.endsWith(QStringLiteral("...")),
                         qPrintable(at + shown.join(QStringLiteral(" | "))));
            const QRectF whole(QPointF(0, 0), size);
            const QRectF plot = chart->chart()->mapRectToScene(chart->chart()->plotArea());
            QList<QRectF> others; // the axes' numbers and titles, the chart's title
            for (QGraphicsItem* item : chart->scene()->items()) {
                const auto* text = dynamic_cast<const QGraphicsTextItem*>(item);
                if (text && text->isVisible() && !inLegend.contains(text) && !text->toPlainText().isEmpty())
                    others << text->sceneBoundingRect();
            }
            for (const QGraphicsTextItem* text : inLegend) {
                const QRectF box = text->sceneBoundingRect();
                const QString what = at + QStringLiteral("\"%1\" at %2, %3 %4 x %5")
                                              .arg(text->toPlainText())
                                              .arg(box.x())
                                              .arg(box.y())
                                              .arg(box.width())
                                              .arg(box.height());
                QVERIFY2(whole.contains(box), qPrintable(what));
                QVERIFY2(!box.adjusted(2, 2, -2, -2).intersects(plot),
                         qPrintable(what + QStringLiteral(" (plot)")));
                for (const QRectF& other : others)
                    QVERIFY2(!box.adjusted(2, 2, -2, -2).intersects(other),
                             qPrintable(what + QStringLiteral(" (a text)")));
            }
        }
    }

    // The chart's title, every axis title and category name read whole: where Qt Charts would shorten it in a
    // narrow chart it gives way to its symbol and unit ("λ [1]"), and where even that finds no room (two of
    // the four axes of q, M, γ, L at 450 px) to none, the axis's colour saying which it is; at the export
    // size again, the titles are as before.
    void axisTitlesReadWhole_data() { legendNamesReadWhole_data(); }
    void axisTitlesReadWhole()
    {
        QFETCH(QString, language);
        QFETCH(QString, name);
        QFETCH(int, kind);
        const auto chart = solvedChartIn(language, name, kind);
        QVERIFY(chart);
        const auto titles = [&] {
            QStringList t;
            for (const QAbstractAxis* axis : chart->chart()->axes())
                t << (axis->isTitleVisible() ? axis->titleText() : QStringLiteral("(none)"));
            return t;
        };
        QStringList wide;
        (void)ui::renderChart(*chart, QSize(1200, 800));
        const QString wholeTitle = chart->chart()->title();
        for (const QSize size : {QSize(1200, 800), QSize(700, 610), QSize(450, 610), QSize(1200, 800)}) {
            (void)ui::renderChart(*chart, size);
            const QString at = QStringLiteral("%1 x %2: ").arg(size.width()).arg(size.height());
            QStringList shown;
            for (const QGraphicsItem* item : chart->scene()->items())
                if (const auto* text = dynamic_cast<const QGraphicsTextItem*>(item);
                    text && text->isVisible())
                    shown << text->toPlainText();
            for (const QAbstractAxis* axis : chart->chart()->axes())
                if (axis->isVisible() && axis->isTitleVisible() && !axis->titleText().isEmpty())
                    QVERIFY2(shown.contains(axis->titleText()),
                             qPrintable(at + axis->titleText() + QStringLiteral(" among ") +
                                        shown.filter(QStringLiteral("...")).join(QStringLiteral(" | "))));
            // So does the chart's title, on two lines or more where one is too narrow.
            QStringList flowing; // the texts with their lines joined
            for (QString text : shown)
                flowing << text.replace(QChar(0x2028), u' ').replace(u'\n', u' ');
            QVERIFY2(flowing.contains(wholeTitle), qPrintable(at + wholeTitle));
            // So do the names of bar categories, or their symbols ("ΔV_D") where the names find no room.
            for (QAbstractAxis* axis : chart->chart()->axes())
                if (auto* categories = qobject_cast<QBarCategoryAxis*>(axis))
                    for (const QString& category : categories->categories())
                        QVERIFY2(shown.contains(category), qPrintable(at + category));
            if (size.width() == 1200) {
                if (wide.isEmpty())
                    wide = titles();
                QCOMPARE(titles(), wide);
                QVERIFY2(!titles().contains(QStringLiteral("(none)")), qPrintable(titles().join(u'|')));
                QCOMPARE(chart->chart()->title(), wholeTitle);
            }
        }
    }

    // The masses on the segments of the mass budget: each one written is its segment's mass in the locale's
    // digits (Qt Charts wrote Saturn V's 2 160 000 kg as "2,16E+06") and lies inside its segment, or beside
    // the bar where the segment is too thin (Qt Charts put the number over its edges), none over another; at
    // the export size the textbook's masses are all written.
    void massesOnTheirSegments_data() { scenarios({"4.1", "4.2", "4.3", "saturn-v", "lifting-ascent"}); }
    void massesOnTheirSegments()
    {
        QFETCH(QString, name);
        const auto made = solvedChartIn(QStringLiteral("cs"), name, int(ui::ChartKind::MassBudget));
        auto* chart = qobject_cast<ui::MassBudgetChart*>(made.get());
        QVERIFY(chart);
        const QLocale czech(QLocale::Czech);
        // At the export size, narrow, and zoomed in (the numbers follow their segments, or go).
        for (const auto& [size, zoom] : {std::pair{QSize(1200, 800), 1.0}, std::pair{QSize(450, 610), 1.0},
                                         std::pair{QSize(1200, 800), 2.5}}) {
            (void)ui::renderChart(*chart, size);
            if (zoom != 1.0) {
                chart->chart()->zoom(zoom);
                (void)ui::renderChart(*chart, size);
            }
            const QBarSet* const sets[] = {chart->emptySet(), chart->propellantSet(), chart->payloadSet()};
            const auto& labels = chart->segmentLabels();
            QCOMPARE(qsizetype(labels.size()), sets[0]->count() * 3);
            int written = 0;
            QList<QRectF> boxes;
            for (int stage = 0; stage < sets[0]->count(); ++stage) {
                double base = 0.0;
                for (int part = 0; part < 3; ++part) {
                    const double mass = sets[part]->at(stage);
                    QAbstractSeries* series = chart->chart()->series().front();
                    const QRectF segment =
                        QRectF(chart->chart()->mapToPosition(QPointF(stage - 0.25, base + mass), series),
                               chart->chart()->mapToPosition(QPointF(stage + 0.25, base), series))
                            .normalized();
                    base += mass;
                    const QGraphicsSimpleTextItem* label = labels[std::size_t(stage * 3 + part)];
                    if (!label->isVisible())
                        continue;
                    ++written;
                    const QString at = QStringLiteral("%1 x %2, stage %3 part %4: \"%5\"")
                                           .arg(size.width())
                                           .arg(size.height())
                                           .arg(stage + 1)
                                           .arg(part)
                                           .arg(label->text());
                    bool ok = false;
                    const double read = czech.toDouble(label->text(), &ok);
                    QVERIFY2(ok && std::abs(read - mass) <= 0.05, qPrintable(at));
                    const QRectF box = label->mapRectToParent(label->boundingRect());
                    // On its segment, or beside the bar level with it (the bottom one above the axis).
                    const QRectF plot = chart->chart()->plotArea().adjusted(-0.5, -0.5, 0.5, 0.5);
                    const bool beside =
                        box.left() >= segment.right() && plot.contains(box) &&
                        (box.top() <= segment.bottom() && box.bottom() >= segment.top() - 0.5);
                    QVERIFY2(segment.contains(box) || beside, qPrintable(at));
                    for (const QRectF& other : boxes)
                        QVERIFY2(!other.intersects(box),
                                 qPrintable(at + QStringLiteral(" overlaps another")));
                    boxes << box;
                }
            }
            if (size.width() == 1200 && zoom == 1.0 && (name == u"4.1" || name == u"4.2"))
                QCOMPARE(written, name == u"4.1" ? 3 : 6); // thin ones (100 kg, 200 kg) beside the bar
        }
    }

    // The velocities of the losses' bars: each its bar's to 0.1 m/s in the locale's digits (Qt Charts wrote
    // six significant digits: "563,817" beside "5 937,16"), written beside the end of its own bar: read from
    // the picture, the pixels just before the label are its bar's colour.
    void lossesValuesBesideTheirBars_data() { scenarios({"4.2", "gravity-turn", "lifting-ascent"}); }
    void lossesValuesBesideTheirBars()
    {
        QFETCH(QString, name);
        const auto made = solvedChartIn(QStringLiteral("cs"), name, int(ui::ChartKind::Losses));
        auto* chart = qobject_cast<ui::LossesChart*>(made.get());
        QVERIFY(chart);
        const QLocale czech(QLocale::Czech);
        for (const QSize size : {QSize(1200, 800), QSize(450, 610)}) {
            const QImage image = ui::renderChart(*chart, size);
            QBarSet* const sets[] = {chart->numericalSet(), chart->closedFormSet()};
            for (int j = 0; j < 2; ++j)
                for (int i = 0; i < sets[j]->count(); ++i) {
                    const QGraphicsSimpleTextItem* label =
                        chart->valueLabels()[std::size_t(j * ui::LossesChart::barCount + i)];
                    const QString at = QStringLiteral("%1 x %2, set %3 bar %4: \"%5\"")
                                           .arg(size.width())
                                           .arg(size.height())
                                           .arg(j)
                                           .arg(i)
                                           .arg(label->text());
                    QVERIFY2(label->isVisible(), qPrintable(at));
                    const double v = sets[j]->at(i);
                    bool ok = false;
                    const double read = czech.toDouble(label->text().section(u' ', 0, -2), &ok);
                    QVERIFY2(ok && std::abs(read - v) <= 0.05 + 1e-9, qPrintable(at));
                    QVERIFY2(label->text().endsWith(QStringLiteral(" m/s")), qPrintable(at));
                    if (v <= 0.0 || label->brush().color() == Qt::white)
                        continue; // at the axis, or inside the bar's end
                    const QRectF box = chart->mapFromScene(label->sceneBoundingRect()).boundingRect();
                    const double axis =
                        chart->mapFromScene(chart->chart()->mapToScene(chart->chart()->plotArea().topLeft()))
                            .x();
                    if (box.left() - 4.0 - axis < 8.0)
                        continue; // a bar too short to see (3.2 m/s of steering loss)
                    const QColor before =
                        image.pixelColor(int(box.left()) - 7, int(box.center().y())); // past the 4 px gap
                    const QColor bar = sets[j]->color();
                    QVERIFY2(std::abs(before.red() - bar.red()) + std::abs(before.green() - bar.green()) +
                                     std::abs(before.blue() - bar.blue()) <
                                 40,
                             qPrintable(at + QStringLiteral(" after ") + before.name()));
                }
        }
    }

    // A chart drawn again for another solution draws what a new chart draws: the window keeps its charts
    // from example to example, and a batch export draws every example with one chart of each kind. Whole
    // images compared, after the chart showed the scenario before.
    void redrawnChartDrawsWhatANewOneDraws_data()
    {
        QTest::addColumn<QString>("before");
        QTest::addColumn<QString>("after");
        QTest::addColumn<int>("kind");
        const std::pair<const char*, const char*> pairs[] = {{"4.1", "4.2"},
                                                             {"4.2", "4.3"},
                                                             {"4.3", "4.1"},
                                                             {"sounding-rocket-drag", "gravity-turn"},
                                                             {"gravity-turn", "lifting-ascent"},
                                                             {"lifting-ascent", "4.2"}};
        for (const auto& [before, after] : pairs)
            for (ui::ChartKind kind : ui::allChartKinds()) {
                // Without a polar of its own the polar chart keeps the one shown before (or typed in): a
                // setting of the view, not drawn from the solution; the batch makes that chart new each time.
                if (kind == ui::ChartKind::Aerodynamics &&
                    !ui::chartApplies(kind, model::solve(test::scenarioNamed(after))))
                    continue;
                QTest::addRow("%s then %s %s", before, after, qPrintable(ui::chartFileName(kind)))
                    << QString(before) << QString(after) << int(kind);
            }
    }
    void redrawnChartDrawsWhatANewOneDraws()
    {
        QFETCH(QString, before);
        QFETCH(QString, after);
        QFETCH(int, kind);
        const model::Solution first = model::solve(test::scenarioNamed(before));
        const model::Solution second = model::solve(test::scenarioNamed(after));
        QVERIFY(first.ok() && second.ok());
        // At the export size, and as narrow as texts give way (short axis titles, titles on lines, legends in
        // rows: those of the scenario before must not stay).
        for (const QSize size : {QSize(1200, 800), QSize(450, 610)}) {
            auto fresh = ui::makeChart(ui::ChartKind(kind));
            fresh->setSolution(second);
            const QImage expected = ui::renderChart(*fresh, size);
            auto reused = ui::makeChart(ui::ChartKind(kind));
            reused->setSolution(first);
            (void)ui::renderChart(*reused, size);
            reused->setSolution(second);
            const QImage drawn = ui::renderChart(*reused, size);
            QCOMPARE(drawn.size(), expected.size());
            int differing = 0;
            for (int y = 0; y < drawn.height(); ++y)
                for (int x = 0; x < drawn.width(); ++x)
                    differing += drawn.pixel(x, y) != expected.pixel(x, y);
            if (differing) { // both pictures, to look at
                const QString stem =
                    QDir::temp().filePath(QStringLiteral("redrawn-%1-%2-%3-%4")
                                              .arg(before, after, ui::chartFileName(ui::ChartKind(kind)))
                                              .arg(size.width()));
                expected.save(stem + QStringLiteral("-new.png"));
                drawn.save(stem + QStringLiteral("-redrawn.png"));
                qWarning("pictures: %s-{new,redrawn}.png", qPrintable(stem));
            }
            QCOMPARE(differing, 0);
        }
    }

    // The given split lies on the curve of the given proportions, the optimum at the top of the curve of
    // the optimal split of the upper stages (with three or more; of the one curve with two), both in the
    // chart's own pixels. Saturn V's optimum was drawn 310 m/s above its only curve, whose upper stages kept
    // their given proportions.
    void markedSplitsOnTheirCurves_data() { scenarios({"4.2", "4.3", "saturn-v"}); }
    void markedSplitsOnTheirCurves()
    {
        QFETCH(QString, name);
        const auto made = solvedChart(name, int(ui::ChartKind::Staging));
        auto* chart = qobject_cast<ui::StagingChart*>(made.get());
        QVERIFY(chart);
        (void)ui::renderChart(*chart, QSize(1200, 800));
        QChart* c = chart->chart();
        const bool many = name == u"saturn-v";
        QCOMPARE(chart->optimalUpperSweep()->isVisible(), many);
        QLineSeries* optimal = many ? chart->optimalUpperSweep() : chart->sweep();
        auto pixelsFrom = [c](QLineSeries* curve, QPointF point) {
            const QPointF p = c->mapToPosition(point, curve);
            const QList<QPointF> drawn = curve->points();
            double best = std::numeric_limits<double>::infinity();
            for (qsizetype k = 1; k < drawn.size(); ++k)
                best = std::min(best, distanceToSegment(p, c->mapToPosition(drawn[k - 1], curve),
                                                        c->mapToPosition(drawn[k], curve)));
            return best;
        };
        QCOMPARE(chart->givenSplit()->count(), 1);
        QCOMPARE(chart->optimum()->count(), 1);
        const QPointF given = chart->givenSplit()->at(0), optimum = chart->optimum()->at(0);
        QVERIFY2(pixelsFrom(chart->sweep(), given) < 1.0,
                 qPrintable(QString::number(pixelsFrom(chart->sweep(), given))));
        QVERIFY2(pixelsFrom(optimal, optimum) < 1.0,
                 qPrintable(QString::number(pixelsFrom(optimal, optimum))));
        // The top of every curve drawn: no point of any lies above the optimum by more than half a pixel.
        const double top = c->mapToPosition(optimum, optimal).y();
        for (QLineSeries* curve : {chart->sweep(), chart->optimalUpperSweep()})
            for (const QPointF& p : curve->points())
                QVERIFY(c->mapToPosition(p, curve).y() > top - 0.5);
    }

    // The point the book marks in Fig. 4-11, ε = 0.1 and λ = 0.05: on the ε = 0.1 curve in the chart's
    // pixels, labelled with the book's 5 837.73 m/s (3 000 ln 7, worked out here by hand: μ = 1.05 / 0.15);
    // gone with a family without ε = 0.1.
    void bookPointOfFigure411()
    {
        const auto made = solvedChart(QStringLiteral("4.1"), int(ui::ChartKind::PayloadRatioMap));
        auto* map = qobject_cast<ui::PayloadRatioMapChart*>(made.get());
        QVERIFY(map);
        (void)ui::renderChart(*map, QSize(1200, 800));
        QCOMPARE(map->bookPoint()->count(), 1);
        QVERIFY(map->bookPoint()->isVisible());
        const QPointF book = map->bookPoint()->at(0);
        QCOMPARE(book.x(), 0.05);
        QVERIFY(std::abs(3000.0 * book.y() - 3000.0 * std::log(1.05 / 0.15)) < 1e-9);
        QLineSeries* tenth = map->familySeries()[1];
        QCOMPARE(map->family()[1], 0.1);
        QChart* c = map->chart();
        const QPointF at = c->mapToPosition(book, map->bookPoint());
        const QList<QPointF> drawn = tenth->points();
        double nearest = 1e9;
        for (qsizetype k = 1; k < drawn.size(); ++k)
            nearest = std::min(nearest, distanceToSegment(at, c->mapToPosition(drawn[k - 1], tenth),
                                                          c->mapToPosition(drawn[k], tenth)));
        QVERIFY2(nearest < 0.5, qPrintable(QString::number(nearest)));
        bool labelled = false;
        for (QGraphicsItem* item : map->scene()->items())
            if (auto* text = dynamic_cast<QGraphicsSimpleTextItem*>(item))
                labelled =
                    labelled || (text->isVisible() && text->text().contains(QStringLiteral("5,837.73 m/s")));
        QVERIFY(labelled);
        map->setFamily({0.05, 0.2}, 0.5);
        (void)ui::renderChart(*map, QSize(1200, 800));
        QVERIFY(!map->bookPoint()->isVisible());
    }

    // Fig. 4-11 marks Example 4.3's two stages as one of the same masses: at λ = m_PL / (m_0 − m_PL) on
    // its ε curve, where I_sp ln((1 + λ) / (ε + λ)) is the solution's single-stage ΔV (the book's 4 597.4
    // m/s), with a label; the book's own point names its λ and ε. Nothing for one stage, or for stages of
    // different I_sp (Example 4.2).
    void mapMarksTheSingleStageEquivalent()
    {
        const model::Solution solution = model::solve(test::scenarioNamed(QStringLiteral("4.3")));
        QVERIFY(solution.ok() && solution.singleStageIdealVelocity);
        ui::PayloadRatioMapChart chart;
        chart.setSolution(solution);
        (void)ui::renderChart(chart, QSize(1200, 800));
        QScatterSeries* single = chart.singleStagePoint();
        QVERIFY(single->isVisible());
        QCOMPARE(single->points().size(), qsizetype(1));
        const QPointF p = single->points().front();
        const double lambda =
            solution.vehicle.payloadMass / (solution.launchMass - solution.vehicle.payloadMass);
        ASCENT_COMPARE_NEAR(p.x(), lambda, 1e-12);
        const double isp = solution.vehicle.stages.front().isp;
        const double eps = solution.stages.front().ratios.structuralRatio;
        ASCENT_COMPARE_NEAR(isp * std::log((1.0 + p.x()) / (eps + p.x())), *solution.singleStageIdealVelocity,
                            1e-9);
        ASCENT_COMPARE_NEAR(*solution.singleStageIdealVelocity, 4597.4, 1e-5); // the book, to its 0.1 m/s
        QStringList texts;
        for (const QGraphicsItem* item : chart.scene()->items())
            if (const auto* t = dynamic_cast<const QGraphicsSimpleTextItem*>(item); t && t->isVisible())
                texts << t->text();
        const QString joined = texts.join(u'|');
        QVERIFY2(joined.contains(QStringLiteral("one stage of the same masses: λ = ")), qPrintable(joined));
        QVERIFY2(joined.contains(QStringLiteral("ΔV = 4,597.4 m/s")), qPrintable(joined));
        QVERIFY2(joined.contains(QStringLiteral("the book's point, λ = 0.05, ε = 0.1:")), qPrintable(joined));
        for (const char* other : {"4.1", "4.2"}) {
            ui::PayloadRatioMapChart map;
            map.setSolution(model::solve(test::scenarioNamed(QString::fromLatin1(other))));
            QVERIFY(!map.singleStagePoint()->isVisible());
        }
    }

    // A design point near the end of the λ axis widens the axis past its last tick (room for its marker):
    // every curve of Fig. 4-11 still runs to the axis's end, and follows (4.87) of its own ε there, V_f /
    // I_sp = ln((1 + λ) / (ε + λ)) worked out here from the logarithm, not by the chart's sampler. Drawn
    // again for a design point far from the end, the curves end at the axis's end again (the family sampled
    // anew).
    void mapCurvesReachTheLambdaAxisEnd()
    {
        const auto solved = [](double lambda) {
            model::Scenario scenario;
            scenario.payloadMass = lambda * 1000.0; // against a 1 000 kg stage
            model::StageInput stage;
            stage.emptyMass = 200.0; // ε = 0.2: a curve of its own beside the family's
            stage.propellantMass = 800.0;
            stage.isp = 3000.0;
            scenario.stages.push_back(stage);
            return model::solve(scenario);
        };
        auto chart = ui::makeChart(ui::ChartKind::PayloadRatioMap);
        auto* map = qobject_cast<ui::PayloadRatioMapChart*>(chart.get());
        QVERIFY(map);
        map->setFamily({0.1, 0.3}, 0.5);
        for (const double lambda : {98.5, 0.3, 98.5}) {
            const model::Solution solution = solved(lambda);
            QVERIFY(solution.ok());
            chart->setSolution(solution);
            (void)ui::renderChart(*chart, QSize(1200, 800));
            const auto* axis = qobject_cast<QValueAxis*>(chart->chart()->axes(Qt::Horizontal).constFirst());
            QVERIFY(axis);
            if (lambda > 90.0)
                QVERIFY2(axis->max() > 100.0, qPrintable(QString::number(axis->max()))); // widened past 100
            int curves = 0;
            for (QAbstractSeries* series : chart->chart()->series()) {
                auto* line = qobject_cast<QLineSeries*>(series);
                if (!line || !line->isVisible() || ui::sampledPoints(line).size() < 10)
                    continue;
                ++curves;
                const auto k = std::find(map->familySeries().begin(), map->familySeries().end(), line) -
                               map->familySeries().begin();
                const bool family = std::size_t(k) < map->familySeries().size();
                const double eps = family ? map->family()[std::size_t(k)] : 0.2;
                const QPointF end = ui::sampledPoints(line).constLast();
                QVERIFY2(std::abs(end.x() - axis->max()) < 1e-6 * axis->max(),
                         qPrintable(QStringLiteral("λ = %1: %2 ends at %3 of %4")
                                        .arg(lambda)
                                        .arg(line->name())
                                        .arg(end.x())
                                        .arg(axis->max())));
                QVERIFY(line->points().constLast() == end); // drawn to there, not only sampled
                const double x = end.x();
                QVERIFY2(std::abs(end.y() - std::log((1.0 + x) / (eps + x))) < 1e-12,
                         qPrintable(QStringLiteral("ε = %1: %2").arg(eps).arg(end.y(), 0, 'g', 17)));
            }
            QCOMPARE(curves, 3); // ε = 0.1 and 0.3 of the family, the stage's 0.2
        }
    }

    // A chart that takes its solution while hidden (a tab not shown) is not laid out until it is shown, then
    // at the size it is shown at: it draws what a chart shown all along draws.
    void hiddenChartLaidOutWhenShown()
    {
        const model::Solution solution = model::solve(test::scenarioNamed(QStringLiteral("4.2")));
        QVERIFY(solution.ok());
        const auto settle = [] {
            for (int i = 0; i < 20; ++i)
                QCoreApplication::processEvents();
        };
        auto shown = ui::makeChart(ui::ChartKind::VelocityAltitude);
        auto hidden = ui::makeChart(ui::ChartKind::VelocityAltitude);
        for (ui::SolutionChart* chart : {shown.get(), hidden.get()}) {
            chart->setAttribute(Qt::WA_DontShowOnScreen);
            chart->resize(900, 600);
        }
        shown->show();
        settle();
        shown->setSolution(solution);
        hidden->setSolution(solution);
        settle();
        QVERIFY(shown->chart()->layout()->isActivated());
        QVERIFY(!hidden->chart()->layout()->isActivated()); // nothing laid out while hidden
        hidden->show();
        settle();
        QVERIFY(hidden->chart()->layout()->isActivated());
        QCOMPARE(hidden->chart()->plotArea(), shown->chart()->plotArea());
        QCOMPARE(hidden->grab().toImage(), shown->grab().toImage());
    }

    // The Fig. 4-11 family and the staging sweep keep their samples for CSV, not the points drawn.
    void csvHasEverySample()
    {
        const model::Solution solution = model::solve(model::textbookExample("4.2")->scenario);
        for (ui::ChartKind kind : {ui::ChartKind::PayloadRatioMap, ui::ChartKind::Staging}) {
            auto chart = ui::makeChart(kind);
            chart->setSolution(solution);
            const ui::ChartTable table = chart->table();
            QVERIFY(!table.columns.empty());
            QVERIFY2(table.columns.front().numbers.size() >= 1000, qPrintable(ui::chartFileName(kind)));
        }
    }
};

QTEST_MAIN(TestChartLines)
#include "tst_chart_lines.moc"
