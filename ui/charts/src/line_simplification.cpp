#include "line_simplification.hpp"

#include "chart_support.hpp"

#include <ascent/charts/solution_chart.hpp>

#include <QCursor>
#include <QFontMetricsF>
#include <QLegend>
#include <QLegendMarker>
#include <QLocale>
#include <QPainter>
#include <QPainterPath>
#include <QPen>
#include <QToolTip>
#include <QVarLengthArray>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace ascent::ui {

namespace {

const char* const sampledProperty = "ascentSampledPoints";
const char* const toleranceProperty = "ascentDrawnTolerance";
const char* const followsAxesProperty = "ascentFollowsAxes";
/// A drawn line stays within this fraction of the axes' spans of every sample: 0.3 px on a 1200 px chart.
constexpr double tolerancePerSpan = 1.0 / 4096.0;
/// Shorter lines are drawn as they are.
constexpr qsizetype simplifyFrom = 64;

/// The points of `p` a polyline needs to pass within one unit of every other point, distances measured in
/// units of (tx, ty): Ramer–Douglas–Peucker, with the distance to the segment (not its line), so that a
/// curve that turns back (a polar) keeps its tip.
QList<QPointF> simplified(const QList<QPointF>& p, double tx, double ty)
{
    const qsizetype n = p.size();
    // In those units once: each point is looked at again at every level of the search (the same quotients,
    // bit for bit, without a division each time).
    std::vector<QPointF> u(static_cast<std::size_t>(n));
    for (qsizetype i = 0; i < n; ++i)
        u[std::size_t(i)] = QPointF(p[i].x() / tx, p[i].y() / ty);
    std::vector<char> keep(static_cast<std::size_t>(n), 0);
    keep.front() = keep.back() = 1;
    std::vector<std::pair<qsizetype, qsizetype>> open{{0, n - 1}};
    while (!open.empty()) {
        const auto [a, b] = open.back();
        open.pop_back();
        if (b - a < 2)
            continue;
        const double ax = u[std::size_t(a)].x(), ay = u[std::size_t(a)].y();
        const double dx = u[std::size_t(b)].x() - ax, dy = u[std::size_t(b)].y() - ay;
        const double length2 = dx * dx + dy * dy;
        double worst = 0.0;
        qsizetype at = a;
        for (qsizetype i = a + 1; i < b; ++i) {
            const double px = u[std::size_t(i)].x() - ax, py = u[std::size_t(i)].y() - ay;
            const double t = length2 > 0.0 ? std::clamp((px * dx + py * dy) / length2, 0.0, 1.0) : 0.0;
            const double ex = px - t * dx, ey = py - t * dy;
            const double d2 = ex * ex + ey * ey;
            if (d2 > worst) {
                worst = d2;
                at = i;
            }
        }
        if (worst > 1.0) {
            keep[std::size_t(at)] = 1;
            open.push_back({a, at});
            open.push_back({at, b});
        }
    }
    QList<QPointF> out;
    out.reserve(qsizetype(std::count(keep.begin(), keep.end(), char(1))));
    for (qsizetype i = 0; i < n; ++i)
        if (keep[std::size_t(i)])
            out.append(p[i]);
    return out;
}

/// The tolerance along one axis: a fraction of the smaller of the axis's span (what is in view) and the
/// data's (an axis not yet fitted to new data may span far more); never zero.
double tolerance(const QValueAxis* axis, double dataLo, double dataHi)
{
    double span = dataHi - dataLo;
    if (axis && axis->max() > axis->min())
        span = span > 0.0 ? std::min(span, axis->max() - axis->min()) : axis->max() - axis->min();
    if (!(span > 0.0))
        span = std::max({std::abs(dataLo), std::abs(dataHi), 1.0}) * 1e-6;
    // A power of two at or below: the points drawn follow from the axes as they are, whatever they were
    // before, so that a chart drawn again for another solution draws what a new one draws.
    return std::exp2(std::floor(std::log2(span * tolerancePerSpan)));
}

/// Draws the series' samples simplified for the current axes; again when a zoom moves the tolerance to
/// another power of two, so that a close look shows every sample's detail.
void drawSampled(QXYSeries* series, bool force)
{
    if (DeferredLines::defers(series))
        return; // drawn once the axes are set
    const QList<QPointF> points = sampledPoints(series);
    if (series->type() != QAbstractSeries::SeriesTypeLine || points.size() < simplifyFrom) {
        if (force)
            series->replace(points);
        return;
    }
    double xLo = points.front().x(), xHi = xLo, yLo = points.front().y(), yHi = yLo;
    for (const QPointF& q : points) {
        if (!std::isfinite(q.x()) || !std::isfinite(q.y())) {
            if (force)
                series->replace(points); // nothing to simplify safely; Qt Charts skips nothing either
            return;
        }
        xLo = std::min(xLo, q.x()), xHi = std::max(xHi, q.x());
        yLo = std::min(yLo, q.y()), yHi = std::max(yHi, q.y());
    }
    const QValueAxis* horizontal = nullptr;
    const QValueAxis* vertical = nullptr;
    for (QAbstractAxis* axis : series->attachedAxes())
        if (auto* v = qobject_cast<QValueAxis*>(axis))
            (v->orientation() == Qt::Horizontal ? horizontal : vertical) = v;
    const QPointF t(tolerance(horizontal, xLo, xHi), tolerance(vertical, yLo, yHi));
    const QPointF used = series->property(toleranceProperty).toPointF();
    if (!force && t == used)
        return;
    series->setProperty(toleranceProperty, t);
    series->replace(simplified(points, t.x(), t.y()));
}

} // namespace

