#include "chart_labels.hpp"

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

QString wrapped(const QString& text, const QFontMetricsF& metrics, double width)
{
    if (metrics.horizontalAdvance(text) <= width)
        return text;
    QStringList pieces; // each ends with the separator that follows it
    int depth = 0, start = 0;
    for (int k = 0; k + 1 < text.size(); ++k) {
        const QChar c = text[k];
        depth += (c == u'(' || c == u'[') - (c == u')' || c == u']');
        if (depth == 0 && (c == u',' || c == u';') && text[k + 1] == u' ') {
            pieces << text.mid(start, k + 2 - start);
            start = k + 2;
        }
    }
    pieces << text.mid(start);
    QStringList lines;
    QString line;
    const auto put = [&](const QString& piece) {
        if (!line.isEmpty() && metrics.horizontalAdvance((line + piece).trimmed()) > width) {
            lines << line.trimmed();
            line.clear();
        }
        line += piece;
    };
    for (const QString& piece : pieces) {
        if (metrics.horizontalAdvance(piece.trimmed()) <= width) {
            put(piece);
            continue;
        }
        // A quantity too wide for a line: broken before the left side of an equation ("at | t = 605.4 s",
        // "impulse | V_f / I_sp = ln(...)") or after a colon, and only where none of those fits, between any
        // two words.
        const QStringList words = piece.split(u' ', Qt::SkipEmptyParts);
        const auto isOperator = [](const QString& w) {
            return w == u"/" || w == u"+" || w == u"−" || w == u"-" || w == u"×" || w == u"·";
        };
        std::vector<bool> starts(std::size_t(words.size()), false);
        for (qsizetype w = 0; w < words.size(); ++w) {
            if (w == 0 || words[w - 1].endsWith(u':'))
                starts[std::size_t(w)] = true;
            if (w + 1 < words.size() && words[w + 1] == u"=") {
                qsizetype left = w; // the left side: symbols joined by operators
                while (left >= 2 && isOperator(words[left - 1]))
                    left -= 2;
                starts[std::size_t(left)] = true;
            }
        }
        QStringList units;
        for (qsizetype w = 0; w < words.size(); ++w) {
            if (starts[std::size_t(w)])
                units << QString();
            units.back() += words[w] + u' ';
        }
        for (const QString& unit : units) {
            if (metrics.horizontalAdvance(unit.trimmed()) <= width) {
                put(unit);
                continue;
            }
            for (const QString& word : unit.split(u' ', Qt::SkipEmptyParts))
                put(word + u' ');
        }
    }
    if (!line.trimmed().isEmpty())
        lines << line.trimmed();
    return lines.join(u'\n');
}

namespace {

/// A label on a backdrop of its chart's background colour, as that is when painted (a palette changes it):
/// a line under it shows through faintly.
class Label : public QGraphicsSimpleTextItem {
public:
    Label(QChart* chart, bool backdrop)
        : QGraphicsSimpleTextItem(chart)
        , m_chart(chart)
        , m_backdrop(backdrop)
    {
    }
    /// A label in the chart's text colour follows it when the palette changes (recolourLabels).
    bool titleColoured = true;
    void setBackdrop(bool backdrop)
    {
        if (backdrop != m_backdrop) {
            m_backdrop = backdrop;
            update();
        }
    }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override
    {
        if (m_backdrop) {
            QColor paper = m_chart->backgroundBrush().color();
            paper.setAlphaF(0.75);
            painter->fillRect(boundingRect(), paper);
        }
        QGraphicsSimpleTextItem::paint(painter, option, widget);
    }

private:
    QChart* m_chart;
    bool m_backdrop;
};

} // namespace

void recolourLabels(QChart* chart)
{
    for (QGraphicsItem* child : chart->childItems())
        if (auto* label = dynamic_cast<Label*>(child);
            label && label->titleColoured && label->brush() != chart->titleBrush())
            label->setBrush(chart->titleBrush());
}

Annotations::Annotations(QChart* chart)
    : QObject(chart)
    , m_chart(chart)
{
    connect(chart, &QChart::plotAreaChanged, this, &Annotations::follow);
}

void Annotations::clear()
{
    // Kept hidden for the next labels: a new text item cost 130 k instructions (callgrind), five of them
    // in each live-edit frame of the velocity chart.
    for (Item& i : m_items) {
        i.text->setVisible(false);
        if (i.leader)
            i.leader->setVisible(false);
    }
    m_items.clear();
    m_textsUsed = 0;
    m_leadersUsed = 0;
    m_held = true; // until the chart has set its axes and calls reposition()
}

