#pragma once
// Pieces the charts share: labelled markers that follow zoom and resize, hover tooltips, axis set-up.
#include <QAbstractSeries>
#include <QChart>
#include <QGraphicsSimpleTextItem>
#include <QObject>
#include <QPointer>
#include <QValueAxis>
#include <QXYSeries>

#include <functional>
#include <vector>

namespace ascent::ui {

/// Text labels anchored at data points of a series; they move with the plot area and the axes.
class Annotations : public QObject {
public:
    explicit Annotations(QChart* chart);
    void clear();
    void add(QPointF value, QAbstractSeries* series, const QString& text,
             Qt::Alignment side = Qt::AlignRight);
    void reposition();

private:
    struct Item {
        QGraphicsSimpleTextItem* text;
        QPointF value;
        QPointer<QAbstractSeries> series;
        Qt::Alignment side;
    };
    QChart* m_chart;
    std::vector<Item> m_items;
};

/// Shows `describe(point)` as a tooltip while the pointer is over the series.
void attachTooltip(QXYSeries* series, std::function<QString(QPointF)> describe);

/// Nice bounds for an axis covering [lo, hi] with a margin.
void fitAxis(QValueAxis* axis, double lo, double hi, bool fromZero = false);

/// Replaces the points of a series in one go (no per-point signals).
void setPoints(QXYSeries* series, const QList<QPointF>& points);

} // namespace ascent::ui
