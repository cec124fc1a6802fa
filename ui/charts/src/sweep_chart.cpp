#include <ascent/charts/sweep_chart.hpp>

#include "chart_support.hpp"
#include <ascent/document/number_format.hpp>

#include <QChart>
#include <QLegend>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace ascent::ui {

using namespace ascent::model;

namespace {
const QColor idealColor(0x1f, 0x5f, 0xbf);
const QColor burnoutColor(0x16, 0x9c, 0xd8);
const QColor gravityColor(0x7a, 0x4f, 0x9a);
const QColor dragColor(0x8a, 0x93, 0xa3);
const QColor altitudeColor(0xc8, 0x37, 0x1e);
const QColor apogeeColor(0xe8, 0x8a, 0x1a);
const QColor invalidColor(0xb0, 0x00, 0x20);
} // namespace

QString compactNumber(double value)
{
    return std::abs(value) >= 1e6 ? formatNumber(value, 0) : QLocale().toString(value, 'g', 6);
}

std::vector<OverlayRun> sweepOverlays(const SweepResult& sweep, std::optional<double> current)
{
    const auto isCurrent = [&current](double value) {
        return current && std::abs(value - *current) <= 1e-12 * std::max(1.0, std::abs(*current));
    };
    std::vector<OverlayRun> runs;
    const std::size_t n = sweep.variants.size();
    const QString symbol = Sweep::symbolOf(sweep.path);
    if (n == 0)
        return runs;
    const ColourScale scale{symbol, sweep.variants.front().value, sweep.variants.back().value};
    for (std::size_t k = 0; k < n; ++k) {
        const SweepVariant& v = sweep.variants[k];
        if (!v.solution || isCurrent(v.value))
            continue;
        // Out of the legend: the colour bar below it names the quantity and the range.
        runs.push_back({QStringLiteral("%1 = %2").arg(symbol, compactNumber(v.value)), v.solution,
                        100 + int(k), sweepColour(n > 1 ? double(k) / double(n - 1) : 0.0), false, scale});
    }
    return runs;
}

SweepChart::SweepChart(QWidget* parent)
    : SolutionChart(parent)
{
    QChart* c = chart();
    m_valueAxis = new QValueAxis;
    m_velocityAxis = new QValueAxis;
    m_altitudeAxis = new QValueAxis;
    c->addAxis(m_valueAxis, Qt::AlignBottom);
    c->addAxis(m_velocityAxis, Qt::AlignLeft);
    c->addAxis(m_altitudeAxis, Qt::AlignRight);
    m_altitudeAxis->setGridLineVisible(false);
    colourAxis(m_velocityAxis, idealColor);
    colourAxis(m_altitudeAxis, altitudeColor);
    m_ideal = addLine(c, m_valueAxis, m_velocityAxis, idealColor, 2.4);
    m_burnoutVelocity = addLine(c, m_valueAxis, m_velocityAxis, burnoutColor, 2.2, Qt::DashLine);
    m_gravityLoss = addLine(c, m_valueAxis, m_velocityAxis, gravityColor, 2.0, Qt::DotLine);
    m_dragLoss = addLine(c, m_valueAxis, m_velocityAxis, dragColor, 1.8, Qt::DashDotLine);
    m_burnoutAltitude = addLine(c, m_valueAxis, m_altitudeAxis, altitudeColor, 2.2, Qt::DashLine);
    m_apogee = addLine(c, m_valueAxis, m_altitudeAxis, apogeeColor, 2.4);
    // The scenario's value: a solid black line, unlike any result's (each of which has a colour or a dash).
    m_current = addLine(c, m_valueAxis, m_velocityAxis, Qt::black, 1.6);
    m_invalid = addMarkers(c, m_valueAxis, m_velocityAxis, QScatterSeries::MarkerShapeRotatedRectangle, 11,
                           invalidColor);
    for (QLineSeries* s : {m_ideal, m_burnoutVelocity, m_gravityLoss, m_dragLoss})
        attachTooltip(s, [](QPointF p) {
            return tr("at %1: %2 m/s").arg(formatSignificant(p.x(), 6), formatNumber(p.y(), 1));
        });
    for (QLineSeries* s : {m_burnoutAltitude, m_apogee})
        attachTooltip(s, [](QPointF p) {
            return tr("at %1: %2 km").arg(formatSignificant(p.x(), 6), formatNumber(p.y(), 2));
        });
    attachTooltip(m_invalid, [this](QPointF p) {
        for (const SweepVariant& v : m_sweep.variants)
            if (!v.solution && std::abs(v.value - p.x()) <= 1e-12 * std::max(1.0, std::abs(v.value)))
                return tr("at %1 no solution: %2").arg(formatSignificant(v.value, 6), v.error);
        return QString();
    });
    c->legend()->setAlignment(Qt::AlignBottom);
    retranslate();
    applyPalette();
}

