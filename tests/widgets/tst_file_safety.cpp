// Careful with the user's files: a failed save leaves the old file intact, unsaved changes are asked about,
// files carry their format version and read back identically, and every kind of bad file gets a clear
// message while the current scenario stays.
#include "file_size_limit.hpp"

#include <ascent/document/language.hpp>
#include <ascent/document/scenario_document.hpp>
#include <ascent/document/scenario_file.hpp>
#include <ascent/model/textbook.hpp>
#include <ascent/widgets/main_window.hpp>

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

using namespace ascent;

namespace {
QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeAll(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

/// Answers the next message box with the given button, from the event loop.
void answerNextMessageBox(QMessageBox::StandardButton button, bool* seen)
{
    QTimer::singleShot(0, qApp, [button, seen] {
        for (QWidget* w : QApplication::topLevelWidgets())
            if (auto* box = qobject_cast<QMessageBox*>(w); box && box->isVisible()) {
                *seen = true;
                box->button(button)->click();
                return;
            }
        answerNextMessageBox(button, seen); // not shown yet
    });
}

/// Changes the window's scenario without saving it (one more kilogram of payload); the changed scenario.
model::Scenario leaveUnsavedChange(ui::MainWindow& w)
{
    model::Scenario edited = w.document()->scenario();
    edited.payloadMass += 1;
    w.document()->setScenario(edited, QStringLiteral("edit"));
    return edited;
}
} // namespace

class TestFileSafety : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void failedSaveKeepsOldFile();
    void savedFileCarriesVersionAndReopensIdentically_data();
    void savedFileCarriesVersionAndReopensIdentically();
    void newerFormatIsRefused();
    void badFiles_data();
    void badFiles();
    void unknownKeysWarn();
    void unsavedChangesAskedOnNew();
    void unsavedChangesAskedOnQuit();
    void unsavedChangesAskedOnExample();

private:
    QTemporaryDir m_dir;
};

void TestFileSafety::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("AscentTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_file_safety"));
    QSettings().clear();
    ui::Language::apply(QStringLiteral("en"));
}

void TestFileSafety::failedSaveKeepsOldFile()
{
    // The old file, then a save that fails in the middle of writing: the process may write at most 64 bytes
    // per file (RLIMIT_FSIZE holds for root too), far less than a scenario.
    const QString path = m_dir.filePath(QStringLiteral("kept.json"));
    QVERIFY(ui::ScenarioFile::write(path, model::textbookExample("4.1")->scenario));
    const QByteArray before = readAll(path);
    QVERIFY(before.size() > 64);

    QString error;
    const bool saved = test::withFileSizeLimit(
        64, [&] { return ui::ScenarioFile::write(path, model::textbookExample("4.2")->scenario, &error); });

    QVERIFY(!saved);
    QVERIFY2(error.contains(QStringLiteral("kept.json")), qPrintable(error));
    QCOMPARE(readAll(path), before);
    // Nothing half-written left beside it.
    QCOMPARE(QDir(m_dir.path()).entryList(QDir::Files).filter(QStringLiteral("kept")).size(), 1);
}

void TestFileSafety::savedFileCarriesVersionAndReopensIdentically_data()
{
    QTest::addColumn<QString>("file");
    for (const QFileInfo& f : QDir(QStringLiteral(ASCENT_SOURCE_DIR "/examples")).entryInfoList({"*.json"}))
        QTest::addRow("%s", qPrintable(f.fileName())) << f.filePath();
}

void TestFileSafety::savedFileCarriesVersionAndReopensIdentically()
{
    QFETCH(QString, file);
    ui::ScenarioDocument doc;
    QString error;
    QVERIFY2(doc.open(file, &error), qPrintable(error));
    const QString copy = m_dir.filePath(QFileInfo(file).fileName());
    QVERIFY(doc.saveAs(copy, &error));
    QVERIFY(readAll(copy).contains("\"format_version\": 1"));
    ui::ScenarioDocument again;
    QVERIFY(again.open(copy, &error));
    QVERIFY(again.scenario() == doc.scenario());
    QVERIFY(again.solution() == doc.solution());
    QVERIFY(!again.isDirty());
}

void TestFileSafety::newerFormatIsRefused()
{
    const auto r = ui::ScenarioFile::parse(R"({"format_version": 2, "payload_mass": 1, "stages": []})");
    QVERIFY(!r.scenario);
    QVERIFY2(r.error.contains(QStringLiteral("format_version")), qPrintable(r.error));
}

