// The runs a chart draws beside its own solution: pinned runs in the window, the scenarios of --compare in
// an export.
#include <ascent/charts/solution_chart.hpp>

#include "chart_support.hpp"
#include "colour_bar.hpp"
#include <ascent/charts/sweep_chart.hpp>
#include <ascent/document/number_format.hpp>

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QScopedValueRollback>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

namespace ascent::ui {

namespace {

/// Okabe and Ito's palette without its yellow, too pale on white: told apart by readers with any of the
/// common colour deficiencies, and by the dash beside it. Green and purple first, which the charts' own
/// lines (blues, reds and oranges) do not use.
const std::array<QColor, 8> overlayColors{
    QColor(0x00, 0x9e, 0x73), QColor(0xcc, 0x79, 0xa7), QColor(0x44, 0x44, 0x44), QColor(0x56, 0xb4, 0xe9),
    QColor(0xd5, 0x5e, 0x00), QColor(0x00, 0x72, 0xb2), QColor(0xe6, 0x9f, 0x00), QColor(0x99, 0x99, 0x99)};

/// Dash patterns in pen widths: each run its own, none solid (the chart's own lines are). Long dashes: the
/// painter strokes each dash as a shape of its own, and a run is redrawn with every frame of a live edit.
const std::array<QList<qreal>, 8> overlayDashes{
    QList<qreal>{8, 3},        QList<qreal>{1.5, 2.5}, QList<qreal>{10, 3, 2, 3},
    QList<qreal>{4, 4},        QList<qreal>{14, 4},    QList<qreal>{6, 2.5, 1.5, 2.5, 1.5, 2.5},
    QList<qreal>{16, 3, 3, 3}, QList<qreal>{3, 6}};

const std::array<QScatterSeries::MarkerShape, 4> overlayShapes{
    QScatterSeries::MarkerShapeRectangle, QScatterSeries::MarkerShapeTriangle,
    QScatterSeries::MarkerShapeRotatedRectangle, QScatterSeries::MarkerShapePentagon};

std::size_t wrap(int style, std::size_t n)
{
    return std::size_t(((style % int(n)) + int(n)) % int(n));
}

} // namespace

QPen overlayPen(int style)
{
    // Opaque: a translucent antialiased stroke costs the raster engine several times as much, and a live
    // edit draws every run again (compare_ms 9 → 15 ms with four runs).
    QPen pen(overlayColors[wrap(style, overlayColors.size())]);
    pen.setWidthF(2.0);
    pen.setCapStyle(Qt::FlatCap);
    pen.setDashPattern(overlayDashes[wrap(style, overlayDashes.size())]);
    return pen;
}

int overlayMarkerShape(int style)
{
    return overlayShapes[wrap(style, overlayShapes.size())];
}

QColor sweepColour(double f)
{
    // Viridis at 0, 0.25, 0.5, 0.75 and 0.9.
    static const std::array<QColor, 5> stops{QColor(0x44, 0x01, 0x54), QColor(0x3b, 0x52, 0x8b),
                                             QColor(0x21, 0x91, 0x8c), QColor(0x5e, 0xc9, 0x62),
                                             QColor(0xa8, 0xbf, 0x1e)};
    f = std::clamp(std::isfinite(f) ? f : 0.0, 0.0, 1.0) * double(stops.size() - 1);
    const std::size_t k = std::min(std::size_t(f), stops.size() - 2);
    const double t = f - double(k);
    const auto mix = [t](int a, int b) { return int(std::lround(a + (b - a) * t)); };
    return QColor(mix(stops[k].red(), stops[k + 1].red()), mix(stops[k].green(), stops[k + 1].green()),
                  mix(stops[k].blue(), stops[k + 1].blue()));
}

std::map<QValueAxis*, QPointF> SolutionChart::reachOf(const std::vector<OverlayCurve>& curves)
{
    std::map<QValueAxis*, QPointF> reach;
    const auto widen = [&reach](QAbstractAxis* any, const QList<QPointF>& points, auto coordinate) {
        auto* axis = qobject_cast<QValueAxis*>(any);
        if (!axis)
            return;
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const QPointF& p : points)
            if (const double v = coordinate(p); std::isfinite(v))
                lo = std::min(lo, v), hi = std::max(hi, v);
        if (!(lo <= hi))
            return;
        auto [it, added] = reach.try_emplace(axis, lo, hi);
        if (!added)
            it->second = {std::min(it->second.x(), lo), std::max(it->second.y(), hi)};
    };
    for (const OverlayCurve& c : curves) {
        widen(c.x, c.points, [](const QPointF& p) { return p.x(); });
        widen(c.y, c.points, [](const QPointF& p) { return p.y(); });
    }
    return reach;
}

