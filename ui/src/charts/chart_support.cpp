#include "chart_support.hpp"

#include <QCursor>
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

void Annotations::add(QPointF value, QAbstractSeries* series, const QString& text, Qt::Alignment side)
{
    auto* item = new QGraphicsSimpleTextItem(text, m_chart);
    QFont f = item->font();
    f.setPointSizeF(f.pointSizeF() * 0.95);
    item->setFont(f);
    item->setBrush(m_chart->titleBrush());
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
    for (Item& i : m_items) {
        if (!i.series)
            continue;
        const QPointF at = m_chart->mapToPosition(i.value, i.series);
        const QRectF box = i.text->boundingRect();
        QPointF pos = at + QPointF(8, -box.height() - 2);
        if (i.side & Qt::AlignLeft)
            pos.setX(at.x() - box.width() - 8);
        if (i.side & Qt::AlignBottom)
            pos.setY(at.y() + 4);
        // Keep the label inside the plot area.
        pos.setX(
            std::clamp(pos.x(), area.left() + 2, std::max(area.left() + 2, area.right() - box.width() - 2)));
        pos.setY(
            std::clamp(pos.y(), area.top() + 2, std::max(area.top() + 2, area.bottom() - box.height() - 2)));
        i.text->setPos(pos);
        i.text->setVisible(area.adjusted(-1, -1, 1, 1).contains(at));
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

} // namespace ascent::ui
