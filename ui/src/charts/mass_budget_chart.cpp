#include "ascent/ui/charts/mass_budget_chart.hpp"

#include "ascent/ui/number_format.hpp"
#include "chart_support.hpp"

#include <QChart>
#include <QCursor>
#include <QToolTip>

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
    m_series->setLabelsVisible(true);
    m_series->setLabelsFormat(QStringLiteral("@value"));
    m_series->setLabelsPrecision(6);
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
    retranslate();
    applyPalette();
}

void MassBudgetChart::showSolution(const Solution& solution)
{
    m_solution = solution;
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
    retranslate();
}

ChartTable MassBudgetChart::table() const
{
    ChartTable t;
    t.headers = {QStringLiteral("stage"), QStringLiteral("m_E [kg]"), QStringLiteral("m_P [kg]"),
                 QStringLiteral("m_PL [kg]"), QStringLiteral("m_0 [kg]")};
    t.columns.resize(5);
    for (std::size_t i = 0; i < m_solution.stages.size(); ++i) {
        const StageResult& r = m_solution.stages[i];
        t.columns[0].push_back(double(i + 1));
        t.columns[1].push_back(r.budget.emptyMass);
        t.columns[2].push_back(r.budget.propellantMass);
        t.columns[3].push_back(r.budget.payloadMass);
        t.columns[4].push_back(r.ratios.launchMass);
    }
    return t;
}

void MassBudgetChart::retranslate()
{
    chart()->setLocale(QLocale());
    QString title = tr("Mass budget of the sub-rockets: m_0i = m_Ei + m_Pi + m_PLi (4.73, 4.88)");
    if (isStale())
        title += tr(" — stale: the input has an error");
    chart()->setTitle(title);
    m_empty->setLabel(tr("empty mass m_E"));
    m_propellant->setLabel(tr("propellant m_P"));
    m_payload->setLabel(tr("payload m_PL (all above the stage)"));
    setAxisTitle(m_massAxis, tr("mass [kg]"), QStringLiteral("m [kg]"));
    m_categories->setTitleText(tr("sub-rocket"));
    QStringList names;
    for (std::size_t i = 0; i < m_solution.stages.size(); ++i)
        names << tr("stage %1").arg(i + 1);
    m_categories->setCategories(names);
}

} // namespace ascent::ui
