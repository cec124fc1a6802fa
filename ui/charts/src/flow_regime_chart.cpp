#include <ascent/charts/flow_regime_chart.hpp>

#include "chart_support.hpp"
#include <ascent/document/number_format.hpp>

#include <QChart>
#include <QCursor>
#include <QFont>
#include <QGraphicsSimpleTextItem>
#include <QLegend>
#include <QLegendMarker>
#include <QPen>
#include <QToolTip>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace ascent::ui {

using namespace ascent::model;
using Strip = FlowRegimeChart::Strip;

namespace {
constexpr int speedBands = 5;
constexpr int flowRegimes = 3;
/// Where each strip lies on the vertical axis: the flow regime below, the speed band above.
constexpr double flowBottom = 0.0, flowTop = 1.0, speedBottom = 1.25, speedTop = 2.25;

/// The Mach numbers between the speed bands (aerodynamics.hpp, SpeedBand).
constexpr std::array<double, speedBands - 1> machLimits{0.5, 0.8, 1.2, 5.0};
/// log10 Kn_δ between the flow regimes (aerodynamics.hpp, FlowRegime): 0.01 and 1.
constexpr std::array<double, flowRegimes - 1> knudsenLimits{-2.0, 0.0};

QColor categoryColour(Strip strip, int category)
{
    static const QColor speed[speedBands] = {QColor(0xcf, 0xe3, 0xf3), QColor(0x8f, 0xbd, 0xe6),
                                             QColor(0xf7, 0xd7, 0x74), QColor(0xf4, 0xa2, 0x59),
                                             QColor(0xe0, 0x62, 0x5a)};
    static const QColor flow[flowRegimes] = {QColor(0xb9, 0xe0, 0xa5), QColor(0x6f, 0xbf, 0x8a),
                                             QColor(0xb3, 0x9d, 0xdb)};
    if (category == FlowRegimeChart::notDefined)
        return QColor(0xe2, 0xe2, 0xe2);
    return strip == Strip::SpeedBand ? speed[category] : flow[category];
}

/// One strip sampled along the flight: the category at each sample and the number that decides it.
struct StripSamples {
    std::vector<int> category;
    std::vector<std::optional<double>> value;
};

StripSamples speedSamples(const NumericalCurves& c)
{
    StripSamples s;
    for (std::size_t k = 0; k < c.time.size(); ++k) {
        s.category.push_back(c.speedBand[k] ? int(*c.speedBand[k]) : FlowRegimeChart::notDefined);
        s.value.push_back(c.mach[k]);
    }
    return s;
}

StripSamples flowSamples(const NumericalCurves& c)
{
    StripSamples s;
    for (std::size_t k = 0; k < c.time.size(); ++k) {
        s.category.push_back(c.flowRegime[k] ? int(*c.flowRegime[k]) : FlowRegimeChart::notDefined);
        const auto& kn = c.boundaryLayerKnudsen[k];
        s.value.push_back(kn && *kn > 0.0 ? std::optional<double>(std::log10(*kn)) : std::nullopt);
    }
    return s;
}

/// The stretches of one strip: a change between two samples falls where the deciding number crosses the
/// limit between neighbouring categories (linear between the samples), else half way.
void appendBands(Strip strip, const std::vector<double>& time, const StripSamples& s, const double* limits,
                 std::vector<FlowRegimeChart::Band>& out)
{
    if (time.empty())
        return;
    FlowRegimeChart::Band current{strip, s.category.front(), time.front(), time.front()};
    for (std::size_t k = 0; k + 1 < time.size(); ++k) {
        const int a = s.category[k], b = s.category[k + 1];
        if (a == b)
            continue;
        double at = 0.5 * (time[k] + time[k + 1]);
        if (a != FlowRegimeChart::notDefined && b != FlowRegimeChart::notDefined && std::abs(a - b) == 1 &&
            s.value[k] && s.value[k + 1] && *s.value[k + 1] != *s.value[k]) {
            const double limit = limits[std::min(a, b)];
            const double f = std::clamp((limit - *s.value[k]) / (*s.value[k + 1] - *s.value[k]), 0.0, 1.0);
            at = time[k] + f * (time[k + 1] - time[k]);
        }
        current.end = at;
        if (current.end > current.begin)
            out.push_back(current);
        current = {strip, b, at, at};
    }
    current.end = time.back();
    if (current.end > current.begin || out.empty() || out.back().strip != strip)
        out.push_back(current);
}
} // namespace

