// ScenarioDocument: edits re-solve, typing a number is one undo step, undo restores value and solution,
// files round-trip, a broken file changes nothing, and the dirty flag follows the undo stack.
#include "tolerance.hpp"

#include <ascent/document/scenario_document.hpp>
#include <ascent/document/scenario_file.hpp>
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <cmath>

using namespace ascent;
using ascent::ui::ScenarioDocument;

namespace {

model::Scenario example(const char* id)
{
    return model::textbookExample(id)->scenario;
}

void setPayload(ScenarioDocument& doc, double mass)
{
    doc.editField(
        QStringLiteral("payload_mass"), [mass](model::Scenario& s) { s.payloadMass = mass; },
        QStringLiteral("Edit payload"));
}

void writeFile(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

} // namespace

class TestScenarioDocument : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void startsWithAValidScenario()
    {
        ScenarioDocument doc;
        QVERIFY(doc.solution().ok());
        QVERIFY(doc.hasValidSolution());
        QVERIFY(!doc.isDirty());
        QVERIFY(doc.filePath().isEmpty());
        QCOMPARE(doc.undoStack()->count(), 0);
    }

    // Pin keeps the current solution as a run beside the document: not in the undo history (an undo changes
    // the scenario, never what was pinned), but in the document's changes (Save is asked for).
    void pinnedRunsStayOutOfTheUndoHistory()
    {
        ScenarioDocument doc;
        QVERIFY(doc.openExample(QStringLiteral("4.2")));
        QSignalSpy pinned(&doc, &ScenarioDocument::pinnedRunsChanged);
        QVERIFY(doc.pin());
        QCOMPARE(pinned.count(), 1);
        QVERIFY(doc.isDirty());
        QCOMPARE(doc.undoStack()->count(), 0);
        QCOMPARE(doc.pinnedRuns().size(), std::size_t(1));
        const ui::PinnedRun& run = doc.pinnedRuns().front();
        QCOMPARE(run.input.name, QStringLiteral("Run 1"));
        QCOMPARE(run.input.scenario, example("4.2"));
        QCOMPARE(*run.solution, model::solve(example("4.2")));
        setPayload(doc, 300.0);
        QVERIFY(doc.pin(QStringLiteral("  heavier payload ")));
        QCOMPARE(doc.pinnedRuns().back().input.name, QStringLiteral("heavier payload"));
        QCOMPARE(doc.pinnedRuns().back().solution->launchMass, 10100.0);
        doc.undoStack()->undo();
        QCOMPARE(doc.scenario(), example("4.2"));
        QCOMPARE(doc.pinnedRuns().size(), std::size_t(2)); // undo leaves the runs
        // A run made current is one undo step; it stays pinned.
        doc.restorePinned(1);
        QCOMPARE(doc.scenario().payloadMass, 300.0);
        QCOMPARE(doc.pinnedRuns().size(), std::size_t(2));
        doc.undoStack()->undo();
        QCOMPARE(doc.scenario(), example("4.2"));
        // A removed run's style is the next run's; the others keep theirs.
        QCOMPARE(doc.pinnedRuns()[1].style, 1);
        doc.removePinned(0);
        QCOMPARE(doc.pinnedRuns().front().style, 1);
        QVERIFY(doc.pin());
        QCOMPARE(doc.pinnedRuns().back().style, 0);
        QCOMPARE(doc.pinnedRuns().back().input.name, QStringLiteral("Run 1")); // the first name free again
        // Renamed, hidden: an empty name is not taken.
        doc.renamePinned(0, QStringLiteral("   "));
        QCOMPARE(doc.pinnedRuns().front().input.name, QStringLiteral("heavier payload"));
        doc.setPinnedVisible(0, false);
        QVERIFY(!doc.pinnedRuns().front().input.visible);
        // Another document: its own runs (none for an example).
        QVERIFY(doc.openExample(QStringLiteral("4.1")));
        QVERIFY(doc.pinnedRuns().empty());
        QVERIFY(!doc.isDirty());
    }

