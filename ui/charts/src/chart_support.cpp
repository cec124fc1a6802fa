#include "chart_support.hpp"


#include <ascent/charts/solution_chart.hpp>

#include <QCursor>
#include <QFontMetricsF>
#include <QLegend>
#include <QLegendMarker>
#include <QLocale>
#include <QPaintEngine>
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

TimeVelocityAltitudeAxes addTimeVelocityAltitudeAxes(QChart* c)
{
    TimeVelocityAltitudeAxes axes{new QValueAxis, new QValueAxis, new QValueAxis};
    axes.altitude->setGridLineVisible(false);
    c->addAxis(axes.time, Qt::AlignBottom);
    c->addAxis(axes.velocity, Qt::AlignLeft);
    c->addAxis(axes.altitude, Qt::AlignRight);
    return axes;
}

namespace {

constexpr const char* niceStepProperty = "ascentNiceStep";
constexpr const char* widenedFromProperty = "ascentWidenedFrom"; // the nice step spaceTicks last spaced
constexpr const char* widenedToProperty = "ascentWidenedTo";     // and the step it set for it
constexpr const char* decimalsProperty = "ascentDecimals";

/// The nice step (1, 2 or 5 × 10^k) after a nice step.
double nextNiceStep(double step)
{
    const double power = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const double fraction = step / power;
    return (fraction < 1.5 ? 2.0 : fraction < 3.5 ? 5.0 : 10.0) * power;
}

} // namespace

QPointF fitAxis(QValueAxis* axis, double lo, double hi, bool fromZero)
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
    axis->setProperty(niceStepProperty, step); // what spaceTicks widens from
    axis->setProperty(decimalsProperty, decimals);
    // Each set only when it changes: Qt Charts lays the whole chart out again (legend included, each text
    // measured by laying it out) whenever a label format is set, even the same one; a live edit did so in
    // every frame.
    if (axis->tickType() != QValueAxis::TicksDynamic)
        axis->setTickType(QValueAxis::TicksDynamic);
    if (axis->tickAnchor() != 0.0)
        axis->setTickAnchor(0.0);
    // A step spaceTicks widened from this same nice step stays: spaceTicks looks at it again for the plot
    // it gets (set to the nice step here and widened there, it changed twice in every frame of a live edit).
    const bool widened = axis->property(widenedFromProperty).toDouble() == step &&
                         axis->property(widenedToProperty).toDouble() == axis->tickInterval();
    if (axis->tickInterval() != step && !widened)
        axis->setTickInterval(step);
    // On an axis at the right a label starts where its tick mark ends: "80" read as "-80". A no-break space
    // keeps them apart (Qt Charts keeps what surrounds the conversion, localized numbers or not).
    const bool right = axis->alignment() == Qt::AlignRight;
    const QString format = (right ? QStringLiteral("\u00a0%.%1f") : QStringLiteral("%.%1f")).arg(decimals);
    if (axis->labelFormat() != format)
        axis->setLabelFormat(format);
    // The range waits for the FittedAxes of the axis's chart, where one is open (the innermost).
    for (FittedAxes* fitted = FittedAxes::s_current; fitted; fitted = fitted->m_outer) {
        if (fitted->m_applied || !fitted->m_chart || !fitted->m_chart->axes().contains(axis))
            continue;
        const auto kept = std::find_if(fitted->m_ranges.begin(), fitted->m_ranges.end(),
                                       [axis](const auto& r) { return r.first == axis; });
        if (kept != fitted->m_ranges.end())
            kept->second = QPointF(first, last); // fitted again: the last fit counts
        else
            fitted->m_ranges.emplace_back(axis, QPointF(first, last));
        return {first, last};
    }
    axis->setRange(first, last);
    return {first, last};
}

FittedAxes* FittedAxes::s_current = nullptr;

FittedAxes::FittedAxes(QChart* chart)
    : m_outer(s_current)
    , m_chart(chart)
{
    s_current = this;
}

FittedAxes::~FittedAxes()
{
    apply();
    s_current = m_outer;
}

