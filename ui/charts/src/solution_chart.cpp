#include <ascent/charts/solution_chart.hpp>

#include "chart_readout.hpp"
#include "chart_support.hpp"
#include <ascent/document/colours.hpp>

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

constexpr const char* spacedProperty = "ascentSpacedBy"; // the axis's changes call spaceTicks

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
    setMouseTracking(true); // the read-out follows the cursor without a button held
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
    connect(chart(), &QChart::plotAreaChanged, this, &SolutionChart::placeColourBar);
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
            const bool overlaid = !m_overlays.empty() || !m_overlaySeries.empty();
            if (overlaid)
                setOverlayReach();
            showSolution(solution);
            if (overlaid)
                drawOverlays(); // over the solution's lines, on its axes
        }
        spaceTicks();
        if (m_readout)
            m_readout->refresh(); // the new lines' values under a resting cursor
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
    const QColor grid = opaqueBlend(p.color(QPalette::Mid), p.color(QPalette::Base), 110.0 / 255.0);
    c->setBackgroundBrush(p.brush(QPalette::Base));
    c->setBackgroundPen(Qt::NoPen);
    c->setTitleBrush(text);
    c->legend()->setLabelColor(text);
    // Each entry drawn as its series is: a short piece of a line in its pen (dashes and all), a marker in
    // its shape; not one colour square for every kind. Bars and areas keep their squares: Qt 6.4 crashes
    // setting the tooltips of a bar set's marker drawn from its series, and draws an area's as an empty box.
    const QList<QAbstractSeries*> all = c->series();
    const bool squares = std::any_of(all.begin(), all.end(), [](const QAbstractSeries* s) {
        return s->type() == QAbstractSeries::SeriesTypeArea || s->type() == QAbstractSeries::SeriesTypeBar ||
               s->type() == QAbstractSeries::SeriesTypeStackedBar ||
               s->type() == QAbstractSeries::SeriesTypeHorizontalBar ||
               s->type() == QAbstractSeries::SeriesTypePercentBar ||
               s->type() == QAbstractSeries::SeriesTypeHorizontalStackedBar ||
               s->type() == QAbstractSeries::SeriesTypeHorizontalPercentBar;
    });
    const auto shape = squares ? QLegend::MarkerShapeDefault : QLegend::MarkerShapeFromSeries;
    if (c->legend()->markerShape() != shape)
        c->legend()->setMarkerShape(shape);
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
    recolourLabels(c); // the point labels already placed
    if (m_colourBar)
        showColourBar(); // in the legend's colour and font
}

void SolutionChart::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::PaletteChange)
        applyPalette();
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        spaceTicks();    // the labels' widths in the new language's numbers (a kept widened step included)
        showColourBar(); // its caption and numbers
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

void SolutionChart::mouseMoveEvent(QMouseEvent* event)
{
    QChartView::mouseMoveEvent(event);
    if (event->buttons() != Qt::NoButton) {
        if (m_readout)
            m_readout->hide();
        return;
    }
    if (!m_readout)
        m_readout = std::make_unique<CursorReadout>(chart());
    m_readout->showAt(mapToScene(event->position().toPoint()));
}

void SolutionChart::leaveEvent(QEvent* event)
{
    if (m_readout)
        m_readout->hide();
    QChartView::leaveEvent(event);
}

} // namespace ascent::ui
