#include "colour_bar.hpp"

#include <ascent/charts/solution_chart.hpp>

#include <QFontMetricsF>
#include <QLinearGradient>
#include <QPainter>

namespace ascent::ui {

namespace {
constexpr double barWidth = 120.0; ///< wide enough to read a colour a variant at 101 of them
constexpr double gap = 6.0;
} // namespace

ColourBar::ColourBar(QGraphicsItem* parent)
    : QGraphicsItem(parent)
{
}

void ColourBar::setTexts(const QString& caption, const QString& from, const QString& to, const QFont& font,
                         const QColor& text)
{
    if (caption == m_caption && from == m_from && to == m_to && font == m_font && text == m_text)
        return;
    prepareGeometryChange();
    m_caption = caption;
    m_from = from;
    m_to = to;
    m_font = font;
    m_text = text;
    const QFontMetricsF metrics(font);
    const double height = metrics.height();
    m_fromAt = metrics.horizontalAdvance(caption) + gap;
    const double barAt = m_fromAt + metrics.horizontalAdvance(from) + gap / 2.0;
    m_bar = QRectF(barAt, height * 0.2, barWidth, height * 0.6);
    m_toAt = m_bar.right() + gap / 2.0;
    m_baseline = metrics.ascent();
    m_bounds = QRectF(0.0, 0.0, m_toAt + metrics.horizontalAdvance(to), height);
    update();
}

QString ColourBar::text() const
{
    return QStringLiteral("%1 %2 \u2013 %3").arg(m_caption, m_from, m_to);
}

void ColourBar::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    QLinearGradient along(m_bar.topLeft(), m_bar.topRight());
    constexpr int stops = 10;
    for (int k = 0; k <= stops; ++k)
        along.setColorAt(double(k) / stops, sweepColour(double(k) / stops));
    painter->setPen(QPen(QColor(0x80, 0x80, 0x80), 1.0));
    painter->setBrush(along);
    painter->drawRect(m_bar);
    painter->setFont(m_font);
    painter->setPen(m_text);
    painter->drawText(QPointF(0.0, m_baseline), m_caption);
    painter->drawText(QPointF(m_fromAt, m_baseline), m_from);
    painter->drawText(QPointF(m_toAt, m_baseline), m_to);
}

} // namespace ascent::ui
