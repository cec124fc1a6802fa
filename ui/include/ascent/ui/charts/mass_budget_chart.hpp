#pragma once
// The mass budget: stacked m_E, m_P and m_PL of each sub-rocket (Fig. 4-10, 4-12).
#include "ascent/ui/charts/solution_chart.hpp"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QStackedBarSeries>
#include <QValueAxis>

namespace ascent::ui {

class MassBudgetChart : public SolutionChart {
    Q_OBJECT
public:
    explicit MassBudgetChart(QWidget* parent = nullptr);
    ChartKind kind() const override { return ChartKind::MassBudget; }
    ChartTable table() const override;
    void retranslate() override;

    QBarSet* emptySet() const { return m_empty; }
    QBarSet* propellantSet() const { return m_propellant; }
    QBarSet* payloadSet() const { return m_payload; }

protected:
    void showSolution(const model::Solution& solution) override;

private:
    model::Solution m_solution;
    QStackedBarSeries* m_series;
    QBarSet* m_empty;
    QBarSet* m_propellant;
    QBarSet* m_payload;
    QBarCategoryAxis* m_categories;
    QValueAxis* m_massAxis;
};

} // namespace ascent::ui
