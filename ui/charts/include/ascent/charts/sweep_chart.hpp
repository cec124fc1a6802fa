#pragma once
// The results of a sweep against the swept value: the ideal velocity ΔV (4.13), the burnout velocity V_f and
// the losses on the left axis, the burnout altitude and the apogee on the right; a variant that has no
// solution (no lift-off, ε out of range) marked at its value on the axis, its reason in the tooltip; the
// scenario's own value as a vertical line.
#include <ascent/charts/solution_chart.hpp>
#include <ascent/document/sweep.hpp>

#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

#include <optional>
#include <vector>

namespace ascent::ui {

/// The variants of a sweep that have a solution, as the charts draw them over the scenario: each in its
/// colour along the range (sweepColour), named by its value ("m_PL = 150") in its tooltip, out of the legend:
/// each carries the sweep's colour scale, which the charts draw as a bar below the legend. A variant at the
/// scenario's own value (`current`) is left out: it is the scenario, drawn already, and drawn over it would
/// hide it.
std::vector<OverlayRun> sweepOverlays(const SweepResult& sweep, std::optional<double> current = {});

/// A value as short as it reads exactly enough: "100", "0.05", "12,500".
QString compactNumber(double value);

class SweepChart : public SolutionChart {
    Q_OBJECT
public:
    explicit SweepChart(QWidget* parent = nullptr);
    ChartKind kind() const override { return ChartKind::Sweep; }
    /// Sweep::table of the sweep shown.
    ChartTable table() const override;
    void retranslate() override;
    /// Draws the sweep; `current` is the value the scenario has now (none: no line).
    void setSweep(SweepResult sweep, std::optional<double> current);
    const SweepResult& sweep() const { return m_sweep; }

    QLineSeries* idealVelocity() const { return m_ideal; }
    QLineSeries* burnoutVelocity() const { return m_burnoutVelocity; }
    QLineSeries* gravityLoss() const { return m_gravityLoss; }
    QLineSeries* dragLoss() const { return m_dragLoss; }
    QLineSeries* burnoutAltitude() const { return m_burnoutAltitude; }
    QLineSeries* apogee() const { return m_apogee; }
    QScatterSeries* invalid() const { return m_invalid; }
    QLineSeries* currentValue() const { return m_current; }

protected:
    void showSolution(const model::Solution& solution) override { Q_UNUSED(solution); }

private:
    void redraw();

    SweepResult m_sweep;
    std::optional<double> m_currentValue;
    QValueAxis* m_valueAxis;
    QValueAxis* m_velocityAxis;
    QValueAxis* m_altitudeAxis;
    QLineSeries* m_ideal;
    QLineSeries* m_burnoutVelocity;
    QLineSeries* m_gravityLoss;
    QLineSeries* m_dragLoss;
    QLineSeries* m_burnoutAltitude;
    QLineSeries* m_apogee;
    QScatterSeries* m_invalid;
    QLineSeries* m_current;
};

} // namespace ascent::ui
