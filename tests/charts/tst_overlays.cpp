// Runs drawn over a chart (the window's pinned runs, the scenarios of --compare): each run's curves are its
// own solution's, on the chart's axes, which reach every point of them; one legend entry a run, in the
// run's colour and dash; a live edit of the chart's own solution keeps the runs' series; a run with an
// error, or none, leaves nothing.
#include "chart_readout.hpp"
#include "colour_bar.hpp"
#include "scenario_test_support.hpp"

#include <ascent/charts/chart_export.hpp>
#include <ascent/charts/solution_chart.hpp>
#include <ascent/charts/sweep_chart.hpp>
#include <ascent/charts/velocity_altitude_chart.hpp>
#include <ascent/model/solution.hpp>

#include <QBarCategoryAxis>
#include <QChart>
#include <QGraphicsTextItem>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>
#include <QtTest>

#include <functional>
#include <memory>

using namespace ascent;

namespace {

std::shared_ptr<const model::Solution> solved(const model::Scenario& scenario)
{
    return std::make_shared<const model::Solution>(model::solve(scenario));
}

std::shared_ptr<const model::Solution> solved(const char* name)
{
    return solved(test::scenarioNamed(QString::fromLatin1(name)));
}

/// The axis of the series along `orientation`.
QValueAxis* axisOf(QXYSeries* series, Qt::Orientation orientation)
{
    for (QAbstractAxis* axis : series->attachedAxes())
        if (axis->orientation() == orientation)
            return qobject_cast<QValueAxis*>(axis);
    return nullptr;
}

/// The names the legend shows, once the chart is drawn as an export draws it.
QStringList legendNames(ui::SolutionChart& chart)
{
    (void)ui::renderChart(chart, QSize(1000, 700));
    QStringList names;
    std::function<void(const QGraphicsItem*)> walk = [&](const QGraphicsItem* item) {
        for (const QGraphicsItem* child : item->childItems()) {
            if (const auto* text = dynamic_cast<const QGraphicsTextItem*>(child); text && text->isVisible())
                names << text->toPlainText();
            walk(child);
        }
    };
    walk(chart.chart()->legend());
    return names;
}

} // namespace

class TestOverlays : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void velocityAndAltitudeOfTheRuns();
    void aLiveEditKeepsTheRunsSeries();
    void everyChartThatOverlaysReachesItsRuns_data();
    void everyChartThatOverlaysReachesItsRuns();
    void nothingForARunWithAnError();
    void aSweepsVariantsHaveAColourBar();
    void aReadOutFollowsTheCursor();
    void valueAlongAPolyline();
};

// Example 4.1 with Example 4.2 over it: the run's V(t) and h(t) are 4.2's samples, on the velocity and
// altitude axes, which now reach 4.2's 1 603 km apogee at 605 s; the legend names the run once, and its
// line has the run's pen.
void TestOverlays::velocityAndAltitudeOfTheRuns()
{
    ui::VelocityAltitudeChart chart;
    chart.resize(1000, 700);
    const auto run = solved("4.2");
    chart.setOverlays({{QStringLiteral("two stages"), run, 2}});
    chart.setSolution(solved("4.1"));
    const std::vector<QXYSeries*>& series = chart.overlaySeries();
    QCOMPARE(series.size(), std::size_t(2));
    QList<QPointF> v, h;
    for (std::size_t k = 0; k < run->curves.time.size(); ++k) {
        v.append({run->curves.time[k], run->curves.velocity[k]});
        h.append({run->curves.time[k], run->curves.altitude[k] / 1000.0});
    }
    QCOMPARE(ui::sampledPoints(series[0]), v);
    QCOMPARE(ui::sampledPoints(series[1]), h);
    QCOMPARE(axisOf(series[0], Qt::Vertical), chart.velocitySeries().front()->attachedAxes().back());
    QCOMPARE(axisOf(series[1], Qt::Vertical), chart.altitudeSeries().front()->attachedAxes().back());
    QVERIFY(axisOf(series[0], Qt::Horizontal)->max() >= 605.4);
    QVERIFY(axisOf(series[1], Qt::Vertical)->max() >= 1602.9);
    const auto* line = qobject_cast<QLineSeries*>(series[0]);
    QVERIFY(line);
    QCOMPARE(line->pen().color(), ui::overlayPen(2).color());
    QCOMPARE(line->pen().dashPattern(), ui::overlayPen(2).dashPattern());
    QCOMPARE(legendNames(chart).count(QStringLiteral("two stages")), 1);
    // Runs differ in their dash as well as their colour.
    for (int a = 0; a < 8; ++a)
        for (int b = a + 1; b < 8; ++b) {
            QVERIFY(ui::overlayPen(a).color() != ui::overlayPen(b).color());
            QVERIFY(ui::overlayPen(a).dashPattern() != ui::overlayPen(b).dashPattern());
        }
    // None: the chart as without runs.
    chart.setOverlays({});
    QVERIFY(chart.overlaySeries().empty());
    QVERIFY(!legendNames(chart).contains(QStringLiteral("two stages")));
}

