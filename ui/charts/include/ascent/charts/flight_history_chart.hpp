#pragma once
// Velocity and altitude over time from both models: the numerical flight (4.55, 4.56) solid, the closed
// form's vertical ascent (4.96–4.110) dashed, so that what drag, gravity and the turn cost shows.
#include <ascent/charts/solution_chart.hpp>

#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

namespace ascent::ui {

class Annotations;

class FlightHistoryChart : public SolutionChart {
    Q_OBJECT
public:
    explicit FlightHistoryChart(QWidget* parent = nullptr);
    ChartKind kind() const override { return ChartKind::FlightHistory; }
    ChartTable table() const override;
    void retranslate() override;

    QLineSeries* numericalVelocity() const { return m_velocity; }
    QLineSeries* numericalAltitude() const { return m_altitude; }
    QLineSeries* closedFormVelocity() const { return m_closedVelocity; }
    QLineSeries* closedFormAltitude() const { return m_closedAltitude; }

    bool overlaysRuns() const override { return true; }

protected:
    std::vector<OverlayCurve> overlayCurves(const model::Solution& run) const override;
    void showSolution(const model::Solution& solution) override;
    void setTexts() override;

private:
    void redraw();

    QValueAxis* m_timeAxis;
    QValueAxis* m_velocityAxis;
    QValueAxis* m_altitudeAxis;
    QLineSeries* m_velocity;
    QLineSeries* m_altitude;
    QLineSeries* m_closedVelocity;
    QLineSeries* m_closedAltitude;
    QScatterSeries* m_burnouts;
    QScatterSeries* m_closedBurnout;
    QScatterSeries* m_apogee;
    QScatterSeries* m_closedApogee;
    Annotations* m_annotations;
};

} // namespace ascent::ui
