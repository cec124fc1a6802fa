#pragma once
// A parameter sweep: one numeric field of the scenario file set to each of a list of values, every variant
// solved. What --sweep prints and the Python module's sweep() returns.
#include <ascent/document/data_table.hpp>
#include <ascent/model/scenario.hpp>
#include <ascent/model/solution.hpp>

#include <QCoreApplication>
#include <QJsonObject>
#include <QString>

#include <memory>
#include <optional>
#include <vector>

namespace ascent::ui {

/// "PATH=FROM:TO:N" of the command line: N values from FROM to TO, both included, evenly spaced.
struct SweepRange {
    QString path;
    double from = 0.0;
    double to = 0.0;
    int count = 0;
    std::vector<double> values() const;
};

inline constexpr int minSweepCount = 2;
inline constexpr int maxSweepCount = 101;

/// One variant: its value and its solution, or the message of its first broken rule (as a single report
/// gives it) where it is invalid (ε out of range, no lift-off, …).
struct SweepVariant {
    double value = 0.0;
    /// Shared, never changed: the window's results chart and the charts' overlays keep it as it is.
    std::shared_ptr<const model::Solution> solution;
    QString error;
};

struct SweepResult {
    QString path;
    std::vector<SweepVariant> variants;
};

class Sweep {
    Q_DECLARE_TR_FUNCTIONS(Sweep)
public:
    /// Reads "PATH=FROM:TO:N"; a translated line naming the problem otherwise (N outside 2–101, FROM = TO, a
    /// part that is not a number).
    static std::optional<SweepRange> parseRange(const QString& text, QString* error);
    /// Whether `path` ("payload_mass", "stages[0].structural_ratio", "pitch_over.time") names a number in
    /// the scenario as its file holds it; a translated line naming the problem otherwise.
    static bool checkPath(const model::Scenario& scenario, const QString& path, QString* error);
    /// The paths of every number in the scenario as its file holds it, in the file's order: what a sweep can
    /// vary ("payload_mass", "stages[0].isp", "pitch_over.time"; not format_version or samples).
    static QStringList numberPaths(const model::Scenario& scenario);
    /// The number at the path, where it names one.
    static std::optional<double> valueAt(const model::Scenario& scenario, const QString& path);
    /// The path in words of the current language, with the book's symbol and unit and the stage's number
    /// from 1: "stage 1: structural ratio ε", "payload mass m_PL [kg]"; the path itself where it has none.
    static QString describePath(const QString& path);
    /// The same shorter, for a legend: "ε (stage 1)", "m_PL".
    static QString symbolOf(const QString& path);
    /// Every value in order, each variant read back through the scenario file's rules and solved (on the
    /// threads of the global pool; the result does not depend on the order they finish in). An invalid
    /// variant carries its message and does not stop the others. Call checkPath first.
    static SweepResult run(const model::Scenario& scenario, const QString& path,
                           const std::vector<double>& values);
    /// {"parameter", "values": [...], "results": [{ideal_velocity, burnout_velocity, burnout_altitude,
    /// burnout_time, apogee_altitude, apogee_time, losses} or {error}, ...]}; null where a number does not
    /// exist (no burnout time without a mass flow).
    static QJsonObject json(const SweepResult& sweep);
    /// A row per value: parameter, value, the results' numbers (losses as three columns), error.
    static DataTable table(const SweepResult& sweep);
    /// The same columns without parameter and value: one scenario's row (--report csv without --sweep).
    static DataTable table(const model::Solution& solution);
};

} // namespace ascent::ui