void TestFileSafety::badFiles_data()
{
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("mustSay");
    QTest::addRow("truncated") << QByteArray(R"({"payload_mass": 100, "stages": [{"isp": 12)") << "line 1";
    QTest::addRow("not UTF-8") << QByteArray("{\"title\": \"\xc3\x28\"}") << "UTF-8";
    QTest::addRow("over 1 MiB") << QByteArray(1024 * 1024 + 10, ' ') << "1024 KiB";
    QTest::addRow("wrong type") << QByteArray(R"({"payload_mass": "heavy", "stages": []})") << "payload_mass";
    QTest::addRow("array, not object") << QByteArray("[1, 2]") << "one JSON object";
    QTest::addRow("comment") << QByteArray("{ // no\n\"payload_mass\": 1}") << "line 1";
    QTest::addRow("stage not an object")
        << QByteArray(R"({"payload_mass": 1, "stages": [3]})") << "stages[0]";
    QTest::addRow("bad drag table") << QByteArray(
                                           R"({"payload_mass": 1, "stages": [{"drag_coefficient": [[1]]}]})")
                                    << "stages[0].drag_coefficient[0]";
    QTest::addRow("titles not an object") << QByteArray(R"({"titles": "Czech"})") << "titles";
    QTest::addRow("title in a language not text") << QByteArray(R"({"titles": {"cs": 5}})") << "titles.cs";
    QTest::addRow("empty") << QByteArray() << "JSON";
}

void TestFileSafety::badFiles()
{
    QFETCH(QByteArray, bytes);
    QFETCH(QString, mustSay);
    const QString path = m_dir.filePath(QStringLiteral("bad.json"));
    writeAll(path, bytes);
    ui::ScenarioDocument doc;
    doc.openExample(QStringLiteral("4.2"));
    const model::Scenario before = doc.scenario();
    QString error;
    QVERIFY(!doc.open(path, &error));
    QVERIFY2(error.contains(mustSay), qPrintable(error));
    QVERIFY(doc.scenario() == before);
    // Missing and folder paths too.
    QVERIFY(!doc.open(m_dir.filePath(QStringLiteral("missing.json")), &error));
    QVERIFY(error.contains(QStringLiteral("no such file")));
    QVERIFY(!doc.open(m_dir.path(), &error));
    QVERIFY(error.contains(QStringLiteral("folder")));
    QVERIFY(doc.scenario() == before);
}

void TestFileSafety::unknownKeysWarn()
{
    const auto r = ui::ScenarioFile::parse(
        R"({"payload_mass": 1, "colour": "red", "stages": [{"stage_mass": 10, "structural_ratio": 0.1, "isp": 2000, "fins": 4}]})");
    QVERIFY(r.scenario);
    QCOMPARE(r.warnings.size(), 2);
    QVERIFY(r.warnings[0].contains(QStringLiteral("colour")) ||
            r.warnings[1].contains(QStringLiteral("colour")));
    QVERIFY(r.warnings.join(u' ').contains(QStringLiteral("stages[0].fins")));
}

void TestFileSafety::unsavedChangesAskedOnNew()
{
    ui::MainWindow w;
    w.show();
    w.openExample(QStringLiteral("4.1"));
    model::Scenario edited = w.document()->scenario();
    edited.payloadMass = 150;
    w.document()->setScenario(edited, QStringLiteral("edit"));
    QVERIFY(w.document()->isDirty());
    bool asked = false;
    answerNextMessageBox(QMessageBox::Cancel, &asked);
    w.action("new")->trigger();
    QVERIFY(asked);
    QCOMPARE(w.document()->scenario().payloadMass, 150.0); // cancelled: nothing lost
    asked = false;
    answerNextMessageBox(QMessageBox::Discard, &asked);
    w.action("new")->trigger();
    QVERIFY(asked);
    QVERIFY(!w.document()->isDirty());
    QVERIFY(w.document()->scenario() == ui::ScenarioDocument::defaultScenario());
}

void TestFileSafety::unsavedChangesAskedOnQuit()
{
    ui::MainWindow w;
    w.show();
    const model::Scenario edited = leaveUnsavedChange(w);
    bool asked = false;
    answerNextMessageBox(QMessageBox::Cancel, &asked);
    w.action("quit")->trigger();
    QVERIFY(asked);
    QVERIFY(w.isVisible());
    answerNextMessageBox(QMessageBox::Discard, &asked);
    w.action("quit")->trigger();
    QVERIFY(!w.isVisible());
}

void TestFileSafety::unsavedChangesAskedOnExample()
{
    ui::MainWindow w;
    w.show();
    const model::Scenario edited = leaveUnsavedChange(w);
    bool asked = false;
    answerNextMessageBox(QMessageBox::Cancel, &asked);
    w.action("example42")->trigger();
    QVERIFY(asked);
    QVERIFY(w.document()->scenario() == edited);
}

QTEST_MAIN(TestFileSafety)
#include "tst_file_safety.moc"
