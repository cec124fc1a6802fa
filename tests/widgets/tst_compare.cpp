// Pinned runs in the window, used as a person would: Pin (its key) keeps the solution, an edit leaves it
// drawn beside the new one on the charts, the Compare tab lists it with its differences, and a rename, a
// box unticked, Make Current and Remove act on it; the runs survive a language switch and undo, are saved
// and opened again, and copy as a table.
#include "window_test_support.hpp"

#include <ascent/charts/solution_chart.hpp>
#include <ascent/document/language.hpp>
#include <ascent/document/number_format.hpp>
#include <ascent/document/scenario_document.hpp>
#include <ascent/widgets/compare_view.hpp>
#include <ascent/widgets/main_window.hpp>
#include <ascent/widgets/scenario_editor.hpp>

#include <ascent/model/textbook.hpp>

#include <QAction>
#include <QClipboard>
#include <QGuiApplication>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

#include <map>
#include <memory>

using namespace ascent;
using ascent::test::typeInto;

namespace {

/// The text of the Compare table's cell in the quantity's row ("ideal velocity …") and the run's column.
QString cell(const ui::CompareView& view, const QString& quantity, int run)
{
    const QTableWidget* table = view.table();
    for (int r = 0; r < table->rowCount(); ++r)
        if (table->item(r, 0) && table->item(r, 0)->text().startsWith(quantity))
            return table->item(r, run + 1) ? table->item(r, run + 1)->text() : QString();
    return QStringLiteral("<no row %1>").arg(quantity);
}

QPushButton* button(const ui::CompareView& view, const char* name)
{
    return view.findChild<QPushButton*>(QString::fromLatin1(name));
}

} // namespace

class TestCompare : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { ascent::test::isolateSettings("tst_compare"); }
    void init()
    {
        m_window = ascent::test::openWindowOnExample41();
        QVERIFY(m_window->isVisible());
        m_window->action("example42")->trigger();
    }
    void cleanup()
    {
        m_window.reset();
        ui::Language::apply(QStringLiteral("en"));
    }
    void pinThenEditDrawsBoth();
    void compareTabListsTheDifferences();
    void runsAreRenamedHiddenMadeCurrentAndRemoved();
    void runsSurviveLanguageUndoAndTheFile();
    void everyShortcutIsItsOwn();

private:
    std::unique_ptr<ui::MainWindow> m_window;
};

// Ctrl+Shift+P pins Example 4.2; a payload typed in draws 4.2 beside the edit, dashed, on V(t): the run's
// velocity is 4.2's, not the edit's.
void TestCompare::pinThenEditDrawsBoth()
{
    ui::MainWindow& w = *m_window;
    QVERIFY(w.findChild<QToolBar*>()->actions().contains(w.action("pin")));
    QTest::keySequence(&w, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P));
    QCOMPARE(w.document()->pinnedRuns().size(), std::size_t(1));
    typeInto(w.editor()->fieldEdit(QStringLiteral("payload_mass")), QStringLiteral("400"));
    QCOMPARE(w.document()->scenario().payloadMass, 400.0);
    ui::SolutionChart* v = test::showChart(w, ui::ChartKind::VelocityAltitude);
    QCOMPARE(v->overlaySeries().size(), std::size_t(2)); // V and h of the run
    const model::Solution pinned = model::solve(model::textbookExample("4.2")->scenario);
    QCOMPARE(ui::sampledPoints(v->overlaySeries()[0]).back(),
             QPointF(pinned.curves.time.back(), pinned.curves.velocity.back()));
    // Another tab drawn when it is shown, with the run too.
    ui::SolutionChart* staging = test::showChart(w, ui::ChartKind::Staging);
    QVERIFY(!staging->overlaySeries().empty());
    QCOMPARE(staging->overlays().front().name, QStringLiteral("Run 1"));
}

