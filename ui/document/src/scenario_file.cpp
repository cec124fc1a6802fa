#include <ascent/document/scenario_file.hpp>

#include <ascent/document/atomic_file.hpp>
#include <ascent/document/stage_fields.hpp>

#include <QFile>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QSet>
#include <QStringDecoder>
#include <optional>

#include <cmath>

namespace ascent::ui {

using namespace ascent::model;

namespace {

/// Thrown only inside this file, caught in parse(): the JSON path and the translated reason.
struct ReadError {
    QString path;
    QString reason;
};

QString typeName(const QJsonValue& v)
{
    switch (v.type()) {
    case QJsonValue::Null:
        return ScenarioFile::tr("null");
    case QJsonValue::Bool:
        return ScenarioFile::tr("a boolean");
    case QJsonValue::Double:
        return ScenarioFile::tr("a number");
    case QJsonValue::String:
        return ScenarioFile::tr("a string");
    case QJsonValue::Array:
        return ScenarioFile::tr("an array");
    case QJsonValue::Object:
        return ScenarioFile::tr("an object");
    case QJsonValue::Undefined:
        break;
    }
    return ScenarioFile::tr("nothing");
}

double number(const QJsonValue& v, const QString& path)
{
    if (!v.isDouble())
        throw ReadError{path, ScenarioFile::tr("must be a number, not %1").arg(typeName(v))};
    return v.toDouble();
}

std::optional<double> optionalNumber(const QJsonObject& o, const char* key, const QString& path)
{
    const auto it = o.constFind(QLatin1String(key));
    if (it == o.constEnd())
        return std::nullopt;
    return number(*it, path + QLatin1String(key));
}

QString string(const QJsonValue& v, const QString& path)
{
    if (!v.isString())
        throw ReadError{path, ScenarioFile::tr("must be a string, not %1").arg(typeName(v))};
    return v.toString();
}

void warnUnknown(const QJsonObject& o, const QSet<QString>& known, const QString& prefix,
                 QStringList& warnings)
{
    for (auto it = o.constBegin(); it != o.constEnd(); ++it)
        if (!known.contains(it.key()))
            warnings << ScenarioFile::tr("%1: unknown key, ignored").arg(prefix + it.key());
}

StageInput readStage(const QJsonValue& value, const QString& path, QStringList& warnings)
{
    if (!value.isObject())
        throw ReadError{path, ScenarioFile::tr("must be an object, not %1").arg(typeName(value))};
    const QJsonObject o = value.toObject();
    const QString p = path + QLatin1Char('.');
    static const QSet<QString> known = [] {
        QSet<QString> keys;
        for (const StageField& f : stageFields())
            keys.insert(QLatin1String(f.key));
        return keys;
    }();
    warnUnknown(o, known, p, warnings);
    StageInput s;
    for (const StageField& f : stageFields())
        if (f.member != &StageInput::dragCoefficient) // a number or a Mach table: below
            s.*f.member = optionalNumber(o, f.key, p);
    const QJsonValue cd = o.value(QLatin1String("drag_coefficient"));
    const QString cdPath = p + QLatin1String("drag_coefficient");
    if (cd.isArray()) {
        const QJsonArray rows = cd.toArray();
        for (qsizetype k = 0; k < rows.size(); ++k) {
            const QString rowPath = cdPath + QStringLiteral("[%1]").arg(k);
            const QJsonArray row = rows.at(k).toArray();
            if (!rows.at(k).isArray() || row.size() != 2)
                throw ReadError{rowPath, ScenarioFile::tr("must be a pair [Mach, C_D]")};
            s.dragTable.push_back({number(row.at(0), rowPath + QLatin1String("[0]")),
                                   number(row.at(1), rowPath + QLatin1String("[1]"))});
        }
        if (s.dragTable.empty())
            throw ReadError{cdPath, ScenarioFile::tr("must have at least one row")};
    } else if (!cd.isUndefined()) {
        s.dragCoefficient = number(cd, cdPath);
    }
    return s;
}

Scenario readScenario(const QJsonObject& o, QStringList& warnings)
{
    static const QSet<QString> known{
        "format_version",      "title",        "titles",          "gravity",     "g0",         "earth_radius",
        "atmosphere",          "payload_mass", "launch_mass",     "stages",      "pitch_over", "samples",
        "angle_of_attack_deg", "$schema",      "earth_curvature", "launch_site", "pinned_runs"};
    warnUnknown(o, known, {}, warnings);
    Scenario s;
    if (o.contains(QLatin1String("$schema")))
        s.schema = string(o.value(QLatin1String("$schema")), QStringLiteral("$schema")).toStdString();
    if (const auto version = optionalNumber(o, "format_version", {})) {
        if (*version != std::floor(*version) || *version < 1)
            throw ReadError{QStringLiteral("format_version"),
                            ScenarioFile::tr("must be a whole number from 1")};
        if (*version > scenarioFormatVersion)
            throw ReadError{QStringLiteral("format_version"),
                            ScenarioFile::tr("is %1, newer than this version of Ascent reads (%2)")
                                .arg(*version)
                                .arg(scenarioFormatVersion)};
    }
    if (o.contains(QLatin1String("title")))
        s.title = string(o.value(QLatin1String("title")), QStringLiteral("title")).toStdString();
    if (o.contains(QLatin1String("titles"))) {
        const QJsonValue v = o.value(QLatin1String("titles"));
        if (!v.isObject())
            throw ReadError{QStringLiteral("titles"),
                            ScenarioFile::tr("must be an object, not %1").arg(typeName(v))};
        const QJsonObject titles = v.toObject();
        for (auto it = titles.constBegin(); it != titles.constEnd(); ++it) {
            const QString path = QStringLiteral("titles.") + it.key();
            if (it.key().isEmpty())
                throw ReadError{QStringLiteral("titles"),
                                ScenarioFile::tr("has a title with no language code")};
            s.titles[it.key().toStdString()] = string(it.value(), path).toStdString();
        }
    }
    if (o.contains(QLatin1String("gravity"))) {
        const QString g = string(o.value(QLatin1String("gravity")), QStringLiteral("gravity"));
        if (g == u"constant")
            s.gravity = GravityModel::Constant;
        else if (g == u"none")
            s.gravity = GravityModel::None;
        else if (g == u"inverse_square")
            s.gravity = GravityModel::InverseSquare;
        else
            throw ReadError{
                QStringLiteral("gravity"),
                ScenarioFile::tr("must be \"constant\", \"none\" or \"inverse_square\", not \"%1\"").arg(g)};
    }
    if (o.contains(QLatin1String("atmosphere"))) {
        const QString a = string(o.value(QLatin1String("atmosphere")), QStringLiteral("atmosphere"));
        if (a == u"none")
            s.atmosphere = AtmosphereModel::None;
        else if (a == u"us1976")
            s.atmosphere = AtmosphereModel::Us1976;
        else
            throw ReadError{QStringLiteral("atmosphere"),
                            ScenarioFile::tr("must be \"us1976\" or \"none\", not \"%1\"").arg(a)};
    }
    s.g0 = optionalNumber(o, "g0", {}).value_or(standardGravity);
    s.earthRadius = optionalNumber(o, "earth_radius", {}).value_or(earthMeanRadius);
    if (!o.contains(QLatin1String("payload_mass")))
        throw ReadError{QStringLiteral("payload_mass"), ScenarioFile::tr("is missing")};
    s.payloadMass = number(o.value(QLatin1String("payload_mass")), QStringLiteral("payload_mass"));
    s.launchMass = optionalNumber(o, "launch_mass", {});
    s.angleOfAttackDeg = optionalNumber(o, "angle_of_attack_deg", {});
    if (const auto samples = optionalNumber(o, "samples", {})) {
        if (*samples != std::floor(*samples) || *samples < 2 || *samples > 100000)
            throw ReadError{QStringLiteral("samples"),
                            ScenarioFile::tr("must be a whole number from 2 to 100000")};
        s.samples = int(*samples);
    }
    const QJsonValue stages = o.value(QLatin1String("stages"));
    if (stages.isUndefined())
        throw ReadError{QStringLiteral("stages"), ScenarioFile::tr("is missing")};
    if (!stages.isArray())
        throw ReadError{QStringLiteral("stages"),
                        ScenarioFile::tr("must be an array, not %1").arg(typeName(stages))};
    const QJsonArray list = stages.toArray();
    for (qsizetype i = 0; i < list.size(); ++i)
        s.stages.push_back(readStage(list.at(i), QStringLiteral("stages[%1]").arg(i), warnings));
    if (o.contains(QLatin1String("earth_curvature"))) {
        const QJsonValue v = o.value(QLatin1String("earth_curvature"));
        if (!v.isBool())
            throw ReadError{QStringLiteral("earth_curvature"),
                            ScenarioFile::tr("must be true or false, not %1").arg(typeName(v))};
        s.earthCurvature = v.toBool();
    }
    if (o.contains(QLatin1String("launch_site"))) {
        const QJsonValue v = o.value(QLatin1String("launch_site"));
        if (!v.isObject())
            throw ReadError{QStringLiteral("launch_site"),
                            ScenarioFile::tr("must be an object, not %1").arg(typeName(v))};
        const QJsonObject site = v.toObject();
        warnUnknown(site, {QStringLiteral("latitude_deg"), QStringLiteral("azimuth_deg")},
                    QStringLiteral("launch_site."), warnings);
        const auto latitude = optionalNumber(site, "latitude_deg", QStringLiteral("launch_site."));
        const auto azimuth = optionalNumber(site, "azimuth_deg", QStringLiteral("launch_site."));
        if (!latitude)
            throw ReadError{QStringLiteral("launch_site.latitude_deg"), ScenarioFile::tr("is missing")};
        if (!azimuth)
            throw ReadError{QStringLiteral("launch_site.azimuth_deg"), ScenarioFile::tr("is missing")};
        s.launchSite = LaunchSite{*latitude, *azimuth};
    }
    const QJsonValue pitch = o.value(QLatin1String("pitch_over"));
    if (!pitch.isUndefined()) {
        if (!pitch.isObject())
            throw ReadError{QStringLiteral("pitch_over"),
                            ScenarioFile::tr("must be an object, not %1").arg(typeName(pitch))};
        const QJsonObject po = pitch.toObject();
        warnUnknown(
            po, {QStringLiteral("time"), QStringLiteral("flight_path_angle_deg"), QStringLiteral("duration")},
            QStringLiteral("pitch_over."), warnings);
        PitchOver p;
        const auto time = optionalNumber(po, "time", QStringLiteral("pitch_over."));
        const auto angle = optionalNumber(po, "flight_path_angle_deg", QStringLiteral("pitch_over."));
        if (!time)
            throw ReadError{QStringLiteral("pitch_over.time"), ScenarioFile::tr("is missing")};
        if (!angle)
            throw ReadError{QStringLiteral("pitch_over.flight_path_angle_deg"),
                            ScenarioFile::tr("is missing")};
        p.time = *time;
        p.flightPathAngleDeg = *angle;
        p.duration = optionalNumber(po, "duration", QStringLiteral("pitch_over."));
        s.pitchOver = p;
    }
    return s;
}

/// The runs pinned beside the scenario: each {"name", "visible", "scenario"}, the scenario as a file holds
/// it; errors and warnings carry the path into the run ("pinned_runs[1].scenario.stages[0].isp").
std::vector<PinnedScenario> readPinned(const QJsonObject& o, QStringList& warnings)
{
    std::vector<PinnedScenario> runs;
    const QJsonValue value = o.value(QLatin1String("pinned_runs"));
    if (value.isUndefined())
        return runs;
    if (!value.isArray())
        throw ReadError{QStringLiteral("pinned_runs"),
                        ScenarioFile::tr("must be an array, not %1").arg(typeName(value))};
    const QJsonArray array = value.toArray();
    if (array.size() > maxPinnedRuns)
        throw ReadError{
            QStringLiteral("pinned_runs"),
            ScenarioFile::tr("holds %1 runs; at most %2 can be pinned").arg(array.size()).arg(maxPinnedRuns)};
    for (qsizetype i = 0; i < array.size(); ++i) {
        const QString path = QStringLiteral("pinned_runs[%1]").arg(i);
        if (!array[i].isObject())
            throw ReadError{path, ScenarioFile::tr("must be an object, not %1").arg(typeName(array[i]))};
        const QJsonObject run = array[i].toObject();
        warnUnknown(run, {QStringLiteral("name"), QStringLiteral("visible"), QStringLiteral("scenario")},
                    path + QLatin1Char('.'), warnings);
        PinnedScenario pinned;
        if (!run.contains(QLatin1String("name")))
            throw ReadError{path + QStringLiteral(".name"), ScenarioFile::tr("is missing")};
        pinned.name = string(run.value(QLatin1String("name")), path + QStringLiteral(".name"));
        if (run.contains(QLatin1String("visible"))) {
            const QJsonValue v = run.value(QLatin1String("visible"));
            if (!v.isBool())
                throw ReadError{path + QStringLiteral(".visible"),
                                ScenarioFile::tr("must be true or false, not %1").arg(typeName(v))};
            pinned.visible = v.toBool();
        }
        const QString scenarioPath = path + QStringLiteral(".scenario");
        const QJsonValue scenario = run.value(QLatin1String("scenario"));
        if (scenario.isUndefined())
            throw ReadError{scenarioPath, ScenarioFile::tr("is missing")};
        if (!scenario.isObject())
            throw ReadError{scenarioPath,
                            ScenarioFile::tr("must be an object, not %1").arg(typeName(scenario))};
        if (scenario.toObject().contains(QLatin1String("pinned_runs")))
            throw ReadError{scenarioPath + QStringLiteral(".pinned_runs"),
                            ScenarioFile::tr("a pinned run cannot hold pinned runs of its own")};
        QStringList inner;
        try {
            pinned.scenario = readScenario(scenario.toObject(), inner);
        } catch (const ReadError& e) {
            throw ReadError{scenarioPath + QLatin1Char('.') + e.path, e.reason};
        }
        for (const QString& w : inner)
            warnings << scenarioPath + QLatin1Char('.') + w; // "KEY: unknown key, ignored"
        runs.push_back(std::move(pinned));
    }
    return runs;
}

void lineAndColumn(const QByteArray& bytes, int offset, int& line, int& column)
{
    line = 1;
    column = 1;
    for (int i = 0; i < offset && i < bytes.size(); ++i) {
        if (bytes[i] == '\n') {
            ++line;
            column = 1;
        } else if ((static_cast<unsigned char>(bytes[i]) & 0xC0) != 0x80) {
            ++column;
        }
    }
}

void put(QJsonObject& o, const char* key, const std::optional<double>& x)
{
    if (x)
        o.insert(QLatin1String(key), *x);
}

} // namespace

ScenarioReadResult ScenarioFile::parse(const QByteArray& bytes)
{
    ScenarioReadResult r;
    if (bytes.size() > maxScenarioFileSize) {
        r.error = tr("the file is larger than %1 KiB").arg(maxScenarioFileSize / 1024);
        return r;
    }
    QStringDecoder decoder(QStringDecoder::Utf8);
    const QString text = decoder.decode(bytes);
    if (decoder.hasError()) {
        r.error = tr("the file is not UTF-8 text");
        return r;
    }
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        int line = 0, column = 0;
        lineAndColumn(bytes, parseError.offset, line, column);
        r.error =
            tr("line %1, column %2: invalid JSON: %3").arg(line).arg(column).arg(parseError.errorString());
        return r;
    }
    if (!doc.isObject()) {
        r.error = tr("the file must hold one JSON object");
        return r;
    }
    try {
        r.scenario = readScenario(doc.object(), r.warnings);
        r.pinned = readPinned(doc.object(), r.warnings);
    } catch (const ReadError& e) {
        r.error = e.path.isEmpty() ? e.reason : tr("%1: %2").arg(e.path, e.reason);
        r.scenario.reset();
        r.pinned.clear();
    }
    return r;
}

