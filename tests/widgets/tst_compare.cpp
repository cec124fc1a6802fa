// Pinned runs in the window, used as a person would: Pin (its key) keeps the solution, an edit leaves it
// drawn beside the new one on the charts, the Compare tab lists it with its differences, and a rename, a
// box unticked, Make Current and Remove act on it; the runs survive a language switch and undo, are saved
// and opened again, and copy as a table.
#include "window_test_support.hpp"

#include <ascent/charts/solution_chart.hpp>
#include <ascent/charts/sweep_chart.hpp>
#include <ascent/document/language.hpp>
#include <ascent/document/number_format.hpp>
#include <ascent/document/scenario_document.hpp>
#include <ascent/widgets/compare_view.hpp>
#include <ascent/widgets/main_window.hpp>
#include <ascent/widgets/scenario_editor.hpp>
#include <ascent/widgets/sweep_view.hpp>

#include <ascent/model/textbook.hpp>

#include <QAction>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QGuiApplication>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMimeData>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

#include <algorithm>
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
    void sweepFollowsTheScenario();
    void sweepMarksTheVariantsWithoutASolution();
    void sweepDrawsItsVariantsOnTheCharts();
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
    w.tabs()->setCurrentWidget(w.compareTabs());
    w.compareTabs()->setCurrentWidget(view);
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
    QCOMPARE(cell(*view, QStringLiteral("maximum dynamic pressure q_max [kPa]"), 1),
             QStringLiteral("—")); // no air
    QVERIFY(!cell(*view, QStringLiteral("burnout velocity V_f (4.100; with drag 4.70) [m/s]"), 0)
                 .startsWith(QStringLiteral("<no row")));
    // Altitudes in km, as the charts give them.
    QCOMPARE(cell(*view, QStringLiteral("apogee h_max [km]"), 0),
             ui::formatNumber(*edited.apogeeAltitude / 1000.0, 2));
    // Pressures in kPa, as the q chart's labels give them (the CSV keeps pascals).
    w.editor()->atmosphereBox()->setCurrentIndex(int(model::AtmosphereModel::Us1976));
    const model::Solution inAir = w.document()->solution();
    QVERIFY(inAir.numerical && inAir.numerical->maxDynamicPressure.value > 0.0);
    QCOMPARE(cell(*view, QStringLiteral("maximum dynamic pressure q_max [kPa]"), 0),
             ui::formatNumber(inAir.numerical->maxDynamicPressure.value / 1000.0, 2));
    w.document()->undoStack()->undo();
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
    w.tabs()->setCurrentWidget(w.compareTabs());
    w.compareTabs()->setCurrentWidget(view);
    QListWidget* list = view->runList();
    QCOMPARE(list->count(), 2);
    // Renamed in the list, as a double-click and typing do: the charts' legends take the name.
    list->item(0)->setText(QStringLiteral("book's payload"));
    QCOMPARE(w.document()->pinnedRuns().front().input.name, QStringLiteral("book's payload"));
    ui::SolutionChart* v = test::showChart(w, ui::ChartKind::VelocityAltitude);
    QCOMPARE(v->overlays().front().name, QStringLiteral("book's payload"));
    // Its box unticked: not drawn, still listed.
    w.tabs()->setCurrentWidget(w.compareTabs());
    w.compareTabs()->setCurrentWidget(view);
    list->item(0)->setCheckState(Qt::Unchecked);
    QVERIFY(!w.document()->pinnedRuns().front().input.visible);
    test::showChart(w, ui::ChartKind::VelocityAltitude);
    QCOMPARE(v->overlays().size(), std::size_t(1));
    QCOMPARE(v->overlays().front().name, QStringLiteral("Run 2"));
    // Made current: the book's payload again, one undo step; it stays pinned.
    w.tabs()->setCurrentWidget(w.compareTabs());
    w.compareTabs()->setCurrentWidget(view);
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
    w.tabs()->setCurrentWidget(w.compareTabs());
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

namespace {
ui::SweepView& showSweep(ui::MainWindow& w)
{
    w.tabs()->setCurrentWidget(w.compareTabs());
    w.compareTabs()->setCurrentWidget(w.sweepView());
    return *w.sweepView();
}
} // namespace

// The Sweep page proposes the payload from half to one and a half times its value; each variant is the
// scenario solved with that payload (checked against solves of its own); an edit of the scenario sweeps
// again, its value marked.
void TestCompare::sweepFollowsTheScenario()
{
    ui::MainWindow& w = *m_window;
    ui::SweepView& sweep = showSweep(w);
    QCOMPARE(sweep.fieldBox()->currentData().toString(), QStringLiteral("payload_mass"));
    QCOMPARE(sweep.fieldBox()->currentText(), QStringLiteral("payload mass m_PL [kg]"));
    QCOMPARE(sweep.fromEdit()->text(), QStringLiteral("100"));
    QCOMPARE(sweep.toEdit()->text(), QStringLiteral("300"));
    sweep.countBox()->setValue(5);
    const ui::SweepResult& r = sweep.result();
    QCOMPARE(r.variants.size(), std::size_t(5));
    for (const ui::SweepVariant& v : r.variants) {
        model::Scenario single = model::textbookExample("4.2")->scenario;
        single.payloadMass = v.value;
        QVERIFY(v.solution);
        // The numbers of a solve of its own; the curves drawn with fewer samples (200 of 1000).
        const model::Solution own = model::solve(single);
        QCOMPARE(v.solution->idealVelocity, own.idealVelocity);
        QCOMPARE(v.solution->burnoutVelocity, own.burnoutVelocity);
        QCOMPARE(v.solution->burnoutAltitude, own.burnoutAltitude);
        QCOMPARE(v.solution->apogeeAltitude, own.apogeeAltitude);
        QCOMPARE(v.solution->apogeeTime, own.apogeeTime);
        QCOMPARE(v.solution->losses, own.losses);
        QVERIFY(v.solution->curves.time.size() < own.curves.time.size() / 4);
    }
    QCOMPARE(ui::sampledPoints(sweep.chart()->idealVelocity()).size(), 5);
    QCOMPARE(ui::sampledPoints(sweep.chart()->currentValue()).front().x(), 200.0);
    typeInto(w.editor()->fieldEdit(QStringLiteral("payload_mass")), QStringLiteral("250"));
    QCOMPARE(ui::sampledPoints(sweep.chart()->currentValue()).front().x(), 250.0);
    QCOMPARE(sweep.result().variants.front().solution->launchMass, 10050.0 - 150.0); // the others as edited
    // A range that is not one says so, and draws nothing.
    typeInto(sweep.fromEdit(), QStringLiteral("abc"));
    QVERIFY(sweep.result().variants.empty());
    QVERIFY(sweep.findChild<QLabel*>(QString(), Qt::FindDirectChildrenOnly) != nullptr);
    bool said = false;
    for (const QLabel* l : sweep.findChildren<QLabel*>())
        said |= l->text() == QStringLiteral("“From” must be a number.");
    QVERIFY(said);
    // In Czech, the field in Czech.
    ui::Language::apply(QStringLiteral("cs"));
    QCoreApplication::processEvents();
    QCOMPARE(sweep.fieldBox()->currentText(), QStringLiteral("hmotnost užitečného zatížení m_PL [kg]"));
}

