#include <ascent/charts/flight_history_chart.hpp>

#include "chart_support.hpp"
#include <ascent/document/number_format.hpp>

#include <QChart>
#include <QLegend>

#include <algorithm>
#include <cmath>

namespace ascent::ui {

using namespace ascent::model;

namespace {
const QColor velocityColor(0x1f, 0x5f, 0xbf);
const QColor altitudeColor(0xc8, 0x37, 0x1e);
const QColor closedVelocityColor(0x6f, 0x9b, 0xe0);
const QColor closedAltitudeColor(0xe8, 0x8a, 0x6e);

bool differ(double a, double b)
{
    return std::abs(a - b) > 1e-3 * std::max({1e-9, std::abs(a), std::abs(b)});
}
} // namespace

FlightHistoryChart::FlightHistoryChart(QWidget* parent)
    : SolutionChart(parent)
{
    const TimeVelocityAltitudeAxes axes = addTimeVelocityAltitudeAxes(chart());
    QChart* c = chart();
    m_timeAxis = axes.time;
    m_velocityAxis = axes.velocity;
    m_altitudeAxis = axes.altitude;
    colourAxis(m_velocityAxis, velocityColor);
    colourAxis(m_altitudeAxis, altitudeColor);
    m_closedVelocity = addLine(c, m_timeAxis, m_velocityAxis, closedVelocityColor, 2.0, Qt::DashLine);
    m_closedAltitude = addLine(c, m_timeAxis, m_altitudeAxis, closedAltitudeColor, 2.0, Qt::DashLine);
    m_velocity = addLine(c, m_timeAxis, m_velocityAxis, velocityColor, 2.4);
    m_altitude = addLine(c, m_timeAxis, m_altitudeAxis, altitudeColor, 2.4);
    m_closedBurnout =
        addMarkers(c, m_timeAxis, m_velocityAxis, QScatterSeries::MarkerShapeCircle, 9, closedVelocityColor);
    m_burnouts =
        addMarkers(c, m_timeAxis, m_velocityAxis, QScatterSeries::MarkerShapeCircle, 10, velocityColor);
    m_closedApogee =
        addMarkers(c, m_timeAxis, m_altitudeAxis, QScatterSeries::MarkerShapeStar, 15, closedAltitudeColor);
    m_apogee = addMarkers(c, m_timeAxis, m_altitudeAxis, QScatterSeries::MarkerShapeStar, 18, altitudeColor);
    for (QLineSeries* s : {m_velocity, m_closedVelocity})
        attachTooltip(s, [](QPointF p) {
            return tr("t = %1 s, V = %2 m/s").arg(formatNumber(p.x(), 2), formatNumber(p.y(), 1));
        });
    for (QLineSeries* s : {m_altitude, m_closedAltitude})
        attachTooltip(s, [](QPointF p) {
            return tr("t = %1 s, h = %2 km").arg(formatNumber(p.x(), 2), formatNumber(p.y(), 3));
        });
    c->legend()->setAlignment(Qt::AlignBottom);
    m_annotations = new Annotations(c);
    retranslate();
    applyPalette();
}

void FlightHistoryChart::showSolution(const Solution& /*solution: shown()*/)
{
    redraw();
    setTexts();
}

void FlightHistoryChart::redraw()
{
    FittedAxes fitted(chart()); // the ranges set once, with room for the marks
    const Solution& s = shown();
    m_annotations->clear();
    QList<QPointF> v, h, cv, ch, burnouts, closedBurnout, apogee, closedApogee;
    double tMax = 0.0, vMin = 0.0, vMax = 0.0, hMin = 0.0, hMax = 0.0;
    auto extend = [&](double t, double velocity, double altitude) {
        tMax = std::max(tMax, t);
        vMin = std::min(vMin, velocity);
        vMax = std::max(vMax, velocity);
        hMin = std::min(hMin, altitude);
        hMax = std::max(hMax, altitude);
    };
    if (s.numerical) {
        const NumericalCurves& c = s.numerical->curves;
        v.reserve(qsizetype(c.time.size()));
        h.reserve(qsizetype(c.time.size()));
        for (std::size_t k = 0; k < c.time.size(); ++k) {
            v.append({c.time[k], c.velocity[k]});
            h.append({c.time[k], c.altitude[k] / 1000.0});
            extend(c.time[k], c.velocity[k], c.altitude[k] / 1000.0);
        }
        for (const StageBurnout& b : s.numerical->stages)
            burnouts.append({b.point.time, b.point.velocity});
        if (const auto& a = s.numerical->apogee)
            apogee.append({a->time, a->altitude / 1000.0});
    }
    const FlightCurves& c = s.curves;
    for (std::size_t k = 0; k < c.time.size(); ++k) {
        cv.append({c.time[k], c.velocity[k]});
        ch.append({c.time[k], c.altitude[k] / 1000.0});
        extend(c.time[k], c.velocity[k], c.altitude[k] / 1000.0);
    }
    for (const FlightEvent& e : c.events) {
        if (e.kind == FlightEventKind::Apogee)
            closedApogee.append({e.time, e.altitude / 1000.0});
        else if (e.stage + 1 == int(s.stages.size()))
            closedBurnout.append({e.time, e.velocity});
    }
    setPoints(m_velocity, v);
    setPoints(m_altitude, h);
    setPoints(m_closedVelocity, cv);
    setPoints(m_closedAltitude, ch);
    setPoints(m_burnouts, burnouts);
    setPoints(m_closedBurnout, closedBurnout);
    setPoints(m_apogee, apogee);
    setPoints(m_closedApogee, closedApogee);
    QChart* ch0 = chart();
    for (QXYSeries* series :
         std::initializer_list<QXYSeries*>{m_velocity, m_altitude, m_closedVelocity, m_closedAltitude,
                                           m_burnouts, m_closedBurnout, m_apogee, m_closedApogee})
        showSeries(ch0, series, !sampledPoints(series).isEmpty(),
                   qobject_cast<QLineSeries*>(series) != nullptr);

    const bool several = burnouts.size() > 1;
    for (qsizetype i = 0; i < burnouts.size(); ++i) {
        const QString index = several ? QString::number(i + 1) : QString();
        m_annotations->add(
            burnouts[i], m_burnouts,
            tr("t_f%1 = %2 s, V_f%1 = %3 m/s")
                .arg(index, formatNumber(burnouts[i].x(), 2), formatNumber(burnouts[i].y(), 1)),
            Qt::AlignLeft);
    }
    if (!closedBurnout.isEmpty() &&
        (burnouts.isEmpty() || differ(closedBurnout.front().y(), burnouts.back().y())))
        m_annotations->add(closedBurnout.front(), m_closedBurnout,
                           tr("closed form: V_f = %1 m/s").arg(formatNumber(closedBurnout.front().y(), 1)),
                           Qt::AlignRight);
    if (!apogee.isEmpty())
        m_annotations->add(
            apogee.front(), m_apogee,
            tr("h_max = %1 km at t = %2 s")
                .arg(formatNumber(apogee.front().y(), 2), formatNumber(apogee.front().x(), 1)));
    if (!closedApogee.isEmpty() && (apogee.isEmpty() || differ(closedApogee.front().y(), apogee.front().y())))
        m_annotations->add(closedApogee.front(), m_closedApogee,
                           tr("closed form: h_max = %1 km").arg(formatNumber(closedApogee.front().y(), 2)),
                           Qt::AlignRight);
    fitAxis(m_timeAxis, 0.0, tMax > 0.0 ? tMax : 1.0, true);
    fitAxis(m_velocityAxis, vMin, vMax * 1.04, true);
    fitAxis(m_altitudeAxis, hMin, hMax * 1.04, true);
    fitted.apply();
    m_annotations->reposition();
}

ChartTable FlightHistoryChart::table() const
{
    ChartTable t;
    const NumericalCurves* n = shown().numerical ? &shown().numerical->curves : nullptr;
    const FlightCurves& c = shown().curves;
    t.columns = {
        {QStringLiteral("numerical_time_s"), tr("t [s], numerical"), n ? n->time : std::vector<double>{}},
        {QStringLiteral("numerical_velocity_m_s"), tr("V [m/s], numerical"),
         n ? n->velocity : std::vector<double>{}},
        {QStringLiteral("numerical_altitude_m"), tr("h [m], numerical"),
         n ? n->altitude : std::vector<double>{}},
        {QStringLiteral("closed_form_time_s"), tr("t [s], closed form"), c.time},
        {QStringLiteral("closed_form_velocity_m_s"), tr("V [m/s], closed form"), c.velocity},
        {QStringLiteral("closed_form_altitude_m"), tr("h [m], closed form"), c.altitude}};
    return t;
}

void FlightHistoryChart::retranslate()
{
    setTexts();
    if (!shown().stages.empty() && !isStale())
        redraw();
}

void FlightHistoryChart::setTexts()
{
    setChartLocale();
    const Solution& s = shown();
    QString title;
    if (!s.numerical && !s.stages.empty())
        title =
            s.curves.time.empty()
                ? tr("Velocity and altitude: %1").arg(noNumericalFlightReason(s))
                : tr("Velocity V(t) and altitude h(t), closed form only: %1").arg(noNumericalFlightReason(s));
    else
        // With runs drawn over it the dashes are not the closed form's alone: the legend tells them apart.
        title =
            overlays().empty()
                ? tr("Velocity V(t) and altitude h(t): numerical (solid) and closed form (dashed)")
                : tr("Velocity V(t) and altitude h(t): numerical (solid), closed form (light, dashed) and "
                     "the runs drawn beside it (their colours, see the legend)");
    if (isStale())
        title += staleSuffix();
    setChartTitle(title);
    setAxisTitle(m_timeAxis, tr("time t [s]"), QStringLiteral("t [s]"));
    setAxisTitle(m_velocityAxis, tr("velocity V [m/s]"), QStringLiteral("V [m/s]"));
    setAxisTitle(m_altitudeAxis, tr("altitude h [km]"), QStringLiteral("h [km]"));
    m_velocity->setName(tr("V, numerical"));
    m_altitude->setName(tr("h, numerical"));
    m_closedVelocity->setName(tr("V, closed form"));
    m_closedAltitude->setName(tr("h, closed form"));
    m_burnouts->setName(tr("burnout"));
    m_closedBurnout->setName(tr("burnout, closed form"));
    m_apogee->setName(tr("apogee h_max"));
    m_closedApogee->setName(tr("apogee, closed form"));
}

std::vector<SolutionChart::OverlayCurve> FlightHistoryChart::overlayCurves(const Solution& run) const
{
    // The run's numerical flight where it has one, else its closed form.
    OverlayCurve v{{}, m_timeAxis, m_velocityAxis, false, QStringLiteral("V [m/s]")};
    OverlayCurve h{{}, m_timeAxis, m_altitudeAxis, false, QStringLiteral("h [km]")};
    const auto put = [&](const auto& c) {
        v.points.reserve(qsizetype(c.time.size()));
        h.points.reserve(qsizetype(c.time.size()));
        for (std::size_t k = 0; k < c.time.size(); ++k) {
            v.points.append({c.time[k], c.velocity[k]});
            h.points.append({c.time[k], c.altitude[k] / 1000.0});
        }
    };
    if (run.numerical)
        put(run.numerical->curves);
    else
        put(run.curves);
    return {v, h};
}

} // namespace ascent::ui
