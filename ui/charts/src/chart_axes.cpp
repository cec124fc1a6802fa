#include "chart_axes.hpp"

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

TimeVelocityAltitudeAxes addTimeVelocityAltitudeAxes(QChart* c)
{
    TimeVelocityAltitudeAxes axes{new QValueAxis, new QValueAxis, new QValueAxis};
    axes.altitude->setGridLineVisible(false);
    c->addAxis(axes.time, Qt::AlignBottom);
    c->addAxis(axes.velocity, Qt::AlignLeft);
    c->addAxis(axes.altitude, Qt::AlignRight);
    return axes;
}

namespace {

constexpr const char* niceStepProperty = "ascentNiceStep";
constexpr const char* widenedFromProperty = "ascentWidenedFrom"; // the nice step spaceTicks last spaced
constexpr const char* widenedToProperty = "ascentWidenedTo";     // and the step it set for it
constexpr const char* decimalsProperty = "ascentDecimals";
constexpr const char* reachProperty = "ascentReach"; // setAxisReach: the overlaid runs' lowest and highest

/// The nice step (1, 2 or 5 × 10^k) after a nice step.
double nextNiceStep(double step)
{
    const double power = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const double fraction = step / power;
    return (fraction < 1.5 ? 2.0 : fraction < 3.5 ? 5.0 : 10.0) * power;
}

} // namespace

double niceStepAtLeast(double rough)
{
    if (!(rough > 0.0) || !std::isfinite(rough))
        return 1.0;
    const double power = std::pow(10.0, std::floor(std::log10(rough)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * power >= rough)
            return m * power;
    return 10.0 * power;
}

void setAxisReach(QValueAxis* axis, std::optional<QPointF> reach)
{
    axis->setProperty(reachProperty, reach ? QVariant(*reach) : QVariant());
}

QPointF fitAxis(QValueAxis* axis, double lo, double hi, bool fromZero)
{
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
        lo = 0;
        hi = 1;
    }
    if (const QVariant reach = axis->property(reachProperty); reach.isValid()) {
        lo = std::min(lo, reach.toPointF().x());
        hi = std::max(hi, reach.toPointF().y());
    }
    if (fromZero)
        lo = std::min(lo, 0.0);
    if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) {
        const double pad = std::max(1.0, std::abs(hi) * 0.1);
        lo -= pad;
        hi += pad;
    }
    // Ticks at 1, 2 or 5 × 10^k, about six of them, labelled with just the decimals the step needs.
    const double raw = (hi - lo) / 6.0;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    const double fraction = raw / power;
    const double step = (fraction < 1.5 ? 1.0 : fraction < 3.5 ? 2.0 : fraction < 7.5 ? 5.0 : 10.0) * power;
    const double first = std::floor(lo / step + 1e-9) * step;
    const double last = std::ceil(hi / step - 1e-9) * step;
    const int decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
    axis->setProperty(niceStepProperty, step); // what spaceTicks widens from
    axis->setProperty(decimalsProperty, decimals);
    // Each set only when it changes: Qt Charts lays the whole chart out again (legend included, each text
    // measured by laying it out) whenever a label format is set, even the same one; a live edit did so in
    // every frame.
    if (axis->tickType() != QValueAxis::TicksDynamic)
        axis->setTickType(QValueAxis::TicksDynamic);
    if (axis->tickAnchor() != 0.0)
        axis->setTickAnchor(0.0);
    // A step spaceTicks widened from this same nice step stays: spaceTicks looks at it again for the plot
    // it gets (set to the nice step here and widened there, it changed twice in every frame of a live edit).
    const bool widened = axis->property(widenedFromProperty).toDouble() == step &&
                         axis->property(widenedToProperty).toDouble() == axis->tickInterval();
    if (axis->tickInterval() != step && !widened)
        axis->setTickInterval(step);
    // On an axis at the right a label starts where its tick mark ends: "80" read as "-80". A no-break space
    // keeps them apart (Qt Charts keeps what surrounds the conversion, localized numbers or not).
    const bool right = axis->alignment() == Qt::AlignRight;
    const QString format = (right ? QStringLiteral("\u00a0%.%1f") : QStringLiteral("%.%1f")).arg(decimals);
    if (axis->labelFormat() != format)
        axis->setLabelFormat(format);
    // The range waits for the FittedAxes of the axis's chart, where one is open (the innermost).
    for (FittedAxes* fitted = FittedAxes::s_current; fitted; fitted = fitted->m_outer) {
        if (fitted->m_applied || !fitted->m_chart || !fitted->m_chart->axes().contains(axis))
            continue;
        const auto kept = std::find_if(fitted->m_ranges.begin(), fitted->m_ranges.end(),
                                       [axis](const auto& r) { return r.first == axis; });
        if (kept != fitted->m_ranges.end())
            kept->second = QPointF(first, last); // fitted again: the last fit counts
        else
            fitted->m_ranges.emplace_back(axis, QPointF(first, last));
        return {first, last};
    }
    axis->setRange(first, last);
    return {first, last};
}

