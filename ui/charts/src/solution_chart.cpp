#include <ascent/charts/solution_chart.hpp>

#include "chart_support.hpp"


#include <ascent/charts/aerodynamics_chart.hpp>
#include <ascent/charts/flight_conditions_chart.hpp>
#include <ascent/charts/flight_history_chart.hpp>
#include <ascent/charts/flow_regime_chart.hpp>
#include <ascent/charts/losses_chart.hpp>
#include <ascent/charts/mass_budget_chart.hpp>
#include <ascent/charts/payload_ratio_map_chart.hpp>
#include <ascent/charts/staging_chart.hpp>
#include <ascent/charts/trajectory_chart.hpp>
#include <ascent/charts/velocity_altitude_chart.hpp>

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

const std::vector<ChartKind>& allChartKinds()
{
    static const std::vector<ChartKind> kinds{ChartKind::VelocityAltitude, ChartKind::PayloadRatioMap,
                                              ChartKind::Staging,          ChartKind::MassBudget,
                                              ChartKind::Trajectory,       ChartKind::FlightHistory,
                                              ChartKind::FlightConditions, ChartKind::Losses,
                                              ChartKind::FlowRegime,       ChartKind::Aerodynamics};
    return kinds;
}

QString chartFileName(ChartKind kind)
{
    switch (kind) {
    case ChartKind::VelocityAltitude:
        return QStringLiteral("velocity-altitude");
    case ChartKind::PayloadRatioMap:
        return QStringLiteral("payload-ratio-map");
    case ChartKind::Staging:
        return QStringLiteral("staging");
    case ChartKind::MassBudget:
        return QStringLiteral("mass-budget");
    case ChartKind::Trajectory:
        return QStringLiteral("trajectory");
    case ChartKind::FlightHistory:
        return QStringLiteral("flight-history");
    case ChartKind::FlightConditions:
        return QStringLiteral("flight-conditions");
    case ChartKind::Losses:
        return QStringLiteral("losses");
    case ChartKind::FlowRegime:
        return QStringLiteral("flow-regime");
    case ChartKind::Aerodynamics:
        return QStringLiteral("aerodynamics");
    }
    return {};
}

QString chartTitle(ChartKind kind)
{
    switch (kind) {
    case ChartKind::VelocityAltitude:
        return SolutionChart::tr("Velocity and altitude");
    case ChartKind::PayloadRatioMap:
        return SolutionChart::tr("V_f / I_sp versus λ (Fig. 4-11)");
    case ChartKind::Staging:
        return SolutionChart::tr("Staging");
    case ChartKind::MassBudget:
        return SolutionChart::tr("Mass budget");
    case ChartKind::Trajectory:
        return SolutionChart::tr("Trajectory");
    case ChartKind::FlightHistory:
        return SolutionChart::tr("Flight history");
    case ChartKind::FlightConditions:
        return SolutionChart::tr("q, M and γ");
    case ChartKind::Losses:
        return SolutionChart::tr("Losses");
    case ChartKind::FlowRegime:
        return SolutionChart::tr("Flow regime");
    case ChartKind::Aerodynamics:
        return SolutionChart::tr("Aerodynamics");
    }
    return {};
}

QString chartTabTitle(ChartKind kind)
{
    switch (kind) {
    case ChartKind::VelocityAltitude:
        return SolutionChart::tr("V(t), h(t)", "tab");
    case ChartKind::PayloadRatioMap:
        return SolutionChart::tr("Fig. 4-11", "tab");
    case ChartKind::Staging:
        return SolutionChart::tr("Staging", "tab");
    case ChartKind::MassBudget:
        return SolutionChart::tr("Masses", "tab");
    case ChartKind::Trajectory:
        return SolutionChart::tr("Trajectory", "tab");
    case ChartKind::FlightHistory:
        return SolutionChart::tr("Flight history", "tab");
    case ChartKind::FlightConditions:
        return SolutionChart::tr("q, M, γ", "tab");
    case ChartKind::Losses:
        return SolutionChart::tr("Losses", "tab");
    case ChartKind::FlowRegime:
        return SolutionChart::tr("Flow", "tab");
    case ChartKind::Aerodynamics:
        return SolutionChart::tr("Polar", "tab");
    }
    return {};
}