// The Compare tab: a column for the current scenario, one for each run with the difference to the current
// one in brackets; the table copies as tab-separated text.
void TestCompare::compareTabListsTheDifferences()
{
    ui::MainWindow& w = *m_window;
    ui::CompareView* view = w.compareView();
    w.tabs()->setCurrentWidget(view);
    QVERIFY(view->table()->isVisible());
    QVERIFY(view->findChild<QLabel*>()->isVisible()); // the hint, while nothing is pinned
    w.action("pin")->trigger();
    typeInto(w.editor()->fieldEdit(QStringLiteral("payload_mass")), QStringLiteral("300"));
    const model::Solution edited = w.document()->solution();
    const model::Solution pinned = model::solve(model::textbookExample("4.2")->scenario);
    QCOMPARE(cell(*view, QStringLiteral("ideal velocity"), 0), ui::formatNumber(edited.idealVelocity, 1));
    const double difference = pinned.idealVelocity - edited.idealVelocity;
    QVERIFY(difference > 0.0); // a lighter payload goes faster
    QCOMPARE(cell(*view, QStringLiteral("ideal velocity"), 1), ui::formatNumber(pinned.idealVelocity, 1) +
                                                                   QStringLiteral("\n(+") +
                                                                   ui::formatNumber(difference, 1) + u')');
    QCOMPARE(cell(*view, QStringLiteral("launch mass"), 1), QStringLiteral("10,000.0\n(−100.0)"));
    QCOMPARE(cell(*view, QStringLiteral("maximum dynamic pressure"), 1), QStringLiteral("—")); // no air
    QCOMPARE(view->table()->horizontalHeaderItem(2)->text(), QStringLiteral("Run 1"));
    w.action("copy")->trigger();
    const QString copied = QGuiApplication::clipboard()->mimeData()->text();
    const QStringList lines = copied.split(u'\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 3); // the header, the current scenario, the run
    QVERIFY(lines[0].startsWith(QStringLiteral("run\t")));
    QVERIFY2(lines[2].startsWith(QStringLiteral("Run 1\tclosed form\t10000\t-100\t")), qPrintable(lines[2]));
    QVERIFY(!copied.contains(u'E')); // a difference that is nothing is 0, not 9.1E-13
}

void TestCompare::runsAreRenamedHiddenMadeCurrentAndRemoved()
{
    ui::MainWindow& w = *m_window;
    ui::CompareView* view = w.compareView();
    w.action("pin")->trigger();
    typeInto(w.editor()->fieldEdit(QStringLiteral("payload_mass")), QStringLiteral("300"));
    w.action("pin")->trigger();
    w.tabs()->setCurrentWidget(view);
    QListWidget* list = view->runList();
    QCOMPARE(list->count(), 2);
    // Renamed in the list, as a double-click and typing do: the charts' legends take the name.
    list->item(0)->setText(QStringLiteral("book's payload"));
    QCOMPARE(w.document()->pinnedRuns().front().input.name, QStringLiteral("book's payload"));
    ui::SolutionChart* v = test::showChart(w, ui::ChartKind::VelocityAltitude);
    QCOMPARE(v->overlays().front().name, QStringLiteral("book's payload"));
    // Its box unticked: not drawn, still listed.
    w.tabs()->setCurrentWidget(view);
    list->item(0)->setCheckState(Qt::Unchecked);
    QVERIFY(!w.document()->pinnedRuns().front().input.visible);
    test::showChart(w, ui::ChartKind::VelocityAltitude);
    QCOMPARE(v->overlays().size(), std::size_t(1));
    QCOMPARE(v->overlays().front().name, QStringLiteral("Run 2"));
    // Made current: the book's payload again, one undo step; it stays pinned.
    w.tabs()->setCurrentWidget(view);
    list->setCurrentRow(0);
    QTest::mouseClick(button(*view, "restoreRun"), Qt::LeftButton);
    QCOMPARE(w.document()->scenario(), model::textbookExample("4.2")->scenario);
    QCOMPARE(list->count(), 2);
    w.action("undo")->trigger();
    QCOMPARE(w.document()->scenario().payloadMass, 300.0);
    // Removed: the other stays, in its own style.
    QTest::mouseClick(button(*view, "removeRun"), Qt::LeftButton);
    QCOMPARE(list->count(), 1);
    QCOMPARE(w.document()->pinnedRuns().front().input.name, QStringLiteral("Run 2"));
    QCOMPARE(w.document()->pinnedRuns().front().style, 1);
    QTest::mouseClick(button(*view, "removeAllRuns"), Qt::LeftButton);
    QVERIFY(w.document()->pinnedRuns().empty());
    QVERIFY(!button(*view, "removeAllRuns")->isEnabled());
}

void TestCompare::runsSurviveLanguageUndoAndTheFile()
{
    ui::MainWindow& w = *m_window;
    w.action("pin")->trigger();
    typeInto(w.editor()->fieldEdit(QStringLiteral("payload_mass")), QStringLiteral("300"));
    w.action("undo")->trigger();
    QCOMPARE(w.document()->pinnedRuns().size(), std::size_t(1));
    QVERIFY(w.isWindowModified()); // a pinned run is a change to save
    w.action("languageCs")->trigger();
    QCoreApplication::processEvents();
    w.tabs()->setCurrentWidget(w.compareView());
    QCOMPARE(w.compareView()->table()->horizontalHeaderItem(1)->text(), QStringLiteral("aktuální scénář"));
    QCOMPARE(w.compareView()->runList()->item(0)->text(), QStringLiteral("Run 1")); // a name stays as given
    QCOMPARE(cell(*w.compareView(), QStringLiteral("ideální rychlost"), 0), ui::formatNumber(5937.16, 1));
    QVERIFY(ui::formatNumber(5937.16, 1).contains(u','));
    w.action("languageEn")->trigger();
    const QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("pinned.ascent.json"));
    QVERIFY(w.document()->saveAs(path));
    QVERIFY(!w.isWindowModified());
    w.action("new")->trigger();
    QVERIFY(w.document()->pinnedRuns().empty());
    QVERIFY(w.openFile(path));
    QCOMPARE(w.compareView()->runList()->count(), 1);
    QCOMPARE(test::velocityChart(w)->overlays().size(), std::size_t(1));
    QVERIFY(!w.isWindowModified());
}

// No two actions answer the same key (Export All and Show the Editor once shared Ctrl+Shift+E, and then
// neither answered).
void TestCompare::everyShortcutIsItsOwn()
{
    std::map<QString, QString> seen;
    for (const QAction* a : m_window->findChildren<QAction*>())
        for (const QKeySequence& key : a->shortcuts()) {
            const QString text = key.toString();
            QVERIFY2(!seen.count(text), qPrintable(text + QStringLiteral(": ") + seen[text] +
                                                   QStringLiteral(" and ") + a->objectName()));
            seen[text] = a->objectName();
        }
    QVERIFY(seen.count(QStringLiteral("Ctrl+Shift+P")));
}

QTEST_MAIN(TestCompare)
#include "tst_compare.moc"