void SolutionChart::setOverlays(std::vector<OverlayRun> runs)
{
    m_overlays = std::move(runs);
    if (!overlaysRuns() && m_overlaySeries.empty())
        return;
    {
        const DeferredLines lines;
        const QScopedValueRollback spacing(m_spacing, true);
        setOverlayReach();
        // The solution drawn again within the axes' new reach (runs removed: back to its own).
        if (m_shown && !m_stale)
            showSolution(*m_shown);
        drawOverlays();
    }
    spaceTicks();
    showColourBar();
}

const ColourBar* SolutionChart::colourBar() const
{
    return m_colourBar && m_colourBar->isVisible() ? m_colourBar : nullptr;
}

void SolutionChart::showColourBar()
{
    const auto swept = std::find_if(m_overlays.begin(), m_overlays.end(),
                                    [](const OverlayRun& run) { return run.scale.has_value(); });
    const bool shown = overlaysRuns() && swept != m_overlays.end();
    if (!shown && !m_colourBar)
        return;
    QChart* c = chart();
    if (!m_colourBar)
        m_colourBar = new ColourBar(c);
    m_colourBar->setVisible(shown);
    if (shown) {
        const ColourScale& scale = *swept->scale;
        m_colourBar->setTexts(tr("Variants of %1:").arg(scale.quantity), compactNumber(scale.from),
                              compactNumber(scale.to), c->legend()->font(), c->legend()->labelColor());
        m_colourBar->setZValue(c->legend()->zValue());
    }
    const double band = shown ? std::ceil(m_colourBar->boundingRect().height()) + 4.0 : 0.0;
    if (band != m_colourBarBand) {
        QMargins margins = c->margins();
        margins.setBottom(margins.bottom() - int(m_colourBarBand) + int(band));
        m_colourBarBand = band;
        c->setMargins(margins); // lays the chart out again, which places the bar (plotAreaChanged)
    }
    placeColourBar();
}

void SolutionChart::placeColourBar()
{
    if (!m_colourBar || !m_colourBar->isVisible())
        return;
    // The band is the colour bar's part of the bottom margin, between the legend's rows (or the legend
    // Qt Charts lays out above the margin) and the chart's own margin below.
    QChart* c = chart();
    const double base = c->margins().bottom() - m_legendBand - m_colourBarBand;
    const QRectF bar = m_colourBar->boundingRect();
    const double top = c->rect().height() - base - m_colourBarBand + 2.0;
    const double x = std::clamp(c->plotArea().center().x() - bar.width() / 2.0, 0.0,
                                std::max(0.0, c->rect().width() - bar.width()));
    m_colourBar->setPos(std::round(x), std::round(top));
}

void SolutionChart::setOverlayReach()
{
    // The runs' extent on each axis, for the chart's own fit: one range for the solution and the runs.
    std::vector<OverlayCurve> curves;
    if (overlaysRuns())
        for (const OverlayRun& run : m_overlays)
            if (run.solution && run.solution->ok())
                for (OverlayCurve& c : overlayCurves(*run.solution))
                    curves.push_back(std::move(c));
    const std::map<QValueAxis*, QPointF> reach = reachOf(curves);
    for (QValueAxis* axis : m_reachedAxes)
        if (axis && !reach.count(axis))
            setAxisReach(axis, std::nullopt);
    m_reachedAxes.clear();
    for (const auto& [axis, r] : reach) {
        setAxisReach(axis, r);
        m_reachedAxes.push_back(axis);
    }
}

