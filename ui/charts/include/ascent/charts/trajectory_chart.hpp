#pragma once
// The path of the flight: altitude over downrange from the numerical model (4.49, 4.50), with the closed
// form's vertical ascent beside it; a vertical flight has no downrange, so there altitude over time.
#include <ascent/charts/solution_chart.hpp>

#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

namespace ascent::ui {

class Annotations;

class TrajectoryChart : public SolutionChart {
    Q_OBJECT
public:
    explicit TrajectoryChart(QWidget* parent = nullptr);
    ChartKind kind() const override { return ChartKind::Trajectory; }
    ChartTable table() const override;
    void retranslate() override;

    /// The flight shown has no downrange: the horizontal axis is the time t [s], not the downrange [km].
    bool isVertical() const { return m_vertical; }
    QLineSeries* numericalSeries() const { return m_numerical; }
    QLineSeries* closedFormSeries() const { return m_closedForm; }
    QScatterSeries* burnoutMarkers() const { return m_burnouts; }
    QScatterSeries* apogeeMarker() const { return m_apogee; }
    QScatterSeries* impactMarker() const { return m_impact; }
    QScatterSeries* closedFormApogeeMarker() const { return m_closedApogee; }

    bool overlaysRuns() const override { return true; }

protected:
    std::vector<OverlayCurve> overlayCurves(const model::Solution& run) const override;
    void showSolution(const model::Solution& solution) override;
    void setTexts() override;

private:
    void redraw();
    /// The horizontal coordinate of a point: downrange [km], or time [s] for a vertical flight.
    double across(double time, double downrange) const;
    /// The line of the edge of space (100 km) from one end of the x axis to the other.
    void spanKarmanLine();

    bool m_vertical = true;
    QValueAxis* m_xAxis;
    QValueAxis* m_altitudeAxis;
    QLineSeries* m_numerical;
    QLineSeries* m_closedForm;
    QLineSeries* m_karman;
    QScatterSeries* m_burnouts;
    QScatterSeries* m_pitchOver;
    QScatterSeries* m_apogee;
    QScatterSeries* m_impact;
    QScatterSeries* m_closedApogee;
    Annotations* m_annotations;
};

} // namespace ascent::ui
