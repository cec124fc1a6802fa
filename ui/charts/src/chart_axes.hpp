#pragma once
// Axes: nice ranges and ticks with room for their labels, fitted once per update; titles and colours.
#include <ascent/document/unshaped_font.hpp>

#include <ascent/model/solution.hpp>

#include <QAbstractSeries>
#include <QChart>
#include <QChartView>
#include <QFontMetricsF>
#include <QGraphicsLineItem>
#include <QGraphicsSimpleTextItem>
#include <QLineSeries>
#include <QObject>
#include <QPointer>
#include <QScatterSeries>
#include <QValueAxis>
#include <QXYSeries>

#include <functional>
#include <optional>
#include <vector>

namespace ascent::ui {

/// The three axes of a chart over time with velocity on the left and altitude on the right, added to the
/// chart; the altitude axis without its own grid.
struct TimeVelocityAltitudeAxes {
    QValueAxis* time;
    QValueAxis* velocity;
    QValueAxis* altitude;
};
TimeVelocityAltitudeAxes addTimeVelocityAltitudeAxes(QChart* chart);

/// Nice bounds for an axis covering [lo, hi] with a margin, and ticks at about six nice steps; returns the
/// bounds. While a FittedAxes exists the range is set by it, once, with room for the chart's marks.
QPointF fitAxis(QValueAxis* axis, double lo, double hi, bool fromZero = false);

/// What an axis must reach beyond what its chart fits it to: the overlaid runs' values (none: nothing).
/// fitAxis takes it into the range it fits, so that the runs need no second range of their own.
void setAxisReach(QValueAxis* axis, std::optional<QPointF> reach);

/// The fitAxis of a chart's redraw, their ranges set together at apply() (or the end): each value axis is
/// widened by a little (3.5 % of its range) past an edge of the plot that a marked point (of a visible
/// scatter series) lies so near that a narrow plot would cut its marker (an impact on h = 0, the closed
/// form's apogee on x = 0: cut in half), as a plot leaves margins. Every axis along that edge gets the same
/// share, so that axes beside each other keep their zeros level; the ticks stay where they are, so the
/// margin has no number. One range set per axis: Qt Charts lays a chart's axes out again, at once, for each
/// range that changes (a second setRange for the room cost a live edit 15 % more instructions).
class FittedAxes {
public:
    explicit FittedAxes(QChart* chart);
    FittedAxes(const FittedAxes&) = delete;
    FittedAxes& operator=(const FittedAxes&) = delete;
    ~FittedAxes();
    /// Sets the ranges fitted so far, the marks being set; later fitAxis calls set theirs at once.
    void apply();
    /// The axis of a quantity that is never negative (q, M): its zero is levelled with another axis's only
    /// where that needs no numbers below zero on it (a Mach number of −8 reads as a fault).
    void keepAboveZero(QValueAxis* axis) { m_aboveZero.push_back(axis); }

private:
    /// Two axes along one edge whose ranges hold zero put it at the same height (or place along x): the
    /// ranges fitted so far widened to the same share below zero.
    void alignZeros();
    friend QPointF fitAxis(QValueAxis*, double, double, bool);
    static FittedAxes* s_current;
    FittedAxes* m_outer;
    QChart* m_chart;
    std::vector<std::pair<QPointer<QValueAxis>, QPointF>> m_ranges;
    std::vector<QValueAxis*> m_aboveZero; ///< see keepAboveZero
    bool m_applied = false;
};

/// Spaces the ticks of the chart's fitted axes (fitAxis) for its plot area: an axis whose labels would run
/// into each other at fitAxis's step takes the next nice one (2, 5, 10 × …) until they have room (a label's
/// width and a line along a horizontal axis, two lines along a vertical one).
void spaceTicks(QChart* chart);

/// The smallest nice step (1, 2 or 5 × 10^k) at least `rough`; 1 for a step that is not positive.
double niceStepAtLeast(double rough);

/// Sets an axis's title, and the short one (its symbol and unit: "q [kPa]") it shows where Qt Charts would
/// shorten the title to fit a narrow chart (see SolutionChart::fitAxisTitles).
void setAxisTitle(QAbstractAxis* axis, const QString& title, const QString& shortTitle);
/// The short title setAxisTitle gave the axis; empty where it gave none.
QString shortAxisTitle(const QAbstractAxis* axis);

/// Colours an axis like the series it belongs to; applyPalette() then leaves it so.
void colourAxis(QAbstractAxis* axis, QColor color);

} // namespace ascent::ui
