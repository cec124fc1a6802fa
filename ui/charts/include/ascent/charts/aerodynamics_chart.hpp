#pragma once
// The analytic polar C_D = C_D0 + k C_L² (4.35) and the lift-to-drag ratio C_L/C_D (4.36) over the same
// C_L axis (Figs. 4-5 to 4-7), with the optimum C_L*, C_D* = 2 C_D0 and (C_L/C_D)max (4.38–4.43) marked.
// C_D0 and k come from the lowest stage of the scenario that gives a polar (k or C_L*, with its C_D at M = 0
// as C_D0); they can be typed into the chart too, to explore, until the scenario's polar changes.
#include <ascent/charts/solution_chart.hpp>

#include <ascent/model/aerodynamics.hpp>

#include <QLineSeries>

#include <QScatterSeries>
#include <QValueAxis>
#include <optional>
#include <tuple>

class QLabel;
class QLineEdit;

namespace ascent::ui {

class Annotations;

class AerodynamicsChart : public SolutionChart {
    Q_OBJECT
public:
    /// A wing-like polar for the start: C_L* ≈ 0.63 and (C_L/C_D)max ≈ 15.8.
    static constexpr double defaultZeroLiftDrag = 0.02;
    static constexpr double defaultInducedDragFactor = 0.05;

    explicit AerodynamicsChart(QWidget* parent = nullptr);
    ChartKind kind() const override { return ChartKind::Aerodynamics; }
    ChartTable table() const override;
    void retranslate() override;
    void copyViewSettings(const SolutionChart& other) override;
    bool hasViewSettings() const override { return true; }

    double zeroLiftDrag() const { return m_zeroLiftDrag; }
    double inducedDragFactor() const { return m_inducedDragFactor; }
    /// Sets C_D0 and k (both > 0, else nothing changes) and shows them in the fields.
    void setPolarParameters(double zeroLiftDrag, double inducedDragFactor);
    const model::PolarCurve& polar() const { return m_polar; }
    /// The stage (from 0) the polar was taken from; -1 while it is the typed or default one.
    int sourceStage() const { return m_sourceStage; }

    QLineEdit* zeroLiftDragEdit() const { return m_zeroLiftDragEdit; }
    /// The note that the polar shown is a demonstration (shown while the scenario has none), for tests.
    QLabel* demonstrationNote() const { return m_demonstration; }
    QLineEdit* inducedDragFactorEdit() const { return m_inducedDragEdit; }
    QLineSeries* polarSeries() const { return m_polarSeries; }     ///< (C_D, C_L)
    QLineSeries* liftToDragSeries() const { return m_liftToDrag; } ///< (C_L/C_D, C_L)
    /// (C_D, C_L) of the hypersonic polar C_D = C_D0 + k |C_L|^n, n from (C_L/C_D)max (4.44)
    QLineSeries* hypersonicPolarSeries() const { return m_hypersonicPolar; }
    QScatterSeries* optimumMarker() const { return m_optimum; }         ///< (C_D*, C_L*)
    QScatterSeries* maxLiftToDragMarker() const { return m_bestRatio; } ///< ((C_L/C_D)max, C_L*)

protected:
    void showSolution(const model::Solution& solution) override;
    void resizeEvent(QResizeEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    void edited();
    void redraw();
    void placePanel();

    double m_zeroLiftDrag = defaultZeroLiftDrag;
    double m_inducedDragFactor = defaultInducedDragFactor;
    bool m_inputValid = true;
    int m_sourceStage = -1;
    /// The scenario's polar last applied (stage, C_D0, k): a new solution with the same one keeps what was
    /// typed since.
    std::optional<std::tuple<int, double, double>> m_appliedPolar;
    model::PolarCurve m_polar;
    QWidget* m_panel;
    QLabel* m_zeroLiftDragLabel;
    QLineEdit* m_zeroLiftDragEdit;
    QLabel* m_demonstration; ///< beside the fields while the polar is not the scenario's
    QLabel* m_inducedDragLabel;
    QLineEdit* m_inducedDragEdit;
    QValueAxis* m_dragAxis;
    QValueAxis* m_liftAxis;
    QValueAxis* m_ratioAxis;
    QLineSeries* m_polarSeries;
    QLineSeries* m_liftToDrag;
    void nameHypersonicPolar();
    QLineSeries* m_hypersonicPolar;
    std::vector<double> m_hypersonicDrag; ///< C_D of (4.44) at the polar's C_L samples
    QLineSeries* m_tangent;
    QLineSeries* m_optimumLine;
    QScatterSeries* m_optimum;
    QScatterSeries* m_bestRatio;
    QScatterSeries* m_zeroLift;
    Annotations* m_annotations;
};

} // namespace ascent::ui
