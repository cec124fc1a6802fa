#include <ascent/document/sweep.hpp>

#include <ascent/document/messages.hpp>
#include <ascent/document/scenario_file.hpp>
#include <ascent/document/stage_fields.hpp>

#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QtConcurrent/QtConcurrentMap>

#include <cmath>
#include <numeric>

namespace ascent::ui {

using namespace ascent::model;

std::vector<double> SweepRange::values() const
{
    std::vector<double> v(std::size_t(std::max(count, 0)));
    for (int k = 0; k < count; ++k)
        v[std::size_t(k)] = k + 1 == count ? to : from + (to - from) * k / (count - 1);
    return v;
}

namespace {

/// The path's steps: a key, or an index into an array ("stages[0].isp" → "stages", 0, "isp").
struct Step {
    QString key;
    int index = -1; ///< ≥ 0: an array element
};

std::optional<std::vector<Step>> steps(const QString& path)
{
    static const QRegularExpression part(QStringLiteral(R"(^([A-Za-z_$][A-Za-z0-9_]*)((?:\[\d{1,6}\])*)$)"));
    std::vector<Step> out;
    for (const QString& piece : path.split(u'.')) {
        const QRegularExpressionMatch m = part.match(piece);
        if (!m.hasMatch())
            return std::nullopt;
        out.push_back({m.captured(1)});
        static const QRegularExpression index(QStringLiteral(R"(\[(\d+)\])"));
        for (auto it = index.globalMatch(m.captured(2)); it.hasNext();)
            out.push_back({{}, it.next().captured(1).toInt()});
    }
    return out;
}

QJsonObject fileObject(const Scenario& scenario)
{
    return QJsonDocument::fromJson(ScenarioFile::serialize(scenario)).object();
}

/// The value at the steps, or Undefined where the path leads nowhere.
QJsonValue valueAtSteps(const QJsonValue& root, const std::vector<Step>& path, std::size_t from = 0)
{
    if (from == path.size())
        return root;
    const Step& s = path[from];
    if (s.index >= 0) {
        if (!root.isArray() || s.index >= root.toArray().size())
            return QJsonValue::Undefined;
        return valueAtSteps(root.toArray().at(s.index), path, from + 1);
    }
    if (!root.isObject() || !root.toObject().contains(s.key))
        return QJsonValue::Undefined;
    return valueAtSteps(root.toObject().value(s.key), path, from + 1);
}

/// `root` with the value at the steps (which exist) replaced by `x`.
QJsonValue withValue(const QJsonValue& root, const std::vector<Step>& path, double x, std::size_t from = 0)
{
    if (from == path.size())
        return x;
    const Step& s = path[from];
    if (s.index >= 0) {
        QJsonArray a = root.toArray();
        a[s.index] = withValue(a.at(s.index), path, x, from + 1);
        return a;
    }
    QJsonObject o = root.toObject();
    o[s.key] = withValue(o.value(s.key), path, x, from + 1);
    return o;
}

/// The paths of every number in the file, in the file's order of keys: what a sweep can vary.
void collectNumberPaths(const QJsonValue& v, const QString& path, QStringList& out)
{
    if (v.isDouble()) {
        out << path;
    } else if (v.isObject()) {
        const QJsonObject o = v.toObject();
        for (auto it = o.constBegin(); it != o.constEnd(); ++it)
            if (it.key() != u"format_version")
                collectNumberPaths(*it, path.isEmpty() ? it.key() : path + u'.' + it.key(), out);
    } else if (v.isArray() && !path.endsWith(QLatin1String("drag_coefficient"))) {
        const QJsonArray a = v.toArray();
        for (qsizetype k = 0; k < a.size(); ++k)
            collectNumberPaths(a.at(k), path + QStringLiteral("[%1]").arg(k), out);
    }
}

QJsonValue orNull(const std::optional<double>& x)
{
    return x && std::isfinite(*x) ? QJsonValue(*x) : QJsonValue();
}

QJsonObject resultJson(const SweepVariant& v)
{
    if (!v.solution)
        return QJsonObject{{QStringLiteral("error"), v.error}};
    const Solution& s = *v.solution;
    QJsonObject losses;
    if (s.losses)
        losses = QJsonObject{{QStringLiteral("gravity"), s.losses->gravity},
                             {QStringLiteral("drag"), s.losses->drag},
                             {QStringLiteral("steering"), s.losses->steering}};
    return QJsonObject{{QStringLiteral("ideal_velocity"), s.idealVelocity},
                       {QStringLiteral("burnout_velocity"), orNull(s.burnoutVelocity)},
                       {QStringLiteral("burnout_altitude"), orNull(s.burnoutAltitude)},
                       {QStringLiteral("burnout_time"), orNull(s.burnoutTime)},
                       {QStringLiteral("apogee_altitude"), orNull(s.apogeeAltitude)},
                       {QStringLiteral("apogee_time"), orNull(s.apogeeTime)},
                       {QStringLiteral("losses"), s.losses ? QJsonValue(losses) : QJsonValue()}};
}

// The result columns of the CSV, after parameter and value (keys with units, a public interface).
constexpr const char* resultKeys[] = {"ideal_velocity_m_s", "burnout_velocity_m_s", "burnout_altitude_m",
                                      "burnout_time_s",     "apogee_altitude_m",    "apogee_time_s",
                                      "gravity_loss_m_s",   "drag_loss_m_s",        "steering_loss_m_s"};

std::vector<double> resultNumbers(const Solution& s)
{
    const auto x = [](const std::optional<double>& v) { return v.value_or(NAN); };
    return {s.idealVelocity,
            x(s.burnoutVelocity),
            x(s.burnoutAltitude),
            x(s.burnoutTime),
            x(s.apogeeAltitude),
            x(s.apogeeTime),
            s.losses ? s.losses->gravity : NAN,
            s.losses ? s.losses->drag : NAN,
            s.losses ? s.losses->steering : NAN};
}

DataTable resultTable(bool withParameter)
{
    DataTable t;
    if (withParameter) {
        t.columns.push_back({QStringLiteral("parameter"), Sweep::tr("parameter")});
        t.columns.push_back({QStringLiteral("value"), Sweep::tr("value")});
    }
    for (const char* key : resultKeys)
        t.columns.push_back({QLatin1String(key), QLatin1String(key)});
    t.columns.push_back({QStringLiteral("error"), Sweep::tr("error")});
    return t;
}

void appendRow(DataTable& t, std::size_t first, const Solution* s, const QString& error)
{
    const std::vector<double> numbers =
        s ? resultNumbers(*s) : std::vector<double>(std::size(resultKeys), NAN);
    for (std::size_t k = 0; k < numbers.size(); ++k)
        t.columns[first + k].numbers.push_back(numbers[k]);
    t.columns.back().texts << error;
}

} // namespace

std::optional<SweepRange> Sweep::parseRange(const QString& text, QString* error)
{
    const auto fail = [error](const QString& message) {
        if (error)
            *error = message;
        return std::nullopt;
    };
    const qsizetype equals = text.lastIndexOf(u'=');
    if (equals <= 0)
        return fail(tr("--sweep: must be PATH=FROM:TO:N, not '%1'").arg(text));
    SweepRange r;
    r.path = text.left(equals);
    const QStringList parts = text.mid(equals + 1).split(u':');
    if (parts.size() != 3)
        return fail(tr("--sweep: must be PATH=FROM:TO:N, not '%1'").arg(text));
    bool okFrom = false, okTo = false, okCount = false;
    r.from = parts[0].toDouble(&okFrom);
    r.to = parts[1].toDouble(&okTo);
    r.count = parts[2].toInt(&okCount);
    if (!okFrom || !std::isfinite(r.from))
        return fail(tr("--sweep: FROM must be a number, not '%1'").arg(parts[0]));
    if (!okTo || !std::isfinite(r.to))
        return fail(tr("--sweep: TO must be a number, not '%1'").arg(parts[1]));
    if (!okCount || r.count < minSweepCount || r.count > maxSweepCount)
        return fail(tr("--sweep: N must be a whole number from %1 to %2, not '%3'")
                        .arg(minSweepCount)
                        .arg(maxSweepCount)
                        .arg(parts[2]));
    if (r.from == r.to)
        return fail(tr("--sweep: FROM and TO must differ (both are %1)").arg(parts[0]));
    return r;
}

bool Sweep::checkPath(const Scenario& scenario, const QString& path, QString* error)
{
    const auto s = steps(path);
    const QJsonValue v = s ? valueAtSteps(fileObject(scenario), *s) : QJsonValue(QJsonValue::Undefined);
    if (v.isUndefined()) {
        QStringList numbers;
        collectNumberPaths(fileObject(scenario), {}, numbers);
        if (error)
            *error = tr("%1 is not a field of this scenario's file; its numbers are %2")
                         .arg(path, numbers.join(QStringLiteral(", ")));
        return false;
    }
    if (!v.isDouble()) {
        if (error)
            *error = tr("%1 is not a number in this scenario's file").arg(path);
        return false;
    }
    return true;
}

SweepResult Sweep::run(const Scenario& scenario, const QString& path, const std::vector<double>& values)
{
    SweepResult out{path, {}};
    const auto s = steps(path);
    const QJsonObject base = fileObject(scenario);
    out.variants.resize(values.size());
    std::vector<std::optional<Scenario>> scenarios(values.size());
    for (std::size_t k = 0; k < values.size(); ++k) {
        SweepVariant& v = out.variants[k];
        v.value = values[k];
        const QJsonValue changed = s ? withValue(base, *s, values[k]) : QJsonValue(base);
        ScenarioReadResult r = ScenarioFile::parse(QJsonDocument(changed.toObject()).toJson());
        if (!r.scenario)
            v.error = r.error; // the reader's own rule, with the path it broke
        else
            scenarios[k] = std::move(*r.scenario);
    }
    std::vector<std::size_t> indices(values.size());
    std::iota(indices.begin(), indices.end(), std::size_t(0));
    // Each variant writes only its own slot: the result is the same in whatever order they finish.
    QtConcurrent::blockingMap(indices, [&](std::size_t k) {
        if (!scenarios[k])
            return;
        Solution solution = solve(*scenarios[k]);
        if (solution.ok())
            out.variants[k].solution = std::make_shared<const Solution>(std::move(solution));
        else
            out.variants[k].error = Messages::describe(solution.errors.front());
    });
    return out;
}

QStringList Sweep::numberPaths(const Scenario& scenario)
{
    QStringList paths;
    collectNumberPaths(fileObject(scenario), {}, paths);
    paths.removeAll(QStringLiteral("samples")); // the curves' resolution, not the rocket
    return paths;
}

std::optional<double> Sweep::valueAt(const Scenario& scenario, const QString& path)
{
    const auto s = steps(path);
    const QJsonValue v = s ? valueAtSteps(fileObject(scenario), *s) : QJsonValue(QJsonValue::Undefined);
    return v.isDouble() ? std::optional(v.toDouble()) : std::nullopt;
}

namespace {

struct TopLevelNumber {
    const char* path;
    const char* name;   ///< QT_TRANSLATE_NOOP("Sweep", …)
    const char* symbol; ///< the book's, untranslated
    const char* unit;
};

constexpr TopLevelNumber topLevelNumbers[] = {
    {"payload_mass", QT_TRANSLATE_NOOP("Sweep", "payload mass"), "m_PL", "kg"},
    {"launch_mass", QT_TRANSLATE_NOOP("Sweep", "launch mass"), "m_0", "kg"},
    {"g0", QT_TRANSLATE_NOOP("Sweep", "standard gravity"), "g_0", "m/s²"},
    {"earth_radius", QT_TRANSLATE_NOOP("Sweep", "Earth radius"), "r_z", "m"},
    {"pitch_over.time", QT_TRANSLATE_NOOP("Sweep", "pitch-over time"), "t_po", "s"},
    {"pitch_over.flight_path_angle_deg", QT_TRANSLATE_NOOP("Sweep", "flight-path angle after the pitch-over"),
     "γ_po", "°"},
    {"pitch_over.duration", QT_TRANSLATE_NOOP("Sweep", "duration of the pitch-over"), "Δt_po", "s"},
    {"angle_of_attack_deg", QT_TRANSLATE_NOOP("Sweep", "angle of attack"), "α", "°"},
    {"launch_site.latitude_deg", QT_TRANSLATE_NOOP("Sweep", "latitude of the launch site"), "φ", "°"},
    {"launch_site.azimuth_deg", QT_TRANSLATE_NOOP("Sweep", "launch azimuth"), "A", "°"},
};

/// "stages[1].isp" → 1 and "isp"; -1 for a path outside the stages.
std::pair<int, QString> stagePart(const QString& path)
{
    static const QRegularExpression stage(QStringLiteral(R"(^stages\[(\d+)\]\.([a-z_]+)$)"));
    const QRegularExpressionMatch m = stage.match(path);
    return m.hasMatch() ? std::pair{m.captured(1).toInt(), m.captured(2)} : std::pair{-1, QString()};
}

} // namespace

QString Sweep::describePath(const QString& path)
{
    for (const TopLevelNumber& n : topLevelNumbers)
        if (path == QLatin1String(n.path))
            return tr("%1 %2 [%3]").arg(tr(n.name), QString::fromUtf8(n.symbol), QString::fromUtf8(n.unit));
    const auto [stage, key] = stagePart(path);
    if (const StageField* f = stage >= 0 ? stageField(key) : nullptr) {
        const QString unit = QString::fromUtf8(f->unit);
        return tr("stage %1: %2")
            .arg(stage + 1)
            .arg(unit.isEmpty() ? f->name() : QStringLiteral("%1 [%2]").arg(f->name(), unit));
    }
    return path;
}

QString Sweep::symbolOf(const QString& path)
{
    for (const TopLevelNumber& n : topLevelNumbers)
        if (path == QLatin1String(n.path))
            return QString::fromUtf8(n.symbol);
    const auto [stage, key] = stagePart(path);
    if (const StageField* f = stage >= 0 ? stageField(key) : nullptr) {
        // The column's header without its unit: "m_P (kg)" → "m_P".
        QString symbol = f->header();
        if (const qsizetype unit = symbol.indexOf(QStringLiteral(" (")); unit > 0)
            symbol.truncate(unit);
        return tr("%1 (stage %2)").arg(symbol).arg(stage + 1);
    }
    return path;
}

QJsonObject Sweep::json(const SweepResult& sweep)
{
    QJsonArray values, results;
    for (const SweepVariant& v : sweep.variants) {
        values.append(v.value);
        results.append(resultJson(v));
    }
    return QJsonObject{{QStringLiteral("parameter"), sweep.path},
                       {QStringLiteral("values"), values},
                       {QStringLiteral("results"), results}};
}

DataTable Sweep::table(const SweepResult& sweep)
{
    DataTable t = resultTable(true);
    for (const SweepVariant& v : sweep.variants) {
        t.columns[0].texts << sweep.path;
        t.columns[1].numbers.push_back(v.value);
        appendRow(t, 2, v.solution ? &*v.solution : nullptr, v.error);
    }
    return t;
}

DataTable Sweep::table(const Solution& solution)
{
    DataTable t = resultTable(false);
    appendRow(t, 0, solution.ok() ? &solution : nullptr,
              solution.ok() ? QString() : Messages::describe(solution.errors.front()));
    return t;
}

} // namespace ascent::ui
