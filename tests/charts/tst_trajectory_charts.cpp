// The charts of the numerical flight, read as a person reads them: the points of the series, the markers,
// the bars, the bands and the titles, against the model's own numbers for the book's examples and the
// example files with air, drag and a gravity turn.
#include "scenario_test_support.hpp"
#include "tolerance.hpp"

#include <ascent/charts/aerodynamics_chart.hpp>
#include <ascent/charts/chart_export.hpp>
#include <ascent/charts/flight_conditions_chart.hpp>
#include <ascent/charts/flight_history_chart.hpp>
#include <ascent/charts/flow_regime_chart.hpp>
#include <ascent/charts/losses_chart.hpp>
#include <ascent/charts/trajectory_chart.hpp>
#include <ascent/charts/velocity_altitude_chart.hpp>
#include <ascent/document/language.hpp>
#include <ascent/document/number_format.hpp>
#include <ascent/document/scenario_file.hpp>
#include <ascent/model/aerodynamics.hpp>
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>

#include <QAbstractSeries>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QSet>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QXYSeries>
#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace ascent;
using ui::FlowRegimeChart;
using ui::LossesChart;

namespace {

model::Solution solved(const QString& name)
{
    const model::Solution s = model::solve(test::scenarioNamed(name));
    if (!s.ok() || !s.numerical)
        qFatal("%s: no numerical flight", qPrintable(name));
    return s;
}

void addFlights()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<bool>("vertical");
    QTest::addRow("Example 4.1") << "4.1" << true;
    QTest::addRow("Example 4.2") << "4.2" << true;
    QTest::addRow("Example 4.1 with drag (sounding-rocket-drag)") << "sounding-rocket-drag" << true;
    QTest::addRow("Example 4.2 in a gravity turn (gravity-turn)") << "gravity-turn" << false;
}

bool allFinite(const QChart* chart)
{
    for (const QAbstractSeries* series : chart->series())
        if (const auto* xy = qobject_cast<const QXYSeries*>(series))
            for (const QPointF& p : xy->points())
                if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
                    return false;
    return true;
}

} // namespace

