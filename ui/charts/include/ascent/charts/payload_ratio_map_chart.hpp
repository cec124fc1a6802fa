#pragma once
// V_f / I_sp over the payload ratio λ for a family of structural ratios ε (4.87, Fig. 4-11), with the design
// point of every stage marked by a cross, and the point the book marks in its figure (ε = 0.1, λ = 0.05).
#include <ascent/charts/solution_chart.hpp>

#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

namespace ascent::ui {

class Annotations;

class PayloadRatioMapChart : public SolutionChart {
    Q_OBJECT
public:
    explicit PayloadRatioMapChart(QWidget* parent = nullptr);
    ChartKind kind() const override { return ChartKind::PayloadRatioMap; }
    ChartTable table() const override;
    void retranslate() override;

    /// The ε of the family and the largest λ shown; the book's figure uses 0.05…0.3 and 0…0.5.
    void setFamily(std::vector<double> structuralRatios, double maxPayloadRatio);
    const std::vector<double>& family() const { return m_family; }
    double maxPayloadRatio() const { return m_maxPayloadRatio; }
    const std::vector<QLineSeries*>& familySeries() const { return m_curves; }
    QScatterSeries* designPoints() const { return m_design; }
    /// The book's point of Fig. 4-11, shown while the family has ε = 0.1.
    QScatterSeries* bookPoint() const { return m_book; }
    /// The vehicle's stages as one stage of the same masses (where they share I_sp and ε), for tests.
    QScatterSeries* singleStagePoint() const { return m_single; }

    bool overlaysRuns() const override { return true; }

protected:
    std::vector<OverlayCurve> overlayCurves(const model::Solution& run) const override;
    void showSolution(const model::Solution& solution) override;

private:
    void rebuildFamily();
    void redraw();

    std::vector<double> m_family{0.05, 0.1, 0.15, 0.2, 0.25, 0.3};
    double m_maxPayloadRatio = 0.5;
    double m_familyEnd = 0.0; ///< the λ the family's curves are sampled to: the end of the λ axis
    int m_samples = 1000;     ///< per curve; drawn simplified (setPoints in chart_support.hpp)
    QValueAxis* m_lambdaAxis;
    QValueAxis* m_ratioAxis;
    std::vector<QLineSeries*> m_curves;
    std::vector<QLineSeries*> m_stageCurves; ///< the curve through each design point
    QScatterSeries* m_design;
    QScatterSeries* m_book;
    QScatterSeries* m_single;
    Annotations* m_annotations;
};

} // namespace ascent::ui