// Each frame of a live edit draws the chart's solution again: the runs' series stay the same objects with
// the same points, and stay last (the legend's order) after the chart made its own lines anew.
void TestOverlays::aLiveEditKeepsTheRunsSeries()
{
    ui::VelocityAltitudeChart chart;
    chart.resize(1000, 700);
    chart.setSolution(solved("4.2"));
    chart.setOverlays({{QStringLiteral("4.1"), solved("4.1"), 0}});
    const std::vector<QXYSeries*> before = chart.overlaySeries();
    model::Scenario edited = test::scenarioNamed(QStringLiteral("4.2"));
    edited.payloadMass = 250.0;
    chart.setSolution(solved(edited));
    QCOMPARE(chart.overlaySeries(), before);
    // One stage instead of two: the chart's lines are made anew, the runs' come after them again.
    chart.setSolution(solved("4.1"));
    const QList<QAbstractSeries*> all = chart.chart()->series();
    QCOMPARE(all.mid(all.size() - 2),
             QList<QAbstractSeries*>(chart.overlaySeries().begin(), chart.overlaySeries().end()));
    QVERIFY(!legendNames(chart).isEmpty());
    QCOMPARE(legendNames(chart).back(), QStringLiteral("4.1"));
}

void TestOverlays::everyChartThatOverlaysReachesItsRuns_data()
{
    QTest::addColumn<QString>("current");
    QTest::addColumn<QString>("run");
    QTest::addRow("4.1 under 4.2") << "4.1"
                                   << "4.2";
    QTest::addRow("4.2 under 4.3") << "4.2"
                                   << "4.3";
    QTest::addRow("drag under the gravity turn") << "sounding-rocket-drag"
                                                 << "gravity-turn";
    QTest::addRow("the gravity turn under the V-2") << "gravity-turn"
                                                    << "v2-vertical";
}

