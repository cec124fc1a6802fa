#pragma once
// The air the numerical flight passes through, as two strips over time: the speed band by the Mach number
// (4.30) and the flow regime by the boundary-layer Knudsen number Kn_δ (4.34), with the events marked.
#include <ascent/charts/solution_chart.hpp>

#include <QAreaSeries>
#include <QCategoryAxis>
#include <QLineSeries>
#include <QValueAxis>

#include <vector>

class QGraphicsSimpleTextItem;

namespace ascent::ui {

class Annotations;

class FlowRegimeChart : public SolutionChart {
    Q_OBJECT
public:
    enum class Strip { SpeedBand, FlowRegime };
    /// Categories of a strip: model::SpeedBand or model::FlowRegime as int, or notDefined.
    static constexpr int notDefined = -1;

    /// One stretch of the flight in one category.
    struct Band {
        Strip strip = Strip::SpeedBand;
        int category = notDefined;
        double begin = 0.0; ///< [s]
        double end = 0.0;   ///< [s]
    };

    explicit FlowRegimeChart(QWidget* parent = nullptr);
    ChartKind kind() const override { return ChartKind::FlowRegime; }
    ChartTable table() const override;
    void retranslate() override;

    /// The stretches drawn, each strip's in time order and without gaps from lift-off to the end.
    const std::vector<Band>& bands() const { return m_bands; }
    /// The area drawn for a category of a strip.
    QAreaSeries* area(Strip strip, int category) const;

protected:
    void showSolution(const model::Solution& solution) override;
    void setTexts() override;

private:
    struct Area {
        Strip strip;
        int category;
        QAreaSeries* series;
        QLineSeries* upper;
        QLineSeries* lower;
    };
    void redraw();
    /// Each stretch's name inside it, near its left edge, where the stretch is wide enough on screen.
    void placeBandLabels();
    QString categoryName(Strip strip, int category) const;

    std::vector<Band> m_bands;
    std::vector<Area> m_areas;
    QValueAxis* m_timeAxis;
    QCategoryAxis* m_stripAxis;
    QLineSeries* m_events;
    /// The kinds of event the flight has, as bits: the legend names them.
    enum EventKind { BurnoutEvent = 1, PitchOverEvent = 2, ApogeeEvent = 4 };
    int m_eventKinds = 0;
    void nameEvents();
    Annotations* m_annotations;
    std::vector<QGraphicsSimpleTextItem*> m_bandLabels; ///< one per band, owned by the chart
};

} // namespace ascent::ui