// A thrust too small to lift off: those variants have no solution, are marked at their value on the
// results chart, and the page says how many and why; the others are solved.
void TestCompare::sweepMarksTheVariantsWithoutASolution()
{
    ui::SweepView& sweep = showSweep(*m_window);
    sweep.fieldBox()->setCurrentIndex(sweep.fieldBox()->findData(QStringLiteral("stages[0].thrust")));
    QVERIFY(sweep.fieldBox()->currentText().startsWith(QStringLiteral("stage 1: thrust")));
    typeInto(sweep.fromEdit(), QStringLiteral("20000"));
    typeInto(sweep.toEdit(), QStringLiteral("600000"));
    sweep.countBox()->setValue(20);
    const auto& variants = sweep.result().variants;
    const auto invalid =
        std::count_if(variants.begin(), variants.end(), [](const auto& v) { return !v.solution; });
    QVERIFY(invalid > 0 && invalid < 20);
    QCOMPARE(ui::sampledPoints(sweep.chart()->invalid()).size(), invalid);
    for (const auto& v : variants)
        QCOMPARE(!v.solution, v.value < 10000.0 * 9.80665); // no lift-off below the weight of 10 t
    bool said = false;
    for (const QLabel* l : sweep.findChildren<QLabel*>())
        said |= l->text().startsWith(QStringLiteral("%1 of 20 variants have no solution").arg(invalid));
    QVERIFY(said);
}

// Ticked, every variant with a solution is drawn on the charts, named by the colour bar below the legend;
// unticked, none; the pinned runs stay.
void TestCompare::sweepDrawsItsVariantsOnTheCharts()
{
    ui::MainWindow& w = *m_window;
    w.action("pin")->trigger();
    ui::SweepView& sweep = showSweep(w);
    sweep.countBox()->setValue(4);
    QTest::mouseClick(sweep.onChartsBox(), Qt::LeftButton, {}, QPoint(4, sweep.onChartsBox()->height() / 2));
    QVERIFY(sweep.onChartsBox()->isChecked());
    ui::SolutionChart* v = test::showChart(w, ui::ChartKind::VelocityAltitude);
    QCOMPARE(v->overlays().size(), std::size_t(5)); // the pinned run and four variants
    QCOMPARE(v->overlays()[1].name, QStringLiteral("m_PL = 100"));
    QCOMPARE(v->overlays()[4].name, QStringLiteral("m_PL = 300"));
    QVERIFY(v->overlays()[0].inLegend && !v->overlays()[1].inLegend && !v->overlays()[4].inLegend);
    QVERIFY(v->colourBar()); // names the variants instead
    QVERIFY(v->overlays()[1].scale == (ui::ColourScale{QStringLiteral("m_PL"), 100.0, 300.0}));
    QCOMPARE(v->overlays()[1].colour, ui::sweepColour(0.0));
    QCOMPARE(v->overlays()[4].colour, ui::sweepColour(1.0));
    QCOMPARE(v->overlaySeries().size(), std::size_t(10)); // V and h of each
    // The sweep follows an edit on the charts too (the page hidden).
    typeInto(w.editor()->fieldEdit(QStringLiteral("g0")), QStringLiteral("9"));
    QCOMPARE(v->overlays()[1].name, QStringLiteral("m_PL = 100")); // the range as it was chosen
    QCOMPARE(v->overlays()[1].solution->g0, 9.0);
    QCOMPARE(v->overlays()[0].solution->g0, 9.80665); // the pinned run as it was pinned
    // Five values from 100 to 300 kg: the one at the scenario's 200 kg is the scenario, not drawn again.
    showSweep(w);
    typeInto(w.editor()->fieldEdit(QStringLiteral("g0")), QStringLiteral("9.80665"));
    sweep.countBox()->setValue(5);
    QCOMPARE(sweep.result().variants.size(), std::size_t(5));
    QCOMPARE(sweep.overlays().size(), std::size_t(4));
    for (const ui::OverlayRun& run : sweep.overlays())
        QVERIFY(run.name != QStringLiteral("m_PL = 200"));
    sweep.onChartsBox()->click();
    test::showChart(w, ui::ChartKind::VelocityAltitude);
    QCOMPARE(v->overlays().size(), std::size_t(1));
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