ScenarioReadResult ScenarioFile::read(const QString& path)
{
    ScenarioReadResult r;
    if (path == u"-") { // standard input, for scripts: ascent --scenario - --report json < file
        // Read once a process: a screenshot checks the input, then the window opens it.
        static std::optional<QByteArray> once;
        if (!once) {
            QFile in;
            if (!in.open(stdin, QIODevice::ReadOnly)) {
                r.error = tr("standard input: cannot be read: %1").arg(in.errorString());
                return r;
            }
            once = in.read(maxScenarioFileSize + 1);
        }
        const QByteArray& bytes = *once;
        if (bytes.size() > maxScenarioFileSize) {
            r.error = tr("standard input: larger than %1 KiB").arg(maxScenarioFileSize / 1024);
            return r;
        }
        r = parse(bytes);
        if (!r.error.isEmpty())
            r.error = tr("%1: %2").arg(tr("standard input"), r.error);
        return r;
    }
    QFileInfo info(path);
    if (!info.exists()) {
        r.error = tr("%1: no such file").arg(path);
        return r;
    }
    if (info.isDir()) {
        r.error = tr("%1: is a folder, not a scenario file").arg(path);
        return r;
    }
    if (!info.isFile()) {
        // A pipe would block until something writes into it, a device might never end.
        r.error = tr("%1: is not a regular file (a pipe or a device); '-' reads standard input").arg(path);
        return r;
    }
    if (info.size() > maxScenarioFileSize) {
        r.error = tr("%1: the file is larger than %2 KiB").arg(path).arg(maxScenarioFileSize / 1024);
        return r;
    }
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        r.error = tr("%1: cannot be read: %2").arg(path, file.errorString());
        return r;
    }
    const QByteArray bytes = file.read(maxScenarioFileSize + 1);
    r = parse(bytes);
    if (!r.error.isEmpty())
        r.error = tr("%1: %2").arg(path, r.error);
    return r;
}