FlowRegimeChart::FlowRegimeChart(QWidget* parent)
    : SolutionChart(parent)
{
    QChart* c = chart();
    m_timeAxis = new QValueAxis;
    m_stripAxis = new QCategoryAxis;
    m_stripAxis->setLabelsPosition(QCategoryAxis::AxisLabelsPositionCenter);
    m_stripAxis->setGridLineVisible(false);
    c->addAxis(m_timeAxis, Qt::AlignBottom);
    c->addAxis(m_stripAxis, Qt::AlignLeft);
    auto addArea = [&](Strip strip, int category) {
        auto* upper = new QLineSeries(this);
        auto* lower = new QLineSeries(this);
        auto* area = new QAreaSeries(upper, lower);
        area->setColor(categoryColour(strip, category));
        area->setBorderColor(categoryColour(strip, category).darker(115));
        c->addSeries(area);
        area->attachAxis(m_timeAxis);
        area->attachAxis(m_stripAxis);
        connect(area, &QAreaSeries::hovered, this, [this, strip, category](QPointF p, bool on) {
            if (on)
                QToolTip::showText(
                    QCursor::pos(),
                    tr("t = %1 s: %2").arg(formatNumber(p.x(), 1), categoryName(strip, category)));
            else
                QToolTip::hideText();
        });
        m_areas.push_back({strip, category, area, upper, lower});
    };
    for (int k = 0; k < speedBands; ++k)
        addArea(Strip::SpeedBand, k);
    for (int k = 0; k < flowRegimes; ++k)
        addArea(Strip::FlowRegime, k);
    addArea(Strip::SpeedBand, notDefined);
    addArea(Strip::FlowRegime, notDefined);
    m_events = addLine(c, m_timeAxis, m_stripAxis, QColor(0x30, 0x30, 0x30), 1.4, Qt::DashLine);
    c->legend()->setAlignment(Qt::AlignRight);
    m_annotations = new Annotations(c);
    connect(c, &QChart::plotAreaChanged, this, &FlowRegimeChart::placeBandLabels);
    connect(m_timeAxis, &QValueAxis::rangeChanged, this, &FlowRegimeChart::placeBandLabels);
    retranslate();
    applyPalette();
}

QAreaSeries* FlowRegimeChart::area(Strip strip, int category) const
{
    for (const Area& a : m_areas)
        if (a.strip == strip && a.category == category)
            return a.series;
    return nullptr;
}

void FlowRegimeChart::showSolution(const Solution& /*solution: shown()*/)
{
    redraw();
    setTexts();
}

