// SolutionChart's legend and titles: placed below the plot in rows, and titles shortened only where they
// do not fit.
#include <ascent/charts/solution_chart.hpp>

#include "chart_support.hpp"

#include <QAbstractAxis>
#include <QCoreApplication>
#include <QEvent>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QKeyEvent>
#include <QLegend>
#include <QLegendMarker>
#include <QLocale>
#include <QScopedValueRollback>
#include <QSet>
#include <QValueAxis>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <functional>

namespace ascent::ui {

namespace {

/// How many texts under the item Qt Charts shortened to fit them (they end in "..." then), leaving out the
/// texts under `skip`.
int shortenedTexts(const QGraphicsItem* item, const QGraphicsItem* skip = nullptr)
{
    int n = 0;
    for (const QGraphicsItem* child : item->childItems()) {
        if (child == skip)
            continue;
        if (const auto* text = dynamic_cast<const QGraphicsTextItem*>(child);
            text && text->isVisible() && text->toPlainText().endsWith(QStringLiteral("...")))
            ++n;
        n += shortenedTexts(child, skip);
    }
    return n;
}

/// How many of the legend's names Qt Charts shortened to fit them: to "..." at their end, or to nothing.
int shortenedNames(const QLegend* legend)
{
    int names = 0;
    for (const QLegendMarker* m : legend->markers())
        names += m->isVisible() && !m->label().isEmpty();
    int whole = 0;
    std::function<void(const QGraphicsItem*)> count = [&](const QGraphicsItem* item) {
        for (const QGraphicsItem* child : item->childItems()) {
            if (const auto* text = dynamic_cast<const QGraphicsTextItem*>(child); text && text->isVisible()) {
                const QString shown = text->toPlainText();
                whole += !shown.isEmpty() && !shown.endsWith(QStringLiteral("..."));
            }
            count(child);
        }
    };
    count(legend);
    return std::max(0, names - whole);
}

} // namespace

void SolutionChart::placeLegend()
{
    QLegend* legend = chart()->legend();
    if (!isVisible())
        return; // placed when shown
    if (m_legendPlace == LegendPlace::Home)
        m_legendHome = legend->alignment(); // the chart's own choice
    if (!legend->isVisible() || (m_legendHome != Qt::AlignBottom && m_legendHome != Qt::AlignRight))
        return;
    const auto place = [&](LegendPlace where) {
        const bool wasRows = m_legendPlace == LegendPlace::Rows;
        m_legendPlace = where;
        if (where == LegendPlace::Rows) {
            if (!wasRows) {
                legend->detachFromChart();
                legend->setAlignment(Qt::AlignTop); // a detached legend fills rows from its top down
            }
            layOutLegendRows();
            return;
        }
        if (wasRows) {
            setLegendBand(0.0);
            legend->attachToChart();
        }
        // Looked at after the next layout.
        legend->setAlignment(where == LegendPlace::Other ? Qt::AlignBottom : m_legendHome);
    };
    QStringList names;
    for (const QLegendMarker* m : legend->markers())
        if (m->isVisible())
            names << m->label();
    const QString joined = names.join(QChar(u'\n'));
    if (joined != m_legendNames) { // other names: at home first, as if new
        m_legendNames = joined;
        m_legendShortenedHome = m_legendMoveFailed = 0.0;
        if (m_legendPlace != LegendPlace::Home)
            return place(LegendPlace::Home);
    }
    const double width = chart()->size().width();
    switch (m_legendPlace) {
    case LegendPlace::Home:
        if (shortenedNames(legend) > 0) {
            m_legendShortenedHome = width;
            // A legend beside the plot tries a row below it first. One below never goes beside: a column of
            // names there takes the plot a third of a narrow chart's width (the labels of its marked points
            // ran into each other), rows below take it a few lines of height.
            if (m_legendHome == Qt::AlignRight && width > m_legendMoveFailed) {
                m_shortenedElsewhere = shortenedTexts(chart(), legend);
                place(LegendPlace::Other);
            } else {
                place(LegendPlace::Rows);
            }
        }
        break;
    case LegendPlace::Other:
        if (shortenedNames(legend) > 0 || shortenedTexts(chart(), legend) > m_shortenedElsewhere) {
            // In a row below the names are still shortened (Qt Charts keeps the row as wide as the chart), or
            // the axes' numbers are now: in rows below the plot, and the row not tried again at this width.
            m_legendMoveFailed = width;
            place(LegendPlace::Rows);
        } else if (width > m_legendShortenedHome + 1.0) {
            place(LegendPlace::Home); // wider than where the names were shortened at home: try there again
        }
        break;
    case LegendPlace::Rows:
        if (width > m_legendShortenedHome + 1.0)
            place(LegendPlace::Home);
        else
            layOutLegendRows(); // for the chart's size now
        break;
    }
}

QSet<QString> SolutionChart::shownTexts() const
{
    QSet<QString> shown;
    std::function<void(const QGraphicsItem*)> walk = [&](const QGraphicsItem* item) {
        for (const QGraphicsItem* child : item->childItems()) {
            if (child == chart()->legend())
                continue;
            if (const auto* text = dynamic_cast<const QGraphicsTextItem*>(child); text && text->isVisible())
                shown.insert(text->toPlainText());
            walk(child);
        }
    };
    walk(chart());
    return shown;
}

bool SolutionChart::fitAxisTitles()
{
    if (!isVisible())
        return false; // fitted when shown
    // A title the chart set again since (a language, a unit) is its whole one: shown, looked at afresh;
    // hidden, kept for when it is shown again.
    for (FullTitle& f : m_fullTitles)
        if (f.axis && !f.axis->isTitleVisible() && f.axis->titleText() != shortAxisTitle(f.axis))
            f.title = f.axis->titleText();
    std::erase_if(m_fullTitles, [](const FullTitle& f) {
        return !f.axis || (f.axis->isTitleVisible() && f.axis->titleText() != shortAxisTitle(f.axis));
    });
    const QSizeF size = chart()->size();
    if (!m_fullTitles.empty() &&
        (size.width() > m_shortTitlesAt.width() + 1.0 || size.height() > m_shortTitlesAt.height() + 1.0)) {
        for (const FullTitle& f : m_fullTitles) { // larger than where they were shortened: whole again
            f.axis->setTitleText(f.title);
            f.axis->setTitleVisible(true);
        }
        m_fullTitles.clear();
        return true;
    }
    // An axis's title is shown whole, or Qt Charts shortened it ("dopravní číslo λ = m_PL / (m_...", or just
    // "..." for a vertical one in the squeeze of four axes).
    const QSet<QString> whole = shownTexts();
    // First every title cut goes short; of those cut even so one goes (the last axis first), and the others
    // are looked at again with the room that made.
    QList<QAbstractAxis*> cut;
    for (QAbstractAxis* axis : chart()->axes())
        if (!shortAxisTitle(axis).isEmpty() && axis->isVisible() && axis->isTitleVisible() &&
            !axis->titleText().isEmpty() && !whole.contains(axis->titleText()))
            cut << axis;
    const auto remember = [this, size](QAbstractAxis* axis) {
        if (std::none_of(m_fullTitles.begin(), m_fullTitles.end(),
                         [axis](const FullTitle& f) { return f.axis == axis; }))
            m_fullTitles.push_back({axis, axis->titleText()});
        m_shortTitlesAt = size;
    };
    bool shortened = false;
    for (QAbstractAxis* axis : cut)
        if (axis->titleText() != shortAxisTitle(axis)) {
            remember(axis);
            axis->setTitleText(shortAxisTitle(axis));
            shortened = true;
        }
    if (!shortened && !cut.isEmpty()) {
        remember(cut.back());
        cut.back()->setTitleVisible(false); // no room even for its symbol: its colour says which it is
    }
    return !cut.isEmpty();
}

void SolutionChart::setChartTitle(const QString& title)
{
    if (chart()->title() != title)
        chart()->setTitle(title);
}

void SolutionChart::setChartLocale()
{
    if (chart()->locale() != QLocale())
        chart()->setLocale(QLocale());
}

void SolutionChart::unfitTexts()
{
    for (const FullTitle& f : m_fullTitles)
        if (f.axis) {
            if (f.axis->titleText() == shortAxisTitle(f.axis))
                f.axis->setTitleText(f.title);
            f.axis->setTitleVisible(true);
        }
    m_fullTitles.clear();
    if (!m_wholeChartTitle.isEmpty() && chart()->title() == m_wrappedChartTitle)
        chart()->setTitle(m_wholeChartTitle);
    m_wholeChartTitle.clear();
}

QString SolutionChart::wholeTitle() const
{
    const QString shown = chart()->title();
    return !m_wholeChartTitle.isEmpty() && shown == m_wrappedChartTitle ? m_wholeChartTitle : shown;
}

bool SolutionChart::fitChartTitle()
{
    QChart* c = chart();
    const QSizeF size = c->size();
    if (!m_wholeChartTitle.isEmpty()) {
        if (c->title() != m_wrappedChartTitle) { // the chart set another since: looked at afresh
            m_wholeChartTitle.clear();
        } else if (size.width() > m_chartTitleWrappedAt.width() + 1.0) {
            c->setTitle(m_wholeChartTitle); // wider than where it was wrapped: on one line again
            m_wholeChartTitle.clear();
            return true;
        } else if (size.width() < m_chartTitleWrappedAt.width() - 1.0) {
            c->setTitle(m_wholeChartTitle); // narrower: wrapped again for this width at the next pass
            m_wholeChartTitle.clear();
            return true;
        } else {
            return false;
        }
    }
    const QString title = c->title();
    if (title.isEmpty() || shownTexts().contains(title))
        return false;
    // Qt Charts shortens a title wider than the chart: on lines of its own instead, each narrower than the
    // chart's content by more than the text's margins (4 px a side) and a text document's rounding.
    const double width = size.width() - c->margins().left() - c->margins().right() - 24.0;
    QStringList lines = wrapped(title, QFontMetricsF(c->titleFont()), width).split(u'\n');
    if (lines.size() < 2)
        return false;
    for (QString& line : lines)
        line = line.toHtmlEscaped();
    m_wholeChartTitle = title;
    m_wrappedChartTitle =
        QStringLiteral("<div align=\"center\">%1</div>").arg(lines.join(QStringLiteral("<br>")));
    m_chartTitleWrappedAt = size;
    c->setTitle(m_wrappedChartTitle);
    return true;
}

void SolutionChart::layOutLegendRows()
{
    QChart* c = chart();
    QLegend* legend = c->legend();
    const QRectF area = c->rect();
    const double left = c->margins().left();
    const double width = std::max(1.0, area.width() - c->margins().left() - c->margins().right());
    qreal inLeft = 0, inTop = 0, inRight = 0, inBottom = 0;
    legend->layout()->getContentsMargins(&inLeft, &inTop, &inRight, &inBottom);
    // Detached, Qt Charts lays the legend out in rows, each name shortened only when it alone is wider than
    // the legend; but it starts a new row when the next name would not fit as wide as the one before, so a
    // wider one runs past the edge (ten names of the flow regimes at 450 px). Its layout gives each name
    // its width and the order; the rows are made here.
    const auto markers = [legend] {
        std::vector<QGraphicsItem*> items;
        for (QGraphicsItem* group : legend->childItems())
            for (QGraphicsItem* marker : group->childItems())
                if (group->isVisible() && marker->isVisible())
                    items.push_back(marker);
        std::stable_sort(items.begin(), items.end(), [](const QGraphicsItem* a, const QGraphicsItem* b) {
            return std::pair(a->pos().y(), a->pos().x()) < std::pair(b->pos().y(), b->pos().x());
        });
        return items;
    };
    const double inner = width - inLeft - inRight;
    const auto rowsOf = [inner](const std::vector<QGraphicsItem*>& items, bool move) {
        QPointF at(0.0, 0.0);
        double rowHeight = 0.0;
        for (QGraphicsItem* item : items) {
            const QSizeF size = item->boundingRect().size();
            if (at.x() > 0.0 && at.x() + size.width() > inner) {
                at = QPointF(0.0, at.y() + rowHeight);
                rowHeight = 0.0;
            }
            if (move)
                item->setPos(at);
            at.rx() += size.width();
            rowHeight = std::max(rowHeight, size.height());
        }
        return at.y() + rowHeight;
    };
    legend->setGeometry(QRectF(left, 0.0, width, area.height()));
    const double rows = std::ceil(rowsOf(markers(), false) + inTop + inBottom);
    constexpr double gap = 6.0; // between the axis's title and the first row
    setLegendBand(rows + gap);
    legend->setGeometry(QRectF(left, area.height() - c->margins().bottom() + gap, width, rows));
    rowsOf(markers(), true); // after Qt Charts' layout for this geometry
}

void SolutionChart::setLegendBand(double band)
{
    band = std::round(band);
    if (band == m_legendBand)
        return;
    QMargins margins = chart()->margins();
    margins.setBottom(margins.bottom() - int(m_legendBand) + int(band));
    m_legendBand = band;
    chart()->setMargins(margins);
}

} // namespace ascent::ui
