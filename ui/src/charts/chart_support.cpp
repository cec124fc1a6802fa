#include "chart_support.hpp"

#include "ascent/ui/charts/solution_chart.hpp"

#include <QCursor>
#include <QLegend>
#include <QLegendMarker>
#include <QPen>
#include <QToolTip>

#include <algorithm>
#include <cmath>

namespace ascent::ui {

Annotations::Annotations(QChart* chart)
    : QObject(chart)
    , m_chart(chart)
{
    connect(chart, &QChart::plotAreaChanged, this, &Annotations::reposition);
}

void Annotations::clear()
{
    for (Item& i : m_items)
        delete i.text;
    m_items.clear();
}

void Annotations::add(QPointF value, QAbstractSeries* series, const QString& text, Qt::Alignment side,
                      const QColor& colour)
{
    auto* item = new QGraphicsSimpleTextItem(text, m_chart);
    QFont f = item->font();
    f.setPointSizeF(f.pointSizeF() * 0.95);
    item->setFont(f);
    item->setBrush(colour.isValid() ? QBrush(colour) : m_chart->titleBrush());
    item->setZValue(20);
    m_items.push_back({item, value, series, side});
    for (QAbstractAxis* axis : series->attachedAxes())
        if (auto* v = qobject_cast<QValueAxis*>(axis))
            connect(v, &QValueAxis::rangeChanged, this, &Annotations::reposition, Qt::UniqueConnection);
    reposition();
}

void Annotations::reposition()
{
    const QRectF area = m_chart->plotArea();
    std::vector<QRectF> placed;
    for (Item& i : m_items) {
        if (!i.series)
            continue;
        const QPointF at = m_chart->mapToPosition(i.value, i.series);
        const QRectF box = i.text->boundingRect();
        QPointF pos = at + QPointF(8, -box.height() - 2);
        // Left or right of the point as asked, unless the label fits only on the other side.
        const bool left = (i.side & Qt::AlignLeft) ? at.x() - box.width() - 8 >= area.left() + 2
                                                   : at.x() + 8 + box.width() > area.right() - 2 &&
                                                         at.x() - box.width() - 8 >= area.left() + 2;
        if (left)
            pos.setX(at.x() - box.width() - 8);
        if (i.side & Qt::AlignBottom)
            pos.setY(at.y() + 4);
        // Keep the label inside the plot area.
        const double top = area.top() + 2, bottom = std::max(top, area.bottom() - box.height() - 2);
        pos.setX(
            std::clamp(pos.x(), area.left() + 2, std::max(area.left() + 2, area.right() - box.width() - 2)));
        pos.setY(std::clamp(pos.y(), top, bottom));
        const bool visible = area.adjusted(-1, -1, 1, 1).contains(at);
        // A label that would cover one already placed moves a line away from its point, up for a label above
        // the point, down for one below; at the plot's edge the other way.
        if (visible) {
            const double step = (box.height() + 1) * ((i.side & Qt::AlignBottom) ? 1.0 : -1.0);
            const QPointF start = pos;
            auto covers = [&](QPointF p) {
                const QRectF r(p, box.size());
                return std::any_of(placed.begin(), placed.end(),
                                   [&](const QRectF& q) { return q.intersects(r); });
            };
            for (int tries = 0; tries < 12 && covers(pos); ++tries) {
                const double y = start.y() + step * ((tries / 2) + 1) * ((tries % 2) ? -1.0 : 1.0);
                pos.setY(std::clamp(y, top, bottom));
            }
            if (covers(pos))
                pos = start;
            placed.emplace_back(pos, box.size());
        }
        i.text->setPos(pos);
        i.text->setVisible(visible);
    }
}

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

TimeVelocityAltitudeAxes makeTimeVelocityAltitudeChart(QChartView* view)
{
    auto* c = new QChart;
    view->setChart(c);
    c->setLocalizeNumbers(true);
    TimeVelocityAltitudeAxes axes{new QValueAxis, new QValueAxis, new QValueAxis};
    axes.altitude->setGridLineVisible(false);
    c->addAxis(axes.time, Qt::AlignBottom);
    c->addAxis(axes.velocity, Qt::AlignLeft);
    c->addAxis(axes.altitude, Qt::AlignRight);
    return axes;
}

void fitAxis(QValueAxis* axis, double lo, double hi, bool fromZero)
{
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
        lo = 0;
        hi = 1;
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
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(0.0);
    axis->setTickInterval(step);
    axis->setLabelFormat(QStringLiteral("%.%1f").arg(decimals));
    axis->setRange(first, last);
}

void setPoints(QXYSeries* series, const QList<QPointF>& points)
{
    series->replace(points);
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