void Annotations::follow()
{
    if (!m_held)
        reposition();
}

void Annotations::add(QPointF value, QAbstractSeries* series, const QString& text, Qt::Alignment side,
                      const QColor& colour)
{
    const bool backdrop = !colour.isValid(); // one in a colour of its own stands on a coloured area
    Label* item = nullptr;
    if (m_textsUsed == m_texts.size()) {
        item = new Label(m_chart, backdrop);
        m_texts.push_back(item);
    } else {
        item = static_cast<Label*>(m_texts[m_textsUsed]); // made here, as a Label
        item->setBackdrop(backdrop);
    }
    ++m_textsUsed;
    QFont f = unshaped(QFont()); // a new text item's font
    f.setPointSizeF(f.pointSizeF() * 0.95);
    if (item->font() != f) // a kept one has it: setting it would lay its old text out again
        item->setFont(f);
    item->setText(text); // laid out once, in its font
    item->titleColoured = !colour.isValid();
    item->setBrush(colour.isValid() ? QBrush(colour) : m_chart->titleBrush());
    item->setZValue(20);
    m_items.push_back({item, nullptr, value, series, side, text});
    for (QAbstractAxis* axis : series->attachedAxes())
        if (auto* v = qobject_cast<QValueAxis*>(axis))
            connect(v, &QValueAxis::rangeChanged, this, &Annotations::follow, Qt::UniqueConnection);
    item->setVisible(false); // until reposition() places it, among the others
}

