// Runs drawn over a chart (the window's pinned runs, the scenarios of --compare): each run's curves are its
// own solution's, on the chart's axes, which reach every point of them; one legend entry a run, in the
// run's colour and dash; a live edit of the chart's own solution keeps the runs' series; a run with an
// error, or none, leaves nothing.
#include "scenario_test_support.hpp"

#include <ascent/charts/chart_export.hpp>
#include <ascent/charts/solution_chart.hpp>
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

QTEST_MAIN(TestOverlays)
#include "tst_overlays.moc"