void FittedAxes::apply()
{
    if (m_applied)
        return;
    m_applied = true;
    const auto fitted = [this](const QAbstractAxis* axis) {
        return std::find_if(m_ranges.begin(), m_ranges.end(),
                            [axis](const auto& r) { return r.first == axis; });
    };
    // Which ends of the plot have a marker that a plot as small as a narrow tab's (300 px) would cut.
    constexpr double smallPlot = 300.0;
    bool low[2] = {false, false}, high[2] = {false, false}; // [horizontal, vertical]
    for (QAbstractSeries* s : m_chart->series()) {
        auto* marks = qobject_cast<QScatterSeries*>(s);
        if (!marks || !marks->isVisible())
            continue;
        const double reach = (marks->markerSize() / 2.0 + 1.0) / smallPlot; // of the axis's range
        for (QAbstractAxis* axis : marks->attachedAxes()) {
            const auto range = fitted(axis);
            if (range == m_ranges.end() || !range->first)
                continue;
            const int o = axis->orientation() == Qt::Horizontal ? 0 : 1;
            const double lo = range->second.x(), span = range->second.y() - range->second.x();
            for (const QPointF& p : sampledPoints(marks)) {
                const double f = ((o == 0 ? p.x() : p.y()) - lo) / span;
                low[o] = low[o] || (f >= 0.0 && f < reach);
                high[o] = high[o] || (f <= 1.0 && f > 1.0 - reach);
            }
        }
    }
    // Every axis along that edge gets the same share of room, so that two axes beside each other keep their
    // zeros level. The end not widened a hair past its tick: Qt Charts draws the grid line of a tick on the
    // plot's edge or not as rounding falls, which differs with what the chart drew before.
    constexpr double room = 0.035;
    for (const auto& [axis, range] : m_ranges) {
        if (!axis)
            continue;
        const int o = axis->orientation() == Qt::Horizontal ? 0 : 1;
        const double lo = range.x(), hi = range.y(), margin = room * (hi - lo), hair = 1e-9 * (hi - lo);
        if (low[o] || high[o])
            axis->setRange(lo - (low[o] ? margin : hair), hi + (high[o] ? margin : hair));
        else
            axis->setRange(lo, hi);
    }
    m_ranges.clear();
}

void spaceTicks(QChart* chart)
{
    const QRectF area = chart->plotArea();
    const QLocale locale = chart->localizeNumbers() ? chart->locale() : QLocale::c();
    for (QAbstractAxis* a : chart->axes()) {
        auto* axis = qobject_cast<QValueAxis*>(a);
        const double nice = axis ? axis->property(niceStepProperty).toDouble() : 0.0;
        if (!(nice > 0.0) || !axis->isVisible() || !axis->labelsVisible())
            continue;
        const bool horizontal = axis->orientation() == Qt::Horizontal;
        const double span = axis->max() - axis->min();
        const double length = horizontal ? area.width() : area.height();
        if (!(span > 0.0) || !(length > 0.0))
            continue;
        const QFontMetricsF metrics(axis->labelsFont());
        double room = 2.0 * metrics.height();
        if (horizontal) {
            // The longest label is at one end of the ticks (the largest magnitude, or a minus sign): the
            // outermost ticks, not the range's ends, which a margin for marks moves off them ("-0").
            const int decimals = axis->property(decimalsProperty).toInt();
            const double firstTick = std::ceil(axis->min() / nice - 1e-9) * nice;
            const double lastTick = std::floor(axis->max() / nice + 1e-9) * nice;
            room = metrics.height() +
                   std::max(metrics.horizontalAdvance(locale.toString(firstTick, 'f', decimals)),
                            metrics.horizontalAdvance(locale.toString(lastTick, 'f', decimals)));
        }
        double step = nice;
        for (int k = 0; k < 30 && step / span * length < room; ++k)
            step = nextNiceStep(step);
        axis->setProperty(widenedFromProperty, nice);
        axis->setProperty(widenedToProperty, step);
        if (step != axis->tickInterval())
            axis->setTickInterval(step);
    }
}