class TestTrajectoryCharts : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { ui::Language::apply(QStringLiteral("en")); }

    void trajectoryEndsWhereTheModelEnds_data() { addFlights(); }
    void trajectoryEndsWhereTheModelEnds()
    {
        QFETCH(QString, name);
        QFETCH(bool, vertical);
        const model::Solution s = solved(name);
        const model::NumericalFlight& f = *s.numerical;
        ui::TrajectoryChart chart;
        chart.setSolution(s);
        QCOMPARE(chart.isVertical(), vertical);
        const QList<QPointF> points = ui::sampledPoints(chart.numericalSeries());
        QCOMPARE(points.size(), qsizetype(f.curves.time.size()));
        QVERIFY(f.impact);
        QVERIFY(f.apogee);
        // The line ends on the ground where the model's flight ends; the horizontal axis is the downrange in
        // km, or the time in s for a vertical flight.
        const double impactX = vertical ? f.impact->time : f.impact->downrange / 1000.0;
        ASCENT_COMPARE_NEAR(points.back().x(), impactX, 1e-12);
        ASCENT_COMPARE_NEAR(points.back().y(), f.impact->altitude / 1000.0, 1e-12);
        QVERIFY(std::abs(points.back().y()) < 1e-6);
        QCOMPARE(chart.impactMarker()->points().size(), 1);
        ASCENT_COMPARE_NEAR(chart.impactMarker()->points().front().x(), impactX, 1e-12);
        // The apogee marker is the model's, and the line's highest point.
        const QPointF apogee = chart.apogeeMarker()->points().value(0);
        ASCENT_COMPARE_NEAR(apogee.y(), f.apogee->altitude / 1000.0, 1e-12);
        ASCENT_COMPARE_NEAR(apogee.x(), vertical ? f.apogee->time : f.apogee->downrange / 1000.0, 1e-12);
        const auto highest = std::max_element(points.begin(), points.end(),
                                              [](QPointF a, QPointF b) { return a.y() < b.y(); });
        ASCENT_COMPARE_NEAR(highest->y(), apogee.y(), 1e-9);
        QCOMPARE(chart.burnoutMarkers()->points().size(), qsizetype(s.stages.size()));
        if (!vertical)
            QVERIFY(impactX > 100.0); // a gravity turn goes downrange
        QVERIFY(
            chart.chart()->title().contains(vertical ? QStringLiteral("time") : QStringLiteral("downrange")));
        QVERIFY(allFinite(chart.chart()));
        // The CSV holds every sample.
        const ui::ChartTable table = chart.table();
        QCOMPARE(table.columns.size(), std::size_t(5));
        QCOMPARE(table.columns[0].numbers.size(), f.curves.time.size());
    }

    // With inverse-square gravity V(t) carries the circular velocity at the burnout altitude as a level
    // line inside the plot; without an orbit there is none.
    void circularVelocityOnVelocityChart()
    {
        const model::Solution s = solved(QStringLiteral("gravity-turn"));
        QVERIFY(s.orbit);
        ui::VelocityAltitudeChart chart;
        chart.resize(1000, 700);
        chart.setSolution(s);
        QLineSeries* line = chart.circularVelocityLine();
        QVERIFY(line->isVisible());
        const QList<QPointF> points = ui::sampledPoints(line);
        QCOMPARE(points.size(), qsizetype(2));
        for (const QPointF& p : points)
            QCOMPARE(p.y(), s.orbit->circularVelocity);
        auto* axis = qobject_cast<QValueAxis*>(line->attachedAxes().at(1));
        QVERIFY(axis && axis->max() >= s.orbit->circularVelocity);
        QVERIFY(line->name().contains(ui::formatNumber(s.orbit->circularVelocity, 0)));
        chart.setSolution(model::solve(model::textbookExample("4.2")->scenario));
        QVERIFY(!chart.circularVelocityLine()->isVisible());
    }

    void closedFormBesideNumerical()
    {
        // Example 4.1 through the air: the closed form (no air) flies higher than the numerical flight.
        const model::Solution s = solved(QStringLiteral("sounding-rocket-drag"));
        QVERIFY(s.closedForm && s.closedForm->apogeeAltitude && s.closedForm->burnoutVelocity);
        ui::TrajectoryChart trajectory;
        trajectory.setSolution(s);
        QVERIFY(trajectory.numericalSeries()->isVisible() &&
                ui::sampledPoints(trajectory.numericalSeries()).size() > 100);
        QVERIFY(trajectory.closedFormSeries()->isVisible() &&
                ui::sampledPoints(trajectory.closedFormSeries()).size() > 100);
        QCOMPARE(trajectory.closedFormSeries()->pen().style(), Qt::DashLine);
        QCOMPARE(trajectory.numericalSeries()->pen().style(), Qt::SolidLine);
        const QPointF closedApogee = trajectory.closedFormApogeeMarker()->points().value(0);
        ASCENT_COMPARE_NEAR(closedApogee.y(), *s.closedForm->apogeeAltitude / 1000.0, 1e-12);
        QVERIFY(closedApogee.y() > trajectory.apogeeMarker()->points().value(0).y() + 5.0);

        ui::FlightHistoryChart history;
        history.setSolution(s);
        for (QLineSeries* series : {history.numericalVelocity(), history.numericalAltitude(),
                                    history.closedFormVelocity(), history.closedFormAltitude()})
            QVERIFY(series->isVisible() && ui::sampledPoints(series).size() > 100);
        // The highest closed-form velocity is its burnout velocity (4.97), the numerical one is lower.
        double closedTop = 0.0, numericalTop = 0.0;
        for (const QPointF& p : ui::sampledPoints(history.closedFormVelocity()))
            closedTop = std::max(closedTop, p.y());
        for (const QPointF& p : ui::sampledPoints(history.numericalVelocity()))
            numericalTop = std::max(numericalTop, p.y());
        ASCENT_COMPARE_NEAR(closedTop, *s.closedForm->burnoutVelocity, 1e-12);
        ASCENT_COMPARE_NEAR(numericalTop, s.numerical->burnout->velocity, 1e-9);
        QVERIFY(numericalTop < closedTop - 10.0);
        QCOMPARE(ui::sampledPoints(history.numericalVelocity()).back().x(), s.numerical->curves.time.back());
    }

    // The edge of space, h = 100 km, is a line from one end of the x axis to the other, after a zoom out and
    // back too (it stopped at 1.02 times the flight's range, short of the axis's rounded end).
    void edgeOfSpaceSpansThePlot()
    {
        ui::TrajectoryChart trajectory;
        trajectory.setSolution(solved(QStringLiteral("gravity-turn")));
        (void)ui::renderChart(trajectory, QSize(1200, 800));
        QLineSeries* edge = nullptr;
        for (QAbstractSeries* s : trajectory.chart()->series())
            if (s->name().startsWith(QStringLiteral("edge of space")))
                edge = qobject_cast<QLineSeries*>(s);
        QVERIFY(edge && edge->isVisible());
        const auto* x = qobject_cast<QValueAxis*>(trajectory.chart()->axes(Qt::Horizontal).value(0));
        QVERIFY(x);
        const auto spans = [&] {
            const QList<QPointF> line = ui::sampledPoints(edge);
            return line.size() == 2 && line[0].x() <= x->min() && line[1].x() >= x->max() &&
                   line[0].y() == 100.0 && line[1].y() == 100.0;
        };
        QVERIFY(spans());
        trajectory.chart()->zoom(0.5);
        QVERIFY(spans());
        trajectory.resetZoom();
        QVERIFY(spans());
    }

    // The Mach number is drawn only where the air has a speed of sound: the gravity turn leaves the model's
    // atmosphere (1000 km) for most of its flight, and one line over that stretch read as a Mach number held
    // there. Every drawn segment joins two samples with no undefined one between them, and every defined
    // sample is drawn.
    void machOnlyWhereDefined()
    {
        const model::Solution s = solved(QStringLiteral("gravity-turn"));
        QVERIFY(s.numerical);
        const model::NumericalCurves& c = s.numerical->curves;
        ui::FlightConditionsChart chart;
        chart.setSolution(s);
        std::vector<QList<QPointF>> lines;
        for (QAbstractSeries* series : chart.chart()->series())
            if (auto* line = qobject_cast<QLineSeries*>(series);
                line && line->isVisible() && line->name() == chart.machSeries()->name())
                lines.push_back(ui::sampledPoints(line));
        QVERIFY2(lines.size() >= 2, "the flight leaves the air and comes back");
        std::size_t defined = 0;
        for (std::size_t k = 0; k < c.time.size(); ++k)
            defined += c.mach[k].has_value();
        std::size_t drawn = 0;
        for (const QList<QPointF>& points : lines) {
            drawn += std::size_t(points.size());
            for (qsizetype k = 1; k < points.size(); ++k)
                for (std::size_t i = 0; i < c.time.size(); ++i)
                    if (c.time[i] > points[k - 1].x() && c.time[i] < points[k].x())
                        QVERIFY2(c.mach[i].has_value(),
                                 qPrintable(QStringLiteral("t = %1 s").arg(c.time[i])));
        }
        QCOMPARE(drawn, defined);
    }

    void maxDynamicPressureMarked_data() { addFlights(); }
    void maxDynamicPressureMarked()
    {
        QFETCH(QString, name);
        QFETCH(bool, vertical);
        const model::Solution s = solved(name);
        ui::FlightConditionsChart chart;
        chart.setSolution(s);
        QVERIFY(allFinite(chart.chart()));
        const bool air = s.features.drag;
        QCOMPARE(chart.dynamicPressureSeries()->isVisible(), air);
        QCOMPARE(chart.machSeries()->isVisible(), air);
        QCOMPARE(chart.flightPathAngleSeries()->isVisible(), !vertical);
        if (!air) {
            QVERIFY(chart.chart()->title().contains(QStringLiteral("atmosphere")));
            return;
        }
        // The marker is the model's q_max, and no point of the line on the way up lies above it.
        const model::FlightPeak& peak = s.numerical->maxDynamicPressure;
        const QPointF marked = chart.maxDynamicPressureMarkers()->points().value(0);
        ASCENT_COMPARE_NEAR(marked.x(), peak.time, 1e-12);
        ASCENT_COMPARE_NEAR(marked.y(), peak.value / chart.pressureUnit(), 1e-12);
        // Kilopascals, megapascals where the flight reaches 1 MPa (up or down), and the axis says which.
        const double highest = std::max(peak.value, s.numerical->descentMaxDynamicPressure.value);
        QCOMPARE(chart.pressureUnit(), highest >= 1e6 ? 1e6 : 1e3);
        const QString unit = chart.pressureUnit() == 1e6 ? QStringLiteral("[MPa]") : QStringLiteral("[kPa]");
        QVERIFY(chart.chart()->axes(Qt::Vertical).constFirst()->titleText().endsWith(unit));
        const double apogeeTime = s.numerical->apogee->time;
        for (const QPointF& p : ui::sampledPoints(chart.dynamicPressureSeries()))
            if (p.x() <= apogeeTime)
                QVERIFY2(p.y() <= marked.y() * (1.0 + 1e-9), qPrintable(QString::number(p.x())));
        QVERIFY(peak.value > 1000.0);
    }

    void lossesAreTheModelsAndAddUp_data() { addFlights(); }
    void lossesAreTheModelsAndAddUp()
    {
        QFETCH(QString, name);
        const model::Solution s = solved(name);
        LossesChart chart;
        chart.setSolution(s);
        QBarSet* numerical = chart.numericalSet();
        QCOMPARE(numerical->count(), int(LossesChart::barCount));
        auto bar = [](QBarSet* set, LossesChart::Bar b) { return set->at(LossesChart::barIndex(b)); };
        const model::Losses& losses = *s.numerical->losses;
        QCOMPARE(bar(numerical, LossesChart::Ideal), s.numerical->idealVelocity);
        QCOMPARE(bar(numerical, LossesChart::Gravity), losses.gravity);
        QCOMPARE(bar(numerical, LossesChart::Drag), losses.drag);
        QCOMPARE(bar(numerical, LossesChart::Steering), losses.steering);
        QCOMPARE(bar(numerical, LossesChart::Achieved), s.numerical->burnout->velocity);
        // What the bars show adds up: ideal − gravity − drag − steering = achieved (4.70).
        const double sum = bar(numerical, LossesChart::Gravity) + bar(numerical, LossesChart::Drag) +
                           bar(numerical, LossesChart::Steering);
        ASCENT_COMPARE_NEAR(bar(numerical, LossesChart::Ideal) - sum, bar(numerical, LossesChart::Achieved),
                            1e-6);
        // The closed form as the second set: vertical in vacuum, all of its loss is gravity's.
        QBarSet* closed = chart.closedFormSet();
        QCOMPARE(closed->count(), int(LossesChart::barCount));
        QCOMPARE(bar(closed, LossesChart::Ideal), s.idealVelocity);
        QCOMPARE(bar(closed, LossesChart::Drag), 0.0);
        QCOMPARE(bar(closed, LossesChart::Achieved), *s.closedForm->burnoutVelocity);
        ASCENT_COMPARE_NEAR(bar(closed, LossesChart::Ideal) - bar(closed, LossesChart::Gravity),
                            bar(closed, LossesChart::Achieved), 1e-9);
        if (s.features.drag)
            QVERIFY(bar(numerical, LossesChart::Drag) > 1.0);
        else
            QCOMPARE(bar(numerical, LossesChart::Drag), 0.0);
    }

    void flowStripsCoverTheFlight_data() { addFlights(); }
    void flowStripsCoverTheFlight()
    {
        QFETCH(QString, name);
        const model::Solution s = solved(name);
        const model::NumericalCurves& c = s.numerical->curves;
        FlowRegimeChart chart;
        chart.setSolution(s);
        QVERIFY(allFinite(chart.chart()));
        for (const FlowRegimeChart::Strip strip :
             {FlowRegimeChart::Strip::SpeedBand, FlowRegimeChart::Strip::FlowRegime}) {
            std::vector<FlowRegimeChart::Band> bands;
            for (const FlowRegimeChart::Band& b : chart.bands())
                if (b.strip == strip)
                    bands.push_back(b);
            QVERIFY(!bands.empty());
            // From lift-off to the end, without gaps or overlaps.
            QCOMPARE(bands.front().begin, c.time.front());
            QCOMPARE(bands.back().end, c.time.back());
            for (std::size_t k = 0; k < bands.size(); ++k) {
                QVERIFY(bands[k].end > bands[k].begin);
                if (k > 0) {
                    QCOMPARE(bands[k].begin, bands[k - 1].end);
                    QVERIFY(bands[k].category != bands[k - 1].category);
                }
            }
            // Each sample whose neighbours share its category lies in a band of that category.
            for (std::size_t k = 1; k + 1 < c.time.size(); ++k) {
                auto category = [&](std::size_t i) {
                    if (strip == FlowRegimeChart::Strip::SpeedBand)
                        return c.speedBand[i] ? int(*c.speedBand[i]) : FlowRegimeChart::notDefined;
                    return c.flowRegime[i] ? int(*c.flowRegime[i]) : FlowRegimeChart::notDefined;
                };
                if (category(k - 1) != category(k) || category(k + 1) != category(k))
                    continue;
                const auto in = std::find_if(bands.begin(), bands.end(), [&](const FlowRegimeChart::Band& b) {
                    return b.begin <= c.time[k] && c.time[k] <= b.end;
                });
                QVERIFY(in != bands.end());
                QCOMPARE(in->category, category(k));
            }
            // The area of each category drawn is there and shown.
            for (const FlowRegimeChart::Band& b : bands)
                QVERIFY(chart.area(strip, b.category)->isVisible());
        }
        if (!s.features.drag) {
            // No air model: one band, not defined, says so.
            QVERIFY(chart.chart()->title().contains(QStringLiteral("atmosphere")));
            QCOMPARE(chart.bands().front().category, FlowRegimeChart::notDefined);
        } else {
            // The sounding rocket and the gravity turn both go supersonic.
            QVERIFY(
                std::any_of(chart.bands().begin(), chart.bands().end(), [](const FlowRegimeChart::Band& b) {
                    return b.strip == FlowRegimeChart::Strip::SpeedBand &&
                           b.category == int(model::SpeedBand::Supersonic);
                }));
        }
    }

    void speedBandChangesWhereMachCrossesTheLimit()
    {
        // The band boundary lies where the Mach number crosses 1.2 (linear between the samples).
        const model::Solution s = solved(QStringLiteral("sounding-rocket-drag"));
        const model::NumericalCurves& c = s.numerical->curves;
        FlowRegimeChart chart;
        chart.setSolution(s);
        const auto first = std::find_if(chart.bands().begin(), chart.bands().end(), [](const auto& b) {
            return b.strip == FlowRegimeChart::Strip::SpeedBand &&
                   b.category == int(model::SpeedBand::Supersonic);
        });
        QVERIFY(first != chart.bands().end());
        const auto k =
            std::size_t(std::upper_bound(c.time.begin(), c.time.end(), first->begin) - c.time.begin());
        QVERIFY(k > 0 && k < c.time.size());
        const double m0 = *c.mach[k - 1], m1 = *c.mach[k];
        QVERIFY(m0 < 1.2 && m1 >= 1.2);
        const double machAtBoundary =
            m0 + (m1 - m0) * (first->begin - c.time[k - 1]) / (c.time[k] - c.time[k - 1]);
        ASCENT_COMPARE_NEAR(machAtBoundary, 1.2, 1e-9);
    }

    // The Polar tab says its polar is a demonstration where the scenario has none of its own (Example 4.2),
    // and not where it draws a stage's polar (the lifting ascent).
    void polarSaysWhenItIsADemonstration()
    {
        ui::AerodynamicsChart chart;
        chart.resize(900, 600);
        chart.setSolution(solved(QStringLiteral("4.2")));
        QVERIFY(chart.demonstrationNote()->isVisibleTo(&chart));
        QVERIFY(chart.demonstrationNote()->text().contains(QStringLiteral("demonstration")));
        chart.setSolution(solved(QStringLiteral("lifting-ascent")));
        QVERIFY(chart.wholeTitle().contains(QStringLiteral("the polar of stage 1")));
        QVERIFY(!chart.demonstrationNote()->isVisibleTo(&chart));
    }

    void polarMarksItsOptimum()
    {
        ui::AerodynamicsChart chart;
        chart.resize(900, 600);
        auto check = [&](double zeroLift, double induced) {
            // (4.38), (4.41), (4.43) worked out here, and a search over the drawn points.
            const double optimalLift = std::sqrt(zeroLift / induced);
            const double best = optimalLift / (2.0 * zeroLift);
            const QPointF marked = chart.maxLiftToDragMarker()->points().value(0);
            ASCENT_COMPARE_NEAR(marked.x(), best, 1e-12);
            ASCENT_COMPARE_NEAR(marked.y(), optimalLift, 1e-12);
            const QPointF optimum = chart.optimumMarker()->points().value(0);
            ASCENT_COMPARE_NEAR(optimum.x(), 2.0 * zeroLift, 1e-12);
            ASCENT_COMPARE_NEAR(optimum.y(), optimalLift, 1e-12);
            double searched = 0.0;
            for (const QPointF& p : ui::sampledPoints(chart.liftToDragSeries()))
                searched = std::max(searched, p.x());
            QVERIFY(searched <= best * (1.0 + 1e-12));
            QVERIFY(searched >= best * (1.0 - 1e-4));
            // The polar passes through the optimum and starts at C_D0.
            const QList<QPointF> polar = ui::sampledPoints(chart.polarSeries());
            ASCENT_COMPARE_NEAR(polar.front().x(), zeroLift, 1e-12);
            QCOMPARE(polar.front().y(), 0.0);
            for (const QPointF& p : polar)
                ASCENT_COMPARE_NEAR(p.x(), zeroLift + induced * p.y() * p.y(), 1e-12);
            // The hypersonic polar (4.44): the induced part k |C_L|^n has one exponent along the whole curve,
            // read back from each point, and that exponent is the book's fit to this (C_L/C_D)max.
            const QList<QPointF> hypersonic = ui::sampledPoints(chart.hypersonicPolarSeries());
            QCOMPARE(hypersonic.size(), polar.size());
            const double n = 2.235 - 0.09567 * best;
            int read = 0;
            for (const QPointF& p : hypersonic) {
                if (p.y() < 0.05 || std::abs(p.y() - 1.0) < 0.05)
                    continue;
                ASCENT_COMPARE_NEAR(std::log((p.x() - zeroLift) / induced) / std::log(p.y()), n, 1e-9);
                ++read;
            }
            QVERIFY(read > 100);
            QCOMPARE(chart.table().columns.size(), std::size_t(4));
        };
        QCOMPARE(chart.zeroLiftDrag(), 0.02);
        QCOMPARE(chart.inducedDragFactor(), 0.05);
        check(0.02, 0.05);
        QVERIFY(chart.chart()->title().contains(QStringLiteral("0.02")));

        // Typed into the chart's own fields.
        chart.zeroLiftDragEdit()->selectAll();
        QTest::keyClicks(chart.zeroLiftDragEdit(), QStringLiteral("0.03"));
        chart.inducedDragFactorEdit()->selectAll();
        QTest::keyClicks(chart.inducedDragFactorEdit(), QStringLiteral("0.08"));
        QCOMPARE(chart.zeroLiftDrag(), 0.03);
        QCOMPARE(chart.inducedDragFactor(), 0.08);
        check(0.03, 0.08);
        // Not a valid k: the field is marked, the last polar stays.
        chart.inducedDragFactorEdit()->selectAll();
        QTest::keyClicks(chart.inducedDragFactorEdit(), QStringLiteral("-1"));
        QVERIFY(!chart.inducedDragFactorEdit()->styleSheet().isEmpty());
        QVERIFY(chart.chart()->title().contains(QStringLiteral("greater than zero")));
        check(0.03, 0.08);

        // An exported copy shows what the window shows.
        auto copy = ui::makeChart(ui::ChartKind::Aerodynamics);
        copy->copyViewSettings(chart);
        QCOMPARE(static_cast<ui::AerodynamicsChart*>(copy.get())->polar(), chart.polar());
        QVERIFY(!chart.zeroLiftDragEdit()->accessibleName().isEmpty());
        QVERIFY(chart.inducedDragFactorEdit()->toolTip().contains(QStringLiteral("(4.35")));
    }

    void noMassFlowSaysWhy()
    {
        // Example 4.3 has no mass flow: no time line, so nothing to integrate.
        const model::Solution s = model::solve(model::textbookExample("4.3")->scenario);
        QVERIFY(s.ok() && !s.numerical);
        for (ui::ChartKind kind :
             {ui::ChartKind::Trajectory, ui::ChartKind::FlightHistory, ui::ChartKind::FlightConditions,
              ui::ChartKind::Losses, ui::ChartKind::FlowRegime}) {
            auto chart = ui::makeChart(kind);
            chart->setSolution(s);
            QVERIFY2(chart->chart()->title().contains(QStringLiteral("mass flow")),
                     qPrintable(chart->chart()->title()));
            QVERIFY(allFinite(chart->chart()));
            for (const QAbstractSeries* series : chart->chart()->series())
                if (const auto* xy = qobject_cast<const QXYSeries*>(series))
                    QVERIFY(xy->count() == 0 || !xy->isVisible() || kind == ui::ChartKind::FlowRegime);
        }
    }

    void everyNewKindExports_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("kind");
        for (const char* name : {"sounding-rocket-drag", "gravity-turn"})
            for (ui::ChartKind kind :
                 {ui::ChartKind::Trajectory, ui::ChartKind::FlightHistory, ui::ChartKind::FlightConditions,
                  ui::ChartKind::Losses, ui::ChartKind::FlowRegime, ui::ChartKind::Aerodynamics})
                QTest::addRow("%s %s", name, qPrintable(ui::chartFileName(kind)))
                    << QString(name) << int(kind);
    }
    void everyNewKindExports()
    {
        QFETCH(QString, name);
        QFETCH(int, kind);
        const model::Solution s = solved(name);
        auto chart = ui::makeChart(ui::ChartKind(kind));
        chart->setSolution(s);
        QTemporaryDir dir;
        const QString keep = qEnvironmentVariable("ASCENT_TEST_OUTPUT");
        const QString path = (keep.isEmpty() ? dir.path() : keep) +
                             QStringLiteral("/%1-%2.png").arg(name, ui::chartFileName(ui::ChartKind(kind)));
        QString error;
        QVERIFY2(ui::exportChart(*chart, path, {QSize(1000, 700), QStringLiteral("png")}, &error),
                 qPrintable(error));
        const QImage image(path);
        QCOMPARE(image.size(), QSize(1000, 700));
        QSet<QRgb> colours;
        for (int y = 0; y < image.height(); y += 3)
            for (int x = 0; x < image.width(); x += 3)
                colours.insert(image.pixel(x, y));
        QVERIFY2(colours.size() > 50, qPrintable(QString::number(colours.size())));
        QVERIFY(!ui::chartCsv(*chart).isEmpty());
    }
};

QTEST_MAIN(TestTrajectoryCharts)
#include "tst_trajectory_charts.moc"