void FlowRegimeChart::redraw()
{
    const Solution& s = shown();
    m_annotations->clear();
    m_bands.clear();
    double tEnd = 1.0;
    QList<QPointF> events;
    m_eventKinds = 0;
    if (s.numerical && !s.numerical->curves.time.empty()) {
        const NumericalCurves& c = s.numerical->curves;
        appendBands(Strip::SpeedBand, c.time, speedSamples(c), machLimits.data(), m_bands);
        appendBands(Strip::FlowRegime, c.time, flowSamples(c), knudsenLimits.data(), m_bands);
        tEnd = std::max(c.time.back(), 1e-9);
        // The events as one line that drops back below the plot between them, where the plot's clip hides it
        // (along the bottom edge it read as a dashed axis).
        constexpr double below = flowBottom - (speedTop - flowBottom);
        for (const TrajectoryEvent& e : s.numerical->events) {
            const int bit = e.kind == TrajectoryEventKind::Burnout     ? BurnoutEvent
                            : e.kind == TrajectoryEventKind::PitchOver ? PitchOverEvent
                            : e.kind == TrajectoryEventKind::Apogee    ? ApogeeEvent
                                                                       : 0;
            if (!bit)
                continue;
            m_eventKinds |= bit;
            events << QPointF(e.point.time, below) << QPointF(e.point.time, speedTop)
                   << QPointF(e.point.time, below);
        }
    }
    for (const Area& a : m_areas) {
        const double bottom = a.strip == Strip::SpeedBand ? speedBottom : flowBottom;
        const double top = a.strip == Strip::SpeedBand ? speedTop : flowTop;
        QList<QPointF> upper, lower;
        for (const Band& b : m_bands) {
            if (b.strip != a.strip || b.category != a.category)
                continue;
            upper << QPointF(b.begin, bottom) << QPointF(b.begin, top) << QPointF(b.end, top)
                  << QPointF(b.end, bottom);
        }
        if (!upper.isEmpty())
            lower = {QPointF(upper.front().x(), bottom), QPointF(upper.back().x(), bottom)};
        setPoints(a.upper, upper);
        setPoints(a.lower, lower);
        showSeries(chart(), a.series, !upper.isEmpty());
    }
    // One legend entry says "not defined" for both strips.
    const QAreaSeries* speedUndefined = area(Strip::SpeedBand, notDefined);
    const QAreaSeries* flowUndefined = area(Strip::FlowRegime, notDefined);
    if (speedUndefined->isVisible())
        for (QLegendMarker* m : chart()->legend()->markers(const_cast<QAreaSeries*>(flowUndefined)))
            m->setVisible(false);
    setPoints(m_events, events);
    showSeries(chart(), m_events, !events.isEmpty());
    nameEvents();

    // Names in the stretches, where they fit (placeBandLabels); the events at the bottom edge.
    for (QGraphicsSimpleTextItem* item : m_bandLabels)
        delete item;
    m_bandLabels.clear();
    for (const Band& b : m_bands) {
        auto* item = new QGraphicsSimpleTextItem(categoryName(b.strip, b.category), chart());
        QFont f = unshaped(item->font());
        f.setPointSizeF(f.pointSizeF() * 0.95);
        item->setFont(f);
        item->setBrush(QColor(0x20, 0x20, 0x20)); // on the light colours of the bands, whatever the theme
        item->setZValue(20);
        m_bandLabels.push_back(item);
    }
    if (s.numerical)
        for (const TrajectoryEvent& e : s.numerical->events) {
            QString name;
            if (e.kind == TrajectoryEventKind::Burnout)
                name = s.numerical->stages.size() > 1 ? tr("burnout %1").arg(e.stage + 1) : tr("burnout");
            else if (e.kind == TrajectoryEventKind::Apogee)
                name = tr("apogee");
            else if (e.kind == TrajectoryEventKind::PitchOver)
                name = tr("pitch-over");
            if (!name.isEmpty())
                m_annotations->add({e.point.time, flowBottom}, m_events, name, Qt::AlignRight,
                                   QColor(0x20, 0x20, 0x20));
        }
    m_timeAxis->setTickType(QValueAxis::TicksDynamic);
    fitAxis(m_timeAxis, 0.0, tEnd, true);
    m_timeAxis->setRange(0.0, tEnd); // the strips fill the plot from lift-off to the end
    m_stripAxis->setRange(flowBottom, speedTop);
    m_annotations->reposition();
    placeBandLabels();
}

void FlowRegimeChart::placeBandLabels()
{
    const QRectF plot = chart()->plotArea();
    for (std::size_t k = 0; k < m_bandLabels.size() && k < m_bands.size(); ++k) {
        const Band& b = m_bands[k];
        QGraphicsSimpleTextItem* item = m_bandLabels[k];
        QAreaSeries* series = area(b.strip, b.category);
        const double top = b.strip == Strip::SpeedBand ? speedTop : flowTop;
        const double left = std::max(plot.left(), chart()->mapToPosition({b.begin, top}, series).x());
        const double right = std::min(plot.right(), chart()->mapToPosition({b.end, top}, series).x());
        const QPointF at = chart()->mapToPosition({b.begin, top}, series);
        const QRectF box = item->boundingRect();
        item->setPos(left + 6, std::max(plot.top(), at.y()) + 4);
        item->setVisible(right - left >= box.width() + 12 && at.y() >= plot.top() - 1 &&
                         at.y() + box.height() + 4 <= plot.bottom());
    }
}