    void pinRefusesAnErrorAndANinthRun()
    {
        ScenarioDocument doc;
        QVERIFY(doc.openExample(QStringLiteral("4.1")));
        for (int k = 0; k < ui::maxPinnedRuns; ++k)
            QVERIFY(doc.pin());
        QString error;
        QVERIFY(!doc.pin({}, &error));
        QVERIFY(error.contains(QStringLiteral("At most 8")));
        doc.clearPinned();
        doc.editField(
            QStringLiteral("stages[0].structural_ratio"),
            [](model::Scenario& s) {
                s.stages[0].emptyMass.reset();
                s.stages[0].propellantMass.reset();
                s.stages[0].stageMass = 3900.0;
                s.stages[0].structuralRatio = 1.2;
            },
            QStringLiteral("Edit ε"));
        QVERIFY(!doc.solution().ok());
        QVERIFY(!doc.pin({}, &error));
        QVERIFY(error.contains(QStringLiteral("error")));
        QVERIFY(doc.pinnedRuns().empty());
    }

    // The runs are saved with the scenario and read back, each solved again: the same runs, shown or hidden,
    // and a clean document.
    void pinnedRunsRoundTripThroughTheFile()
    {
        const QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("pinned.ascent.json"));
        ScenarioDocument doc;
        QVERIFY(doc.openExample(QStringLiteral("4.2")));
        QVERIFY(doc.pin(QStringLiteral("two stages")));
        setPayload(doc, 150.0);
        QVERIFY(doc.pin(QStringLiteral("light payload")));
        doc.setPinnedVisible(1, false);
        QVERIFY(doc.saveAs(path));
        QVERIFY(!doc.isDirty());
        doc.renamePinned(0, QStringLiteral("renamed"));
        QVERIFY(doc.isDirty()); // a rename is a change to save
        QVERIFY(doc.save());
        QVERIFY(!doc.isDirty());