void SweepChart::setSweep(SweepResult sweep, std::optional<double> current)
{
    m_sweep = std::move(sweep);
    m_currentValue = current;
    {
        const DeferredLines lines;
        redraw();
    }
    retranslate();
}

void SweepChart::redraw()
{
    FittedAxes fitted(chart());
    QList<QPointF> ideal, burnout, gravity, drag, altitude, apogee, invalid;
    double vMax = 0.0, hMax = 0.0;
    const auto add = [](QList<QPointF>& line, double x, const std::optional<double>& y, double scale,
                        double& top) {
        if (y && std::isfinite(*y)) {
            line.append({x, *y / scale});
            top = std::max(top, *y / scale);
        }
    };
    double lo = INFINITY, hi = -INFINITY;
    for (const SweepVariant& v : m_sweep.variants) {
        lo = std::min(lo, v.value);
        hi = std::max(hi, v.value);
        if (!v.solution) {
            invalid.append({v.value, 0.0});
            continue;
        }
        const Solution& s = *v.solution;
        add(ideal, v.value, s.idealVelocity, 1.0, vMax);
        add(burnout, v.value, s.burnoutVelocity, 1.0, vMax);
        add(gravity, v.value, s.losses ? std::optional(s.losses->gravity) : std::nullopt, 1.0, vMax);
        add(drag, v.value, s.losses ? std::optional(s.losses->drag) : std::nullopt, 1.0, vMax);
        add(altitude, v.value, s.burnoutAltitude, 1000.0, hMax);
        add(apogee, v.value, s.apogeeAltitude, 1000.0, hMax);
    }
    // A loss that is nothing all along (no air: no drag) is left out, and so its legend entry.
    const auto nothing = [](const QList<QPointF>& line) {
        return std::all_of(line.begin(), line.end(), [](QPointF p) { return p.y() == 0.0; });
    };
    if (nothing(drag))
        drag.clear();
    QChart* c = chart();
    for (auto [series, points] : {std::pair{m_ideal, &ideal}, std::pair{m_burnoutVelocity, &burnout},
                                  std::pair{m_gravityLoss, &gravity}, std::pair{m_dragLoss, &drag},
                                  std::pair{m_burnoutAltitude, &altitude}, std::pair{m_apogee, &apogee}}) {
        setPoints(series, *points);
        showSeries(c, series, !points->isEmpty());
    }
    setPoints(m_invalid, invalid);
    showSeries(c, m_invalid, !invalid.isEmpty());
    const bool currentShown = m_currentValue && std::isfinite(*m_currentValue) && !m_sweep.variants.empty();
    if (!std::isfinite(lo)) {
        lo = 0.0;
        hi = 1.0;
    }
    const QPointF x = fitAxis(m_valueAxis, std::min(lo, currentShown ? *m_currentValue : lo),
                              std::max(hi, currentShown ? *m_currentValue : hi));
    const QPointF v = fitAxis(m_velocityAxis, 0.0, vMax > 0.0 ? vMax * 1.05 : 1.0, true);
    fitAxis(m_altitudeAxis, 0.0, hMax > 0.0 ? hMax * 1.05 : 1.0, true);
    Q_UNUSED(x);
    setPoints(m_current, currentShown ? QList<QPointF>{{*m_currentValue, v.x()}, {*m_currentValue, v.y()}}
                                      : QList<QPointF>{});
    showSeries(c, m_current, currentShown);
    fitted.apply();
}

ChartTable SweepChart::table() const
{
    return Sweep::table(m_sweep);
}

void SweepChart::retranslate()
{
    setChartLocale();
    const QString what = m_sweep.path.isEmpty() ? QString() : Sweep::describePath(m_sweep.path);
    setChartTitle(what.isEmpty()
                      ? tr("Results against the swept value")
                      : tr("Results against %1, %2 variants").arg(what).arg(m_sweep.variants.size()));
    setAxisTitle(m_valueAxis, what.isEmpty() ? tr("swept value") : what,
                 m_sweep.path.isEmpty() ? tr("value") : Sweep::symbolOf(m_sweep.path));
    setAxisTitle(m_velocityAxis, tr("velocity [m/s]"), QStringLiteral("V [m/s]"));
    setAxisTitle(m_altitudeAxis, tr("altitude [km]"), QStringLiteral("h [km]"));
    m_ideal->setName(tr("ideal velocity ΔV (4.13)"));
    m_burnoutVelocity->setName(tr("burnout velocity V_f"));
    m_gravityLoss->setName(tr("gravity loss"));
    m_dragLoss->setName(tr("drag loss"));
    m_burnoutAltitude->setName(tr("burnout altitude h_f"));
    m_apogee->setName(tr("apogee h_max"));
    m_invalid->setName(tr("no solution (the tooltip says why)"));
    m_current->setName(tr("the scenario's value"));
}

} // namespace ascent::ui
