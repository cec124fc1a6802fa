// The window around the document, used as a person would: the title bar names the document, the Examples
// menu lists every shipped example in the chosen language, Ctrl+Y redoes, and the last stage cannot be
// removed.
#include "window_test_support.hpp"

#include <ascent/charts/solution_chart.hpp>
#include <ascent/document/language.hpp>
#include <ascent/document/report.hpp>
#include <ascent/document/scenario_document.hpp>
#include <ascent/document/scenario_file.hpp>
#include <ascent/widgets/main_window.hpp>
#include <ascent/widgets/scenario_editor.hpp>
#include <ascent/widgets/worked_solution_view.hpp>

#include <QAction>
#include <QChart>
#include <QClipboard>
#include <QFile>
#include <QGuiApplication>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QStatusBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <QXYSeries>

#include <memory>

using namespace ascent;
using ascent::test::typeInto;

namespace {
QMenu* examplesMenu(ui::MainWindow& w)
{
    for (QAction* a : w.menuBar()->actions())
        if (a->menu() && a->menu()->actions().contains(w.action("example41")))
            return a->menu();
    return nullptr;
}

QPushButton* removeButton(ui::MainWindow& w)
{
    for (QPushButton* b : w.editor()->findChildren<QPushButton*>())
        if (b->text().remove(u'&') == QStringLiteral("Remove stage"))
            return b;
    return nullptr;
}
} // namespace

class TestWindowDocument : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void init();
    void cleanup();
    void titleNamesTheDocument();
    void examplesMenuListsEveryShippedExample();
    void shippedExampleOpensUntitled();
    void redoAnswersCtrlY();
    void saveAsKeepsTheExamplesTitles();
    void saveWarnsOfFieldsThatAreNotNumbers();
    void tabsWithNothingToShowAreDisabled();
    void anInvalidFileShowsNoOtherRocket();
    void placeholdersFitTheirCells();
    void copyPutsTheChartOrTheSolutionOnTheClipboard();
    void presentationShowsTheChartsAlone();
    void lastStageStays();

private:
    std::unique_ptr<ui::MainWindow> m_window;
};

void TestWindowDocument::initTestCase()
{
    ascent::test::isolateSettings("tst_window_document");
}

void TestWindowDocument::init()
{
    m_window = ascent::test::openWindowOnExample41();
    QVERIFY(m_window->isVisible());
}

void TestWindowDocument::cleanup()
{
    m_window.reset();
    ui::Language::apply(QStringLiteral("en"));
}

void TestWindowDocument::titleNamesTheDocument()
{
    ui::MainWindow& w = *m_window;
    QCOMPARE(w.windowTitle(),
             QStringLiteral("Example 4.1: single-stage sounding rocket, vertical ascent[*]"));
    QVERIFY(!w.isWindowModified());
    // Another example: its own name, not the last one's.
    w.action("example42")->trigger();
    QCOMPARE(w.windowTitle(), QStringLiteral("Example 4.2: two-stage sounding rocket, vertical ascent[*]"));
    // Edited, it keeps its name and is marked modified.
    typeInto(w.editor()->fieldEdit(QStringLiteral("payload_mass")), QStringLiteral("250"));
    QVERIFY(w.windowTitle().startsWith(QStringLiteral("Example 4.2:")));
    QVERIFY(w.isWindowModified());
    // In Czech, in Czech.
    ui::Language::apply(QStringLiteral("cs"));
    QCoreApplication::processEvents(); // the language change reaches the window
    QVERIFY2(w.windowTitle().startsWith(QStringLiteral("Příklad 4.2")), qPrintable(w.windowTitle()));
    ui::Language::apply(QStringLiteral("en"));
    // Saved, it is named by its file; new, it is untitled.
    const QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("my-rocket.ascent.json"));
    QVERIFY(w.document()->saveAs(path));
    QCOMPARE(w.windowTitle(), QStringLiteral("my-rocket.ascent.json[*]"));
    QVERIFY(!w.isWindowModified());
    w.action("new")->trigger();
    QCOMPARE(w.windowTitle(), QStringLiteral("Untitled[*]"));
    QVERIFY(w.openFile(path));
    QCOMPARE(w.windowTitle(), QStringLiteral("my-rocket.ascent.json[*]"));
}