void SolutionChart::drawOverlays()
{
    struct Wanted {
        OverlayCurve curve;
        const OverlayRun* run;
        bool first; ///< the run's first curve: the one in the legend
    };
    std::vector<Wanted> wanted;
    if (overlaysRuns())
        for (const OverlayRun& run : m_overlays) {
            if (!run.solution || !run.solution->ok())
                continue;
            bool first = true;
            for (OverlayCurve& c : overlayCurves(*run.solution)) {
                if (c.points.isEmpty() || !c.x || !c.y)
                    continue;
                wanted.push_back({std::move(c), &run, first});
                first = false;
            }
        }
    // The series stay where each is the same kind on the same axes in the same style: a live edit with
    // pinned runs sets no series anew, only the points that changed.
    const auto fits = [](QXYSeries* s, const Wanted& w) {
        const bool markers = s->type() == QAbstractSeries::SeriesTypeScatter;
        const QList<QAbstractAxis*> axes = s->attachedAxes();
        return markers == w.curve.markers && axes.contains(w.curve.x) && axes.contains(w.curve.y);
    };
    // … and last in the chart's list, which is the legend's order: a chart that made its own series anew
    // (another number of stages) put them after the overlays.
    QChart* c = chart();
    const QList<QAbstractSeries*> all = c->series();
    bool same = m_overlaySeries.size() == wanted.size() && all.size() >= qsizetype(wanted.size());
    for (std::size_t k = 0; same && k < wanted.size(); ++k)
        same = all[all.size() - qsizetype(wanted.size()) + qsizetype(k)] == m_overlaySeries[k];
    for (std::size_t k = 0; same && k < wanted.size(); ++k)
        same = fits(m_overlaySeries[k], wanted[k]) && m_overlayStyles[k] == wanted[k].run->style &&
               m_overlayLooks[k] == std::pair(wanted[k].run->colour, wanted[k].run->inLegend);
    if (!same) {
        for (QXYSeries* s : m_overlaySeries)
            c->removeSeries(s), delete s;
        m_overlaySeries.clear();
        m_overlayStyles.clear();
        m_overlayLooks.clear();
        for (const Wanted& w : wanted) {
            QPen pen = overlayPen(w.run->style);
            if (w.run->colour.isValid()) { // a variant of a sweep: its colour on the sweep's scale
                pen = QPen(w.run->colour); // thin: the scenario's own line stands out of the family
                pen.setWidthF(1.2);
            }
            QXYSeries* s = nullptr;
            if (w.curve.markers) {
                auto* marks = new QScatterSeries;
                // A sweep's variants differ by their colour along the scale alone: one shape for all.
                marks->setMarkerShape(w.run->colour.isValid()
                                          ? QScatterSeries::MarkerShapeCircle
                                          : QScatterSeries::MarkerShape(overlayMarkerShape(w.run->style)));
                marks->setMarkerSize(w.run->colour.isValid() ? 8 : 10);
                marks->setColor(pen.color());
                marks->setBorderColor(Qt::black);
                s = marks;
            } else {
                auto* line = new QLineSeries;
                line->setPen(pen);
                s = line;
            }
            c->addSeries(s);
            s->attachAxis(w.curve.x);
            s->attachAxis(w.curve.y);
            m_overlaySeries.push_back(s);
            m_overlayStyles.push_back(w.run->style);
            m_overlayLooks.emplace_back(w.run->colour, w.run->inLegend);
        }
    }
    // Names, points and the legend: one entry a run, its first curve's.
    for (std::size_t k = 0; k < wanted.size(); ++k) {
        QXYSeries* s = m_overlaySeries[k];
        const Wanted& w = wanted[k];
        if (s->name() != w.run->name)
            s->setName(w.run->name);
        if (sampledPoints(s) != w.curve.points)
            setPoints(s, w.curve.points);
        const QString name = w.run->name, quantity = w.curve.quantity;
        if (!same)
            attachTooltip(s, [name, quantity](QPointF p) {
                return quantity.isEmpty()
                           ? QStringLiteral("%1: %2, %3")
                                 .arg(name, formatNumber(p.x(), 4), formatNumber(p.y(), 4))
                           : QStringLiteral("%1: %2 = %3 at %4")
                                 .arg(name, quantity, formatNumber(p.y(), 4), formatNumber(p.x(), 4));
            });
        if (!same)
            showSeries(c, s, true, w.first && w.run->inLegend);
    }
    // Every axis reaches the overlays' points (setOverlayReach told the chart's fit); where the chart's
    // state moved a run's points since (another kind of flight), the axis is widened to them.
    std::vector<OverlayCurve> curves;
    for (const Wanted& w : wanted)
        curves.push_back(w.curve);
    for (const auto& [axis, range] : reachOf(curves))
        if (range.x() < axis->min() || range.y() > axis->max())
            fitAxis(axis, std::min(range.x(), axis->min()), std::max(range.y(), axis->max()));
}

} // namespace ascent::ui