QList<QPointF> sampledPoints(const QXYSeries* series)
{
    const QVariant sampled = series->property(sampledProperty);
    return sampled.isValid() ? sampled.value<QList<QPointF>>() : series->points();
}

DeferredLines* DeferredLines::s_current = nullptr;

DeferredLines::DeferredLines()
    : m_outer(s_current)
{
    s_current = this;
}

DeferredLines::~DeferredLines()
{
    s_current = m_outer;
    for (const QPointer<QXYSeries>& series : m_series)
        if (series)
            drawSampled(series, true);
    for (const QPointer<Annotations>& annotations : m_annotations)
        if (annotations)
            annotations->reposition();
}

bool DeferredLines::placesLater(Annotations* annotations)
{
    if (!s_current)
        return false;
    DeferredLines* outermost = s_current; // the last to end: every line is drawn then
    while (outermost->m_outer)
        outermost = outermost->m_outer;
    if (std::none_of(outermost->m_annotations.begin(), outermost->m_annotations.end(),
                     [annotations](const QPointer<Annotations>& a) { return a == annotations; }))
        outermost->m_annotations.emplace_back(annotations);
    return true;
}

bool DeferredLines::defers(const QXYSeries* series)
{
    for (const DeferredLines* d = s_current; d; d = d->m_outer)
        if (std::any_of(d->m_series.begin(), d->m_series.end(),
                        [series](const QPointer<QXYSeries>& s) { return s == series; }))
            return true;
    return false;
}

void setPoints(QXYSeries* series, const QList<QPointF>& points)
{
    series->setProperty(sampledProperty, QVariant::fromValue(points));
    if (!series->property(followsAxesProperty).toBool() && !series->attachedAxes().isEmpty()) {
        series->setProperty(followsAxesProperty, true);
        for (QAbstractAxis* axis : series->attachedAxes())
            if (auto* v = qobject_cast<QValueAxis*>(axis))
                QObject::connect(v, &QValueAxis::rangeChanged, series,
                                 [series] { drawSampled(series, false); });
    }
    if (DeferredLines* d = DeferredLines::s_current) {
        // Empty until the axes are set: Qt Charts recomputes a series with points on every axis change.
        if (!DeferredLines::defers(series))
            d->m_series.push_back(series);
        series->clear();
        return;
    }
    drawSampled(series, true);
}

} // namespace ascent::ui