namespace {

const char* const sampledProperty = "ascentSampledPoints";
const char* const toleranceProperty = "ascentDrawnTolerance";
const char* const followsAxesProperty = "ascentFollowsAxes";
/// A drawn line stays within this fraction of the axes' spans of every sample: 0.3 px on a 1200 px chart.
constexpr double tolerancePerSpan = 1.0 / 4096.0;
/// Shorter lines are drawn as they are.
constexpr qsizetype simplifyFrom = 64;

/// The points of `p` a polyline needs to pass within one unit of every other point, distances measured in
/// units of (tx, ty): Ramer–Douglas–Peucker, with the distance to the segment (not its line), so that a
/// curve that turns back (a polar) keeps its tip.
QList<QPointF> simplified(const QList<QPointF>& p, double tx, double ty)
{
    const qsizetype n = p.size();
    // In those units once: each point is looked at again at every level of the search (the same quotients,
    // bit for bit, without a division each time).
    std::vector<QPointF> u(static_cast<std::size_t>(n));
    for (qsizetype i = 0; i < n; ++i)
        u[std::size_t(i)] = QPointF(p[i].x() / tx, p[i].y() / ty);
    std::vector<char> keep(static_cast<std::size_t>(n), 0);
    keep.front() = keep.back() = 1;
    std::vector<std::pair<qsizetype, qsizetype>> open{{0, n - 1}};
    while (!open.empty()) {
        const auto [a, b] = open.back();
        open.pop_back();
        if (b - a < 2)
            continue;
        const double ax = u[std::size_t(a)].x(), ay = u[std::size_t(a)].y();
        const double dx = u[std::size_t(b)].x() - ax, dy = u[std::size_t(b)].y() - ay;
        const double length2 = dx * dx + dy * dy;
        double worst = 0.0;
        qsizetype at = a;
        for (qsizetype i = a + 1; i < b; ++i) {
            const double px = u[std::size_t(i)].x() - ax, py = u[std::size_t(i)].y() - ay;
            const double t = length2 > 0.0 ? std::clamp((px * dx + py * dy) / length2, 0.0, 1.0) : 0.0;
            const double ex = px - t * dx, ey = py - t * dy;
            const double d2 = ex * ex + ey * ey;
            if (d2 > worst) {
                worst = d2;
                at = i;
            }
        }
        if (worst > 1.0) {
            keep[std::size_t(at)] = 1;
            open.push_back({a, at});
            open.push_back({at, b});
        }
    }
    QList<QPointF> out;
    out.reserve(qsizetype(std::count(keep.begin(), keep.end(), char(1))));
    for (qsizetype i = 0; i < n; ++i)
        if (keep[std::size_t(i)])
            out.append(p[i]);
    return out;
}

/// The tolerance along one axis: a fraction of the smaller of the axis's span (what is in view) and the
/// data's (an axis not yet fitted to new data may span far more); never zero.
double tolerance(const QValueAxis* axis, double dataLo, double dataHi)
{
    double span = dataHi - dataLo;
    if (axis && axis->max() > axis->min())
        span = span > 0.0 ? std::min(span, axis->max() - axis->min()) : axis->max() - axis->min();
    if (!(span > 0.0))
        span = std::max({std::abs(dataLo), std::abs(dataHi), 1.0}) * 1e-6;
    // A power of two at or below: the points drawn follow from the axes as they are, whatever they were
    // before, so that a chart drawn again for another solution draws what a new one draws.
    return std::exp2(std::floor(std::log2(span * tolerancePerSpan)));
}

/// Draws the series' samples simplified for the current axes; again when a zoom moves the tolerance to
/// another power of two, so that a close look shows every sample's detail.
void drawSampled(QXYSeries* series, bool force)
{
    if (DeferredLines::defers(series))
        return; // drawn once the axes are set
    const QList<QPointF> points = sampledPoints(series);
    if (series->type() != QAbstractSeries::SeriesTypeLine || points.size() < simplifyFrom) {
        if (force)
            series->replace(points);
        return;
    }
    double xLo = points.front().x(), xHi = xLo, yLo = points.front().y(), yHi = yLo;
    for (const QPointF& q : points) {
        if (!std::isfinite(q.x()) || !std::isfinite(q.y())) {
            if (force)
                series->replace(points); // nothing to simplify safely; Qt Charts skips nothing either
            return;
        }
        xLo = std::min(xLo, q.x()), xHi = std::max(xHi, q.x());
        yLo = std::min(yLo, q.y()), yHi = std::max(yHi, q.y());
    }
    const QValueAxis* horizontal = nullptr;
    const QValueAxis* vertical = nullptr;
    for (QAbstractAxis* axis : series->attachedAxes())
        if (auto* v = qobject_cast<QValueAxis*>(axis))
            (v->orientation() == Qt::Horizontal ? horizontal : vertical) = v;
    const QPointF t(tolerance(horizontal, xLo, xHi), tolerance(vertical, yLo, yHi));
    const QPointF used = series->property(toleranceProperty).toPointF();
    if (!force && t == used)
        return;
    series->setProperty(toleranceProperty, t);
    series->replace(simplified(points, t.x(), t.y()));
}

} // namespace

