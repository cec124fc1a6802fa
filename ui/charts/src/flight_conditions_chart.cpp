#include <ascent/charts/flight_conditions_chart.hpp>

#include "chart_support.hpp"
#include <ascent/document/number_format.hpp>

#include <QChart>
#include <QLegend>

#include <algorithm>
#include <cmath>

namespace ascent::ui {

using namespace ascent::model;

namespace {

/// The values where they exist, NaN elsewhere (a table's empty cell).
std::vector<double> present(const std::vector<std::optional<double>>& xs)
{
    std::vector<double> out(xs.size());
    std::transform(xs.begin(), xs.end(), out.begin(), [](const auto& x) { return x.value_or(NAN); });
    return out;
}
const QColor pressureColor(0x1a, 0x8a, 0x3a);
const QColor machColor(0x6a, 0x3d, 0x9a);
const QColor angleColor(0xb8, 0x6a, 0x00);
const QColor liftColor(0x1f, 0x5f, 0xbf);
} // namespace

QString FlightConditionsChart::machTooltip(QPointF p)
{
    return tr("t = %1 s, M = %2").arg(formatNumber(p.x(), 1), formatNumber(p.y(), 2));
}

FlightConditionsChart::FlightConditionsChart(QWidget* parent)
    : SolutionChart(parent)
{
    QChart* c = chart();
    m_timeAxis = new QValueAxis;
    m_pressureAxis = new QValueAxis;
    m_machAxis = new QValueAxis;
    m_angleAxis = new QValueAxis;
    m_liftAxis = new QValueAxis;
    m_machAxis->setGridLineVisible(false);
    m_angleAxis->setGridLineVisible(false);
    m_liftAxis->setGridLineVisible(false);
    c->addAxis(m_timeAxis, Qt::AlignBottom);
    c->addAxis(m_pressureAxis, Qt::AlignLeft);
    c->addAxis(m_machAxis, Qt::AlignRight);
    c->addAxis(m_angleAxis, Qt::AlignRight);
    c->addAxis(m_liftAxis, Qt::AlignLeft);
    colourAxis(m_pressureAxis, pressureColor);
    colourAxis(m_machAxis, machColor);
    colourAxis(m_angleAxis, angleColor);
    colourAxis(m_liftAxis, liftColor);
    m_lift = addLine(c, m_timeAxis, m_liftAxis, liftColor, 2.0, Qt::DashLine);
    m_angle = addLine(c, m_timeAxis, m_angleAxis, angleColor, 2.0, Qt::DashDotLine);
    m_mach = addLine(c, m_timeAxis, m_machAxis, machColor, 2.2);
    m_pressure = addLine(c, m_timeAxis, m_pressureAxis, pressureColor, 2.6);
    m_maxPressure =
        addMarkers(c, m_timeAxis, m_pressureAxis, QScatterSeries::MarkerShapeStar, 18, pressureColor);
    attachTooltip(m_pressure, [this](QPointF p) {
        return tr("t = %1 s, q = %2 kPa")
            .arg(formatNumber(p.x(), 1), formatNumber(p.y() * m_pressureUnit / 1e3, 2));
    });
    attachTooltip(m_mach, machTooltip);
    attachTooltip(m_lift, [](QPointF p) {
        return tr("t = %1 s, L = %2 kN").arg(formatNumber(p.x(), 1), formatNumber(p.y(), 2));
    });
    attachTooltip(m_angle, [](QPointF p) {
        return tr("t = %1 s, γ = %2°").arg(formatNumber(p.x(), 1), formatNumber(p.y(), 1));
    });
    c->legend()->setAlignment(Qt::AlignBottom);
    m_annotations = new Annotations(c);
    retranslate();
    applyPalette();
}

void FlightConditionsChart::showSolution(const Solution& /*solution: shown()*/)
{
    redraw();
    setTexts();
}

void FlightConditionsChart::redraw()
{
    FittedAxes fitted(chart()); // the ranges set once, with room for the marks
    const Solution& s = shown();
    m_annotations->clear();
    QList<QPointF> q, angle, peaks, lift;
    std::vector<QList<QPointF>> machRuns; ///< the Mach number's stretches where it is defined
    double tMax = 0.0, qMax = 0.0, machMax = 0.0, angleMin = 0.0, angleMax = 90.0, liftMin = 0.0,
           liftMax = 0.0;
    m_air = false;
    m_turn = false;
    m_lifting = false;
    m_pressureUnit = 1e3;
    if (s.numerical) {
        const NumericalCurves& c = s.numerical->curves;
        const double peak =
            std::max(s.numerical->maxDynamicPressure.value, s.numerical->descentMaxDynamicPressure.value);
        m_pressureUnit = peak >= 1e6 ? 1e6 : 1e3;
        for (std::size_t k = 0; k < c.time.size(); ++k) {
            tMax = std::max(tMax, c.time[k]);
            q.append({c.time[k], c.dynamicPressure[k] / m_pressureUnit});
            qMax = std::max(qMax, q.back().y());
            angle.append({c.time[k], c.flightPathAngleDeg[k]});
            angleMin = std::min(angleMin, c.flightPathAngleDeg[k]);
            angleMax = std::max(angleMax, c.flightPathAngleDeg[k]);
            m_turn |= c.flightPathAngleDeg[k] != 90.0;
            lift.append({c.time[k], c.lift[k] / 1000.0});
            liftMin = std::min(liftMin, lift.back().y());
            liftMax = std::max(liftMax, lift.back().y());
            m_lifting |= c.lift[k] != 0.0;
            if (c.mach[k]) {
                if (machRuns.empty() || !c.mach[k - 1])
                    machRuns.emplace_back(); // the first stretch, or one after a stretch without air
                machRuns.back().append({c.time[k], *c.mach[k]});
                machMax = std::max(machMax, *c.mach[k]);
            }
        }
        m_air = !machRuns.empty();
        if (m_air) {
            const FlightPeak& up = s.numerical->maxDynamicPressure;
            const FlightPeak& down = s.numerical->descentMaxDynamicPressure;
            peaks.append({up.time, up.value / m_pressureUnit});
            if (down.value > 0.0)
                peaks.append({down.time, down.value / m_pressureUnit});
        }
    }
    if (!m_air)
        q.clear();
    if (!m_turn)
        angle.clear();
    if (!m_lifting)
        lift.clear();
    setPoints(m_pressure, q);
    const QList<QPointF> mach = machRuns.empty() ? QList<QPointF>{} : machRuns.front();
    setPoints(m_mach, mach);
    for (std::size_t k = 1; k < machRuns.size(); ++k) {
        if (m_machLater.size() < k) {
            QLineSeries* later = addLine(chart(), m_timeAxis, m_machAxis, m_mach->pen().color(), 2.2);
            later->setPen(m_mach->pen());
            later->setName(m_mach->name());
            attachTooltip(later, machTooltip);
            m_machLater.push_back(later);
        }
        setPoints(m_machLater[k - 1], machRuns[k]);
    }
    for (std::size_t k = 0; k < m_machLater.size(); ++k)
        showSeries(chart(), m_machLater[k], k + 1 < machRuns.size(), false);
    setPoints(m_angle, angle);
    setPoints(m_lift, lift);
    setPoints(m_maxPressure, peaks);
    QChart* c = chart();
    showSeries(c, m_pressure, !q.isEmpty());
    showSeries(c, m_mach, !mach.isEmpty());
    showSeries(c, m_angle, !angle.isEmpty());
    showSeries(c, m_lift, !lift.isEmpty());
    showSeries(c, m_maxPressure, !peaks.isEmpty(), false);
    m_pressureAxis->setVisible(m_air || !m_turn);
    m_machAxis->setVisible(m_air);
    m_angleAxis->setVisible(m_turn);
    m_liftAxis->setVisible(m_lifting);

    if (!peaks.isEmpty()) {
        const FlightPeak& up = s.numerical->maxDynamicPressure;
        m_annotations->add(peaks.front(), m_maxPressure,
                           tr("q_max = %1 kPa at t = %2 s, h = %3 km")
                               .arg(formatNumber(up.value / 1000.0, 2), formatNumber(up.time, 1),
                                    formatNumber(up.altitude / 1000.0, 2)));
    }
    if (peaks.size() > 1) {
        const FlightPeak& down = s.numerical->descentMaxDynamicPressure;
        m_annotations->add(
            peaks.back(), m_maxPressure,
            tr("on the way down: q_max = %1 kPa at h = %2 km")
                .arg(formatNumber(down.value / 1000.0, 2), formatNumber(down.altitude / 1000.0, 2)),
            Qt::AlignLeft);
    }
    fitted.keepAboveZero(m_pressureAxis); // q and M are never negative; γ and the lift may be
    fitted.keepAboveZero(m_machAxis);
    fitAxis(m_timeAxis, 0.0, tMax > 0.0 ? tMax : 1.0, true);
    fitAxis(m_pressureAxis, 0.0, qMax > 0.0 ? qMax * 1.08 : 1.0, true);
    fitAxis(m_machAxis, 0.0, machMax > 0.0 ? machMax * 1.04 : 1.0, true);
    fitAxis(m_angleAxis, angleMin, angleMax, true);
    fitAxis(m_liftAxis, liftMin * 1.05, liftMax > liftMin ? liftMax * 1.05 : 1.0, true);
    fitted.apply();
    m_annotations->reposition();
}

ChartTable FlightConditionsChart::table() const
{
    ChartTable t;
    t.columns = {{QStringLiteral("time_s"), QStringLiteral("t [s]")},
                 {QStringLiteral("dynamic_pressure_pa"), QStringLiteral("q [Pa]")},
                 {QStringLiteral("mach"), QStringLiteral("M")},
                 {QStringLiteral("flight_path_angle_deg"), QStringLiteral("γ [°]")},
                 {QStringLiteral("altitude_m"), QStringLiteral("h [m]")},
                 {QStringLiteral("lift_n"), QStringLiteral("L [N]")},
                 {QStringLiteral("lift_coefficient"), QStringLiteral("C_L")}};
    if (shown().numerical) {
        const NumericalCurves& c = shown().numerical->curves;
        t.columns[0].numbers = c.time;
        t.columns[1].numbers = c.dynamicPressure;
        t.columns[2].numbers = present(c.mach);
        t.columns[3].numbers = c.flightPathAngleDeg;
        t.columns[4].numbers = c.altitude;
        t.columns[5].numbers = c.lift;
        t.columns[6].numbers = c.liftCoefficient;
    }
    return t;
}

void FlightConditionsChart::retranslate()
{
    setTexts();
    if (!shown().stages.empty() && !isStale())
        redraw();
}

void FlightConditionsChart::setTexts()
{
    setChartLocale();
    const Solution& s = shown();
    QString title;
    if (!s.numerical && !s.stages.empty())
        title = tr("Dynamic pressure, Mach number and flight-path angle: %1").arg(noNumericalFlightReason(s));
    else if (!m_air && !m_turn)
        title = tr("No atmosphere model and a vertical flight: no dynamic pressure, no Mach number, γ = 90°");
    else if (!m_air)
        title =
            tr("Flight-path angle γ(t) (4.56); without an atmosphere model there is no q and no Mach number");
    else if (!m_turn)
        title = tr("Dynamic pressure q = ½ ρ V² and Mach number M (4.30); vertical flight, γ = 90°");
    else if (m_lifting)
        title = tr("Dynamic pressure q = ½ ρ V², Mach number M (4.30), flight-path angle γ (4.56) and lift L "
                   "(4.27) at α = %1°")
                    .arg(formatNumber(s.numerical->angleOfAttackDeg, 1));
    else
        title = tr("Dynamic pressure q = ½ ρ V², Mach number M (4.30) and flight-path angle γ (4.56)");
    if (isStale())
        title += staleSuffix();
    setChartTitle(title);
    setAxisTitle(m_timeAxis, tr("time t [s]"), QStringLiteral("t [s]"));
    if (m_pressureUnit == 1e6)
        setAxisTitle(m_pressureAxis, tr("dynamic pressure q [MPa]"), QStringLiteral("q [MPa]"));
    else
        setAxisTitle(m_pressureAxis, tr("dynamic pressure q [kPa]"), QStringLiteral("q [kPa]"));
    setAxisTitle(m_machAxis, tr("Mach number M"), QStringLiteral("M"));
    setAxisTitle(m_angleAxis, tr("flight-path angle γ [°]"), QStringLiteral("γ [°]"));
    setAxisTitle(m_liftAxis, tr("lift L [kN]"), QStringLiteral("L [kN]"));
    m_lift->setName(tr("lift L (4.27)"));
    m_pressure->setName(tr("dynamic pressure q"));
    m_mach->setName(tr("Mach number M"));
    for (QLineSeries* later : m_machLater)
        later->setName(m_mach->name()); // read out as the Mach number where the cursor is
    m_angle->setName(tr("flight-path angle γ"));
    m_maxPressure->setName(tr("maximum dynamic pressure q_max"));
}

std::vector<SolutionChart::OverlayCurve> FlightConditionsChart::overlayCurves(const Solution& run) const
{
    // The dynamic pressure and the Mach number of a run through air, as the chart's own.
    if (!run.numerical)
        return {};
    const NumericalCurves& c = run.numerical->curves;
    OverlayCurve q{{}, m_timeAxis, m_pressureAxis, false, QStringLiteral("q")};
    OverlayCurve mach{{}, m_timeAxis, m_machAxis, false, QStringLiteral("M")};
    for (std::size_t k = 0; k < c.time.size(); ++k)
        if (c.mach[k]) {
            q.points.append({c.time[k], c.dynamicPressure[k] / m_pressureUnit});
            mach.points.append({c.time[k], *c.mach[k]});
        }
    return {q, mach};
}

} // namespace ascent::ui