namespace {

constexpr const char* spacedProperty = "ascentSpacedBy"; // the axis's changes call spaceTicks

/// `top` laid over `under` with the given opacity, as one opaque colour.
QColor mixed(const QColor& top, const QColor& under, double opacity)
{
    const auto mix = [opacity](double a, double b) { return float(opacity * a + (1.0 - opacity) * b); };
    return QColor::fromRgbF(mix(top.redF(), under.redF()), mix(top.greenF(), under.greenF()),
                            mix(top.blueF(), under.blueF()));
}

/// The chart every view draws, numbers in its locale. Handed to QChartView's constructor: its default one
/// builds a chart of its own (themed, with title, legend and layout), which a later setChart() would throw
/// away; that was a twentieth of the time of a chart export.
QChart* newChart()
{
    auto* c = new QChart;
    c->setLocalizeNumbers(true);
    // A square background, filled as a rectangle: a rounded one goes through the antialiasing rasteriser,
    // whose cost grows with the area the path spans (a whole chart, on every frame).
    c->setBackgroundRoundness(0);
    return c;
}

} // namespace

SolutionChart::SolutionChart(QWidget* parent)
    : QChartView(newChart(), parent)
{
    setRenderHint(QPainter::Antialiasing);
    setRubberBand(QChartView::RectangleRubberBand);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    // The chart at the view's size from the start, as setChart() would make it: at its own empty size every
    // axis label of a layout before the first resize is shortened, one text measurement per letter (a hidden
    // tab is laid out so; the window's first start measured 2.5 times the texts).
    chart()->resize(size());
    setSceneRect(chart()->geometry());
    // No BSP index: every solution moves, resizes or re-texts most of the chart's hundred-odd items, and
    // each such change took the item out of the tree and put it back (a new label's text cost 165 k
    // instructions; a live edit 13 % fewer in all without it, callgrind). A look-up goes through the
    // items in a list instead, which for a hundred is nothing.
    scene()->setItemIndexMethod(QGraphicsScene::NoIndex);
    connect(chart(), &QChart::plotAreaChanged, this, &SolutionChart::spaceTicks);
    // The legend is placed once the layouts of an event have settled: a window's first start lays its
    // chart out at passing widths (350 px, then 890), and a move there and back is two layouts more, each
    // shortening nine names letter by letter.
    connect(chart(), &QChart::plotAreaChanged, this, &SolutionChart::placeLegendLater);
    // After every layout of the chart or its legend: Qt Charts lays a legend detached from the chart out
    // again its own way when a name changes (see layOutLegendRows), and a new axis title (another
    // language) may not fit where the plot area stays as it was.
    chart()->installEventFilter(this);
    chart()->legend()->installEventFilter(this);
}

bool SolutionChart::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::LayoutRequest && !isVisible() &&
        (watched == chart() || watched == chart()->legend())) {
        // A hidden chart is laid out when it is shown (showEvent), at the size it is shown at: a window's
        // start laid each hidden tab's chart out at 640 × 480 with its axes and legend, a sixth of the
        // start's instructions, for a layout that the first showing does again.
        m_layoutWaits = true;
        return true;
    }
    if (event->type() == QEvent::LayoutRequest && isVisible())
        placeLegendLater();
    return QChartView::eventFilter(watched, event);
}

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

SolutionChart::~SolutionChart()
{
    // The chart and its axes outlive this part of the object (QChartView deletes them): no more calls here.
    if (QChart* c = chart()) {
        c->disconnect(this);
        for (QAbstractAxis* axis : c->axes())
            axis->disconnect(this);
    }
}