void TestWindowDocument::examplesMenuListsEveryShippedExample()
{
    QMenu* menu = examplesMenu(*m_window);
    QVERIFY(menu);
    const QStringList shipped = ui::MainWindow::shippedExamples();
    QStringList names;
    for (const QString& path : shipped)
        names << QFileInfo(path).baseName();
    QCOMPARE(names, (QStringList{"gravity-turn", "lifting-ascent", "saturn-v", "sounding-rocket-coast",
                                 "sounding-rocket-drag", "v2-vertical", "vanguard"}));
    for (const char* language : {"en", "cs"}) {
        ui::Language::apply(QString::fromLatin1(language));
        QCoreApplication::processEvents();
        QStringList texts;
        for (QAction* a : menu->actions())
            if (!a->isSeparator())
                texts << a->text();
        QCOMPARE(texts.size(), 3 + shipped.size());
        for (const QString& path : shipped) {
            QAction* a =
                m_window->findChild<QAction*>(QStringLiteral("shipped:") + QFileInfo(path).baseName());
            QVERIFY(a && menu->actions().contains(a));
            const ui::ScenarioReadResult read = ui::ScenarioFile::read(path);
            QVERIFY(read.scenario);
            // The title in this language: its first sentence shown, the whole as the tooltip.
            QCOMPARE(a->toolTip(), ui::Report::scenarioTitle(*read.scenario));
            QVERIFY(!a->text().isEmpty() && a->text().size() <= 80);
            QVERIFY2(a->toolTip().startsWith(a->text().chopped(a->text().endsWith(u'…') ? 1 : 0)),
                     qPrintable(a->text()));
        }
        if (QString::fromLatin1(language) == u"cs")
            QVERIFY(
                texts.contains(QStringLiteral("Dvoustupňová raketa z příkladu 4.2 v gravitačním obratu")));
        else
            QVERIFY(texts.contains(
                QStringLiteral("Saturn V (Apollo 11, 1969) as a vertical ascent without air")));
    }
}

// A shipped example opens as a new document: its scenario, no file (Save asks for one, it never writes
// into the program's examples), named by its title.
void TestWindowDocument::shippedExampleOpensUntitled()
{
    const QString path = QStringLiteral(":/examples/gravity-turn.ascent.json");
    m_window->findChild<QAction*>(QStringLiteral("shipped:gravity-turn"))->trigger();
    const ui::ScenarioReadResult read = ui::ScenarioFile::read(path);
    QVERIFY(read.scenario);
    QVERIFY(m_window->document()->scenario() == *read.scenario);
    QVERIFY(m_window->document()->filePath().isEmpty());
    QVERIFY(!m_window->isWindowModified());
    QCOMPARE(m_window->windowTitle(), QStringLiteral("Two-stage rocket of Example 4.2 in a gravity turn[*]"));
    QVERIFY(m_window->document()->solution().ok());
}

void TestWindowDocument::redoAnswersCtrlY()
{
    QAction* redo = m_window->action("redo");
    QVERIFY(redo->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_Y)));
    QVERIFY(redo->shortcuts().contains(QKeySequence(QKeySequence::Redo)));
    QLineEdit* payload = m_window->editor()->fieldEdit(QStringLiteral("payload_mass"));
    typeInto(payload, QStringLiteral("250"));
    QCOMPARE(m_window->document()->scenario().payloadMass, 250.0);
    m_window->action("undo")->trigger();
    QCOMPARE(m_window->document()->scenario().payloadMass, 100.0);
    m_window->activateWindow();
    if (!QTest::qWaitForWindowActive(m_window.get()))
        QSKIP("the platform gives the window no focus for its shortcuts");
    QTest::keyClick(m_window.get(), Qt::Key_Y, Qt::ControlModifier);
    QCOMPARE(m_window->document()->scenario().payloadMass, 250.0);
}

