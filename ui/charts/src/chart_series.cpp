#include "chart_series.hpp"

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

void attachTooltip(QXYSeries* series, std::function<QString(QPointF)> describe)
{
    QObject::connect(series, &QXYSeries::hovered, series,
                     [describe = std::move(describe)](QPointF p, bool on) {
                         if (on)
                             QToolTip::showText(QCursor::pos(), describe(p));
                         else
                             QToolTip::hideText();
                     });
}

QLineSeries* addLine(QChart* chart, QAbstractAxis* x, QAbstractAxis* y, QColor color, double width,
                     Qt::PenStyle style)
{
    auto* s = new QLineSeries;
    QPen pen(color);
    pen.setWidthF(width);
    pen.setStyle(style);
    s->setPen(pen);
    chart->addSeries(s);
    s->attachAxis(x);
    s->attachAxis(y);
    return s;
}

QScatterSeries* addMarkers(QChart* chart, QAbstractAxis* x, QAbstractAxis* y,
                           QScatterSeries::MarkerShape shape, double size, QColor color)
{
    auto* s = new QScatterSeries;
    s->setMarkerShape(shape);
    s->setMarkerSize(size);
    s->setColor(color);
    s->setBorderColor(Qt::black);
    chart->addSeries(s);
    s->attachAxis(x);
    s->attachAxis(y);
    return s;
}

QString noNumericalFlightReason(const model::Solution& solution)
{
    if (solution.numerical)
        return {};
    if (!solution.timed)
        return SolutionChart::tr("no flight to integrate: every stage needs its propellant mass flow ṁ_P");
    return SolutionChart::tr("the numerical flight was not computed");
}

QString staleSuffix()
{
    return SolutionChart::tr(" — stale: the input has an error");
}

} // namespace ascent::ui