        ScenarioDocument other;
        QVERIFY(other.open(path));
        QVERIFY(!other.isDirty());
        QCOMPARE(other.scenario(), doc.scenario());
        QCOMPARE(other.pinnedScenarios(), doc.pinnedScenarios());
        QCOMPARE(other.pinnedRuns()[0].input.name, QStringLiteral("renamed"));
        QVERIFY(!other.pinnedRuns()[1].input.visible);
        for (const ui::PinnedRun& run : other.pinnedRuns())
            QCOMPARE(*run.solution, model::solve(run.input.scenario));
        QCOMPARE(other.pinnedRuns()[1].solution->stages.size(), std::size_t(2));
        QVERIFY(other.readWarnings().isEmpty());
    }

    void editChangesSolution()
    {
        ScenarioDocument doc;
        QVERIFY(doc.openExample(QStringLiteral("4.1")));
        const double before = *doc.solution().burnoutVelocity;
        int solutions = 0;
        double emitted = 0.0;
        connect(&doc, &ScenarioDocument::solutionChanged, this, [&](const model::Solution& s) {
            ++solutions;
            emitted = s.burnoutVelocity.value_or(0.0);
        });
        setPayload(doc, 250.0);
        model::Scenario edited = example("4.1");
        edited.payloadMass = 250.0;
        const model::Solution expected = model::solve(edited);
        QCOMPARE(solutions, 1);
        QCOMPARE(doc.scenario(), edited);
        ASCENT_COMPARE_NEAR(*doc.solution().burnoutVelocity, *expected.burnoutVelocity, 1e-15);
        ASCENT_COMPARE_NEAR(emitted, *expected.burnoutVelocity, 1e-15);
        QVERIFY(std::abs(*doc.solution().burnoutVelocity - before) > 1.0);
    }

    void editsOfOneFieldMerge()
    {
        ScenarioDocument doc;
        doc.openExample(QStringLiteral("4.1"));
        // What typing "250" does: 2, 25, 250.
        for (double v : {2.0, 25.0, 250.0})
            setPayload(doc, v);
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.scenario().payloadMass, 250.0);
        doc.undoStack()->undo();
        QCOMPARE(doc.scenario().payloadMass, 100.0);
    }

    void editsOfOtherFieldsAndRunsDoNotMerge()
    {
        ScenarioDocument doc;
        doc.openExample(QStringLiteral("4.1"));
        setPayload(doc, 120.0);
        doc.editField(
            QStringLiteral("stages[0].isp"), [](model::Scenario& s) { s.stages[0].isp = 1300.0; },
            QStringLiteral("Edit Isp"));
        QCOMPARE(doc.undoStack()->count(), 2);
        setPayload(doc, 130.0);
        QCOMPARE(doc.undoStack()->count(), 3);
        doc.closeEditRun(); // the field lost focus
        setPayload(doc, 140.0);
        QCOMPARE(doc.undoStack()->count(), 4);
    }

    void typingBackToTheStartLeavesNothingToUndo()
    {
        ScenarioDocument doc;
        doc.openExample(QStringLiteral("4.1"));
        setPayload(doc, 1.0);
        setPayload(doc, 100.0);
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(!doc.isDirty());
    }

    void undoRestoresValueAndSolution()
    {
        ScenarioDocument doc;
        doc.openExample(QStringLiteral("4.2"));
        const double before = *doc.solution().burnoutAltitude;
        model::Scenario edited = doc.scenario();
        edited.stages[1].massFlow = 50.0;
        doc.setScenario(edited, QStringLiteral("Edit mass flow"));
        QVERIFY(*doc.solution().burnoutAltitude != before);
        doc.undoStack()->undo();
        QCOMPARE(doc.scenario(), example("4.2"));
        QCOMPARE(*doc.solution().burnoutAltitude, before);
        QCOMPARE(doc.exampleId(), std::optional<std::string>("4.2"));
        doc.undoStack()->redo();
        QCOMPARE(doc.scenario(), edited);
        QVERIFY(!doc.exampleId());
    }

    void undoThenTypingIsANewStep()
    {
        ScenarioDocument doc;
        doc.openExample(QStringLiteral("4.1"));
        setPayload(doc, 200.0);
        setPayload(doc, 300.0);
        doc.undoStack()->undo();
        doc.undoStack()->redo();
        setPayload(doc, 400.0);
        QCOMPARE(doc.undoStack()->count(), 2);
        doc.undoStack()->undo();
        QCOMPARE(doc.scenario().payloadMass, 300.0);
    }

    void lastValidSolutionSurvivesAnInvalidEdit()
    {
        ScenarioDocument doc;
        doc.openExample(QStringLiteral("4.1"));
        doc.editField(
            QStringLiteral("stages[0].structural_ratio"),
            [](model::Scenario& s) { s.stages[0].structuralRatio = 1.5; }, QStringLiteral("Edit ε"));
        QVERIFY(!doc.solution().ok());
        QCOMPARE(doc.solution().errors.front().field, std::string("stages[0].structural_ratio"));
        QVERIFY(doc.lastValidSolution().ok());
        ASCENT_COMPARE_NEAR(*doc.lastValidSolution().burnoutVelocity, 1052.0345792, 1e-9);
        for (double v : doc.lastValidSolution().curves.velocity)
            QVERIFY(std::isfinite(v));
    }

    void brokenFileKeepsTheScenario_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("errorPart");
        QTest::addRow("syntax error")
            << QByteArray("{ \"payload_mass\": 100,\n  \"stages\": [ }") << QString("2");
        QTest::addRow("missing payload") << QByteArray("{ \"stages\": [] }") << QString("payload_mass");
        QTest::addRow("wrong type") << QByteArray("{ \"payload_mass\": \"heavy\", \"stages\": [] }")
                                    << QString("payload_mass");
        QTest::addRow("not an object") << QByteArray("[1, 2, 3]") << QString();
    }

    void brokenFileKeepsTheScenario()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QString, errorPart);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(QStringLiteral("broken.json"));
        writeFile(path, bytes);

        ScenarioDocument doc;
        doc.openExample(QStringLiteral("4.2"));
        setPayload(doc, 300.0);
        const model::Scenario before = doc.scenario();
        QSignalSpy scenarioSpy(&doc, &ScenarioDocument::scenarioChanged);
        QSignalSpy pathSpy(&doc, &ScenarioDocument::filePathChanged);
        QString error;
        QVERIFY(!doc.open(path, &error));
        QVERIFY(!error.isEmpty());
        QVERIFY2(error.contains(errorPart), qPrintable(error));
        QCOMPARE(doc.scenario(), before);
        QCOMPARE(scenarioSpy.count(), 0);
        QCOMPARE(pathSpy.count(), 0);
        QVERIFY(doc.filePath().isEmpty());
        QCOMPARE(doc.undoStack()->count(), 1); // the edit can still be undone
        QVERIFY(doc.isDirty());
    }

    void missingFileIsAnError()
    {
        ScenarioDocument doc;
        QString error;
        QVERIFY(!doc.open(QStringLiteral("no-such-dir/no-such-file.json"), &error));
        QVERIFY(!error.isEmpty());
    }

    void saveThenOpenRoundTrips_data()
    {
        QTest::addColumn<QString>("id");
        QTest::addRow("example 4.1") << QStringLiteral("4.1");
        QTest::addRow("example 4.2") << QStringLiteral("4.2");
        QTest::addRow("example 4.3") << QStringLiteral("4.3");
        QTest::addRow("new scenario") << QString();
    }

    void saveThenOpenRoundTrips()
    {
        QFETCH(QString, id);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(QStringLiteral("scenario.json"));

        ScenarioDocument doc;
        if (id.isEmpty())
            doc.newScenario();
        else
            QVERIFY(doc.openExample(id));
        setPayload(doc, 150.5);
        QVERIFY(doc.isDirty());
        QSignalSpy pathSpy(&doc, &ScenarioDocument::filePathChanged);
        QString error;
        QVERIFY2(doc.saveAs(path, &error), qPrintable(error));
        QVERIFY(!doc.isDirty());
        QCOMPARE(pathSpy.count(), 1);
        QCOMPARE(QFileInfo(doc.filePath()), QFileInfo(path));

        ScenarioDocument other;
        QVERIFY2(other.open(path, &error), qPrintable(error));
        QCOMPARE(other.scenario(), doc.scenario());
        QCOMPARE(ui::ScenarioFile::serialize(other.scenario()), ui::ScenarioFile::serialize(doc.scenario()));
        QVERIFY(other.readWarnings().isEmpty());
        QVERIFY(!other.isDirty());
        QCOMPARE(other.undoStack()->count(), 0);
        QCOMPARE(other.solution().burnoutVelocity, doc.solution().burnoutVelocity);
        QCOMPARE(other.solution().idealVelocity, doc.solution().idealVelocity);
    }

    void saveWritesToTheOpenFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("a.json"));
        ScenarioDocument doc;
        QString error;
        QVERIFY(!doc.save(&error)); // no file yet
        QVERIFY(!error.isEmpty());
        QVERIFY(doc.saveAs(path, &error));
        setPayload(doc, 123.0);
        QVERIFY(doc.isDirty());
        QVERIFY(doc.save(&error));
        QVERIFY(!doc.isDirty());
        ScenarioDocument other;
        QVERIFY(other.open(path));
        QCOMPARE(other.scenario().payloadMass, 123.0);
    }

    void failedSaveKeepsDirty()
    {
        ScenarioDocument doc;
        setPayload(doc, 123.0);
        QString error;
        QVERIFY(!doc.saveAs(QStringLiteral("/nonexistent-dir-for-ascent/x.json"), &error));
        QVERIFY(!error.isEmpty());
        QVERIFY(doc.isDirty());
        QVERIFY(doc.filePath().isEmpty());
    }

    void dirtyFlagFollowsTheUndoStack()
    {
        ScenarioDocument doc;
        QSignalSpy spy(&doc, &ScenarioDocument::dirtyChanged);
        QVERIFY(!doc.isDirty());
        setPayload(doc, 200.0);
        QVERIFY(doc.isDirty());
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.last().at(0).toBool(), true);
        doc.undoStack()->undo();
        QVERIFY(!doc.isDirty());
        QCOMPARE(spy.last().at(0).toBool(), false);
        doc.undoStack()->redo();
        QVERIFY(doc.isDirty());
        doc.openExample(QStringLiteral("4.3"));
        QVERIFY(!doc.isDirty());
        QCOMPARE(spy.last().at(0).toBool(), false);
    }

    void exampleIdWhileUnchanged()
    {
        ScenarioDocument doc;
        QVERIFY(!doc.exampleId());
        QVERIFY(!doc.openExample(QStringLiteral("9.9")));
        QVERIFY(doc.openExample(QStringLiteral("4.1")));
        QCOMPARE(doc.exampleId(), std::optional<std::string>("4.1"));
        setPayload(doc, 101.0);
        QVERIFY(!doc.exampleId());
        setPayload(doc, 100.0); // typed back: the example again
        QCOMPARE(doc.exampleId(), std::optional<std::string>("4.1"));
        doc.newScenario();
        QVERIFY(!doc.exampleId());
    }

    void unknownKeysAreWarnings()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("w.json"));
        QByteArray bytes = ui::ScenarioFile::serialize(example("4.1"));
        bytes.insert(bytes.indexOf('{') + 1, "\"colour\": \"red\",");
        writeFile(path, bytes);
        ScenarioDocument doc;
        QString error;
        QVERIFY2(doc.open(path, &error), qPrintable(error));
        QCOMPARE(doc.readWarnings().size(), 1);
        QVERIFY(doc.readWarnings().front().contains(QStringLiteral("colour")));
    }
};

QTEST_MAIN(TestScenarioDocument)
#include "tst_scenario_document.moc"