void TestWindowDocument::lastStageStays()
{
    QPushButton* remove = removeButton(*m_window);
    QVERIFY(remove);
    QCOMPARE(m_window->document()->scenario().stages.size(), std::size_t(1));
    QVERIFY(!remove->isEnabled());
    QTest::mouseClick(remove, Qt::LeftButton);
    QCOMPARE(m_window->document()->scenario().stages.size(), std::size_t(1));
    QVERIFY(m_window->document()->solution().ok());
    // Two stages: one goes, then the button is off again.
    m_window->action("example42")->trigger();
    QVERIFY(remove->isEnabled());
    QTest::mouseClick(remove, Qt::LeftButton);
    QCOMPARE(m_window->document()->scenario().stages.size(), std::size_t(1));
    QVERIFY(!remove->isEnabled());
    QVERIFY(m_window->document()->solution().ok());
}

// A field whose text is not a number keeps its last number in the document: Save says so, naming the field
// and what it shows, and writes nothing unless told to save anyway.
void TestWindowDocument::saveWarnsOfFieldsThatAreNotNumbers()
{
    ui::MainWindow& w = *m_window;
    const QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("rocket.ascent.json"));
    QVERIFY(w.document()->saveAs(path));
    const double payload = w.document()->scenario().payloadMass;
    QVERIFY(payload != 250.0);
    typeInto(w.editor()->fieldEdit(QStringLiteral("payload_mass")), QStringLiteral("250"));
    typeInto(w.editor()->fieldEdit(QStringLiteral("g0")), QStringLiteral("9,8.1"));
    QCOMPARE(w.document()->scenario().payloadMass, 250.0);
    QString asked;
    const auto answer = [&asked](QMessageBox::StandardButton button) {
        QTimer::singleShot(0, [&asked, button] {
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            if (!box)
                return;
            asked = box->text() + u'\n' + box->informativeText();
            box->button(button)->click();
        });
    };
    answer(QMessageBox::Cancel);
    w.action("save")->trigger();
    QVERIFY2(asked.contains(QStringLiteral("9,8.1")), qPrintable(asked));
    QVERIFY2(asked.contains(QStringLiteral("g_0")), qPrintable(asked));
    QVERIFY(w.document()->isDirty()); // nothing written
    QCOMPARE(ui::ScenarioFile::read(path).scenario->payloadMass, payload);
    asked.clear();
    answer(QMessageBox::Save);
    w.action("save")->trigger();
    QVERIFY(!w.document()->isDirty());
    QVERIFY(!asked.isEmpty());
    const ui::ScenarioReadResult saved = ui::ScenarioFile::read(path);
    QVERIFY(saved.scenario);
    QCOMPARE(saved.scenario->payloadMass, 250.0);
    QCOMPARE(saved.scenario->g0, w.document()->scenario().g0); // the last number, as the box said
    QVERIFY(w.editor()->fieldEdit(QStringLiteral("g0"))->text() == QStringLiteral("9,8.1")); // still shown
    // With every field a number, Save asks nothing.
    typeInto(w.editor()->fieldEdit(QStringLiteral("g0")), QStringLiteral("9.81"));
    asked.clear();
    answer(QMessageBox::Cancel);
    w.action("save")->trigger();
    QVERIFY(asked.isEmpty());
    QVERIFY(!w.document()->isDirty());
    QCoreApplication::processEvents(); // the single shot, which finds no box
}

// Save As proposes a name made from the title, and a book example saved keeps what its shipped file has:
// the whole title and the Czech one.
void TestWindowDocument::saveAsKeepsTheExamplesTitles()
{
    QCOMPARE(ui::MainWindow::suggestedFileName(QStringLiteral("Example 4.2: two-stage sounding rocket")),
             QStringLiteral("example-4.2-two-stage-sounding-rocket.ascent.json"));
    QCOMPARE(ui::MainWindow::suggestedFileName(QStringLiteral("Příklad 4.2: dvoustupňová sondážní raketa")),
             QStringLiteral("priklad-4.2-dvoustupnova-sondazni-raketa.ascent.json"));
    QCOMPARE(ui::MainWindow::suggestedFileName(QStringLiteral("  ")), QStringLiteral("scenario.ascent.json"));
    m_window->action("example42")->trigger();
    const QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("saved.ascent.json"));
    QVERIFY(m_window->document()->saveAs(path));
    const ui::ScenarioReadResult saved = ui::ScenarioFile::read(path);
    const ui::ScenarioReadResult shipped =
        ui::ScenarioFile::read(QStringLiteral(":/examples/example-4.2.ascent.json"));
    QVERIFY(saved.scenario && shipped.scenario);
    QCOMPARE(saved.scenario->title, shipped.scenario->title);
    QVERIFY(saved.scenario->titles == shipped.scenario->titles);
    QVERIFY(*saved.scenario == *shipped.scenario);
}

