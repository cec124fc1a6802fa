#include "chart_readout.hpp"

#include "chart_axes.hpp"
#include <ascent/charts/solution_chart.hpp>
#include <ascent/document/number_format.hpp>

#include <QBrush>
#include <QCategoryAxis>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace ascent::ui {

namespace {

/// The axis's symbol and unit from its short title ("V [m/s]"), or its whole title.
std::pair<QString, QString> symbolAndUnit(const QAbstractAxis* axis)
{
    QString title = shortAxisTitle(axis);
    if (title.isEmpty())
        title = axis->titleText();
    const qsizetype open = title.lastIndexOf(QStringLiteral(" ["));
    if (open < 0 || !title.endsWith(u']'))
        return {title, QString()};
    QString unit = title.mid(open + 2, title.size() - open - 3);
    return {title.left(open), unit == u"1" || unit == u"-" ? QString() : unit};
}

/// At most this many lines are read out; with more (a sweep's family), those named in the legend.
constexpr int mostLines = 12;

} // namespace

std::optional<double> valueAlong(const QList<QPointF>& points, double x)
{
    for (qsizetype k = 1; k < points.size(); ++k) {
        const QPointF a = points[k - 1], b = points[k];
        if (!(std::min(a.x(), b.x()) <= x && x <= std::max(a.x(), b.x())))
            continue;
        const double y = a.x() == b.x() ? a.y() : a.y() + (x - a.x()) / (b.x() - a.x()) * (b.y() - a.y());
        if (std::isfinite(y))
            return y;
    }
    return std::nullopt;
}

CursorReadout::CursorReadout(QChart* chart)
    : m_chart(chart)
    , m_guide(new QGraphicsLineItem(chart))
    , m_box(new QGraphicsRectItem(chart))
    , m_text(new QGraphicsSimpleTextItem(m_box))
{
    QPen guide(QColor(0x70, 0x70, 0x70), 1.0, Qt::DashLine);
    guide.setCosmetic(true);
    m_guide->setPen(guide);
    m_guide->setZValue(30); // over the lines and their labels
    m_box->setZValue(31);
    m_box->setPen(QPen(QColor(0x90, 0x90, 0x90), 1.0));
    hide();
}

void CursorReadout::hide()
{
    m_guide->setVisible(false);
    m_box->setVisible(false);
}

QLineF CursorReadout::guide() const
{
    return QLineF(m_guide->mapToScene(m_guide->line().p1()), m_guide->mapToScene(m_guide->line().p2()));
}

void CursorReadout::refresh()
{
    if (isVisible())
        showAt(m_at);
}