// Every chart kind: the ones that overlay draw the run where it has the chart's quantities, every point of
// it inside the axes' ranges (the bars' charts mark it on their bars); the others (the orbit, the flow
// regime, the polar) draw nothing for it.
void TestOverlays::everyChartThatOverlaysReachesItsRuns()
{
    QFETCH(QString, current);
    QFETCH(QString, run);
    const auto own = solved(test::scenarioNamed(current));
    const auto other = solved(test::scenarioNamed(run));
    QVERIFY(own->ok() && other->ok());
    int drawn = 0;
    for (ui::ChartKind kind : ui::allChartKinds()) {
        auto chart = ui::makeChart(kind);
        chart->resize(1000, 700);
        chart->setOverlays({{QStringLiteral("the run"), other, 1}});
        chart->setSolution(own);
        const QString name = ui::chartFileName(kind);
        if (!chart->overlaysRuns()) {
            QVERIFY2(chart->overlaySeries().empty(), qPrintable(name));
            continue;
        }
        drawn += int(!chart->overlaySeries().empty());
        for (QXYSeries* s : chart->overlaySeries()) {
            // Each point inside its axis: a value axis's range, or a bar chart's categories (their index).
            const auto inside = [](QAbstractAxis* axis, double v) {
                if (const auto* values = qobject_cast<QValueAxis*>(axis))
                    return v >= values->min() && v <= values->max();
                if (const auto* categories = qobject_cast<QBarCategoryAxis*>(axis))
                    return v >= 0.0 && v <= categories->count() - 1.0;
                return false;
            };
            QAbstractAxis *x = nullptr, *y = nullptr;
            for (QAbstractAxis* axis : s->attachedAxes())
                (axis->orientation() == Qt::Horizontal ? x : y) = axis;
            QVERIFY2(x && y, qPrintable(name));
            for (const QPointF& p : ui::sampledPoints(s)) {
                QVERIFY2(inside(x, p.x()), qPrintable(name));
                QVERIFY2(inside(y, p.y()), qPrintable(name));
            }
        }
        if (!chart->overlaySeries().empty())
            QCOMPARE(legendNames(*chart).count(QStringLiteral("the run")), 1);
    }
    QVERIFY(drawn >= 2); // V(t) or Fig. 4-11 at least, and the trajectory
}

void TestOverlays::nothingForARunWithAnError()
{
    model::Scenario broken = test::scenarioNamed(QStringLiteral("4.2"));
    broken.stages[0].propellantMass = -1.0;
    const auto run = solved(broken);
    QVERIFY(!run->ok());
    for (ui::ChartKind kind : ui::allChartKinds()) {
        auto chart = ui::makeChart(kind);
        chart->setSolution(solved("4.2"));
        chart->setOverlays({{QStringLiteral("broken"), run, 0}, {QStringLiteral("none"), nullptr, 1}});
        QVERIFY(chart->overlaySeries().empty());
    }
}

// A sweep's variants drawn on V(t): out of the legend, named by a colour bar below it, which reads the
// quantity and the two ends, is drawn in the sweep's colours (dark at the first value, light at the last),
// stays clear of the legend's names and of the plot, and goes with the variants.
void TestOverlays::aSweepsVariantsHaveAColourBar()
{
    ui::SweepResult sweep{QStringLiteral("payload_mass"), {}};
    for (double payload : {100.0, 200.0, 300.0}) {
        model::Scenario s = test::scenarioNamed(QStringLiteral("4.2"));
        s.payloadMass = payload;
        sweep.variants.push_back({payload, solved(s), {}});
    }
    ui::VelocityAltitudeChart chart;
    chart.resize(1000, 700);
    chart.setSolution(solved("4.2")); // 200 kg: that variant is the scenario itself
    const std::vector<ui::OverlayRun> runs = ui::sweepOverlays(sweep, 200.0);
    QCOMPARE(runs.size(), std::size_t(2));
    std::vector<ui::OverlayRun> all = runs;
    all.insert(all.begin(), {QStringLiteral("pinned"), solved("4.1"), 0});
    chart.setOverlays(all);
    const QStringList names = legendNames(chart); // drawn as an export draws it
    QVERIFY(names.contains(QStringLiteral("pinned")));
    for (const QString& name : names)
        QVERIFY2(!name.startsWith(QStringLiteral("m_PL")), qPrintable(name));
    const ui::ColourBar* bar = chart.colourBar();
    QVERIFY(bar);
    QCOMPARE(bar->text(), QStringLiteral("Variants of m_PL: 100 \u2013 300"));
    const QRectF box = bar->sceneBoundingRect();
    QVERIFY(chart.chart()->rect().contains(box));
    QVERIFY(box.top() > chart.chart()->plotArea().bottom());
    std::function<void(const QGraphicsItem*)> clear = [&](const QGraphicsItem* item) {
        for (const QGraphicsItem* child : item->childItems()) {
            if (child->isVisible() && dynamic_cast<const QGraphicsTextItem*>(child))
                QVERIFY2(!child->sceneBoundingRect().intersects(box),
                         qPrintable(static_cast<const QGraphicsTextItem*>(child)->toPlainText()));
            clear(child);
        }
    };
    clear(chart.chart()->legend());
    const QImage image = ui::renderChart(chart, QSize(1000, 700));
    const QRectF inner = bar->mapRectToScene(bar->barRect());
    const auto near = [](QColor a, QColor b) {
        return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue()) <
               40;
    };
    const double y = inner.center().y();
    QVERIFY(near(image.pixelColor(QPoint(int(inner.left() + 3), int(y))), ui::sweepColour(0.0)));
    QVERIFY(near(image.pixelColor(QPoint(int(inner.right() - 3), int(y))), ui::sweepColour(1.0)));
    // The pinned run alone: no bar, and its band of the margin given back.
    const QRectF plot = chart.chart()->plotArea();
    chart.setOverlays({all.front()});
    (void)ui::renderChart(chart, QSize(1000, 700));
    QVERIFY(!chart.colourBar());
    QVERIFY(chart.chart()->plotArea().height() > plot.height());
    // A chart that draws no runs shows no bar either.
    auto orbit = ui::makeChart(ui::ChartKind::Orbit);
    orbit->setSolution(solved("4.2"));
    orbit->setOverlays(runs);
    QVERIFY(!orbit->colourBar());
}