void SolutionChart::showEvent(QShowEvent* event)
{
    QChartView::showEvent(event);
    if (m_layoutWaits) { // the layouts asked for while hidden (eventFilter)
        m_layoutWaits = false;
        QCoreApplication::postEvent(chart()->legend(), new QEvent(QEvent::LayoutRequest));
        QCoreApplication::postEvent(chart(), new QEvent(QEvent::LayoutRequest));
    }
    // Its ticks and legend are placed for the size it is shown at: a hidden chart is laid out only where
    // something asks for it at once (an export, settleLayout), at whatever size its tab had.
    spaceTicks();
    placeLegendLater();
}

void SolutionChart::placeLegendLater()
{
    if (m_legendQueued)
        return;
    m_legendQueued = true;
    QMetaObject::invokeMethod(
        this,
        [this] {
            m_legendQueued = false;
            placeLegend();
            if (isVisible() && layoutSettled()) { // else after the layout it asked for (see eventFilter)
                fitChartTitle();
                fitAxisTitles();
                fitLabels();
            }
        },
        Qt::QueuedConnection);
}

bool SolutionChart::layoutSettled() const
{
    // isActivated: laid out, and not invalidated since.
    const QGraphicsLayout* const layouts[] = {chart()->layout(), chart()->legend()->layout()};
    return std::all_of(std::begin(layouts), std::end(layouts),
                       [](const QGraphicsLayout* l) { return !l || l->isActivated(); });
}

void SolutionChart::settleLayout()
{
    // Placing the legend, widening a tick step or shortening an axis title asks for another layout; a few
    // passes settle it. The titles are looked at in a settled layout only: one on the way to it shortens
    // titles that fit in the end.
    QGraphicsLayout* const layouts[] = {chart()->layout(), chart()->legend()->layout()};
    for (int pass = 0; pass < 12; ++pass) {
        for (QGraphicsLayout* layout : layouts)
            if (layout && !layout->isActivated())
                layout->activate();
        placeLegend();
        if (!layoutSettled())
            continue;
        // A title or label put anew is laid out by the next pass (Qt Charts asks for no layout at once).
        // Each is looked at, whatever the one before found (no short cut).
        const bool title = fitChartTitle();
        const bool axisTitles = fitAxisTitles();
        const bool labels = isVisible() && fitLabels();
        if (title || axisTitles || labels)
            chart()->layout()->invalidate();
        else if (layoutSettled())
            break;
    }
}

void SolutionChart::spaceTicks()
{
    if (m_spacing || !isVisible())
        return; // a step it sets itself, or placed when shown
    const QScopedValueRollback spacing(m_spacing, true);
    for (QAbstractAxis* axis : chart()->axes()) {
        auto* v = qobject_cast<QValueAxis*>(axis);
        if (!v || v->property(spacedProperty).toBool())
            continue;
        v->setProperty(spacedProperty, true); // a zoom, or a fit outside setSolution, spaces it again
        connect(v, &QValueAxis::rangeChanged, this, &SolutionChart::spaceTicks);
        connect(v, &QValueAxis::tickIntervalChanged, this, &SolutionChart::spaceTicks);
    }
    ui::spaceTicks(chart());
}

void SolutionChart::resetZoom()
{
    chart()->zoomReset();
}

void SolutionChart::setSolution(const model::Solution& solution)
{
    setSolution(std::make_shared<const model::Solution>(solution));
}

const model::Solution& SolutionChart::shown() const
{
    static const model::Solution none;
    return m_shown ? *m_shown : none;
}

void SolutionChart::setSolution(std::shared_ptr<const model::Solution> given)
{
    Q_ASSERT(given);
    const model::Solution& solution = *given;
    const bool wasStale = m_stale;
    m_stale = !solution.ok();
    // A stale chart is drawn faded: it shows the last valid solution while the input has an error.
    chart()->setOpacity(m_stale ? 0.35 : 1.0);
    if (!m_stale) {
        m_shown = std::move(given);
        unfitTexts(); // another solution's numbers may leave room for the whole titles: looked at afresh
        {
            const DeferredLines lines; // drawn once at the end, for the axes the solution gets
            const QScopedValueRollback spacing(m_spacing, true); // once, after every axis is fitted
            showSolution(solution);
        }
        spaceTicks();
    }
    if (m_stale != wasStale)
        setTexts(); // the title says whether the picture is stale
}

