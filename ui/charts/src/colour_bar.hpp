#pragma once
// The colour bar of a sweep's variants drawn on a chart: what is swept, and the values at the bar's ends.
#include <QColor>
#include <QFont>
#include <QGraphicsItem>
#include <QString>

namespace ascent::ui {

/// "Variants: m_P (stage 1)  4,000 ▬▬▬ 9,000": the caption, the first value, a bar along sweepColour from
/// 0 to 1, and the last value, on one line.
class ColourBar : public QGraphicsItem {
public:
    explicit ColourBar(QGraphicsItem* parent);
    void setTexts(const QString& caption, const QString& from, const QString& to, const QFont& font,
                  const QColor& text);
    /// The caption and the two values as shown, for tests and the chart's accessible description.
    QString text() const;
    /// The bar itself in the item's coordinates (without the texts).
    QRectF barRect() const { return m_bar; }
    QRectF boundingRect() const override { return m_bounds; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    QString m_caption, m_from, m_to;
    QFont m_font;
    QColor m_text;
    QRectF m_bounds, m_bar;
    double m_fromAt = 0.0, m_toAt = 0.0, m_baseline = 0.0; ///< where the texts start and stand
};

} // namespace ascent::ui
