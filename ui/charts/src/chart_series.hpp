#pragma once
// Series on charts: lines and markers added to their axes, shown with their legend entries, tooltips.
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

/// Shows `describe(point)` as a tooltip while the pointer is over the series.
void attachTooltip(QXYSeries* series, std::function<QString(QPointF)> describe);

/// A line series added to the chart and attached to the two axes.
QLineSeries* addLine(QChart* chart, QAbstractAxis* x, QAbstractAxis* y, QColor color, double width,
                     Qt::PenStyle style = Qt::SolidLine);

/// A marker series (burnout, apogee …) added to the chart and attached to the two axes.
QScatterSeries* addMarkers(QChart* chart, QAbstractAxis* x, QAbstractAxis* y,
                           QScatterSeries::MarkerShape shape, double size, QColor color);

/// Shows or hides a series together with its legend entry; `inLegend` false keeps it out of the legend (a
/// marker that has a label of its own).
void showSeries(QChart* chart, QAbstractSeries* series, bool visible, bool inLegend = true);

/// Why a solution has no numerical flight to draw (translated); empty where it has one.
QString noNumericalFlightReason(const model::Solution& solution);

/// " — stale: the input has an error", translated, for a title.
QString staleSuffix();

} // namespace ascent::ui
