#include <ascent/charts/trajectory_chart.hpp>

#include "chart_support.hpp"
#include <ascent/document/number_format.hpp>

#include <QChart>
#include <QLegend>

#include <algorithm>
#include <cmath>

namespace ascent::ui {

using namespace ascent::model;

namespace {
const QColor numericalColor(0xc8, 0x37, 0x1e);
const QColor closedFormColor(0x55, 0x55, 0x55);
const QColor karmanColor(0x8a, 0x8a, 0xa0);

/// No point of the flight leaves the vertical through the pad (by more than a millimetre per kilometre).
bool isVerticalFlight(const NumericalFlight& f)
{
    double across = 0.0, up = 1.0;
    for (std::size_t k = 0; k < f.curves.time.size(); ++k) {
        across = std::max(across, std::abs(f.curves.downrange[k]));
        up = std::max(up, std::abs(f.curves.altitude[k]));
    }
    return across <= 1e-6 * up;
}
} // namespace

TrajectoryChart::TrajectoryChart(QWidget* parent)
    : SolutionChart(parent)
{
    QChart* c = chart();
    m_xAxis = new QValueAxis;
    m_altitudeAxis = new QValueAxis;
    c->addAxis(m_xAxis, Qt::AlignBottom);
    c->addAxis(m_altitudeAxis, Qt::AlignLeft);
    m_karman = addLine(c, m_xAxis, m_altitudeAxis, karmanColor, 1.2, Qt::DotLine);
    m_closedForm = addLine(c, m_xAxis, m_altitudeAxis, closedFormColor, 2.0, Qt::DashLine);
    m_numerical = addLine(c, m_xAxis, m_altitudeAxis, numericalColor, 2.4);
    m_burnouts =
        addMarkers(c, m_xAxis, m_altitudeAxis, QScatterSeries::MarkerShapeCircle, 10, numericalColor);
    m_pitchOver = addMarkers(c, m_xAxis, m_altitudeAxis, QScatterSeries::MarkerShapeRotatedRectangle, 11,
                             QColor(0xe8, 0x8a, 0x1a));
    m_apogee = addMarkers(c, m_xAxis, m_altitudeAxis, QScatterSeries::MarkerShapeStar, 18, numericalColor);
    m_impact =
        addMarkers(c, m_xAxis, m_altitudeAxis, QScatterSeries::MarkerShapeTriangle, 12, numericalColor);
    m_closedApogee =
        addMarkers(c, m_xAxis, m_altitudeAxis, QScatterSeries::MarkerShapeStar, 16, closedFormColor);
    for (QLineSeries* s : {m_numerical, m_closedForm})
        attachTooltip(s, [this](QPointF p) {
            return m_vertical
                       ? tr("t = %1 s, h = %2 km").arg(formatNumber(p.x(), 1), formatNumber(p.y(), 3))
                       : tr("x = %1 km, h = %2 km").arg(formatNumber(p.x(), 2), formatNumber(p.y(), 3));
        });
    // The line of the edge of space runs across the whole plot, zoomed or not.
    connect(m_xAxis, &QValueAxis::rangeChanged, this, &TrajectoryChart::spanKarmanLine);
    c->legend()->setAlignment(Qt::AlignBottom);
    m_annotations = new Annotations(c);
    retranslate();
    applyPalette();
}

double TrajectoryChart::across(double time, double downrange) const
{
    return m_vertical ? time : downrange / 1000.0;
}

void TrajectoryChart::showSolution(const Solution& solution)
{
    m_vertical = !solution.numerical || isVerticalFlight(*solution.numerical);
    redraw();
    setTexts(); // the title and the axis say which kind of flight it is
}

void TrajectoryChart::redraw()
{
    FittedAxes fitted(chart()); // the ranges set once, with room for the marks
    const Solution& s = shown();
    m_annotations->clear();
    QList<QPointF> numerical, closed, burnouts, pitchOver, apogee, impact, closedApogee;
    double xMax = 0.0, hMax = 0.0, hMin = 0.0;
    auto extend = [&](QPointF p) {
        xMax = std::max(xMax, p.x());
        hMax = std::max(hMax, p.y());
        hMin = std::min(hMin, p.y());
    };
    if (s.numerical) {
        const NumericalCurves& c = s.numerical->curves;
        numerical.reserve(qsizetype(c.time.size()));
        for (std::size_t k = 0; k < c.time.size(); ++k) {
            numerical.append({across(c.time[k], c.downrange[k]), c.altitude[k] / 1000.0});
            extend(numerical.back());
        }
        for (const StageBurnout& b : s.numerical->stages)
            burnouts.append({across(b.point.time, b.point.downrange), b.point.altitude / 1000.0});
        for (const TrajectoryEvent& e : s.numerical->events)
            if (e.kind == TrajectoryEventKind::PitchOver)
                pitchOver.append({across(e.point.time, e.point.downrange), e.point.altitude / 1000.0});
        if (const auto& a = s.numerical->apogee)
            apogee.append({across(a->time, a->downrange), a->altitude / 1000.0});
        if (const auto& i = s.numerical->impact)
            impact.append({across(i->time, i->downrange), i->altitude / 1000.0});
    }
    // The closed form is the vertical ascent: over time where the numerical flight is vertical too, on the
    // line x = 0 above the pad otherwise.
    const FlightCurves& cf = s.curves;
    closed.reserve(qsizetype(cf.time.size()));
    for (std::size_t k = 0; k < cf.time.size(); ++k) {
        closed.append({across(cf.time[k], 0.0), cf.altitude[k] / 1000.0});
        extend(closed.back());
    }
    for (const FlightEvent& e : cf.events)
        if (e.kind == FlightEventKind::Apogee)
            closedApogee.append({across(e.time, 0.0), e.altitude / 1000.0});

    setPoints(m_numerical, numerical);
    setPoints(m_closedForm, closed);
    setPoints(m_burnouts, burnouts);
    setPoints(m_pitchOver, pitchOver);
    setPoints(m_apogee, apogee);
    setPoints(m_impact, impact);
    setPoints(m_closedApogee, closedApogee);
    QChart* c = chart();
    showSeries(c, m_numerical, !numerical.isEmpty());
    showSeries(c, m_closedForm, !closed.isEmpty());
    showSeries(c, m_burnouts, !burnouts.isEmpty(), false);
    showSeries(c, m_pitchOver, !pitchOver.isEmpty(), false);
    showSeries(c, m_apogee, !apogee.isEmpty(), false);
    showSeries(c, m_impact, !impact.isEmpty(), false);
    showSeries(c, m_closedApogee, !closedApogee.isEmpty(), false);

    const double karman = karmanLineAltitude / 1000.0;
    const bool showKarman = hMax >= 0.8 * karman;
    showSeries(c, m_karman, showKarman); // across the x axis's range, once it is set (spanKarmanLine)

    const bool several = s.numerical && s.numerical->stages.size() > 1;
    for (std::size_t i = 0; i < std::size_t(burnouts.size()); ++i)
        m_annotations->add(
            burnouts[qsizetype(i)], m_burnouts,
            several ? tr("burnout %1: h = %2 km").arg(i + 1).arg(formatNumber(burnouts[qsizetype(i)].y(), 2))
                    : tr("burnout: h = %1 km").arg(formatNumber(burnouts[qsizetype(i)].y(), 2)),
            Qt::AlignRight | Qt::AlignBottom);
    if (!pitchOver.isEmpty() && s.numerical && s.numerical->pitchOverTime)
        m_annotations->add(pitchOver.front(), m_pitchOver,
                           tr("pitch-over at t = %1 s").arg(formatNumber(*s.numerical->pitchOverTime, 1)));
    if (!apogee.isEmpty()) {
        const FlightPoint& a = *s.numerical->apogee;
        m_annotations->add(
            apogee.front(), m_apogee,
            m_vertical
                ? tr("h_max = %1 km at t = %2 s")
                      .arg(formatNumber(a.altitude / 1000.0, 2), formatNumber(a.time, 1))
                : tr("h_max = %1 km at x = %2 km")
                      .arg(formatNumber(a.altitude / 1000.0, 2), formatNumber(a.downrange / 1000.0, 1)));
    }
    if (!impact.isEmpty()) {
        const FlightPoint& i = *s.numerical->impact;
        m_annotations->add(impact.front(), m_impact,
                           m_vertical
                               ? tr("impact at t = %1 s").arg(formatNumber(i.time, 1))
                               : tr("impact at x = %1 km, t = %2 s")
                                     .arg(formatNumber(i.downrange / 1000.0, 1), formatNumber(i.time, 1)),
                           Qt::AlignLeft);
    }
    // Where the two models give the same apogee one label says it.
    if (!closedApogee.isEmpty() &&
        (apogee.isEmpty() || std::abs(closedApogee.front().y() - apogee.front().y()) >
                                 1e-3 * std::max(1e-3, std::abs(apogee.front().y()))))
        m_annotations->add(closedApogee.front(), m_closedApogee,
                           tr("closed form: h_max = %1 km").arg(formatNumber(closedApogee.front().y(), 2)),
                           m_vertical ? Qt::AlignRight : Qt::AlignRight | Qt::AlignBottom);

    fitAxis(m_xAxis, 0.0, xMax > 0.0 ? xMax : 1.0, true);
    fitAxis(m_altitudeAxis, hMin, std::max(hMax, showKarman ? karman : 0.0) * 1.04, true);
    fitted.apply(); // the closed form's apogee on x = 0, the impact on h = 0
    spanKarmanLine();
    m_annotations->reposition();
}

void TrajectoryChart::spanKarmanLine()
{
    const double karman = karmanLineAltitude / 1000.0;
    setPoints(m_karman, m_karman->isVisible()
                            ? QList<QPointF>{{m_xAxis->min(), karman}, {m_xAxis->max(), karman}}
                            : QList<QPointF>{});
}

ChartTable TrajectoryChart::table() const
{
    ChartTable t;
    t.columns = {{QStringLiteral("time_s"), QStringLiteral("t [s]")},
                 {QStringLiteral("downrange_m"), QStringLiteral("x [m]")},
                 {QStringLiteral("altitude_m"), QStringLiteral("h [m]")},
                 {QStringLiteral("velocity_m_s"), QStringLiteral("V [m/s]")},
                 {QStringLiteral("flight_path_angle_deg"), QStringLiteral("γ [°]")}};
    if (shown().numerical) {
        const NumericalCurves& c = shown().numerical->curves;
        t.columns[0].numbers = c.time;
        t.columns[1].numbers = c.downrange;
        t.columns[2].numbers = c.altitude;
        t.columns[3].numbers = c.velocity;
        t.columns[4].numbers = c.flightPathAngleDeg;
    }
    return t;
}

void TrajectoryChart::retranslate()
{
    setTexts();
    if (!shown().stages.empty() && !isStale())
        redraw();
}

void TrajectoryChart::setTexts()
{
    setChartLocale();
    const Solution& s = shown();
    QString title;
    if (!s.numerical && s.curves.time.empty() && !s.stages.empty())
        title = tr("Trajectory: %1").arg(noNumericalFlightReason(s));
    else if (!s.numerical && !s.stages.empty())
        title =
            tr("Trajectory of the closed form: altitude h over time t (%1)").arg(noNumericalFlightReason(s));
    else if (m_vertical)
        title = tr("Trajectory of a vertical flight, which has no downrange: altitude h over time t");
    else
        title = tr("Trajectory: altitude h over downrange x (4.49, 4.50)");
    if (isStale())
        title += staleSuffix();
    setChartTitle(title);
    if (m_vertical)
        setAxisTitle(m_xAxis, tr("time t [s]"), QStringLiteral("t [s]"));
    else
        setAxisTitle(m_xAxis, tr("downrange x [km]"), QStringLiteral("x [km]"));
    setAxisTitle(m_altitudeAxis, tr("altitude h [km]"), QStringLiteral("h [km]"));
    m_numerical->setName(tr("numerical (4.55, 4.56)"));
    m_closedForm->setName(m_vertical ? tr("closed form: vertical, no air (4.96–4.110)")
                                     : tr("closed form: vertical ascent, x = 0"));
    m_karman->setName(tr("edge of space, h = 100 km"));
    m_burnouts->setName(tr("burnout"));
    m_pitchOver->setName(tr("pitch-over"));
    m_apogee->setName(tr("apogee h_max"));
    m_impact->setName(tr("impact"));
    m_closedApogee->setName(tr("apogee, closed form"));
}

std::vector<SolutionChart::OverlayCurve> TrajectoryChart::overlayCurves(const Solution& run) const
{
    // The run's numerical flight where it has one, else its closed form, over the axis the chart has now.
    OverlayCurve h{{}, m_xAxis, m_altitudeAxis, false, QStringLiteral("h [km]")};
    if (run.numerical) {
        const NumericalCurves& c = run.numerical->curves;
        for (std::size_t k = 0; k < c.time.size(); ++k)
            h.points.append({across(c.time[k], c.downrange[k]), c.altitude[k] / 1000.0});
    } else {
        const FlightCurves& c = run.curves;
        for (std::size_t k = 0; k < c.time.size(); ++k)
            h.points.append({across(c.time[k], 0.0), c.altitude[k] / 1000.0});
    }
    return {h};
}

} // namespace ascent::ui