// A chart tab with nothing to show for the scenario is disabled, its reason as the tab's tooltip; the
// polar's tab never is (it shows a demonstration polar). After an edit that gives it something, it is
// enabled again.
void TestWindowDocument::tabsWithNothingToShowAreDisabled()
{
    ui::MainWindow& w = *m_window;
    const auto tabOf = [&w](ui::ChartKind kind) {
        for (ui::SolutionChart* c : w.charts())
            if (c->kind() == kind)
                return w.tabs()->indexOf(c);
        return -1;
    };
    const int staging = tabOf(ui::ChartKind::Staging), velocity = tabOf(ui::ChartKind::VelocityAltitude),
              polar = tabOf(ui::ChartKind::Aerodynamics);
    QVERIFY(staging >= 0 && velocity >= 0 && polar >= 0);
    QVERIFY(!w.tabs()->isTabEnabled(staging)); // Example 4.1: one stage
    QCOMPARE(w.tabs()->tabToolTip(staging), QStringLiteral("Staging needs two stages or more."));
    QVERIFY(w.tabs()->isTabEnabled(velocity));
    QVERIFY(w.tabs()->isTabEnabled(polar));
    w.action("example42")->trigger();
    QVERIFY(w.tabs()->isTabEnabled(staging));
    QCOMPARE(w.tabs()->tabToolTip(staging), ui::chartTitle(ui::ChartKind::Staging));
    w.action("example43")->trigger(); // no mass flows: nothing over time
    QVERIFY(!w.tabs()->isTabEnabled(velocity));
    QVERIFY(w.tabs()->tabToolTip(velocity).contains(QStringLiteral("mass flow")));
    QVERIFY(w.tabs()->isTabEnabled(w.tabs()->currentIndex()));
    QVERIFY(w.tabs()->isTabEnabled(polar));
    // In Czech, in Czech.
    ui::Language::apply(QStringLiteral("cs"));
    QCoreApplication::processEvents();
    QVERIFY(!w.tabs()->tabToolTip(velocity).contains(QStringLiteral("mass flow")));
}

// A file with an error opened after Example 4.1: nothing of 4.1 is shown as if it were the file's (no last
// valid solution carried over, no derived launch mass of other masses), and the problem itself stands in the
// status bar in plain words.
void TestWindowDocument::anInvalidFileShowsNoOtherRocket()
{
    const QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bad.ascent.json"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(R"({"payload_mass": 200, "stages": [{"empty_mass": 500, "propellant_mass": 2000, "isp": 2500,
                   "mass_flow": 20}, {"stage_mass": 900, "structural_ratio": 1.2, "isp": 3000}]})");
    file.close();
    QVERIFY(m_window->openFile(path));
    QVERIFY(!m_window->document()->solution().ok());
    QVERIFY(!m_window->document()->hasValidSolution());
    QVERIFY(m_window->editor()->fieldEdit(QStringLiteral("launch_mass"))->text().isEmpty());
    const QString expected =
        QStringLiteral("Structural ratio ε of stage 2 must lie between 0 and 1; you entered 1.2");
    QVERIFY(m_window->editor()->messageText().contains(expected));
    bool inStatusBar = false;
    for (const QLabel* label : m_window->statusBar()->findChildren<QLabel*>())
        inStatusBar = inStatusBar || label->text() == expected;
    QVERIFY(inStatusBar);
    // No chart draws the numbers of Example 4.1, opened before: every tab shows nothing, faded.
    for (ui::SolutionChart* chart : m_window->charts()) {
        m_window->tabs()->setCurrentWidget(chart);
        QVERIFY(chart->isStale());
        for (QAbstractSeries* series : chart->chart()->series())
            if (auto* xy = qobject_cast<QXYSeries*>(series);
                xy && chart->kind() != ui::ChartKind::PayloadRatioMap &&
                chart->kind() != ui::ChartKind::Aerodynamics)
                QVERIFY2(xy->points().isEmpty(),
                         qPrintable(ui::chartFileName(chart->kind()) + u' ' + xy->name()));
    }
}

