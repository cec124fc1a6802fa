#include <ascent/document/comparison.hpp>

#include <ascent/document/messages.hpp>

#include <algorithm>
#include <cmath>

namespace ascent::ui {

using namespace ascent::model;

std::vector<ComparisonQuantity> Comparison::quantities()
{
    const QString ms = QStringLiteral("m/s"), m = QStringLiteral("m"), s = QStringLiteral("s");
    return {
        {"launch_mass_kg", tr("launch mass m_0"), QStringLiteral("kg"), 1,
         [](const Solution& x) -> std::optional<double> { return x.launchMass; }},
        {"ideal_velocity_m_s", tr("ideal velocity of the vehicle ΔV (4.13)"), ms, 1,
         [](const Solution& x) -> std::optional<double> { return x.idealVelocity; }},
        {"burnout_velocity_m_s", tr("burnout velocity V_f (4.100; with drag 4.70)"), ms, 1,
         [](const Solution& x) { return x.burnoutVelocity; }},
        {"burnout_altitude_m", tr("burnout altitude h_f"), m, 0,
         [](const Solution& x) { return x.burnoutAltitude; }},
        {"burnout_time_s", tr("burnout time t_f"), s, 2, [](const Solution& x) { return x.burnoutTime; }},
        {"apogee_altitude_m", tr("apogee h_max"), m, 0, [](const Solution& x) { return x.apogeeAltitude; }},
        {"apogee_time_s", tr("time of the apogee"), s, 1, [](const Solution& x) { return x.apogeeTime; }},
        {"gravity_loss_m_s", tr("gravity loss"), ms, 1,
         [](const Solution& x) { return x.losses ? std::optional(x.losses->gravity) : std::nullopt; }},
        {"drag_loss_m_s", tr("drag loss"), ms, 1,
         [](const Solution& x) { return x.losses ? std::optional(x.losses->drag) : std::nullopt; }},
        {"steering_loss_m_s", tr("steering loss"), ms, 1,
         [](const Solution& x) { return x.losses ? std::optional(x.losses->steering) : std::nullopt; }},
        {"max_dynamic_pressure_pa", tr("maximum dynamic pressure q_max"), QStringLiteral("Pa"), 0,
         [](const Solution& x) {
             return x.numerical && x.numerical->maxDynamicPressure.value > 0.0
                        ? std::optional(x.numerical->maxDynamicPressure.value)
                        : std::nullopt;
         }},
        {"optimum_ideal_velocity_m_s", tr("ΔV at the optimum split of the stage masses"), ms, 1,
         [](const Solution& x) {
             return x.optimalStaging ? std::optional(x.optimalStaging->idealVelocity) : std::nullopt;
         }},
        {"optimum_first_stage_mass_kg", tr("stage 1's mass m_1 at the optimum split"), QStringLiteral("kg"),
         1,
         [](const Solution& x) {
             return x.optimalStaging && !x.optimalStaging->stageMasses.empty()
                        ? std::optional(x.optimalStaging->stageMasses.front())
                        : std::nullopt;
         }},
    };
}

QString Comparison::model(const Solution& solution)
{
    return solution.primaryModel == FlightModel::Numerical ? tr("numerical flight") : tr("closed form");
}

namespace {

/// a − b, and 0 where they differ by rounding alone (two sums of the same terms in another order).
double differenceOf(double a, double b)
{
    const double d = a - b;
    return std::abs(d) <= 1e-12 * std::max(std::abs(a), std::abs(b)) ? 0.0 : d;
}

} // namespace

DataTable Comparison::table(const std::vector<ComparedRun>& runs)
{
    const std::vector<ComparisonQuantity> quantities = Comparison::quantities();
    const auto valueOf = [](const ComparedRun& run, const ComparisonQuantity& q) -> double {
        if (!run.solution || !run.solution->ok())
            return NAN;
        const std::optional<double> v = q.value(*run.solution);
        return v && std::isfinite(*v) ? *v : NAN;
    };
    DataTable t;
    DataColumn name(QStringLiteral("run"), tr("run")), from(QStringLiteral("model"), tr("numbers from"));
    for (const ComparedRun& run : runs) {
        name.texts << run.name;
        from.texts << (run.solution && run.solution->ok() ? model(*run.solution) : QString());
    }
    t.columns = {name, from};
    for (const ComparisonQuantity& q : quantities) {
        const QString key = QLatin1String(q.key);
        const QString header = QStringLiteral("%1 [%2]").arg(q.label, q.unit);
        DataColumn values(key, header),
            difference(key + QStringLiteral("_difference"),
                       tr("difference to %1: %2").arg(runs.empty() ? QString() : runs.front().name, header));
        for (const ComparedRun& run : runs) {
            values.numbers.push_back(valueOf(run, q));
            difference.numbers.push_back(
                runs.empty() ? NAN : differenceOf(valueOf(run, q), valueOf(runs.front(), q)));
        }
        t.columns.push_back(values);
        t.columns.push_back(difference);
    }
    DataColumn error(QStringLiteral("error"), tr("error"));
    for (const ComparedRun& run : runs)
        error.texts << (!run.solution || run.solution->ok()
                            ? QString()
                            : Messages::explain(run.solution->errors.front()));
    t.columns.push_back(error);
    return t;
}

} // namespace ascent::ui
