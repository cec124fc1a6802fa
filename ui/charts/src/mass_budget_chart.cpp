#include <ascent/charts/mass_budget_chart.hpp>

#include "chart_support.hpp"
#include <ascent/document/number_format.hpp>

#include <QChart>
#include <QCursor>
#include <QEvent>
#include <QToolTip>

#include <cmath>
#include <iterator>

namespace ascent::ui {

using namespace ascent::model;

MassBudgetChart::MassBudgetChart(QWidget* parent)
    : SolutionChart(parent)
{
    QChart* c = chart();
    m_series = new QStackedBarSeries;
    m_empty = new QBarSet(QString());
    m_propellant = new QBarSet(QString());
    m_payload = new QBarSet(QString());
    m_empty->setColor(QColor(0x70, 0x7b, 0x8c));
    m_propellant->setColor(QColor(0xe8, 0x8a, 0x1a));
    m_payload->setColor(QColor(0x1a, 0x9a, 0x3a));
    m_series->append({m_empty, m_propellant, m_payload});
    m_series->setLabelsVisible(false); // written by placeSegmentLabels
    c->addSeries(m_series);
    m_categories = new QBarCategoryAxis;
    m_massAxis = new QValueAxis;
    c->addAxis(m_categories, Qt::AlignBottom);
    c->addAxis(m_massAxis, Qt::AlignLeft);
    m_series->attachAxis(m_categories);
    m_series->attachAxis(m_massAxis);
    c->legend()->setAlignment(Qt::AlignRight);
    connect(m_series, &QStackedBarSeries::hovered, this, [](bool on, int index, QBarSet* set) {
        if (on)
            QToolTip::showText(QCursor::pos(),
                               tr("%1: %2 kg").arg(set->label(), formatNumber(set->at(index), 1)));
        else
            QToolTip::hideText();
    });
    connect(c, &QChart::plotAreaChanged, this, &MassBudgetChart::placeSegmentLabels);
    // A zoom or a pan moves the segments along either axis.
    connect(m_massAxis, &QValueAxis::rangeChanged, this, &MassBudgetChart::placeSegmentLabels);
    connect(m_categories, &QBarCategoryAxis::rangeChanged, this, &MassBudgetChart::placeSegmentLabels);
    retranslate();
    applyPalette();
}

void MassBudgetChart::changeEvent(QEvent* event)
{
    SolutionChart::changeEvent(event); // applies the palette to the axes first
    if (event->type() == QEvent::PaletteChange)
        placeSegmentLabels();
}

void MassBudgetChart::placeSegmentLabels()
{
    const QBarSet* const sets[] = {m_empty, m_propellant, m_payload};
    const std::size_t count = shown().stages.size() * std::size(sets);
    while (m_labels.size() < count) {
        auto* label = new QGraphicsSimpleTextItem(chart());
        label->setZValue(10.0); // above the bars
        m_labels.push_back(label);
    }
    for (QGraphicsSimpleTextItem* label : m_labels)
        label->setVisible(false);
    const double half = m_series->barWidth() / 2.0;
    const QRectF plot = chart()->plotArea();
    for (std::size_t i = 0; i < shown().stages.size(); ++i) {
        double base = 0.0;
        QRectF besideAbove; // the last label put beside this bar, the one below the next
        const double nextBar = chart()->mapToPosition(QPointF(double(i + 1) - half, 0.0), m_series).x();
        for (std::size_t k = 0; k < std::size(sets); ++k) {
            QGraphicsSimpleTextItem* label = m_labels[i * std::size(sets) + k];
            const double mass = sets[k]->count() > int(i) ? sets[k]->at(int(i)) : 0.0;
            const QRectF segment =
                QRectF(chart()->mapToPosition(QPointF(double(i) - half, base + mass), m_series),
                       chart()->mapToPosition(QPointF(double(i) + half, base), m_series))
                    .normalized();
            base += mass;
            if (!(mass > 0.0) || !plot.adjusted(-1, -1, 1, 1).contains(segment))
                continue; // nothing to write, or zoomed out of sight
            const bool whole = std::abs(mass - std::round(mass)) < 0.05;
            label->setFont(unshaped(sets[k]->labelFont()));
            label->setText(formatNumber(mass, whole ? 0 : 1, chart()->locale())); // as its axes
            const QSizeF size = label->boundingRect().size();
            if (size.height() + 2.0 <= segment.height() && size.width() + 4.0 <= segment.width()) {
                label->setBrush(Qt::white);
                label->setPos(segment.center() - QPointF(size.width() / 2.0, size.height() / 2.0));
                label->setVisible(true);
                continue;
            }
            // Too thin a segment: beside the bar, in the axes' colour, where that is free.
            QRectF box(QPointF(segment.right() + 4.0, segment.center().y() - size.height() / 2.0), size);
            if (box.bottom() > plot.bottom()) // the bottom segment: level with it, above the axis
                box.moveBottom(plot.bottom());
            if (!plot.contains(box) || box.right() + 4.0 > nextBar ||
                (!besideAbove.isNull() && box.bottom() > besideAbove.top()))
                continue;
            label->setBrush(m_massAxis->labelsBrush());
            label->setPos(box.topLeft());
            label->setVisible(true);
            besideAbove = box;
        }
    }
}

void MassBudgetChart::showSolution(const Solution& solution)
{
    QList<qreal> empty, propellant, payload;
    double top = 0.0;
    for (const StageResult& r : solution.stages) {
        empty.append(r.budget.emptyMass);
        propellant.append(r.budget.propellantMass);
        payload.append(r.budget.payloadMass);
        top = std::max(top, r.ratios.launchMass);
    }
    m_empty->remove(0, m_empty->count());
    m_propellant->remove(0, m_propellant->count());
    m_payload->remove(0, m_payload->count());
    m_empty->append(empty);
    m_propellant->append(propellant);
    m_payload->append(payload);
    fitAxis(m_massAxis, 0.0, top * 1.02, true);
    retranslate(); // writes the masses on the segments too
}

ChartTable MassBudgetChart::table() const
{
    ChartTable t;
    t.columns = {{QStringLiteral("stage"), tr("stage")},
                 {QStringLiteral("empty_mass_kg"), QStringLiteral("m_E [kg]")},
                 {QStringLiteral("propellant_mass_kg"), QStringLiteral("m_P [kg]")},
                 {QStringLiteral("payload_mass_kg"), QStringLiteral("m_PL [kg]")},
                 {QStringLiteral("launch_mass_kg"), QStringLiteral("m_0 [kg]")}};
    for (std::size_t i = 0; i < shown().stages.size(); ++i) {
        const StageResult& r = shown().stages[i];
        t.columns[0].numbers.push_back(double(i + 1));
        t.columns[1].numbers.push_back(r.budget.emptyMass);
        t.columns[2].numbers.push_back(r.budget.propellantMass);
        t.columns[3].numbers.push_back(r.budget.payloadMass);
        t.columns[4].numbers.push_back(r.ratios.launchMass);
    }
    return t;
}

void MassBudgetChart::retranslate()
{
    setChartLocale();
    QString title = tr("Mass budget of the sub-rockets: m_0i = m_Ei + m_Pi + m_PLi (4.73, 4.88)");
    if (isStale())
        title += tr(" — stale: the input has an error");
    setChartTitle(title);
    m_empty->setLabel(tr("empty mass m_E"));
    m_propellant->setLabel(tr("propellant m_P"));
    m_payload->setLabel(tr("payload m_PL (all above the stage)"));
    setAxisTitle(m_massAxis, tr("mass [kg]"), QStringLiteral("m [kg]"));
    m_categories->setTitleText(tr("sub-rocket"));
    QStringList names;
    for (std::size_t i = 0; i < shown().stages.size(); ++i)
        names << tr("stage %1").arg(i + 1);
    m_categories->setCategories(names);
    placeSegmentLabels(); // in the locale's digits
}

std::vector<SolutionChart::OverlayCurve> MassBudgetChart::overlayCurves(const Solution& run) const
{
    // On the bars the chart has: a run's stage above the scenario's last has no bar to be marked on.
    OverlayCurve tops{{}, m_categories, m_massAxis, true, QStringLiteral("m_0 [kg]")};
    for (std::size_t i = 0; i < run.stages.size() && i < shown().stages.size(); ++i)
        tops.points.append({double(i), run.stages[i].ratios.launchMass});
    return {tops};
}

} // namespace ascent::ui