// At 1024×700, in both languages, every empty field of the editor shows its whole placeholder.
void TestWindowDocument::placeholdersFitTheirCells()
{
    m_window->resize(1024, 700);
    m_window->action("example43")->trigger(); // no mass flows: their cells are empty
    for (const char* language : {"en", "cs"}) {
        ui::Language::apply(QString::fromLatin1(language));
        QCoreApplication::processEvents();
        int checked = 0;
        for (QLineEdit* edit : m_window->editor()->findChildren<QLineEdit*>()) {
            if (!edit->isVisible() || !edit->text().isEmpty() || edit->placeholderText().isEmpty())
                continue;
            const int room = edit->width() - 10; // the frame and the text margins
            QVERIFY2(edit->fontMetrics().horizontalAdvance(edit->placeholderText()) <= room,
                     qPrintable(QStringLiteral("%1: '%2' in %3 px")
                                    .arg(edit->accessibleName(), edit->placeholderText())
                                    .arg(edit->width())));
            ++checked;
        }
        QVERIFY(checked >= 2); // the two stages' mass flows at least
    }
}

// Ctrl+C (Edit → Copy Chart) puts the chart on show as an image and its data as tab-separated text with a
// header onto the clipboard; on the Solution tab the worked solution as rich text, and the menu items are
// named for it.
void TestWindowDocument::copyPutsTheChartOrTheSolutionOnTheClipboard()
{
    ui::MainWindow& w = *m_window;
    QCOMPARE(w.action("copy")->shortcut(), QKeySequence(QKeySequence::Copy));
    QCOMPARE(w.action("copy")->text().remove(u'&'), QStringLiteral("Copy Chart"));
    w.action("copy")->trigger();
    const QMimeData* data = QGuiApplication::clipboard()->mimeData();
    QVERIFY(data && data->hasImage());
    QCOMPARE(qvariant_cast<QImage>(data->imageData()).size(), w.currentChart()->size());
    const QStringList lines = data->text().split(u'\n', Qt::SkipEmptyParts);
    QVERIFY(lines.size() > 100); // a header and the samples
    const QStringList header = lines.front().split(u'\t');
    QVERIFY(header.size() >= 2);
    QCOMPARE(lines.at(1).split(u'\t').size(), header.size());
    QCOMPARE(lines.at(1).split(u'\t').front().toDouble(), 0.0); // t = 0 first

    w.tabs()->setCurrentWidget(w.workedSolution());
    QCOMPARE(w.action("exportChart")->text().remove(u'&'), QStringLiteral("Export Worked Solution…"));
    QCOMPARE(w.action("copy")->text().remove(u'&'), QStringLiteral("Copy Worked Solution"));
    w.action("copy")->trigger();
    data = QGuiApplication::clipboard()->mimeData();
    QVERIFY(data && data->hasHtml());
    QVERIFY(data->text().contains(QStringLiteral("Textbook check")));
}

// View → Presentation (F11): full screen with the charts alone; Ctrl+Shift+E brings the editor back, Esc
// or F11 again leaves, with the editor as it was.
void TestWindowDocument::presentationShowsTheChartsAlone()
{
    ui::MainWindow& w = *m_window;
    QCOMPARE(w.action("presentation")->shortcut(), QKeySequence(Qt::Key_F11));
    w.action("presentation")->trigger();
    QVERIFY(w.windowState() & Qt::WindowFullScreen);
    QVERIFY(!w.editor()->isVisible());
    QVERIFY(w.currentChart()->isVisible());
    w.action("showEditor")->trigger(); // the key brings it back
    QVERIFY(w.editor()->isVisible());
    w.action("showEditor")->trigger();
    QVERIFY(!w.editor()->isVisible());
    QTest::keyClick(&w, Qt::Key_Escape);
    QVERIFY(!(w.windowState() & Qt::WindowFullScreen));
    QVERIFY(w.editor()->isVisible());
    QVERIFY(!w.action("presentation")->isChecked());
    QVERIFY(w.action("showEditor")->isChecked());
}

QTEST_MAIN(TestWindowDocument)
#include "tst_window_document.moc"
