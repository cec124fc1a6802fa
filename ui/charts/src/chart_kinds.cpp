// The chart kinds: their order (the window's tabs), file names, titles, and a new chart of each.
#include <ascent/charts/solution_chart.hpp>

#include <ascent/charts/aerodynamics_chart.hpp>
#include <ascent/charts/flight_conditions_chart.hpp>
#include <ascent/charts/flight_history_chart.hpp>
#include <ascent/charts/flow_regime_chart.hpp>
#include <ascent/charts/losses_chart.hpp>
#include <ascent/charts/mass_budget_chart.hpp>
#include <ascent/charts/orbit_chart.hpp>
#include <ascent/charts/payload_ratio_map_chart.hpp>
#include <ascent/charts/staging_chart.hpp>
#include <ascent/charts/sweep_chart.hpp>
#include <ascent/charts/trajectory_chart.hpp>
#include <ascent/charts/velocity_altitude_chart.hpp>

#include <QCoreApplication>

namespace ascent::ui {

const std::vector<ChartKind>& allChartKinds()
{
    static const std::vector<ChartKind> kinds{
        ChartKind::VelocityAltitude, ChartKind::PayloadRatioMap,  ChartKind::Staging,
        ChartKind::MassBudget,       ChartKind::Trajectory,       ChartKind::Orbit,
        ChartKind::FlightHistory,    ChartKind::FlightConditions, ChartKind::Losses,
        ChartKind::FlowRegime,       ChartKind::Aerodynamics};
    return kinds;
}

QString chartFileName(ChartKind kind)
{
    switch (kind) {
    case ChartKind::VelocityAltitude:
        return QStringLiteral("velocity-altitude");
    case ChartKind::PayloadRatioMap:
        return QStringLiteral("payload-ratio-map");
    case ChartKind::Staging:
        return QStringLiteral("staging");
    case ChartKind::MassBudget:
        return QStringLiteral("mass-budget");
    case ChartKind::Trajectory:
        return QStringLiteral("trajectory");
    case ChartKind::Orbit:
        return QStringLiteral("orbit");
    case ChartKind::FlightHistory:
        return QStringLiteral("flight-history");
    case ChartKind::FlightConditions:
        return QStringLiteral("flight-conditions");
    case ChartKind::Losses:
        return QStringLiteral("losses");
    case ChartKind::FlowRegime:
        return QStringLiteral("flow-regime");
    case ChartKind::Aerodynamics:
        return QStringLiteral("aerodynamics");
    case ChartKind::Sweep:
        return QStringLiteral("sweep");
    }
    return {};
}

QString chartTitle(ChartKind kind)
{
    switch (kind) {
    case ChartKind::VelocityAltitude:
        return SolutionChart::tr("Velocity and altitude");
    case ChartKind::PayloadRatioMap:
        return SolutionChart::tr("V_f / I_sp versus λ (Fig. 4-11)");
    case ChartKind::Staging:
        return SolutionChart::tr("Staging");
    case ChartKind::MassBudget:
        return SolutionChart::tr("Mass budget");
    case ChartKind::Trajectory:
        return SolutionChart::tr("Trajectory");
    case ChartKind::Orbit:
        return SolutionChart::tr("Orbit around the Earth");
    case ChartKind::FlightHistory:
        return SolutionChart::tr("Flight history");
    case ChartKind::FlightConditions:
        return SolutionChart::tr("q, M and γ");
    case ChartKind::Losses:
        return SolutionChart::tr("Losses");
    case ChartKind::FlowRegime:
        return SolutionChart::tr("Flow regime");
    case ChartKind::Aerodynamics:
        return SolutionChart::tr("Aerodynamics");
    case ChartKind::Sweep:
        return SolutionChart::tr("Results against the swept value");
    }
    return {};
}

QString chartTabTitle(ChartKind kind)
{
    switch (kind) {
    case ChartKind::VelocityAltitude:
        return SolutionChart::tr("V(t), h(t)", "tab");
    case ChartKind::PayloadRatioMap:
        return SolutionChart::tr("Fig. 4-11", "tab");
    case ChartKind::Staging:
        return SolutionChart::tr("Staging", "tab");
    case ChartKind::MassBudget:
        return SolutionChart::tr("Masses", "tab");
    case ChartKind::Trajectory:
        return SolutionChart::tr("Trajectory", "tab");
    case ChartKind::Orbit:
        return SolutionChart::tr("Orbit", "tab");
    case ChartKind::FlightHistory:
        return SolutionChart::tr("History", "tab");
    case ChartKind::FlightConditions:
        return SolutionChart::tr("q, M, γ", "tab");
    case ChartKind::Losses:
        return SolutionChart::tr("Losses", "tab");
    case ChartKind::FlowRegime:
        return SolutionChart::tr("Flow", "tab");
    case ChartKind::Aerodynamics:
        return SolutionChart::tr("Polar", "tab");
    case ChartKind::Sweep:
        return SolutionChart::tr("Sweep", "tab");
    }
    return {};
}

std::unique_ptr<SolutionChart> makeChart(ChartKind kind, QWidget* parent)
{
    switch (kind) {
    case ChartKind::VelocityAltitude:
        return std::make_unique<VelocityAltitudeChart>(parent);
    case ChartKind::PayloadRatioMap:
        return std::make_unique<PayloadRatioMapChart>(parent);
    case ChartKind::Staging:
        return std::make_unique<StagingChart>(parent);
    case ChartKind::MassBudget:
        return std::make_unique<MassBudgetChart>(parent);
    case ChartKind::Trajectory:
        return std::make_unique<TrajectoryChart>(parent);
    case ChartKind::Orbit:
        return std::make_unique<OrbitChart>(parent);
    case ChartKind::FlightHistory:
        return std::make_unique<FlightHistoryChart>(parent);
    case ChartKind::FlightConditions:
        return std::make_unique<FlightConditionsChart>(parent);
    case ChartKind::Losses:
        return std::make_unique<LossesChart>(parent);
    case ChartKind::FlowRegime:
        return std::make_unique<FlowRegimeChart>(parent);
    case ChartKind::Aerodynamics:
        return std::make_unique<AerodynamicsChart>(parent);
    case ChartKind::Sweep:
        return std::make_unique<SweepChart>(parent);
    }
    return nullptr;
}

} // namespace ascent::ui
