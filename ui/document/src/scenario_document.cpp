#include <ascent/document/scenario_document.hpp>

#include <ascent/document/scenario_file.hpp>

#include <ascent/model/textbook.hpp>

#include <QFileInfo>
#include <QUndoCommand>
#include <QUndoStack>

#include <algorithm>

namespace ascent::ui {

/// One change of the scenario: the value before and after. Edits of one field within one run merge, as in
/// KDE Step, so that the keystrokes of one number are a single undo step.
class ScenarioCommand : public QUndoCommand {
public:
    static constexpr int fieldEditId = 0x41534345; // any constant other than -1

    ScenarioCommand(ScenarioDocument* document, model::Scenario before, model::Scenario after,
                    const QString& text, QString field = {}, int run = 0)
        : QUndoCommand(text)
        , m_document(document)
        , m_before(std::move(before))
        , m_after(std::move(after))
        , m_field(std::move(field))
        , m_run(run)
    {
    }

    void undo() override { m_document->apply(m_before); }
    void redo() override { m_document->apply(m_after); }
    int id() const override { return m_field.isEmpty() ? -1 : fieldEditId; }

    bool mergeWith(const QUndoCommand* other) override
    {
        const auto* next = static_cast<const ScenarioCommand*>(other);
        if (next->m_field != m_field || next->m_run != m_run || next->m_before != m_after)
            return false;
        m_after = next->m_after;
        // Typing a value back to what it was leaves nothing to undo.
        setObsolete(m_after == m_before);
        return true;
    }

private:
    ScenarioDocument* m_document;
    model::Scenario m_before;
    model::Scenario m_after;
    QString m_field;
    int m_run;
};

ScenarioDocument::ScenarioDocument(QObject* parent)
    : QObject(parent)
    , m_undo(new QUndoStack(this))
{
    connect(m_undo, &QUndoStack::cleanChanged, this, [this](bool clean) {
        if (!m_pinsChanged)
            Q_EMIT dirtyChanged(!clean);
    });
    // Undo and redo end a run of typing: what is typed next is a step of its own.
    connect(m_undo, &QUndoStack::indexChanged, this, [this] {
        if (!m_pushing)
            ++m_editRun;
    });
    apply(defaultScenario());
}

ScenarioDocument::~ScenarioDocument()
{
    // The commands call back into this object; they must go before its members do.
    m_undo->disconnect(this);
    delete m_undo;
    m_undo = nullptr;
}

model::Scenario ScenarioDocument::defaultScenario()
{
    model::Scenario s;
    s.gravity = model::GravityModel::Constant;
    s.payloadMass = 100.0;
    model::StageInput stage;
    stage.emptyMass = 780.0;
    stage.propellantMass = 3120.0;
    stage.isp = 1200.0;
    stage.massFlow = 40.0;
    s.stages = {stage};
    return s;
}

bool ScenarioDocument::isDirty() const
{
    return !m_undo->isClean() || m_pinsChanged;
}

void ScenarioDocument::setPinsChanged(bool changed)
{
    const bool was = isDirty();
    m_pinsChanged = changed;
    if (isDirty() != was)
        Q_EMIT dirtyChanged(isDirty());
}

std::vector<PinnedScenario> ScenarioDocument::pinnedScenarios() const
{
    std::vector<PinnedScenario> runs;
    for (const PinnedRun& run : m_pinned)
        runs.push_back(run.input);
    return runs;
}

QString ScenarioDocument::nextRunName() const
{
    for (int n = 1;; ++n) {
        const QString name = tr("Run %1").arg(n);
        if (std::none_of(m_pinned.begin(), m_pinned.end(),
                         [&](const PinnedRun& run) { return run.input.name == name; }))
            return name;
    }
}

namespace {

/// The first style no run has: a run keeps its colour and dash when another is removed.
int freeStyle(const std::vector<PinnedRun>& runs)
{
    for (int style = 0;; ++style)
        if (std::none_of(runs.begin(), runs.end(), [&](const PinnedRun& run) { return run.style == style; }))
            return style;
}

} // namespace

bool ScenarioDocument::pin(const QString& name, QString* error)
{
    if (!m_solution->ok()) {
        if (error)
            *error = tr("Only a solved scenario can be pinned: the input has an error.");
        return false;
    }
    if (int(m_pinned.size()) >= maxPinnedRuns) {
        if (error)
            *error = tr("At most %1 runs can be pinned; remove one first.").arg(maxPinnedRuns);
        return false;
    }
    const QString given = name.trimmed();
    PinnedRun run{
        {given.isEmpty() ? nextRunName() : given, true, m_scenario}, m_solution, freeStyle(m_pinned)};
    m_pinned.push_back(std::move(run));
    setPinsChanged(true);
    Q_EMIT pinnedRunsChanged();
    return true;
}

void ScenarioDocument::renamePinned(int index, const QString& name)
{
    const QString given = name.trimmed();
    if (index < 0 || index >= int(m_pinned.size()) || given.isEmpty() ||
        m_pinned[std::size_t(index)].input.name == given)
        return;
    m_pinned[std::size_t(index)].input.name = given;
    setPinsChanged(true);
    Q_EMIT pinnedRunsChanged();
}

void ScenarioDocument::setPinnedVisible(int index, bool visible)
{
    if (index < 0 || index >= int(m_pinned.size()) || m_pinned[std::size_t(index)].input.visible == visible)
        return;
    m_pinned[std::size_t(index)].input.visible = visible;
    setPinsChanged(true);
    Q_EMIT pinnedRunsChanged();
}

void ScenarioDocument::removePinned(int index)
{
    if (index < 0 || index >= int(m_pinned.size()))
        return;
    m_pinned.erase(m_pinned.begin() + index);
    setPinsChanged(true);
    Q_EMIT pinnedRunsChanged();
}

void ScenarioDocument::clearPinned()
{
    if (m_pinned.empty())
        return;
    m_pinned.clear();
    setPinsChanged(true);
    Q_EMIT pinnedRunsChanged();
}

void ScenarioDocument::restorePinned(int index)
{
    if (index < 0 || index >= int(m_pinned.size()))
        return;
    const PinnedRun& run = m_pinned[std::size_t(index)];
    setScenario(run.input.scenario, tr("Make %1 the scenario").arg(run.input.name));
}

void ScenarioDocument::apply(const model::Scenario& scenario)
{
    m_scenario = scenario;
    m_solution = std::make_shared<const model::Solution>(model::solve(m_scenario));
    if (m_solution->ok()) {
        m_lastValid = m_solution;
        m_hasValid = true;
    }
    m_exampleId.reset();
    for (const model::TextbookExample& example : model::textbookExamples())
        if (example.scenario == m_scenario) {
            m_exampleId = example.id;
            break;
        }
    Q_EMIT scenarioChanged(m_scenario);
    Q_EMIT solutionChanged(*m_solution);
}

void ScenarioDocument::setScenario(const model::Scenario& scenario, const QString& undoText)
{
    if (scenario == m_scenario)
        return;
    m_pushing = true;
    m_undo->push(new ScenarioCommand(this, m_scenario, scenario, undoText));
    m_pushing = false;
    ++m_editRun;
}

void ScenarioDocument::editField(const QString& field, const std::function<void(model::Scenario&)>& change,
                                 const QString& undoText)
{
    model::Scenario next = m_scenario;
    change(next);
    if (next == m_scenario)
        return;
    m_pushing = true;
    m_undo->push(new ScenarioCommand(this, m_scenario, std::move(next), undoText, field, m_editRun));
    m_pushing = false;
}

void ScenarioDocument::closeEditRun()
{
    ++m_editRun;
}

void ScenarioDocument::setFilePath(const QString& path)
{
    if (path == m_filePath)
        return;
    m_filePath = path;
    Q_EMIT filePathChanged(m_filePath);
}

void ScenarioDocument::reset(const model::Scenario& scenario, const QString& path,
                             const QStringList& warnings, const std::vector<PinnedScenario>& pinned)
{
    // The runs of the document opened, each solved again (a solution is not in the file).
    m_pinned.clear();
    for (const PinnedScenario& run : pinned)
        m_pinned.push_back(
            {run, std::make_shared<const model::Solution>(model::solve(run.scenario)), freeStyle(m_pinned)});
    setPinsChanged(false);
    Q_EMIT pinnedRunsChanged();
    m_undo->clear();
    ++m_editRun;
    m_readWarnings = warnings;
    // Another document: the last valid solution of the one before is not this one's (a file with an error
    // would otherwise show another rocket's numbers, faded, as its own).
    m_hasValid = false;
    m_lastValid = std::make_shared<const model::Solution>();
    setFilePath(path);
    apply(scenario);
}

void ScenarioDocument::newScenario()
{
    reset(defaultScenario(), {}, {});
}

bool ScenarioDocument::openExample(const QString& id)
{
    const auto example = model::textbookExample(id.toStdString());
    if (!example)
        return false;
    reset(example->scenario, {}, {});
    return true;
}

bool ScenarioDocument::open(const QString& path, QString* error)
{
    ScenarioReadResult read = ScenarioFile::read(path);
    if (!read.scenario) {
        if (error)
            *error = read.error;
        return false;
    }
    // Read from standard input ("-"), the scenario has no file of its own yet: Save asks for one.
    reset(*read.scenario, path == u"-" ? QString() : QFileInfo(path).absoluteFilePath(), read.warnings,
          read.pinned);
    return true;
}

bool ScenarioDocument::openCopy(const QString& path, QString* error)
{
    ScenarioReadResult read = ScenarioFile::read(path);
    if (!read.scenario) {
        if (error)
            *error = read.error;
        return false;
    }
    reset(*read.scenario, {}, read.warnings, read.pinned);
    return true;
}

bool ScenarioDocument::save(QString* error)
{
    if (m_filePath.isEmpty()) {
        if (error)
            *error = tr("The scenario has no file yet; choose one with Save As.");
        return false;
    }
    return saveAs(m_filePath, error);
}

bool ScenarioDocument::saveAs(const QString& path, QString* error)
{
    if (!ScenarioFile::write(path, m_scenario, pinnedScenarios(), error))
        return false;
    setPinsChanged(false);
    m_readWarnings.clear();
    setFilePath(QFileInfo(path).absoluteFilePath());
    m_undo->setClean();
    return true;
}

} // namespace ascent::ui
