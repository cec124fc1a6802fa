#pragma once
// The mass budget: stacked m_E, m_P and m_PL of each sub-rocket (Fig. 4-10, 4-12).
#include <ascent/charts/solution_chart.hpp>

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QGraphicsSimpleTextItem>
#include <QStackedBarSeries>
#include <QValueAxis>

#include <vector>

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
    /// The masses written on the segments, one for each stage and part (m_E, m_P, m_PL of stage 1, then of
    /// stage 2, ...); hidden where the segment is too small for its number.
    const std::vector<QGraphicsSimpleTextItem*>& segmentLabels() const { return m_labels; }

    bool overlaysRuns() const override { return true; }

protected:
    /// A run's launch mass m_0 of each stage (the top of its bar), a marker on the stage's bar.
    std::vector<OverlayCurve> overlayCurves(const model::Solution& run) const override;
    void showSolution(const model::Solution& solution) override;
    void changeEvent(QEvent* event) override; ///< a new palette: the numbers beside the bars take its colour

private:
    /// Each segment's mass in the locale's digits (Qt Charts writes 2 160 000 as "2,16E+06" and puts a number
    /// on a segment thinner than it), in the middle of its segment where it fits.
    void placeSegmentLabels();

    std::vector<QGraphicsSimpleTextItem*> m_labels;
    QStackedBarSeries* m_series;
    QBarSet* m_empty;
    QBarSet* m_propellant;
    QBarSet* m_payload;
    QBarCategoryAxis* m_categories;
    QValueAxis* m_massAxis;
};

} // namespace ascent::ui