QString FlowRegimeChart::categoryName(Strip strip, int category) const
{
    if (category == notDefined)
        return strip == Strip::SpeedBand ? tr("not defined: no atmosphere model")
                                         : tr("not defined: at rest, no air model or no reference area S");
    if (strip == Strip::SpeedBand) {
        switch (SpeedBand(category)) {
        case SpeedBand::Incompressible:
            return tr("incompressible, M < 0.5");
        case SpeedBand::Subsonic:
            return tr("subsonic, 0.5 ≤ M < 0.8");
        case SpeedBand::Transonic:
            return tr("transonic, 0.8 ≤ M < 1.2");
        case SpeedBand::Supersonic:
            return tr("supersonic, 1.2 ≤ M < 5");
        case SpeedBand::Hypersonic:
            return tr("hypersonic, M ≥ 5");
        }
    }
    switch (FlowRegime(category)) {
    case FlowRegime::Continuum:
        return tr("continuum, Kn_δ ≤ 0.01");
    case FlowRegime::Slip:
        return tr("slip flow, 0.01 < Kn_δ ≤ 1");
    case FlowRegime::Molecular:
        return tr("free molecular flow, Kn_δ > 1");
    }
    return {};
}

ChartTable FlowRegimeChart::table() const
{
    ChartTable t;
    t.columns = {{QStringLiteral("time_s"), QStringLiteral("t [s]")},
                 {QStringLiteral("mach"), QStringLiteral("M")},
                 {QStringLiteral("speed_band"),
                  tr("speed band (0 incompressible, 1 subsonic, 2 transonic, 3 supersonic, 4 hypersonic)")},
                 {QStringLiteral("boundary_layer_knudsen"), QStringLiteral("Kn_δ")},
                 {QStringLiteral("flow_regime"), tr("flow regime (0 continuum, 1 slip, 2 molecular)")}};
    if (!shown().numerical)
        return t;
    const NumericalCurves& c = shown().numerical->curves;
    const auto code = [](const auto& x) { return x ? double(int(*x)) : NAN; };
    for (std::size_t k = 0; k < c.time.size(); ++k) {
        t.columns[0].numbers.push_back(c.time[k]);
        t.columns[1].numbers.push_back(c.mach[k].value_or(NAN));
        t.columns[2].numbers.push_back(code(c.speedBand[k]));
        t.columns[3].numbers.push_back(c.boundaryLayerKnudsen[k].value_or(NAN));
        t.columns[4].numbers.push_back(code(c.flowRegime[k]));
    }
    return t;
}

void FlowRegimeChart::retranslate()
{
    setTexts();
    if (!shown().stages.empty() && !isStale())
        redraw();
}

void FlowRegimeChart::setTexts()
{
    setChartLocale();
    const Solution& s = shown();
    const bool noAir = s.numerical && !s.numerical->curves.time.empty() &&
                       std::none_of(s.numerical->curves.mach.begin(), s.numerical->curves.mach.end(),
                                    [](const std::optional<double>& m) { return m.has_value(); });
    QString title;
    if (!s.numerical && !s.stages.empty())
        title = tr("Speed band and flow regime: %1").arg(noNumericalFlightReason(s));
    else if (noAir)
        title = tr("Speed band and flow regime: they need the US 1976 atmosphere model");
    else
        title = tr("Speed band by M (4.30) and flow regime by Kn_δ (4.34) along the flight");
    if (isStale())
        title += staleSuffix();
    setChartTitle(title);
    m_timeAxis->setTitleText(tr("time t [s]"));
    for (const QString& label : m_stripAxis->categoriesLabels())
        m_stripAxis->remove(label);
    m_stripAxis->setStartValue(flowBottom);
    m_stripAxis->append(tr("flow regime"), flowTop);
    m_stripAxis->append(QStringLiteral(" "), speedBottom);
    m_stripAxis->append(tr("speed band"), speedTop);
    // The legend reads its names as rich text: "<" must be escaped there.
    for (const Area& a : m_areas)
        a.series->setName(categoryName(a.strip, a.category).toHtmlEscaped());
    area(Strip::SpeedBand, notDefined)->setName(tr("not defined"));
    area(Strip::FlowRegime, notDefined)->setName(tr("not defined"));
    nameEvents();
}

void FlowRegimeChart::nameEvents()
{
    QStringList kinds;
    if (m_eventKinds & BurnoutEvent)
        kinds << tr("burnout");
    if (m_eventKinds & PitchOverEvent)
        kinds << tr("pitch-over");
    if (m_eventKinds & ApogeeEvent)
        kinds << tr("apogee");
    const QString name = tr("events: %1").arg(kinds.join(QStringLiteral(", ")));
    if (m_events->name() != name)
        m_events->setName(name);
}

} // namespace ascent::ui
