#pragma once
// Ideal velocity versus the split of the stage mass between the first stage and those above it, with the
// given and the optimal split marked and the single stage for comparison. With three or more stages two
// curves: the upper stages in their given proportions (through the given split), and split optimally
// (through the optimum).
#include <ascent/charts/solution_chart.hpp>

#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

namespace ascent::ui {

class Annotations;

class StagingChart : public SolutionChart {
    Q_OBJECT
public:
    explicit StagingChart(QWidget* parent = nullptr);
    ChartKind kind() const override { return ChartKind::Staging; }
    ChartTable table() const override;
    void retranslate() override;

    QLineSeries* sweep() const { return m_sweep; }
    /// Three or more stages: the upper stages split optimally; the optimum is its highest point.
    QLineSeries* optimalUpperSweep() const { return m_optimalUpper; }
    QScatterSeries* givenSplit() const { return m_given; }
    QScatterSeries* optimum() const { return m_optimum; }
    QLineSeries* singleStage() const { return m_single; }

    bool overlaysRuns() const override { return true; }

protected:
    std::vector<OverlayCurve> overlayCurves(const model::Solution& run) const override;
    void showSolution(const model::Solution& solution) override;
    void setTexts() override;

private:
    void redraw();

    QValueAxis* m_massAxis;
    QValueAxis* m_velocityAxis;
    QLineSeries* m_sweep;
    QLineSeries* m_optimalUpper;
    QLineSeries* m_single;
    QScatterSeries* m_given;
    QScatterSeries* m_optimum;
    Annotations* m_annotations;
};

} // namespace ascent::ui
