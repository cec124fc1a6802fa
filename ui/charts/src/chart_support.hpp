#pragma once
// Pieces the charts share: labelled markers that follow zoom and resize, hover tooltips, axis set-up.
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

/// The text on as many lines as it needs to be at most `width` wide: broken after the ", " or "; " between
/// its quantities (none inside brackets, which hold equation numbers), and a quantity wider than that before
/// an equation in it. A word wider than `width` stays whole.
QString wrapped(const QString& text, const QFontMetricsF& metrics, double width);

/// Text labels anchored at data points of a series; they move with the plot area and the axes.
class Annotations : public QObject {
public:
    explicit Annotations(QChart* chart);
    void clear();
    /// A label beside the point, shown by the next reposition(); `side` is where it goes first (right and
    /// above unless asked otherwise); `colour` where it stands on a coloured area (the title's colour
    /// otherwise).
    void add(QPointF value, QAbstractSeries* series, const QString& text, Qt::Alignment side = Qt::AlignRight,
             const QColor& colour = QColor());
    /// Places every label next to its point for the plot as it is: clear of the labels placed before it and
    /// of every marked point, over as little of the lines as it can, on the side asked where that is no
    /// worse. Called again by the chart's plot area and axes when they change.
    void reposition();

private:
    /// reposition() when the plot area or an axis changes, except between clear() and the chart's own
    /// reposition() once it has set its axes.
    void follow();
    bool m_held = false;
    struct Item {
        QGraphicsSimpleTextItem* text;
        QGraphicsLineItem* leader; ///< to a label that found room only farther from its point; made then
        QPointF value;
        QPointer<QAbstractSeries> series;
        Qt::Alignment side;
        QString whole; ///< the text on one line
    };
    QChart* m_chart;
    std::vector<Item> m_items;
    // Every label and leader made, in the order made (owned by the chart; hidden until used again), and how
    // many are in use: they are used again in that order, so that they stack as a new chart's would.
    std::vector<QGraphicsSimpleTextItem*> m_texts;
    std::size_t m_textsUsed = 0;
    std::vector<QGraphicsLineItem*> m_leaders;
    std::size_t m_leadersUsed = 0;
};

/// Shows `describe(point)` as a tooltip while the pointer is over the series.
void attachTooltip(QXYSeries* series, std::function<QString(QPointF)> describe);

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

private:
    friend QPointF fitAxis(QValueAxis*, double, double, bool);
    static FittedAxes* s_current;
    FittedAxes* m_outer;
    QChart* m_chart;
    std::vector<std::pair<QPointer<QValueAxis>, QPointF>> m_ranges;
    bool m_applied = false;
};

/// Spaces the ticks of the chart's fitted axes (fitAxis) for its plot area: an axis whose labels would run
/// into each other at fitAxis's step takes the next nice one (2, 5, 10 × …) until they have room (a label's
/// width and a line along a horizontal axis, two lines along a vertical one).
void spaceTicks(QChart* chart);

/// Replaces the points of a series in one go (no per-point signals). A line series draws them simplified to
/// what shows (sampledPoints() keeps them all): within 1/4096 of the axes' spans of every sample, again on
/// zoom. A 1000-sample curve is then drawn with a few dozen points: Qt Charts strokes every point of a line
/// twice per change of data or axes (once for its hover shape), which was most of a chart's drawing time.
/// Add the series to its chart and attach it to its axes first.
void setPoints(QXYSeries* series, const QList<QPointF>& points);

/// While one exists (GUI thread), setPoints() only keeps the samples and empties the series; the lines are
/// drawn when it ends, once, for the axes as they are then. A chart's update sets its points first and fits
/// its axes after; Qt Charts would otherwise lay every line out again for each axis that changes.
class DeferredLines {
public:
    DeferredLines();
    DeferredLines(const DeferredLines&) = delete;
    DeferredLines& operator=(const DeferredLines&) = delete;
    ~DeferredLines();
    /// Whether the series waits for the end of a DeferredLines.
    static bool defers(const QXYSeries* series);
    /// While one exists, the labels' reposition() waits for its end too (placed once, by the lines drawn):
    /// true if it does.
    static bool placesLater(Annotations* annotations);

private:
    friend void setPoints(QXYSeries* series, const QList<QPointF>& points);
    static DeferredLines* s_current;
    DeferredLines* m_outer;
    std::vector<QPointer<QXYSeries>> m_series;
    std::vector<QPointer<Annotations>> m_annotations;
};

/// A line series added to the chart and attached to the two axes.
QLineSeries* addLine(QChart* chart, QAbstractAxis* x, QAbstractAxis* y, QColor color, double width,
                     Qt::PenStyle style = Qt::SolidLine);

/// A marker series (burnout, apogee …) added to the chart and attached to the two axes.
QScatterSeries* addMarkers(QChart* chart, QAbstractAxis* x, QAbstractAxis* y,
                           QScatterSeries::MarkerShape shape, double size, QColor color);

/// Shows or hides a series together with its legend entry; `inLegend` false keeps it out of the legend (a
/// marker that has a label of its own).
void showSeries(QChart* chart, QAbstractSeries* series, bool visible, bool inLegend = true);

/// Sets an axis's title, and the short one (its symbol and unit: "q [kPa]") it shows where Qt Charts would
/// shorten the title to fit a narrow chart (see SolutionChart::fitAxisTitles).
void setAxisTitle(QAbstractAxis* axis, const QString& title, const QString& shortTitle);
/// The short title setAxisTitle gave the axis; empty where it gave none.
QString shortAxisTitle(const QAbstractAxis* axis);

/// Colours an axis like the series it belongs to; applyPalette() then leaves it so.
void colourAxis(QAbstractAxis* axis, QColor color);

/// Why a solution has no numerical flight to draw (translated); empty where it has one.
QString noNumericalFlightReason(const model::Solution& solution);

/// " — stale: the input has an error", translated, for a title.
QString staleSuffix();

} // namespace ascent::ui