void SolutionChart::applyPalette()
{
    QChart* c = chart();
    if (!c)
        return;
    const QPalette p = palette();
    const QColor text = p.color(QPalette::WindowText);
    // The grid: a light shade of Mid over the background, as one opaque colour.
    const QColor grid = mixed(p.color(QPalette::Mid), p.color(QPalette::Base), 110.0 / 255.0);
    c->setBackgroundBrush(p.brush(QPalette::Base));
    c->setBackgroundPen(Qt::NoPen);
    c->setTitleBrush(text);
    c->legend()->setLabelColor(text);
    // A legend too long for its row (nine entries on a 1024 × 768 screen) elides its names: whole on hover.
    c->legend()->setShowToolTips(true);
    c->setTitleFont(unshaped(c->titleFont())); // see unshaped(): no HarfBuzz for a chart's texts
    c->legend()->setFont(unshaped(c->legend()->font()));
    for (QAbstractAxis* axis : c->axes()) {
        axis->setLabelsFont(unshaped(axis->labelsFont()));
        axis->setTitleFont(unshaped(axis->titleFont()));
        axis->setTitleBrush(text);
        axis->setGridLineColor(grid);
        if (axis->property("ascentOwnColour").toBool())
            continue; // an axis coloured like its series
        axis->setLabelsColor(text);
        axis->setLinePenColor(p.color(QPalette::Dark));
    }
}

void SolutionChart::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::PaletteChange)
        applyPalette();
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        spaceTicks(); // the labels' widths in the new language's numbers (a kept widened step included)
    }
    QChartView::changeEvent(event);
}

void SolutionChart::wheelEvent(QWheelEvent* event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0.0)
        chart()->zoom(std::pow(1.15, steps));
    event->accept();
}

void SolutionChart::keyPressEvent(QKeyEvent* event)
{
    switch (event->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        chart()->zoomIn();
        break;
    case Qt::Key_Minus:
        chart()->zoomOut();
        break;
    case Qt::Key_Left:
        chart()->scroll(-20, 0);
        break;
    case Qt::Key_Right:
        chart()->scroll(20, 0);
        break;
    case Qt::Key_Up:
        chart()->scroll(0, 20);
        break;
    case Qt::Key_Down:
        chart()->scroll(0, -20);
        break;
    case Qt::Key_0:
    case Qt::Key_Home:
        resetZoom();
        break;
    default:
        QChartView::keyPressEvent(event);
        return;
    }
    event->accept();
}

void SolutionChart::mouseDoubleClickEvent(QMouseEvent* event)
{
    resetZoom();
    QChartView::mouseDoubleClickEvent(event);
}

std::unique_ptr<SolutionChart> makeChart(ChartKind kind, QWidget* parent)
{
    switch (kind) {
    case ChartKind::VelocityAltitude:
        return std::make_unique<VelocityAltitudeChart>(parent);
    case ChartKind::PayloadRatioMap:
        return std::make_unique<PayloadRatioMapChart>(parent);
    case ChartKind::Staging:
        return std::make_unique<StagingChart>(parent);
    case ChartKind::MassBudget:
        return std::make_unique<MassBudgetChart>(parent);
    case ChartKind::Trajectory:
        return std::make_unique<TrajectoryChart>(parent);
    case ChartKind::FlightHistory:
        return std::make_unique<FlightHistoryChart>(parent);
    case ChartKind::FlightConditions:
        return std::make_unique<FlightConditionsChart>(parent);
    case ChartKind::Losses:
        return std::make_unique<LossesChart>(parent);
    case ChartKind::FlowRegime:
        return std::make_unique<FlowRegimeChart>(parent);
    case ChartKind::Aerodynamics:
        return std::make_unique<AerodynamicsChart>(parent);
    }
    return nullptr;
}

} // namespace ascent::ui