QList<QPointF> sampledPoints(const QXYSeries* series)
{
    const QVariant sampled = series->property(sampledProperty);
    return sampled.isValid() ? sampled.value<QList<QPointF>>() : series->points();
}

DeferredLines* DeferredLines::s_current = nullptr;

DeferredLines::DeferredLines()
    : m_outer(s_current)
{
    s_current = this;
}

DeferredLines::~DeferredLines()
{
    s_current = m_outer;
    for (const QPointer<QXYSeries>& series : m_series)
        if (series)
            drawSampled(series, true);
    for (const QPointer<Annotations>& annotations : m_annotations)
        if (annotations)
            annotations->reposition();
}

bool DeferredLines::placesLater(Annotations* annotations)
{
    if (!s_current)
        return false;
    DeferredLines* outermost = s_current; // the last to end: every line is drawn then
    while (outermost->m_outer)
        outermost = outermost->m_outer;
    if (std::none_of(outermost->m_annotations.begin(), outermost->m_annotations.end(),
                     [annotations](const QPointer<Annotations>& a) { return a == annotations; }))
        outermost->m_annotations.emplace_back(annotations);
    return true;
}

bool DeferredLines::defers(const QXYSeries* series)
{
    for (const DeferredLines* d = s_current; d; d = d->m_outer)
        if (std::any_of(d->m_series.begin(), d->m_series.end(),
                        [series](const QPointer<QXYSeries>& s) { return s == series; }))
            return true;
    return false;
}

void setPoints(QXYSeries* series, const QList<QPointF>& points)
{
    series->setProperty(sampledProperty, QVariant::fromValue(points));
    if (!series->property(followsAxesProperty).toBool() && !series->attachedAxes().isEmpty()) {
        series->setProperty(followsAxesProperty, true);
        for (QAbstractAxis* axis : series->attachedAxes())
            if (auto* v = qobject_cast<QValueAxis*>(axis))
                QObject::connect(v, &QValueAxis::rangeChanged, series,
                                 [series] { drawSampled(series, false); });
    }
    if (DeferredLines* d = DeferredLines::s_current) {
        // Empty until the axes are set: Qt Charts recomputes a series with points on every axis change.
        if (!DeferredLines::defers(series))
            d->m_series.push_back(series);
        series->clear();
        return;
    }
    drawSampled(series, true);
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

namespace {
constexpr const char* shortTitleProperty = "ascentShortTitle";
} // namespace

void setAxisTitle(QAbstractAxis* axis, const QString& title, const QString& shortTitle)
{
    axis->setProperty(shortTitleProperty, shortTitle);
    axis->setTitleText(title);
}

QString shortAxisTitle(const QAbstractAxis* axis)
{
    return axis->property(shortTitleProperty).toString();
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
