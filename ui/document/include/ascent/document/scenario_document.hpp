#pragma once
// The one open scenario: its value, the undo stack, the file it came from and whether it changed since.
// Every change re-solves and tells the views; the editor, the charts and the worked solution all hang on
// this.
#include <ascent/document/scenario_file.hpp>
#include <ascent/model/scenario.hpp>
#include <ascent/model/solution.hpp>

#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class QUndoStack;

namespace ascent::ui {

/// A solution kept for comparison: what the charts overlay and the Compare tab lists beside the current one.
struct PinnedRun {
    PinnedScenario input; ///< its name, whether it is shown, and the scenario it was solved from
    std::shared_ptr<const model::Solution> solution;
    int style = 0; ///< the colour and dash the charts draw it in: its own while it stays pinned (0 … 7)
};

class ScenarioDocument : public QObject {
    Q_OBJECT
public:
    explicit ScenarioDocument(QObject* parent = nullptr);
    ~ScenarioDocument() override;

    /// What File ▸ New starts from: one stage, valid, with Example 4.1's numbers as masses.
    static model::Scenario defaultScenario();

    const model::Scenario& scenario() const { return m_scenario; }
    /// The solution of scenario(); it may carry errors.
    const model::Solution& solution() const { return *m_solution; }
    /// The latest solution without errors, for views that show it as stale while the current one has errors.
    const model::Solution& lastValidSolution() const { return *m_lastValid; }
    /// The same two, shared with the views that keep them: a solution is never changed once made, and a
    /// copy of one (two dozen sampled curves) for each chart shown cost more than the chart's series.
    std::shared_ptr<const model::Solution> sharedSolution() const { return m_solution; }
    std::shared_ptr<const model::Solution> sharedLastValidSolution() const { return m_lastValid; }
    bool hasValidSolution() const { return m_hasValid; }

    QUndoStack* undoStack() const { return m_undo; }
    /// Empty for a scenario never saved or opened from a file.
    QString filePath() const { return m_filePath; }
    bool isDirty() const;
    /// Whether the scenario is changing by a new edit (setScenario, editField) rather than by an undo, a
    /// redo or an open: true while scenarioChanged is emitted for it.
    bool isApplyingNewEdit() const { return m_pushing; }
    /// The book's example ("4.1" …) while the scenario is exactly that example's; nullopt otherwise.
    std::optional<std::string> exampleId() const { return m_exampleId; }
    /// Translated warnings from reading the current file (unknown keys …); empty otherwise.
    QStringList readWarnings() const { return m_readWarnings; }

    /// The runs pinned, in the order they were pinned. They belong to the document (saved with it, read from
    /// its file) but not to its undo history: an undo changes the scenario, never what was pinned.
    const std::vector<PinnedRun>& pinnedRuns() const { return m_pinned; }
    /// The pinned runs as the file holds them.
    std::vector<PinnedScenario> pinnedScenarios() const;
    /// Pins the current solution as a run named `name` ("Run 3" where empty). Fails with a translated reason
    /// where the input has an error or maxPinnedRuns are pinned already.
    bool pin(const QString& name = {}, QString* error = nullptr);
    /// A name for the next run: "Run N" with the first N no run has.
    QString nextRunName() const;
    void renamePinned(int index, const QString& name);
    void setPinnedVisible(int index, bool visible);
    void removePinned(int index);
    void clearPinned();
    /// Makes the run's scenario the current one, as one undo step; the run stays pinned.
    void restorePinned(int index);

    /// Replaces the scenario as one undo step that never merges (stage added, form switched, …).
    void setScenario(const model::Scenario& scenario, const QString& undoText);
    /// Changes one field, identified by its path ("payload_mass", "stages[0].isp"). Consecutive edits of the
    /// same field merge into one undo step, so that typing a number is undone at once.
    void editField(const QString& field, const std::function<void(model::Scenario&)>& change,
                   const QString& undoText);
    /// Ends the current run of merging edits: the next edit of the same field is a new undo step.
    void closeEditRun();

    /// Starts over with defaultScenario(): no file, an empty undo stack, clean.
    void newScenario();
    /// Opens one of the book's examples; false for an unknown id.
    bool openExample(const QString& id);
    /// Reads a scenario file. On failure the current scenario stays and `error` gets one translated line.
    bool open(const QString& path, QString* error = nullptr);
    /// Reads a scenario file as a new document with no file of its own (a shipped example, which Save must
    /// not overwrite): Save asks for a name. Fails as open() does.
    bool openCopy(const QString& path, QString* error = nullptr);
    /// Writes to filePath(); fails (with a reason) when there is none yet.
    bool save(QString* error = nullptr);
    /// Writes to `path` and makes it the document's file.
    bool saveAs(const QString& path, QString* error = nullptr);

Q_SIGNALS:
    void scenarioChanged(const ascent::model::Scenario& scenario);
    void solutionChanged(const ascent::model::Solution& solution);
    void dirtyChanged(bool dirty);
    void filePathChanged(const QString& path);
    /// A run was pinned, renamed, shown, hidden or removed, or another document's runs came.
    void pinnedRunsChanged();

private:
    friend class ScenarioCommand;
    void apply(const model::Scenario& scenario);
    void reset(const model::Scenario& scenario, const QString& path, const QStringList& warnings,
               const std::vector<PinnedScenario>& pinned = {});
    /// The pinned runs changed (`changed`) or were saved (false): dirtyChanged where isDirty() did.
    void setPinsChanged(bool changed);
    void setFilePath(const QString& path);

    model::Scenario m_scenario;
    std::shared_ptr<const model::Solution> m_solution = std::make_shared<const model::Solution>();
    std::shared_ptr<const model::Solution> m_lastValid = m_solution;
    bool m_hasValid = false;
    std::optional<std::string> m_exampleId;
    QString m_filePath;
    QStringList m_readWarnings;
    QUndoStack* m_undo = nullptr;
    std::vector<PinnedRun> m_pinned;
    bool m_pinsChanged = false; ///< the pinned runs differ from the file's
    int m_editRun = 0;          ///< edits merge only within one run
    bool m_pushing = false;
};

} // namespace ascent::ui