void CursorReadout::showAt(QPointF scenePosition)
{
    m_at = scenePosition;
    const QPointF at = m_chart->mapFromScene(scenePosition);
    const QRectF plot = m_chart->plotArea();
    QValueAxis* horizontal = nullptr;
    for (QAbstractAxis* axis : m_chart->axes(Qt::Horizontal))
        if (auto* v = qobject_cast<QValueAxis*>(axis); v && v->isVisible()) {
            horizontal = v;
            break;
        }
    if (!plot.contains(at) || !horizontal) {
        hide();
        return;
    }
    // The named lines on that axis, with their values at the cursor's abscissa.
    struct Line {
        QString text;
        bool inLegend;
    };
    std::vector<Line> lines;
    double x = 0.0;
    bool haveX = false;
    const QList<QLegendMarker*> markers = m_chart->legend()->markers();
    for (QAbstractSeries* s : m_chart->series()) {
        auto* series = qobject_cast<QLineSeries*>(s);
        if (!series || !series->isVisible() || series->name().isEmpty() ||
            !series->attachedAxes().contains(horizontal))
            continue;
        QAbstractAxis* vertical = nullptr;
        for (QAbstractAxis* axis : series->attachedAxes())
            if (axis->orientation() == Qt::Vertical)
                vertical = axis;
        if (!vertical || qobject_cast<QCategoryAxis*>(vertical))
            continue; // a line over named strips (the Flow tab's events) has no value to read
        if (!haveX) {
            x = m_chart->mapToValue(at, series).x();
            haveX = true;
        }
        const std::optional<double> y = valueAlong(sampledPoints(series), x);
        if (!y)
            continue;
        const bool inLegend = std::any_of(markers.begin(), markers.end(), [series](QLegendMarker* m) {
            return m->series() == series && m->isVisible();
        });
        const QString unit = symbolAndUnit(vertical).second;
        lines.push_back(
            {QStringLiteral("%1: %2%3")
                 .arg(series->name(), formatSignificant(*y, 5), unit.isEmpty() ? QString() : u' ' + unit),
             inLegend});
    }
    if (qsizetype(lines.size()) > mostLines)
        lines.erase(std::remove_if(lines.begin(), lines.end(), [](const Line& l) { return !l.inLegend; }),
                    lines.end());
    if (lines.empty()) {
        hide();
        return;
    }
    const auto [symbol, unit] = symbolAndUnit(horizontal);
    QStringList text{QStringLiteral("%1 = %2%3")
                         .arg(symbol, formatSignificant(x, 5), unit.isEmpty() ? QString() : u' ' + unit)};
    for (std::size_t k = 0; k < lines.size() && k < std::size_t(mostLines); ++k)
        text << lines[k].text;
    m_text->setText(text.join(u'\n'));
    m_text->setFont(m_chart->legend()->font());
    m_text->setBrush(m_chart->titleBrush());
    m_text->setPos(6.0, 4.0);
    const QRectF inner = m_text->boundingRect();
    const QSizeF size(inner.width() + 12.0, inner.height() + 8.0);
    QColor background = m_chart->backgroundBrush().color();
    background.setAlpha(235);
    m_box->setBrush(background);
    m_box->setRect(QRectF(QPointF(0.0, 0.0), size));
    // Beside the guide, from the plot's top down: the first place inside the plot that hides no label of the
    // chart's points, else the one that hides the least of them.
    std::vector<QRectF> labels;
    const std::function<void(const QGraphicsItem*)> collect = [&](const QGraphicsItem* item) {
        for (const QGraphicsItem* child : item->childItems()) {
            if (child == m_box || !child->isVisible())
                continue;
            if (dynamic_cast<const QGraphicsSimpleTextItem*>(child))
                labels.push_back(m_chart->mapRectFromScene(child->sceneBoundingRect()));
            collect(child);
        }
    };
    collect(m_chart);
    const double right = at.x() + 12.0, leftOfGuide = at.x() - 12.0 - size.width();
    const double top = plot.top() + 6.0, bottom = plot.bottom() - 6.0 - size.height();
    QPointF best;
    double hidden = std::numeric_limits<double>::infinity();
    std::vector<QPointF> places;
    for (const double y : {top, top + (bottom - top) / 3.0, top + 2.0 * (bottom - top) / 3.0, bottom})
        places.insert(places.end(), {QPointF(right, y), QPointF(leftOfGuide, y)});
    for (const QPointF& p : places) {
        const QRectF r(p, size);
        if (r.left() < plot.left() || r.right() > plot.right() || r.top() < plot.top())
            continue;
        double area = 0.0;
        for (const QRectF& l : labels)
            if (const QRectF both = l & r; !both.isEmpty())
                area += both.width() * both.height();
        if (area < hidden) {
            hidden = area;
            best = p;
        }
        if (area == 0.0)
            break;
    }
    if (!std::isfinite(hidden)) // no room beside the guide: at the plot's left, at its top
        best = QPointF(plot.left(), top);
    m_box->setPos(std::round(best.x()), std::round(best.y()));
    m_guide->setLine(QLineF(at.x(), plot.top(), at.x(), plot.bottom()));
    m_guide->setVisible(true);
    m_box->setVisible(true);
}

} // namespace ascent::ui