FittedAxes* FittedAxes::s_current = nullptr;

FittedAxes::FittedAxes(QChart* chart)
    : m_outer(s_current)
    , m_chart(chart)
{
    s_current = this;
}

FittedAxes::~FittedAxes()
{
    apply();
    s_current = m_outer;
}

void FittedAxes::apply()
{
    if (m_applied)
        return;
    m_applied = true;
    const auto fitted = [this](const QAbstractAxis* axis) {
        return std::find_if(m_ranges.begin(), m_ranges.end(),
                            [axis](const auto& r) { return r.first == axis; });
    };
    // Which ends of the plot have a marker that a plot as small as a narrow tab's (300 px) would cut.
    constexpr double smallPlot = 300.0;
    bool low[2] = {false, false}, high[2] = {false, false}; // [horizontal, vertical]
    for (QAbstractSeries* s : m_chart->series()) {
        auto* marks = qobject_cast<QScatterSeries*>(s);
        if (!marks || !marks->isVisible())
            continue;
        const double reach = (marks->markerSize() / 2.0 + 1.0) / smallPlot; // of the axis's range
        for (QAbstractAxis* axis : marks->attachedAxes()) {
            const auto range = fitted(axis);
            if (range == m_ranges.end() || !range->first)
                continue;
            const int o = axis->orientation() == Qt::Horizontal ? 0 : 1;
            const double lo = range->second.x(), span = range->second.y() - range->second.x();
            for (const QPointF& p : sampledPoints(marks)) {
                const double f = ((o == 0 ? p.x() : p.y()) - lo) / span;
                low[o] = low[o] || (f >= 0.0 && f < reach);
                high[o] = high[o] || (f <= 1.0 && f > 1.0 - reach);
            }
        }
    }
    alignZeros();
    // Every axis along that edge gets the same share of room, so that two axes beside each other keep their
    // zeros level. The end not widened a hair past its tick: Qt Charts draws the grid line of a tick on the
    // plot's edge or not as rounding falls, which differs with what the chart drew before.
    constexpr double room = 0.035;
    for (const auto& [axis, range] : m_ranges) {
        if (!axis)
            continue;
        const int o = axis->orientation() == Qt::Horizontal ? 0 : 1;
        const double lo = range.x(), hi = range.y(), margin = room * (hi - lo), hair = 1e-9 * (hi - lo);
        if (low[o] || high[o])
            axis->setRange(lo - (low[o] ? margin : hair), hi + (high[o] ? margin : hair));
        else
            axis->setRange(lo, hi);
    }
    m_ranges.clear();
}

namespace {

/// An axis's fitted range that holds zero, and its share below zero, f = -lo / (hi - lo).
struct Holding {
    QPointF* range;
    double share;
    bool aboveZero; ///< FittedAxes::keepAboveZero: its lower end stays
};

/// Levels the axes' zeros at one share f by widening, never narrowing: an axis with less below zero gets a
/// lower end down, one with more an upper end up. The share chosen widens the axes least in all (each
/// axis's growth as a fraction of its span): the plot loses as little as it can. False where no share can
/// be reached (an axis that must keep its lower end at zero beside one that has numbers below zero).
bool level(const std::vector<Holding>& holding)
{
    if (holding.size() < 2)
        return true;
    const auto [least, most] = std::minmax_element(
        holding.begin(), holding.end(), [](const Holding& a, const Holding& b) { return a.share < b.share; });
    const double low = least->share, high = most->share;
    if (high - low < 1e-9)
        return true;
    const auto cost = [&holding](double f) {
        double total = 0.0;
        for (const auto& [range, share, aboveZero] : holding) {
            const double span = range->y() - range->x();
            if (share < f)
                total += f < 1.0 && !aboveZero ? (range->y() / (1.0 - f) - span) / span : INFINITY;
            else if (share > f)
                total += f > 0.0 ? (-range->x() / f - span) / span : INFINITY;
        }
        return total;
    };
    double best = low, bestCost = cost(low);
    constexpr int steps = 64;
    for (int k = 1; k <= steps; ++k)
        if (const double f = low + (high - low) * k / steps, c = cost(f); c < bestCost)
            best = f, bestCost = c;
    if (!std::isfinite(bestCost))
        return false;
    for (const auto& [range, share, aboveZero] : holding) {
        if (share < best)
            range->setX(-best * range->y() / (1.0 - best));
        else if (share > best)
            range->setY(-range->x() * (1.0 - best) / best);
    }
    return true;
}

} // namespace

