#include <ascent/charts/losses_chart.hpp>

#include "chart_support.hpp"
#include <ascent/document/number_format.hpp>

#include <QChart>
#include <QCursor>
#include <QEvent>
#include <QLegend>
#include <QToolTip>

#include <algorithm>
#include <array>
#include <optional>

namespace ascent::ui {

using namespace ascent::model;

namespace {
/// ideal, gravity, drag, steering, achieved [m/s]
using Bars = std::array<double, LossesChart::barCount>;

std::optional<Bars> numericalBars(const Solution& s)
{
    if (!s.numerical || !s.numerical->losses || !s.numerical->burnout)
        return std::nullopt;
    const Losses& l = *s.numerical->losses;
    return Bars{s.numerical->idealVelocity, l.gravity, l.drag, l.steering, s.numerical->burnout->velocity};
}

std::optional<Bars> closedFormBars(const Solution& s)
{
    if (!s.closedForm || !s.closedForm->losses || !s.closedForm->burnoutVelocity)
        return std::nullopt;
    const Losses& l = *s.closedForm->losses;
    return Bars{s.idealVelocity, l.gravity, l.drag, l.steering, *s.closedForm->burnoutVelocity};
}

void fill(QBarSet* set, const std::optional<Bars>& bars)
{
    set->remove(0, set->count());
    if (bars)
        set->append(QList<qreal>(bars->rbegin(), bars->rend())); // from the bottom up
}
} // namespace

LossesChart::LossesChart(QWidget* parent)
    : SolutionChart(parent)
{
    QChart* c = chart();
    m_series = new QHorizontalBarSeries;
    m_numerical = new QBarSet(QString());
    m_closedForm = new QBarSet(QString());
    m_numerical->setColor(QColor(0xc8, 0x37, 0x1e));
    m_closedForm->setColor(QColor(0x8a, 0x93, 0xa3));
    m_series->append({m_numerical, m_closedForm});
    m_series->setLabelsVisible(false); // written by placeValueLabels
    m_series->setBarWidth(0.7);
    c->addSeries(m_series);
    m_categories = new QBarCategoryAxis;
    m_velocityAxis = new QValueAxis;
    c->addAxis(m_categories, Qt::AlignLeft);
    c->addAxis(m_velocityAxis, Qt::AlignBottom);
    m_series->attachAxis(m_categories);
    m_series->attachAxis(m_velocityAxis);
    c->legend()->setAlignment(Qt::AlignBottom);
    connect(m_series, &QHorizontalBarSeries::hovered, this, [this](bool on, int index, QBarSet* set) {
        if (on && index >= 0 && index < m_categories->count())
            QToolTip::showText(QCursor::pos(), tr("%1, %2: %3 m/s")
                                                   .arg(categoryNames().at(index), set->label(),
                                                        formatNumber(set->at(index), 3)));
        else
            QToolTip::hideText();
    });
    connect(c, &QChart::plotAreaChanged, this, &LossesChart::placeValueLabels);
    // A zoom or a pan moves the bars along either axis.
    connect(m_velocityAxis, &QValueAxis::rangeChanged, this, &LossesChart::placeValueLabels);
    connect(m_categories, &QBarCategoryAxis::rangeChanged, this, &LossesChart::placeValueLabels);
    retranslate();
    applyPalette();
    applyLabelColour();
}

void LossesChart::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::PaletteChange)
        applyLabelColour();
    SolutionChart::changeEvent(event);
}

void LossesChart::applyLabelColour()
{
    placeValueLabels(); // the values stand beside the bars, on the chart's background
}

void LossesChart::showSolution(const Solution& /*solution: shown()*/)
{
    retranslate(); // draws too
}

void LossesChart::redraw()
{
    const auto numerical = numericalBars(shown());
    const auto closed = closedFormBars(shown());
    fill(m_numerical, numerical);
    fill(m_closedForm, closed);
    // An empty set keeps its legend entry: the title says which model is missing.
    double top = 0.0;
    for (const auto& bars : {numerical, closed})
        if (bars)
            top = std::max(top, *std::max_element(bars->begin(), bars->end()));
    fitAxis(m_velocityAxis, 0.0, top > 0.0 ? top * 1.18 : 1.0, true); // room for the values
    placeValueLabels();
}

void LossesChart::placeValueLabels()
{
    const QBarSet* const sets[] = {m_numerical, m_closedForm};
    while (m_values.size() < 2 * std::size_t(barCount)) {
        auto* label = new QGraphicsSimpleTextItem(chart());
        label->setZValue(10.0); // above the bars
        m_values.push_back(label);
    }
    const QRectF plot = chart()->plotArea();
    const double half = m_series->barWidth() / 2.0; // a category's two bars: its lower and upper half
    for (std::size_t j = 0; j < 2; ++j)
        for (int i = 0; i < barCount; ++i) {
            QGraphicsSimpleTextItem* label = m_values[j * std::size_t(barCount) + std::size_t(i)];
            label->setVisible(false);
            if (i >= sets[j]->count())
                continue;
            const double v = sets[j]->at(i);
            const QPointF end =
                chart()->mapToPosition(QPointF(v, i - half + (double(j) + 0.5) * half), m_series);
            const QPointF start = chart()->mapToPosition(QPointF(0.0, 0.0), m_series);
            label->setFont(unshaped(sets[j]->labelFont()));
            label->setText(tr("%1 m/s").arg(formatNumber(v, 1, chart()->locale())));
            const QSizeF size = label->boundingRect().size();
            QPointF at(end.x() + 4.0, end.y() - size.height() / 2.0);
            label->setBrush(palette().color(QPalette::WindowText)); // on the chart's background
            if (at.x() + size.width() > plot.right() && end.x() - start.x() > size.width() + 8.0) {
                at.setX(end.x() - size.width() - 4.0); // inside the bar's end
                label->setBrush(Qt::white);
            }
            label->setPos(at);
            label->setVisible(plot.adjusted(-1, -1, 1, 1).contains(end));
        }
}

