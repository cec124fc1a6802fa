#include <ascent/document/flight_data.hpp>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace ascent::ui {

using namespace ascent::model;

namespace {

struct Column {
    const char* key;
    const char* header;
};

// The keys are a public interface (docs/scenario-format.md, share/ascent/schema/export-data.schema.json).
constexpr Column columns[] = {
    {"model", QT_TRANSLATE_NOOP("FlightData", "model")},
    {"stage", QT_TRANSLATE_NOOP("FlightData", "stage burning (0: none)")},
    {"time_s", "t [s]"},
    {"mass_kg", "m [kg]"},
    {"velocity_m_s", "V [m/s]"},
    {"altitude_m", "h [m]"},
    {"downrange_m", "x [m]"},
    {"flight_path_angle_deg", "γ [°]"},
    {"acceleration_m_s2", QT_TRANSLATE_NOOP("FlightData", "acceleration (F cos α − D)/m [m/s²]")},
    {"dynamic_pressure_pa", "q [Pa]"},
    {"mach", "M"},
    {"gravity_loss_m_s", QT_TRANSLATE_NOOP("FlightData", "gravity loss so far ΔV_G [m/s]")},
    {"drag_loss_m_s", QT_TRANSLATE_NOOP("FlightData", "drag loss so far ΔV_D [m/s]")},
    {"steering_loss_m_s", QT_TRANSLATE_NOOP("FlightData", "steering loss so far ΔV_C [m/s]")},
};
constexpr std::size_t columnCount = std::size(columns);
enum Index {
    Model,
    Stage,
    Time,
    Mass,
    Velocity,
    Altitude,
    Downrange,
    FlightPathAngle,
    Acceleration,
    DynamicPressure,
    Mach,
    GravityLoss,
    DragLoss,
    SteeringLoss
};

void appendNumerical(const NumericalCurves& c, DataTable& t)
{
    auto& col = t.columns;
    for (std::size_t k = 0; k < c.time.size(); ++k) {
        col[Model].texts << QStringLiteral("numerical");
        col[Stage].numbers.push_back(c.phase[k] < 0 ? 0.0 : c.phase[k] + 1.0);
        col[Time].numbers.push_back(c.time[k]);
        col[Mass].numbers.push_back(c.mass[k]);
        col[Velocity].numbers.push_back(c.velocity[k]);
        col[Altitude].numbers.push_back(c.altitude[k]);
        col[Downrange].numbers.push_back(c.downrange[k]);
        col[FlightPathAngle].numbers.push_back(c.flightPathAngleDeg[k]);
        col[Acceleration].numbers.push_back(c.acceleration[k]);
        col[DynamicPressure].numbers.push_back(c.dynamicPressure[k]);
        col[Mach].numbers.push_back(c.mach[k].value_or(NAN));
        col[GravityLoss].numbers.push_back(c.gravityLoss[k]);
        col[DragLoss].numbers.push_back(c.dragLoss[k]);
        col[SteeringLoss].numbers.push_back(c.steeringLoss[k]);
    }
}

/// The closed form's samples (vertical, no air, constant g: 4.96–4.110). Its curves hold t, V, h and the
/// stage; the rest follows from the stage's burn: m = m0_i − ṁ_i (t − t_ign,i) while stage i burns and the
/// final mass after, the thrust acceleration ṁ_i I_sp,i / m, the gravity loss g t (sin γ = 1), no drag or
/// steering loss, q = 0, no Mach number.
void appendClosedForm(const Solution& s, DataTable& t)
{
    const FlightCurves& c = s.curves;
    const double g = s.gravity == GravityModel::None ? 0.0 : s.g0;
    auto& col = t.columns;
    for (std::size_t k = 0; k < c.time.size(); ++k) {
        const int phase = c.phase[k];
        double mass = s.finalMass, acceleration = 0.0;
        if (phase >= 0 && std::size_t(phase) < s.stages.size()) {
            const StageResult& r = s.stages[std::size_t(phase)];
            mass =
                r.ratios.launchMass - r.massFlow.value_or(0.0) * (c.time[k] - r.ignitionTime.value_or(0.0));
            acceleration = r.massFlow.value_or(0.0) * r.isp / mass;
        }
        col[Model].texts << QStringLiteral("closed_form");
        col[Stage].numbers.push_back(phase < 0 ? 0.0 : phase + 1.0);
        col[Time].numbers.push_back(c.time[k]);
        col[Mass].numbers.push_back(mass);
        col[Velocity].numbers.push_back(c.velocity[k]);
        col[Altitude].numbers.push_back(c.altitude[k]);
        col[Downrange].numbers.push_back(0.0);
        col[FlightPathAngle].numbers.push_back(90.0);
        col[Acceleration].numbers.push_back(acceleration);
        col[DynamicPressure].numbers.push_back(0.0);
        col[Mach].numbers.push_back(NAN);
        col[GravityLoss].numbers.push_back(g * c.time[k]);
        col[DragLoss].numbers.push_back(0.0);
        col[SteeringLoss].numbers.push_back(0.0);
    }
}

} // namespace

QStringList FlightData::columnKeys()
{
    QStringList keys;
    for (const Column& c : columns)
        keys << QLatin1String(c.key);
    return keys;
}

DataTable FlightData::table(const Solution& solution)
{
    DataTable t;
    for (const Column& c : columns)
        t.columns.push_back({QLatin1String(c.key), tr(c.header)});
    if (!solution.ok())
        return t;
    if (solution.numerical)
        appendNumerical(solution.numerical->curves, t);
    appendClosedForm(solution, t);
    return t;
}

QByteArray FlightData::csv(const Solution& solution)
{
    return toCsv(table(solution), CsvDialect::Machine).toUtf8();
}

QByteArray FlightData::json(const ReportInput& input)
{
    const DataTable t = table(input.solution);
    QJsonArray samples;
    for (qsizetype r = 0; r < t.rows(); ++r) {
        QJsonObject row;
        for (std::size_t k = 0; k < columnCount; ++k) {
            const DataColumn& c = t.columns[k];
            if (!c.texts.isEmpty()) {
                row.insert(c.key, c.texts[r]);
                continue;
            }
            const double x = c.numbers[std::size_t(r)];
            if (k == Stage)
                row.insert(c.key, int(x));
            else
                row.insert(c.key, std::isfinite(x) ? QJsonValue(x) : QJsonValue());
        }
        samples.append(row);
    }
    QJsonObject o{{QStringLiteral("export_data_version"), flightDataVersion},
                  {QStringLiteral("title"), QString::fromStdString(input.scenario.title)},
                  {QStringLiteral("columns"), QJsonArray::fromStringList(columnKeys())},
                  {QStringLiteral("samples"), samples}};
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

} // namespace ascent::ui