namespace {
void moveOver(ui::SolutionChart& chart, QPointF scene, Qt::MouseButtons buttons = Qt::NoButton)
{
    const QPointF at = chart.mapFromScene(scene);
    QMouseEvent move(QEvent::MouseMove, at, chart.viewport()->mapToGlobal(at), Qt::NoButton, buttons,
                     Qt::NoModifier);
    QCoreApplication::sendEvent(chart.viewport(), &move);
}

/// The number after "name: " on its line of the read-out ("V, coasting: 3,423.3 m/s" → 3423.3).
double readOut(const QString& text, const QString& name)
{
    for (const QString& line : text.split(u'\n'))
        if (line.startsWith(name + QStringLiteral(": ")))
            return QLocale(QLocale::English).toDouble(line.mid(name.size() + 2).section(u' ', 0, 0));
    return NAN;
}
} // namespace

// Over the plot, a guide at the cursor and the value of each line there: Example 4.2 coasts in vacuum under
// constant g_0 after its second burnout, so V there is V_f2 − g_0 (t − t_f2) and h follows the parabola;
// the read-out's numbers agree to their five digits. Off the plot, with a button held (a zoom) or after
// the cursor left, none.
void TestOverlays::aReadOutFollowsTheCursor()
{
    const auto solution = solved("4.2");
    ui::VelocityAltitudeChart chart;
    chart.resize(1000, 700);
    chart.setSolution(solution);
    chart.show();
    QVERIFY(QTest::qWaitForWindowExposed(&chart));
    QCoreApplication::processEvents();
    QLineSeries* anyLine = nullptr;
    for (QAbstractSeries* s : chart.chart()->series())
        if (auto* line = qobject_cast<QLineSeries*>(s); line && line->isVisible() && !anyLine)
            anyLine = line;
    QVERIFY(anyLine);
    const QPointF position = chart.chart()->mapToPosition(QPointF(257.0, 100.0), anyLine);
    moveOver(chart, chart.chart()->mapToScene(position));
    const ui::CursorReadout* readout = chart.readout();
    QVERIFY(readout && readout->isVisible());
    // The read-out against the coasting flight of `run` after its last burnout.
    const auto agrees = [&readout](const model::Solution& run) {
        const QString text = readout->text();
        if (!text.startsWith(QStringLiteral("t = ")))
            return text;
        const auto& last = run.numerical->stages.back().point; // Example 4.2's V(t): its numerical flight
        const double t =
            QLocale(QLocale::English).toDouble(text.section(u'\n', 0, 0).mid(4).section(u' ', 0, 0));
        const double dt = t - last.time, g0 = run.g0;
        const double v = readOut(text, QStringLiteral("V, coasting"));
        const double h = readOut(text, QStringLiteral("h, coasting"));
        const bool ok =
            dt > 0.0 && std::abs(v - (last.velocity - g0 * dt)) < 0.2 &&
            std::abs(h - (last.altitude + last.velocity * dt - g0 * dt * dt / 2.0) / 1000.0) < 0.2 &&
            std::isnan(readOut(text, QStringLiteral("V, stage 1"))); // burnt out long before
        return ok ? QString() : text;
    };
    QVERIFY(solution->numerical);
    QCOMPARE(agrees(*solution), QString());
    const QLineF guide = readout->guide();
    QCOMPARE(guide.x1(), guide.x2());
    QVERIFY(std::abs(guide.x1() - chart.chart()->mapToScene(position).x()) < 1.0);
    QVERIFY(chart.chart()->plotArea().contains(readout->box().topLeft()));
    // It hides none of the chart's labels (the burnouts', the apogee's) where a place is free: beside the
    // guide at the top, or at the bottom (at t = 40 s the top right is the second burnout's label).
    for (const double t : {257.0, 40.0, 580.0}) {
        moveOver(chart, chart.chart()->mapToScene(chart.chart()->mapToPosition(QPointF(t, 100.0), anyLine)));
        QVERIFY(readout->isVisible());
        for (const QGraphicsItem* item : chart.scene()->items())
            if (const auto* label = dynamic_cast<const QGraphicsSimpleTextItem*>(item);
                label && label->isVisible() && label->parentItem() == chart.chart())
                QVERIFY2(!label->sceneBoundingRect().intersects(readout->box()),
                         qPrintable(QStringLiteral("t = %1 s: %2").arg(t).arg(label->text())));
    }
    moveOver(chart, chart.chart()->mapToScene(position));
    // A new solution under the resting cursor: its numbers.
    model::Scenario heavier = test::scenarioNamed(QStringLiteral("4.2"));
    heavier.payloadMass = 300.0;
    const auto second = solved(heavier);
    chart.setSolution(second);
    QVERIFY(readout->isVisible());
    QCOMPARE(agrees(*second), QString());
    moveOver(chart, chart.chart()->mapToScene(position), Qt::LeftButton);
    QVERIFY(!readout->isVisible());
    moveOver(chart, chart.chart()->mapToScene(position));
    QVERIFY(readout->isVisible());
    moveOver(chart, QPointF(2.0, 2.0)); // the chart's margin
    QVERIFY(!readout->isVisible());
    moveOver(chart, chart.chart()->mapToScene(position));
    QEvent leave(QEvent::Leave);
    QCoreApplication::sendEvent(&chart, &leave);
    QVERIFY(!readout->isVisible());
}

void TestOverlays::valueAlongAPolyline()
{
    const QList<QPointF> line{{0, 0}, {1, 10}, {3, 30}, {3, 40}, {2, 50}};
    QCOMPARE(*ui::valueAlong(line, 0.5), 5.0);
    QCOMPARE(*ui::valueAlong(line, 2.0), 20.0); // the first segment that spans it
    QCOMPARE(*ui::valueAlong(line, 3.0), 30.0);
    QVERIFY(!ui::valueAlong(line, -0.1));
    QVERIFY(!ui::valueAlong(line, 3.5));
    QVERIFY(!ui::valueAlong({}, 1.0));
}

QTEST_MAIN(TestOverlays)
#include "tst_overlays.moc"