namespace {

QJsonObject scenarioObject(const Scenario& s)
{
    QJsonObject o;
    if (!s.schema.empty())
        o.insert(QLatin1String("$schema"), QString::fromStdString(s.schema));
    o.insert(QLatin1String("format_version"), scenarioFormatVersion);
    if (!s.title.empty())
        o.insert(QLatin1String("title"), QString::fromStdString(s.title));
    if (!s.titles.empty()) {
        QJsonObject titles;
        for (const auto& [language, title] : s.titles)
            titles.insert(QString::fromStdString(language), QString::fromStdString(title));
        o.insert(QLatin1String("titles"), titles);
    }
    o.insert(QLatin1String("gravity"), s.gravity == GravityModel::None ? QStringLiteral("none")
                                       : s.gravity == GravityModel::Constant
                                           ? QStringLiteral("constant")
                                           : QStringLiteral("inverse_square"));
    o.insert(QLatin1String("g0"), s.g0);
    if (s.roundEarth() || s.earthRadius != earthMeanRadius)
        o.insert(QLatin1String("earth_radius"), s.earthRadius);
    if (s.atmosphere != AtmosphereModel::None)
        o.insert(QLatin1String("atmosphere"), QStringLiteral("us1976"));
    o.insert(QLatin1String("payload_mass"), s.payloadMass);
    put(o, "launch_mass", s.launchMass);
    if (s.samples != Scenario{}.samples)
        o.insert(QLatin1String("samples"), s.samples);
    QJsonArray stages;
    for (const StageInput& st : s.stages) {
        QJsonObject so;
        for (const StageField& f : stageFields()) {
            if (f.member == &StageInput::dragCoefficient && !st.dragTable.empty()) {
                QJsonArray table;
                for (const MachDrag& row : st.dragTable)
                    table.append(QJsonArray{row.mach, row.dragCoefficient});
                so.insert(QLatin1String(f.key), table);
            } else {
                put(so, f.key, st.*f.member);
            }
        }
        stages.append(so);
    }
    o.insert(QLatin1String("stages"), stages);
    if (s.pitchOver) {
        QJsonObject pitch{{QStringLiteral("time"), s.pitchOver->time},
                          {QStringLiteral("flight_path_angle_deg"), s.pitchOver->flightPathAngleDeg}};
        put(pitch, "duration", s.pitchOver->duration);
        o.insert(QLatin1String("pitch_over"), pitch);
    }
    put(o, "angle_of_attack_deg", s.angleOfAttackDeg);
    if (s.earthCurvature)
        o.insert(QLatin1String("earth_curvature"), *s.earthCurvature);
    if (s.launchSite)
        o.insert(QLatin1String("launch_site"),
                 QJsonObject{{QStringLiteral("latitude_deg"), s.launchSite->latitudeDeg},
                             {QStringLiteral("azimuth_deg"), s.launchSite->azimuthDeg}});
    return o;
}

} // namespace

QByteArray ScenarioFile::serialize(const Scenario& scenario, const std::vector<PinnedScenario>& pinned)
{
    QJsonObject o = scenarioObject(scenario);
    if (!pinned.empty()) {
        QJsonArray runs;
        for (const PinnedScenario& run : pinned) {
            QJsonObject inner = scenarioObject(run.scenario);
            inner.remove(QLatin1String("$schema")); // the file's format and schema are the outer object's
            inner.remove(QLatin1String("format_version"));
            runs.append(QJsonObject{{QStringLiteral("name"), run.name},
                                    {QStringLiteral("visible"), run.visible},
                                    {QStringLiteral("scenario"), inner}});
        }
        o.insert(QLatin1String("pinned_runs"), runs);
    }
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

bool ScenarioFile::write(const QString& path, const Scenario& scenario, QString* error)
{
    return write(path, scenario, {}, error);
}

bool ScenarioFile::write(const QString& path, const Scenario& scenario,
                         const std::vector<PinnedScenario>& pinned, QString* error)
{
    return AtomicFile::write(path, serialize(scenario, pinned), error);
}

} // namespace ascent::ui
