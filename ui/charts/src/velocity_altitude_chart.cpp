#include <ascent/charts/velocity_altitude_chart.hpp>

#include "chart_support.hpp"
#include <ascent/document/number_format.hpp>

#include <QChart>
#include <QPen>

#include <algorithm>

namespace ascent::ui {

using namespace ascent::model;

namespace {
const QColor velocityColors[] = {QColor(0x1f, 0x5f, 0xbf), QColor(0x16, 0x9c, 0xd8), QColor(0x2b, 0x3a, 0x8f),
                                 QColor(0x00, 0x87, 0x87)};
const QColor altitudeColors[] = {QColor(0xc8, 0x37, 0x1e), QColor(0xe8, 0x8a, 0x1a), QColor(0x96, 0x1e, 0x4b),
                                 QColor(0xb8, 0x6a, 0x00)};
} // namespace

VelocityAltitudeChart::VelocityAltitudeChart(QWidget* parent)
    : SolutionChart(parent)
{
    const TimeVelocityAltitudeAxes axes = addTimeVelocityAltitudeAxes(chart());
    QChart* c = chart();
    m_timeAxis = axes.time;
    m_velocityAxis = axes.velocity;
    m_altitudeAxis = axes.altitude;
    colourAxis(m_velocityAxis, velocityColors[0]);
    colourAxis(m_altitudeAxis, altitudeColors[0]);

    auto markers = [&](QScatterSeries::MarkerShape shape, double size, QColor color, QValueAxis* y) {
        auto* s = new QScatterSeries;
        s->setMarkerShape(shape);
        s->setMarkerSize(size);
        s->setColor(color);
        s->setBorderColor(Qt::black);
        c->addSeries(s);
        s->attachAxis(m_timeAxis);
        s->attachAxis(y);
        return s;
    };
    m_burnouts = markers(QScatterSeries::MarkerShapeCircle, 10, velocityColors[0], m_velocityAxis);
    m_burnoutAltitudes = markers(QScatterSeries::MarkerShapeCircle, 10, altitudeColors[0], m_altitudeAxis);
    m_apogee = markers(QScatterSeries::MarkerShapeStar, 18, altitudeColors[0], m_altitudeAxis);
    m_circular = new QLineSeries;
    QPen level(QColor(0x55, 0x55, 0x55));
    level.setWidthF(1.6);
    level.setStyle(Qt::DashDotLine);
    m_circular->setPen(level);
    c->addSeries(m_circular);
    m_circular->attachAxis(m_timeAxis);
    m_circular->attachAxis(m_velocityAxis);
    m_circular->setVisible(false);
    c->legend()->setAlignment(Qt::AlignBottom);
    m_annotations = new Annotations(c);
    retranslate();
    applyPalette();
}

void VelocityAltitudeChart::ensurePhases(std::size_t stages, std::size_t coasts)
{
    // The stages, the coast after the last, then each coast between two stages (coast_before): a line of
    // its own each, as a line series joins all its points.
    const std::size_t phases = stages + 1 + coasts;
    if (m_velocity.size() == phases && m_stages == stages)
        return;
    m_stages = stages;
    for (QLineSeries* s : m_velocity)
        chart()->removeSeries(s), delete s;
    for (QLineSeries* s : m_altitude)
        chart()->removeSeries(s), delete s;
    m_velocity.clear();
    m_altitude.clear();
    for (std::size_t k = 0; k < phases; ++k) {
        const bool coast = k >= stages;
        for (int which = 0; which < 2; ++which) {
            auto* s = new QLineSeries;
            QPen pen((which == 0 ? velocityColors : altitudeColors)[coast ? 0 : k % 4]);
            pen.setWidthF(2.2);
            if (coast)
                pen.setStyle(Qt::DashLine);
            s->setPen(pen);
            chart()->addSeries(s);
            s->attachAxis(m_timeAxis);
            s->attachAxis(which == 0 ? m_velocityAxis : m_altitudeAxis);
            const QString unit = which == 0 ? QStringLiteral("m/s") : QStringLiteral("km");
            attachTooltip(s, [unit](QPointF p) {
                return SolutionChart::tr("t = %1 s, %2 %3")
                    .arg(formatNumber(p.x(), 2), formatNumber(p.y(), 3), unit);
            });
            (which == 0 ? m_velocity : m_altitude).push_back(s);
        }
    }
    // Markers on top of the lines.
    chart()->removeSeries(m_circular);
    chart()->addSeries(m_circular);
    m_circular->attachAxis(m_timeAxis);
    m_circular->attachAxis(m_velocityAxis);
    for (QScatterSeries* s : {m_burnouts, m_burnoutAltitudes, m_apogee}) {
        chart()->removeSeries(s);
        chart()->addSeries(s);
        s->attachAxis(m_timeAxis);
        s->attachAxis(s == m_burnouts ? m_velocityAxis : m_altitudeAxis);
    }
    setTexts(); // the new series' names (retranslate() would draw again)
}

void VelocityAltitudeChart::showSolution(const Solution& /*solution: shown()*/)
{
    redraw();
    setChartTitle(titleText());
}

void VelocityAltitudeChart::redraw()
{
    FittedAxes fitted(chart()); // the ranges set once, with room for the marks
    const Solution& s = shown();
    const FlightCurves& c = s.curves;
    const std::size_t n = s.stages.size();
    // The series of each stage's coast before ignition, after the stages' and the final coast's.
    std::vector<std::size_t> coastSeries(n, 0);
    std::size_t coasts = 0;
    for (std::size_t i = 1; i < n && i < s.vehicle.stages.size(); ++i)
        if (s.vehicle.stages[i].coastBefore > 0.0)
            coastSeries[i] = n + 1 + coasts++;
    ensurePhases(n, coasts);
    // Each sample's series: its stage's while burning; while coasting, that of the coast before the next
    // burn, or the final coast's.
    std::vector<std::size_t> series(c.time.size(), n);
    std::size_t nextBurn = n;
    for (std::size_t k = c.time.size(); k-- > 0;) {
        if (c.phase[k] >= 0) {
            nextBurn = std::size_t(c.phase[k]);
            series[k] = nextBurn;
        } else if (nextBurn < n && coastSeries[nextBurn] > 0) {
            series[k] = coastSeries[nextBurn];
        }
    }
    std::vector<QList<QPointF>> v(m_velocity.size()), h(m_altitude.size());
    // Every sample: setPoints draws a line with the ones that show at the axes' scale, and again on zoom.
    for (std::size_t k = 0; k < c.time.size(); ++k) {
        v[series[k]].append({c.time[k], c.velocity[k]});
        h[series[k]].append({c.time[k], c.altitude[k] / 1000.0});
        // Each phase starts where the previous ended, so the lines join.
        if (k + 1 < c.time.size() && series[k + 1] != series[k]) {
            v[series[k + 1]].append({c.time[k], c.velocity[k]});
            h[series[k + 1]].append({c.time[k], c.altitude[k] / 1000.0});
        }
    }
    for (std::size_t k = 0; k < v.size(); ++k) {
        setPoints(m_velocity[k], v[k]);
        setPoints(m_altitude[k], h[k]);
        // One legend entry for all the coasts: the final one's. The legend is left alone for the others
        // (a marker set visible again lays the legend out again, in every frame of a live edit).
        if (k <= n) {
            m_velocity[k]->setVisible(!v[k].isEmpty());
            m_altitude[k]->setVisible(!h[k].isEmpty());
        } else {
            showSeries(chart(), m_velocity[k], !v[k].isEmpty(), false);
            showSeries(chart(), m_altitude[k], !h[k].isEmpty(), false);
        }
    }
    QList<QPointF> burnouts, burnoutAltitudes, apogee;
    m_annotations->clear();
    for (const FlightEvent& e : c.events) {
        if (e.kind == FlightEventKind::Burnout) {
            burnouts.append({e.time, e.velocity});
            burnoutAltitudes.append({e.time, e.altitude / 1000.0});
        } else {
            apogee.append({e.time, e.altitude / 1000.0});
        }
    }
    setPoints(m_burnouts, burnouts);
    setPoints(m_burnoutAltitudes, burnoutAltitudes);
    setPoints(m_apogee, apogee);
    for (const FlightEvent& e : c.events) {
        if (e.kind == FlightEventKind::Burnout) {
            const QString label = s.stages.size() > 1 ? QStringLiteral("%1").arg(e.stage + 1) : QString();
            m_annotations->add({e.time, e.velocity}, m_burnouts,
                               tr("t_f%1 = %2 s, V_f%1 = %3 m/s")
                                   .arg(label, formatNumber(e.time, 2), formatNumber(e.velocity, 1)),
                               Qt::AlignLeft);
            m_annotations->add({e.time, e.altitude / 1000.0}, m_burnoutAltitudes,
                               tr("h_f%1 = %2 km").arg(label, formatNumber(e.altitude / 1000.0, 2)),
                               Qt::AlignBottom);
        } else {
            m_annotations->add({e.time, e.altitude / 1000.0}, m_apogee,
                               tr("h_max = %1 km at t = %2 s")
                                   .arg(formatNumber(e.altitude / 1000.0, 2), formatNumber(e.time, 1)),
                               Qt::AlignBottom);
        }
    }
    // The yardstick of orbit: the circular velocity at the burnout altitude (4.57's gravity, μ = g0 r_z²).
    const bool circular = s.orbit && !c.time.empty();
    m_circular->setVisible(circular);
    setPoints(m_circular, circular ? QList<QPointF>{{0.0, s.orbit->circularVelocity},
                                                    {c.time.back(), s.orbit->circularVelocity}}
                                   : QList<QPointF>{});
    if (circular)
        // The circular velocity √(GM/(r_z + h_f)) at the numerical flight's burnout altitude.
        m_circular->setName(tr("circular v_c = %1 m/s at the numerical h_f = %2 km")
                                .arg(formatNumber(s.orbit->circularVelocity, 0),
                                     formatNumber(s.orbit->burnout.altitude / 1000.0, 0)));
    if (!c.time.empty()) {
        const auto [vmin, vmax] = std::minmax_element(c.velocity.begin(), c.velocity.end());
        const auto [hmin, hmax] = std::minmax_element(c.altitude.begin(), c.altitude.end());
        fitAxis(m_timeAxis, 0.0, c.time.back(), true);
        fitAxis(m_velocityAxis, *vmin, circular ? std::max(*vmax, s.orbit->circularVelocity) : *vmax, true);
        fitAxis(m_altitudeAxis, *hmin / 1000.0, *hmax / 1000.0, true);
    } else {
        for (QValueAxis* axis : {m_timeAxis, m_velocityAxis, m_altitudeAxis})
            fitAxis(axis, 0.0, 1.0, true);
    }
    fitted.apply();
    m_annotations->reposition();
}

ChartTable VelocityAltitudeChart::table() const
{
    const FlightCurves& c = shown().curves;
    std::vector<double> phase(c.phase.size());
    std::transform(c.phase.begin(), c.phase.end(), phase.begin(),
                   [](int p) { return p < 0 ? 0.0 : p + 1.0; });
    ChartTable t;
    t.columns = {{QStringLiteral("time_s"), QStringLiteral("t [s]"), c.time},
                 {QStringLiteral("velocity_m_s"), QStringLiteral("V [m/s]"), c.velocity},
                 {QStringLiteral("altitude_m"), QStringLiteral("h [m]"), c.altitude},
                 {QStringLiteral("stage"), tr("stage (0 = coasting)"), phase}};
    return t;
}

QString VelocityAltitudeChart::titleText() const
{
    // These curves are the closed form, which is vertical and without air; say so where the scenario is not,
    // and where it turns, that the flight drawn here is not the one asked for.
    const bool numerical = shown().primaryModel == model::FlightModel::Numerical;
    QString title =
        !shown().stages.empty() && !shown().timed
            ? tr("Velocity V(t) and altitude h(t) need the mass flow ṁ_P of every stage")
        : numerical && shown().features.pitchOver
            ? tr("Velocity V(t) and altitude h(t) of a vertical ascent, closed form; the flight is "
                 "a gravity turn (4.55, 4.56), see the Flight history tab")
        : numerical ? tr("Velocity V(t) and altitude h(t), closed form: vertical, no air, constant g_0 "
                         "(the numerical flight is on the Trajectory tabs)")
                    : tr("Velocity V(t) and altitude h(t), vertical ascent");
    if (isStale())
        title += tr(" — stale: the input has an error");
    return title;
}

void VelocityAltitudeChart::retranslate()
{
    setTexts();
    if (!shown().curves.time.empty() && !isStale())
        redraw();
}

void VelocityAltitudeChart::setTexts()
{
    setChartLocale();
    setChartTitle(titleText());
    setAxisTitle(m_timeAxis, tr("time t [s]"), QStringLiteral("t [s]"));
    setAxisTitle(m_velocityAxis, tr("velocity V [m/s]"), QStringLiteral("V [m/s]"));
    setAxisTitle(m_altitudeAxis, tr("altitude h [km]"), QStringLiteral("h [km]"));
    const std::size_t stages = m_stages;
    for (std::size_t k = 0; k < m_velocity.size(); ++k) {
        const bool coast = k >= stages;
        const QString phase = coast ? tr("coasting") : stages > 1 ? tr("stage %1").arg(k + 1) : tr("powered");
        m_velocity[k]->setName(tr("V, %1").arg(phase));
        m_altitude[k]->setName(tr("h, %1").arg(phase));
    }
    m_burnouts->setName(tr("burnout"));
    m_burnoutAltitudes->setName(tr("burnout altitude"));
    m_apogee->setName(tr("apogee h_max"));
}

std::vector<SolutionChart::OverlayCurve> VelocityAltitudeChart::overlayCurves(const Solution& run) const
{
    const FlightCurves& c = run.curves;
    OverlayCurve v{{}, m_timeAxis, m_velocityAxis, false, QStringLiteral("V [m/s]")};
    OverlayCurve h{{}, m_timeAxis, m_altitudeAxis, false, QStringLiteral("h [km]")};
    v.points.reserve(qsizetype(c.time.size()));
    h.points.reserve(qsizetype(c.time.size()));
    for (std::size_t k = 0; k < c.time.size(); ++k) {
        v.points.append({c.time[k], c.velocity[k]});
        h.points.append({c.time[k], c.altitude[k] / 1000.0});
    }
    return {v, h};
}

} // namespace ascent::ui