namespace {

/// The part of the segment inside the rectangle (Liang-Barsky), none where it passes by.
std::optional<QLineF> clipped(const QLineF& line, const QRectF& r)
{
    double t0 = 0.0, t1 = 1.0;
    const QPointF a = line.p1(), d = line.p2() - line.p1();
    const auto clip = [&](double p, double q) {
        if (p == 0.0)
            return q >= 0.0;
        const double t = q / p;
        if (p < 0.0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        return t0 <= t1;
    };
    if (!clip(-d.x(), a.x() - r.left()) || !clip(d.x(), r.right() - a.x()) ||
        !clip(-d.y(), a.y() - r.top()) || !clip(d.y(), r.bottom() - a.y()))
        return std::nullopt;
    return QLineF(a + d * t0, a + d * t1);
}

/// The segments of a line series as drawn, in the chart's coordinates: between its points one after
/// another (a few dozen, within a fraction of a pixel of the samples: see setPoints), none to or from a point
/// that maps to `limit` pixels or farther, or to no number. Value axes map affinely, so three points of the
/// chart's own map are the whole map.
QVarLengthArray<QLineF, 256> pixelSegments(QChart* chart, QXYSeries* series, double limit)
{
    const QPointF origin = chart->mapToPosition(QPointF(0, 0), series);
    const QPointF alongX = chart->mapToPosition(QPointF(1, 0), series) - origin;
    const QPointF alongY = chart->mapToPosition(QPointF(0, 1), series) - origin;
    QVarLengthArray<QLineF, 256> segments;
    QPointF previous;
    bool joined = false; // to the previous point (none before a gap)
    for (const QPointF& v : series->points()) {
        const QPointF p = origin + alongX * v.x() + alongY * v.y();
        const bool within = std::abs(p.x()) < limit && std::abs(p.y()) < limit; // false for NaN
        if (within && joined)
            segments.append(QLineF(previous, p));
        previous = p;
        joined = within;
    }
    return segments;
}

/// Where the chart's lines run in the plot, in cells of a few pixels: how much of them a rectangle covers.
class LineInk {
public:
    LineInk(QChart* chart, const QRectF& area);
    /// The cells with a line through them under the rectangle.
    int under(const QRectF& r) const;

private:
    static constexpr double cell = 6.0;
    void draw(QPointF a, QPointF b);
    QRectF m_area;
    int m_columns = 1, m_rows = 1;
    std::vector<unsigned char> m_ink;
    std::vector<int> m_sum; ///< summed-area table, (m_rows + 1) × (m_columns + 1)
};

LineInk::LineInk(QChart* chart, const QRectF& area)
    : m_area(area)
    , m_columns(std::max(1, int(std::ceil(area.width() / cell))))
    , m_rows(std::max(1, int(std::ceil(area.height() / cell))))
    , m_ink(std::size_t(m_columns) * std::size_t(m_rows), 0)
{
    for (QAbstractSeries* series : chart->series()) {
        if (!series->isVisible() || (series->type() != QAbstractSeries::SeriesTypeLine &&
                                     series->type() != QAbstractSeries::SeriesTypeSpline))
            continue;
        // The line as drawn (never one waiting to be drawn, see DeferredLines::placesLater); a point
        // millions of pixels away is off the plot either way.
        for (const QLineF& segment : pixelSegments(chart, static_cast<QXYSeries*>(series), 1e9))
            draw(segment.p1(), segment.p2());
    }
    m_sum.assign(std::size_t(m_rows + 1) * std::size_t(m_columns + 1), 0);
    const auto at = [this](int r, int c) -> int& {
        return m_sum[std::size_t(r) * std::size_t(m_columns + 1) + std::size_t(c)];
    };
    for (int r = 0; r < m_rows; ++r)
        for (int c = 0; c < m_columns; ++c)
            at(r + 1, c + 1) = m_ink[std::size_t(r) * std::size_t(m_columns) + std::size_t(c)] +
                               at(r, c + 1) + at(r + 1, c) - at(r, c);
}

void LineInk::draw(QPointF a, QPointF b)
{
    // Clipped to the plot first: a zoomed-in line may run thousands of pixels beyond it.
    const std::optional<QLineF> inside = clipped(QLineF(a, b), m_area);
    if (!inside)
        return;
    const QPointF from = inside->p1(), to = inside->p2();
    const int steps = std::max(
        1, int(std::ceil(std::max(std::abs(to.x() - from.x()), std::abs(to.y() - from.y())) / (cell / 2))));
    for (int k = 0; k <= steps; ++k) {
        const QPointF p = from + (to - from) * (double(k) / steps);
        const int c = std::clamp(int((p.x() - m_area.left()) / cell), 0, m_columns - 1);
        const int r = std::clamp(int((p.y() - m_area.top()) / cell), 0, m_rows - 1);
        m_ink[std::size_t(r) * std::size_t(m_columns) + std::size_t(c)] = 1;
    }
}

int LineInk::under(const QRectF& rect) const
{
    const auto column = [this](double x) {
        return std::clamp(int(std::floor((x - m_area.left()) / cell)), 0, m_columns);
    };
    const auto row = [this](double y) {
        return std::clamp(int(std::floor((y - m_area.top()) / cell)), 0, m_rows);
    };
    const int c0 = column(rect.left()), c1 = column(rect.right() + cell - 1e-9);
    const int r0 = row(rect.top()), r1 = row(rect.bottom() + cell - 1e-9);
    const auto at = [this](int r, int c) {
        return m_sum[std::size_t(r) * std::size_t(m_columns + 1) + std::size_t(c)];
    };
    return at(r1, c1) - at(r0, c1) - at(r1, c0) + at(r0, c0);
}

/// The point of the rectangle nearest to p (p itself inside it).
QPointF nearestIn(const QRectF& r, QPointF p)
{
    return {std::clamp(p.x(), r.left(), r.right()), std::clamp(p.y(), r.top(), r.bottom())};
}

/// The distance between two points. Not QLineF::length: its std::hypot guards against overflow that no
/// pixel distance reaches, and was half the time of placing a chart's labels.
double distance(QPointF a, QPointF b)
{
    const QPointF d = b - a;
    return std::sqrt(d.x() * d.x() + d.y() * d.y());
}

/// A marked point: a label must not hide it.
struct Mark {
    QPointF at;
    double radius;
    bool under(const QRectF& r) const
    {
        const QPointF d = nearestIn(r, at) - at;
        return d.x() * d.x() + d.y() * d.y() < radius * radius;
    }
};

} // namespace

void Annotations::reposition()
{
    if (DeferredLines::placesLater(this))
        return; // once the lines are drawn for the axes being set
    m_held = false;
    const QRectF area = m_chart->plotArea();
    // What a label keeps off, first to last: the labels placed before it, every marked point (its own
    // too), the lines from the labels before it to their points and theirs through it, the chart's lines; and
    // it stays next to its point, on the side asked, as near as it can.
    std::vector<Mark> marks;
    for (QAbstractSeries* series : m_chart->series())
        if (auto* scatter = qobject_cast<QScatterSeries*>(series); scatter && scatter->isVisible())
            for (const QPointF& v : sampledPoints(scatter))
                marks.push_back({m_chart->mapToPosition(v, scatter), scatter->markerSize() / 2.0 + 1.0});
    for (const Item& i : m_items)
        if (i.series)
            marks.push_back({m_chart->mapToPosition(i.value, i.series), 4.0});
    const LineInk ink(m_chart, area);
    // Each shown label's point and room; then the labels placed one after another in the order they were
    // added and in the reverse order, and the order that covers less kept: the first label placed takes
    // the best place, which may leave none for a later one.
    struct Spot {
        Item* item;
        QPointF at;
        QSizeF box;
        double own; ///< the radius of the marker drawn at the point, if any
        double gap; ///< from the point to a label beside it
        /// The thin line from the edge of the point's marker to the nearest point of a label farther away
        /// than beside it; a null line where the label is beside it.
        QLineF leader(const QRectF& r) const { return leader(nearestIn(r, at)); }
        /// The same, given the label's point nearest to this one.
        QLineF leader(QPointF nearest) const
        {
            const double length = distance(at, nearest);
            if (length <= gap + 6.0)
                return QLineF();
            return QLineF(QLineF(at, nearest).pointAt(std::min(0.5, (own + 1.0) / length)), nearest);
        }
    };
    std::vector<Spot> spots;
    for (Item& i : m_items) {
        if (i.leader)
            i.leader->setVisible(false);
        if (!i.series) {
            i.text->setVisible(false); // its series is gone
            continue;
        }
        const QPointF at = m_chart->mapToPosition(i.value, i.series);
        // On two lines or more where the plot is narrower than the label (a narrow window, Czech).
        if (const QString lines = wrapped(i.whole, QFontMetricsF(i.text->font()), area.width() - 4);
            lines != i.text->text())
            i.text->setText(lines);
        const bool visible = area.adjusted(-1, -1, 1, 1).contains(at);
        i.text->setVisible(visible);
        if (!visible)
            continue;
        double own = 4.0;
        for (const Mark& m : marks)
            if (distance(m.at, at) < 1.0)
                own = std::max(own, m.radius);
        spots.push_back({&i, at, i.text->boundingRect().size(), own, std::max(8.0, own + 3.0)});
    }
    const double top = area.top() + 2, leftmost = area.left() + 2;
    // The best place for a label next to the ones placed, and what it costs.
    const auto best = [&](const Spot& s, const std::vector<QRectF>& placed,
                          const std::vector<QLineF>& lines) {
        const QSizeF box = s.box;
        const QPointF at = s.at;
        // Beside the point (left or right, above, level or below), or over or under it; each of those moved
        // a line or a few up or down.
        const double right = at.x() + s.gap, left = at.x() - s.gap - box.width(),
                     centre = at.x() - box.width() / 2;
        const double above = at.y() - box.height() - 2, below = at.y() + 4, level = at.y() - box.height() / 2;
        const double overY = at.y() - s.own - 2 - box.height(), underY = at.y() + s.own + 2;
        const bool leftFirst = s.item->side & Qt::AlignLeft;
        const bool belowFirst = s.item->side & Qt::AlignBottom;
        const double near[2] = {leftFirst ? left : right, leftFirst ? right : left};
        const double first = belowFirst ? below : above, second = belowFirst ? above : below;
        const QPointF bases[] = {{near[0], first},
                                 {near[0], level},
                                 {near[0], second},
                                 {near[1], first},
                                 {near[1], level},
                                 {near[1], second},
                                 {centre, belowFirst ? underY : overY},
                                 {centre, belowFirst ? overY : underY}};
        const double bottom = std::max(top, area.bottom() - box.height() - 2);
        const double rightmost = std::max(leftmost, area.right() - box.width() - 2);
        std::pair<double, QPointF> chosen{std::numeric_limits<double>::infinity(), bases[0]};
        for (int rank = 0; rank < int(std::size(bases)); ++rank)
            for (const int shift : {0, 1, -1, 2, -2, 3, -3, 4, -4, 5, -5, 6, -6}) {
                const QPointF wanted =
                    bases[rank] + QPointF(0, shift * (box.height() + 1) * (belowFirst ? 1.0 : -1.0));
                const QPointF p(std::clamp(wanted.x(), leftmost, rightmost),
                                std::clamp(wanted.y(), top, bottom));
                const QRectF r(p, box);
                const QPointF nearest = nearestIn(r, at);
                double cost = 3.0 * rank + 8.0 * std::abs(shift) + 1.5 * distance(at, nearest) +
                              0.2 * distance(p, wanted);
                // What follows only adds (no term is negative): a place already no better than the best so
                // far is left before the dearer checks, and the best found is the same, to the bit
                // (placing V(t), h(t)'s five labels: 1.46 M instructions, a third of that now).
                if (cost >= chosen.first)
                    continue;
                cost += 0.5 * ink.under(r);
                const QLineF joint = s.leader(nearest);
                for (const QRectF& q : placed) {
                    if (q.intersects(r))
                        cost += 1e6 + (q & r).width() * (q & r).height();
                    if (!joint.isNull() && clipped(joint, q))
                        cost += 1e4; // its line to the point would run through another label
                }
                if (cost >= chosen.first)
                    continue;
                for (const QLineF& line : lines)
                    if (clipped(line, r))
                        cost += 1e4; // over the line of another label to its point
                for (const Mark& m : marks)
                    cost += m.under(r) ? 1e5 : 0.0;
                if (cost < chosen.first)
                    chosen = {cost, p};
            }
        return chosen;
    };
    const auto placeAll = [&](bool reversed) {
        std::vector<QRectF> placed(spots.size());
        std::vector<QRectF> before;
        std::vector<QLineF> lines; // of the labels before that found room only farther from their points
        double total = 0.0;
        for (std::size_t k = 0; k < spots.size(); ++k) {
            const std::size_t n = reversed ? spots.size() - 1 - k : k;
            const auto [cost, pos] = best(spots[n], before, lines);
            total += cost;
            placed[n] = QRectF(pos, spots[n].box);
            before.push_back(placed[n]);
            if (const QLineF joint = spots[n].leader(placed[n]); !joint.isNull())
                lines.push_back(joint);
        }
        return std::pair{total, placed};
    };
    // Not a structured binding: clang 14 does not let the lambdas below capture one.
    auto forward = placeAll(false);
    std::vector<QRectF> placed = std::move(forward.second);
    if (spots.size() > 1)
        if (auto [reversedTotal, reversedPlaced] = placeAll(true); reversedTotal < forward.first)
            placed = std::move(reversedPlaced);
    // Then each label placed again among all the others, a few rounds while one moves: one placed early
    // took its place before the later ones were there (a line from it to its point could run through a
    // label put beside the next point). What two labels cost each other is counted for either, so no move
    // makes the whole worse. A label still in another's way (over its line) is tried again with that one:
    // the first placed where it would go without the other, then the other; kept where the two cost less.
    constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
    const auto bestAmongOthers = [&](std::size_t n, std::size_t without) {
        std::vector<QRectF> others;
        std::vector<QLineF> lines;
        for (std::size_t m = 0; m < spots.size(); ++m) {
            if (m == n || m == without)
                continue;
            others.push_back(placed[m]);
            if (const QLineF joint = spots[m].leader(placed[m]); !joint.isNull())
                lines.push_back(joint);
        }
        return best(spots[n], others, lines);
    };
    for (int round = 0; round < 3 && spots.size() > 1; ++round) {
        bool moved = false;
        for (std::size_t n = 0; n < spots.size(); ++n) {
            const auto [cost, pos] = bestAmongOthers(n, none);
            if (pos != placed[n].topLeft()) {
                placed[n].moveTopLeft(pos);
                moved = true;
            }
            if (cost < 1e4)
                continue;
            for (std::size_t m = 0; m < spots.size(); ++m) {
                if (m == n)
                    continue;
                const double before = bestAmongOthers(n, none).first + bestAmongOthers(m, none).first;
                const QRectF keptN = placed[n], keptM = placed[m];
                placed[n].moveTopLeft(bestAmongOthers(n, m).second);
                placed[m].moveTopLeft(bestAmongOthers(m, none).second);
                placed[n].moveTopLeft(bestAmongOthers(n, none).second);
                if (bestAmongOthers(n, none).first + bestAmongOthers(m, none).first < before) {
                    moved = true;
                    break;
                }
                placed[n] = keptN;
                placed[m] = keptM;
            }
        }
        if (!moved)
            break;
    }
    for (std::size_t n = 0; n < spots.size(); ++n) {
        Item& i = *spots[n].item;
        i.text->setPos(placed[n].topLeft());
        if (const QLineF joint = spots[n].leader(placed[n]); !joint.isNull()) {
            if (!i.leader) {
                if (m_leadersUsed == m_leaders.size())
                    m_leaders.push_back(new QGraphicsLineItem(m_chart));
                i.leader = m_leaders[m_leadersUsed++];
                QColor ink = i.text->brush().color();
                ink.setAlphaF(0.6);
                i.leader->setPen(QPen(ink, 1.0));
                i.leader->setZValue(19);
            }
            i.leader->setLine(joint);
            i.leader->setVisible(true);
        }
    }
}

} // namespace ascent::ui