void FittedAxes::alignZeros()
{
    // Per orientation, the axes whose range holds zero (their ticks are anchored there). Where the axes kept
    // above zero cannot be levelled with the others, the others are levelled among themselves.
    for (const Qt::Orientation o : {Qt::Horizontal, Qt::Vertical}) {
        std::vector<Holding> holding;
        for (auto& [axis, range] : m_ranges)
            if (axis && axis->orientation() == o && range.x() <= 0.0 && range.y() >= 0.0 &&
                range.y() > range.x())
                holding.push_back(
                    {&range, -range.x() / (range.y() - range.x()),
                     std::find(m_aboveZero.begin(), m_aboveZero.end(), axis.data()) != m_aboveZero.end()});
        if (level(holding))
            continue;
        std::erase_if(holding, [](const Holding& h) { return h.aboveZero; });
        level(holding); // else one axis all above zero from it, another all below: no widening levels them
    }
}

void spaceTicks(QChart* chart)
{
    const QRectF area = chart->plotArea();
    const QLocale locale = chart->localizeNumbers() ? chart->locale() : QLocale::c();
    for (QAbstractAxis* a : chart->axes()) {
        auto* axis = qobject_cast<QValueAxis*>(a);
        const double nice = axis ? axis->property(niceStepProperty).toDouble() : 0.0;
        if (!(nice > 0.0) || !axis->isVisible() || !axis->labelsVisible())
            continue;
        const bool horizontal = axis->orientation() == Qt::Horizontal;
        const double span = axis->max() - axis->min();
        const double length = horizontal ? area.width() : area.height();
        if (!(span > 0.0) || !(length > 0.0))
            continue;
        const QFontMetricsF metrics(axis->labelsFont());
        double room = 2.0 * metrics.height();
        if (horizontal) {
            // The longest label is at one end of the ticks (the largest magnitude, or a minus sign): the
            // outermost ticks, not the range's ends, which a margin for marks moves off them ("-0").
            const int decimals = axis->property(decimalsProperty).toInt();
            const double firstTick = std::ceil(axis->min() / nice - 1e-9) * nice;
            const double lastTick = std::floor(axis->max() / nice + 1e-9) * nice;
            room = metrics.height() +
                   std::max(metrics.horizontalAdvance(locale.toString(firstTick, 'f', decimals)),
                            metrics.horizontalAdvance(locale.toString(lastTick, 'f', decimals)));
        }
        double step = nice;
        for (int k = 0; k < 30 && step / span * length < room; ++k)
            step = nextNiceStep(step);
        axis->setProperty(widenedFromProperty, nice);
        axis->setProperty(widenedToProperty, step);
        if (step != axis->tickInterval())
            axis->setTickInterval(step);
    }
}

namespace {
constexpr const char* shortTitleProperty = "ascentShortTitle";
} // namespace

void setAxisTitle(QAbstractAxis* axis, const QString& title, const QString& shortTitle)
{
    axis->setProperty(shortTitleProperty, shortTitle);
    axis->setTitleText(title);
}

QString shortAxisTitle(const QAbstractAxis* axis)
{
    return axis->property(shortTitleProperty).toString();
}

void showSeries(QChart* chart, QAbstractSeries* series, bool visible, bool inLegend)
{
    series->setVisible(visible);
    for (QLegendMarker* m : chart->legend()->markers(series))
        m->setVisible(visible && inLegend);
}

void colourAxis(QAbstractAxis* axis, QColor color)
{
    axis->setProperty("ascentOwnColour", true);
    axis->setLinePenColor(color);
    axis->setLabelsColor(color);
}

} // namespace ascent::ui
