#pragma once
// The read-out that follows the cursor over a chart: a vertical guide at the cursor's abscissa and, beside
// it, that abscissa and the value of every named line there, read from the line's samples.
#include <QChart>
#include <QGraphicsLineItem>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QList>
#include <QPointF>

#include <optional>

namespace ascent::ui {

/// The value at `x` of the polyline through `points`, linear between samples: on the first segment that
/// spans `x`; none where no segment does (before the line starts, after it ends).
std::optional<double> valueAlong(const QList<QPointF>& points, double x);

class CursorReadout {
public:
    explicit CursorReadout(QChart* chart); ///< its items belong to the chart
    /// Shows the read-out for the cursor at this scene position: over the plot, where a line has a value at
    /// that abscissa; hidden otherwise.
    void showAt(QPointF scenePosition);
    void hide();
    bool isVisible() const { return m_guide->isVisible(); }
    /// Shown again where it was, for the lines as they are now (a new solution under a resting cursor).
    void refresh();
    /// What it reads, one line a quantity: the abscissa first ("t = 57.49 s"), then "name: value unit".
    QString text() const { return m_text->text(); }
    /// The guide and the box of text, in scene coordinates.
    QLineF guide() const;
    QRectF box() const { return m_box->sceneBoundingRect(); }

private:
    QChart* m_chart;
    QGraphicsLineItem* m_guide;
    QGraphicsRectItem* m_box;
    QGraphicsSimpleTextItem* m_text;
    QPointF m_at; ///< the scene position last shown
};

} // namespace ascent::ui
