#pragma once
// Text on charts: labels anchored at data points that keep clear of the lines, and wrapped texts.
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

/// The text on as many lines as it needs to be at most `width` wide: broken after the ", " or "; " between
/// its quantities (none inside brackets, which hold equation numbers), and a quantity wider than that before
/// an equation in it. A word wider than `width` stays whole.
QString wrapped(const QString& text, const QFontMetricsF& metrics, double width);

/// Text labels anchored at data points of a series; they move with the plot area and the axes.
class Annotations : public QObject {
public:
    explicit Annotations(QChart* chart);
    void clear();
    /// A label beside the point, shown by the next reposition(); `side` is where it goes first (right and
    /// above unless asked otherwise); `colour` where it stands on a coloured area (the title's colour
    /// otherwise).
    void add(QPointF value, QAbstractSeries* series, const QString& text, Qt::Alignment side = Qt::AlignRight,
             const QColor& colour = QColor());
    /// Places every label next to its point for the plot as it is: clear of the labels placed before it and
    /// of every marked point, over as little of the lines as it can, on the side asked where that is no
    /// worse. Called again by the chart's plot area and axes when they change.
    void reposition();

private:
    /// reposition() when the plot area or an axis changes, except between clear() and the chart's own
    /// reposition() once it has set its axes.
    void follow();
    bool m_held = false;
    struct Item {
        QGraphicsSimpleTextItem* text;
        QGraphicsLineItem* leader; ///< to a label that found room only farther from its point; made then
        QPointF value;
        QPointer<QAbstractSeries> series;
        Qt::Alignment side;
        QString whole; ///< the text on one line
    };
    QChart* m_chart;
    std::vector<Item> m_items;
    // Every label and leader made, in the order made (owned by the chart; hidden until used again), and how
    // many are in use: they are used again in that order, so that they stack as a new chart's would.
    std::vector<QGraphicsSimpleTextItem*> m_texts;
    std::size_t m_textsUsed = 0;
    std::vector<QGraphicsLineItem*> m_leaders;
    std::size_t m_leadersUsed = 0;
};

/// Gives the chart's labels in its text colour the chart's title brush as it is now: after a palette change.
void recolourLabels(QChart* chart);

} // namespace ascent::ui
