#pragma once
// The points of a line series: all samples kept, only those that show at the axes' scale drawn.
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

class Annotations;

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

} // namespace ascent::ui
