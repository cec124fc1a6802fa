#pragma once
// The scenario file: strict JSON in SI units (docs/scenario-format.md). Reading reports the first error
// with its JSON path (and line and column for a syntax error) and warns of unknown keys; writing goes
// through QSaveFile so that a failed save never damages the old file.
#include <ascent/model/scenario.hpp>

#include <QByteArray>
#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace ascent::ui {

/// The format this version writes; files of a newer format are refused.
inline constexpr int scenarioFormatVersion = 1;
/// Files larger than this are refused before parsing.
inline constexpr qint64 maxScenarioFileSize = 1024 * 1024;

/// A run kept beside the scenario for comparison (the window's Pin): the scenario it was solved from, the
/// name a person gave it and whether its curves are shown. A file holds them under "pinned_runs".
struct PinnedScenario {
    QString name;
    bool visible = true;
    model::Scenario scenario;
    bool operator==(const PinnedScenario&) const = default;
};

/// At most this many runs are pinned (and read from a file).
inline constexpr int maxPinnedRuns = 8;

struct ScenarioReadResult {
    std::optional<model::Scenario> scenario;
    std::vector<PinnedScenario> pinned; ///< the file's "pinned_runs", in order
    QString error;                      ///< one translated line when reading failed
    QStringList warnings;               ///< translated, e.g. unknown keys
};

class ScenarioFile {
    Q_DECLARE_TR_FUNCTIONS(ScenarioFile)
public:
    static ScenarioReadResult parse(const QByteArray& bytes);
    static ScenarioReadResult read(const QString& path);
    /// The file's text: the scenario, then its pinned runs (none: no "pinned_runs" key).
    static QByteArray serialize(const model::Scenario& scenario,
                                const std::vector<PinnedScenario>& pinned = {});
    /// Writes atomically; on failure returns false with a translated reason and leaves any old file intact.
    static bool write(const QString& path, const model::Scenario& scenario, QString* error = nullptr);
    static bool write(const QString& path, const model::Scenario& scenario,
                      const std::vector<PinnedScenario>& pinned, QString* error = nullptr);
};

} // namespace ascent::ui