ChartTable LossesChart::table() const
{
    ChartTable t;
    t.columns = {{QStringLiteral("bar"),
                  tr("bar (1 ideal ΔV, 2 gravity ΔV_G, 3 drag ΔV_D, 4 steering ΔV_C, 5 burnout V_f)")},
                 {QStringLiteral("numerical_m_s"), tr("numerical [m/s]")},
                 {QStringLiteral("closed_form_m_s"), tr("closed form [m/s]")}};
    const auto numerical = numericalBars(shown());
    const auto closed = closedFormBars(shown());
    if (!numerical && !closed)
        return t;
    for (int k = 0; k < barCount; ++k)
        t.columns[0].numbers.push_back(k + 1);
    if (numerical)
        t.columns[1].numbers.assign(numerical->begin(), numerical->end());
    if (closed)
        t.columns[2].numbers.assign(closed->begin(), closed->end());
    return t;
}

QStringList LossesChart::categoryNames() const
{
    return {tr("burnout velocity V_f"), tr("steering loss ΔV_C"), tr("drag loss ΔV_D"),
            tr("gravity loss ΔV_G"), tr("ideal velocity ΔV")};
}

QStringList LossesChart::categorySymbols()
{
    return {QStringLiteral("V_f"), QStringLiteral("ΔV_C"), QStringLiteral("ΔV_D"), QStringLiteral("ΔV_G"),
            QStringLiteral("ΔV")};
}

bool LossesChart::fitLabels()
{
    const QSizeF size = chart()->size();
    if (!m_symbolsAt.isEmpty()) {
        if (size.width() > m_symbolsAt.width() + 1.0 || size.height() > m_symbolsAt.height() + 1.0) {
            m_categories->setCategories(categoryNames());
            m_symbolsAt = QSizeF();
            return true;
        }
        return false;
    }
    const QSet<QString> shown = shownTexts();
    const QStringList names = categoryNames();
    if (std::all_of(names.begin(), names.end(), [&](const QString& n) { return shown.contains(n); }))
        return false;
    m_categories->setCategories(categorySymbols());
    m_symbolsAt = size;
    return true;
}

void LossesChart::retranslate()
{
    setChartLocale();
    const Solution& s = shown();
    QString title;
    if (!s.numerical && !s.stages.empty())
        title = closedFormBars(s)
                    ? tr("Velocity losses of the closed form only; %1").arg(noNumericalFlightReason(s))
                    : tr("Velocity losses: %1").arg(noNumericalFlightReason(s));
    else if (s.numerical && !s.numerical->losses)
        title = tr("Velocity losses: the flight ended before the final burnout");
    else
        title = tr("Velocity losses: ideal ΔV − (ΔV_G + ΔV_D + ΔV_C) = V_f (4.70–4.72)");
    // Said in the title, not the legend: a name that long is shortened in any legend of a narrow chart.
    if (s.numerical && s.numerical->losses && s.numerical->pressureThrustGain != 0.0)
        title += tr("; the numerical ideal ΔV includes %1 m/s of pressure thrust (4.25)")
                     .arg(formatNumber(s.numerical->pressureThrustGain, 1));
    if (isStale())
        title += staleSuffix();
    setChartTitle(title);
    m_categories->setCategories(categoryNames()); // their symbols where these are cut: fitLabels
    m_symbolsAt = QSizeF();
    setAxisTitle(m_velocityAxis, tr("velocity [m/s]"), QStringLiteral("ΔV [m/s]"));
    m_numerical->setLabel(tr("numerical (4.55, 4.56)"));
    m_closedForm->setLabel(tr("closed form: vertical, no air (4.96–4.110)"));
    if (!s.stages.empty() && !isStale())
        redraw();
    else
        placeValueLabels(); // in the new language's digits
}

std::vector<SolutionChart::OverlayCurve> LossesChart::overlayCurves(const Solution& run) const
{
    // The primary model's bars of the run: the numerical flight's where it has one.
    const auto bars = numericalBars(run) ? numericalBars(run) : closedFormBars(run);
    if (!bars)
        return {};
    OverlayCurve marks{{}, m_velocityAxis, m_categories, true, QStringLiteral("m/s")};
    for (int k = 0; k < barCount; ++k)
        marks.points.append({(*bars)[std::size_t(k)], double(barIndex(Bar(k)))});
    return {marks};
}

} // namespace ascent::ui
