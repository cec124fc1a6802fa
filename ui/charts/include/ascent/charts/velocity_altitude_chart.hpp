#pragma once
// V(t) and h(t) through powered and coasting flight (Fig. 4-13, 4-14), burnouts and apogee marked.
#include <ascent/charts/solution_chart.hpp>

#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

namespace ascent::ui {

class Annotations;

class VelocityAltitudeChart : public SolutionChart {
    Q_OBJECT
public:
    explicit VelocityAltitudeChart(QWidget* parent = nullptr);
    ChartKind kind() const override { return ChartKind::VelocityAltitude; }
    ChartTable table() const override;
    void retranslate() override;

    /// The velocity series of each phase: stage 0…n−1, the final coast, then each coast between two stages
    /// (for tests and CSV).
    const std::vector<QLineSeries*>& velocitySeries() const { return m_velocity; }
    const std::vector<QLineSeries*>& altitudeSeries() const { return m_altitude; }
    QScatterSeries* burnoutMarkers() const { return m_burnouts; }
    QScatterSeries* apogeeMarker() const { return m_apogee; }
    /// The circular velocity √(μ/r) at the burnout altitude, a level line where the solution has an orbit
    /// (inverse-square gravity): the speed a rocket needs to stay up.
    QLineSeries* circularVelocityLine() const { return m_circular; }

    bool overlaysRuns() const override { return true; }

protected:
    std::vector<OverlayCurve> overlayCurves(const model::Solution& run) const override;
    void showSolution(const model::Solution& solution) override;
    void setTexts() override;

private:
    /// The lines: one a stage, one for the coast after the last, one a coast between two stages.
    void ensurePhases(std::size_t stages, std::size_t coasts);
    QString titleText() const;
    void redraw();

    QValueAxis* m_timeAxis;
    QValueAxis* m_velocityAxis;
    QValueAxis* m_altitudeAxis;
    std::size_t m_stages = 0; ///< the stages of the lines made; m_velocity[m_stages] is the final coast
    std::vector<QLineSeries*> m_velocity;
    std::vector<QLineSeries*> m_altitude;
    QScatterSeries* m_burnouts;
    QScatterSeries* m_burnoutAltitudes;
    QScatterSeries* m_apogee;
    QLineSeries* m_circular;
    Annotations* m_annotations;
};

} // namespace ascent::ui
