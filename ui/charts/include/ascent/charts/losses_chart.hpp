#pragma once
// Where the ideal velocity goes (4.70–4.72): the ideal velocity, the gravity, drag and steering losses and
// the burnout velocity achieved, as bars for the numerical flight and, where it exists, the closed form.
#include <ascent/charts/solution_chart.hpp>

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QGraphicsSimpleTextItem>
#include <QHorizontalBarSeries>
#include <QValueAxis>

#include <vector>

namespace ascent::ui {

class LossesChart : public SolutionChart {
    Q_OBJECT
public:
    /// The bars of each set, read from the top down like the equation (4.70).
    enum Bar { Ideal, Gravity, Drag, Steering, Achieved, barCount };
    /// Where a bar is in a set: the bars are drawn from the bottom up, so the ideal velocity comes last.
    static int barIndex(Bar bar) { return barCount - 1 - int(bar); }

    explicit LossesChart(QWidget* parent = nullptr);
    ChartKind kind() const override { return ChartKind::Losses; }
    ChartTable table() const override;
    void retranslate() override;

    QBarSet* numericalSet() const { return m_numerical; }   ///< empty without a numerical burnout
    QBarSet* closedFormSet() const { return m_closedForm; } ///< empty without a closed form
    /// The velocities written at the bars' ends: the numerical set's five, then the closed form's.
    const std::vector<QGraphicsSimpleTextItem*>& valueLabels() const { return m_values; }

    bool overlaysRuns() const override { return true; }

protected:
    /// A run's five velocities as markers on their bars' rows.
    std::vector<OverlayCurve> overlayCurves(const model::Solution& run) const override;
    void showSolution(const model::Solution& solution) override;
    void changeEvent(QEvent* event) override;
    /// The categories' names give way to their symbols ("ΔV_D") where Qt Charts would shorten them (Czech at
    /// 450 px: "aerodynamické ztráty ..."), whole again when the chart is larger.
    bool fitLabels() override;

private:
    void redraw();
    /// Each bar's velocity to 0.1 m/s in the locale's digits beside its end, where Qt Charts wrote six
    /// significant digits ("563,817 m/s" beside "5 937,16 m/s"); inside the bar where the plot ends first.
    void placeValueLabels();
    QStringList categoryNames() const;    ///< from the bottom up, translated
    static QStringList categorySymbols(); ///< the same by their symbols
    void applyLabelColour();

    QHorizontalBarSeries* m_series;
    QBarSet* m_numerical;
    QBarSet* m_closedForm;
    QBarCategoryAxis* m_categories;
    QValueAxis* m_velocityAxis;
    std::vector<QGraphicsSimpleTextItem*> m_values;
    QSizeF m_symbolsAt; ///< the chart's size when the categories went to their symbols; empty: names
};

} // namespace ascent::ui
