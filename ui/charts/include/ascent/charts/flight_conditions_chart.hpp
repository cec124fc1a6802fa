#pragma once
// What the air and the turn do along the numerical flight: dynamic pressure q = ½ ρ V², the Mach number
// (4.30), the flight-path angle γ (4.56) and, where the flight has lift, L = C_L ½ ρ V² S (4.27) over time,
// with the largest q on the way up and down marked.
#include <ascent/charts/solution_chart.hpp>

#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

namespace ascent::ui {

class Annotations;

class FlightConditionsChart : public SolutionChart {
    Q_OBJECT
public:
    explicit FlightConditionsChart(QWidget* parent = nullptr);
    ChartKind kind() const override { return ChartKind::FlightConditions; }
    ChartTable table() const override;
    void retranslate() override;

    /// q over t [s], in kilopascals, or in megapascals where q reaches 1 MPa (a descent from a high apogee):
    /// beside the Mach and γ axes a narrow chart has no room for "5 000".
    QLineSeries* dynamicPressureSeries() const { return m_pressure; }
    /// Pascals in one unit of the q axis: 1e3 (kPa) or 1e6 (MPa).
    double pressureUnit() const { return m_pressureUnit; }
    QLineSeries* machSeries() const { return m_mach; }
    QLineSeries* flightPathAngleSeries() const { return m_angle; } ///< γ [°]; hidden for a vertical flight
    QLineSeries* liftSeries() const { return m_lift; } ///< L [kN]; hidden where the lift is 0 throughout
    /// The ascent's q_max, then the descent's where there is one [pressureUnit()].
    QScatterSeries* maxDynamicPressureMarkers() const { return m_maxPressure; }

    bool overlaysRuns() const override { return true; }

protected:
    std::vector<OverlayCurve> overlayCurves(const model::Solution& run) const override;
    void showSolution(const model::Solution& solution) override;
    void setTexts() override;

private:
    void redraw();
    /// The tooltip of every stretch of the Mach number's line.
    static QString machTooltip(QPointF point);

    bool m_air = false;
    bool m_turn = false;
    bool m_lifting = false;
    double m_pressureUnit = 1e3;
    QValueAxis* m_timeAxis;
    QValueAxis* m_pressureAxis;
    QValueAxis* m_machAxis;
    QValueAxis* m_angleAxis;
    QValueAxis* m_liftAxis;
    QLineSeries* m_pressure;
    QLineSeries* m_mach; ///< the Mach number's first stretch of samples where the air has a speed of sound
    /// Its later stretches, one series each (not in the legend): a line over a stretch without air (above
    /// 1000 km) would read as a Mach number held there.
    std::vector<QLineSeries*> m_machLater;
    QLineSeries* m_angle;
    QLineSeries* m_lift;
    QScatterSeries* m_maxPressure;
    Annotations* m_annotations;
};

} // namespace ascent::ui
