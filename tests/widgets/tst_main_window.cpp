// The real window driven as a person would: menu actions, typing into fields, undo, language; checks what
// is drawn (series points, titles, messages).
#include "tolerance.hpp"
#include "window_test_support.hpp"

#include <ascent/charts/chart_export.hpp>
#include <ascent/charts/payload_ratio_map_chart.hpp>
#include <ascent/charts/staging_chart.hpp>
#include <ascent/charts/velocity_altitude_chart.hpp>
#include <ascent/document/language.hpp>
#include <ascent/document/scenario_document.hpp>
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>
#include <ascent/widgets/app_style.hpp>
#include <ascent/widgets/main_window.hpp>
#include <ascent/widgets/payload_ratio_family_dialog.hpp>
#include <ascent/widgets/scenario_editor.hpp>

#include <QAbstractAxis>
#include <QAction>
#include <QDialogButtonBox>
#include <QGraphicsTextItem>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLegend>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QScopeGuard>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStandardPaths>
#include <QTabBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QValueAxis>

#include <functional>

using namespace ascent;
using ascent::test::menuTitles;
using ascent::test::typeInto;
using ascent::test::velocityChart;

namespace {
QPointF burnoutPoint(ui::MainWindow& w)
{
    return velocityChart(w)->burnoutMarkers()->points().value(0);
}

bool allSeriesFinite(ui::MainWindow& w)
{
    for (ui::SolutionChart* c : w.charts())
        for (QAbstractSeries* s : c->chart()->series())
            if (auto* xy = qobject_cast<QXYSeries*>(s))
                for (const QPointF& p : xy->points())
                    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
                        return false;
    return true;
}

} // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void init();
    void opensExample41();
    void chosenTabComesBackAfterAPassingEdit();
    void payloadEditMovesBurnout();
    void invalidStructuralRatioKeepsChartsFinite();
    void undoRestoresValueAndChart();
    void hiddenChartShowsTheLastValidEdit();
    void example43ShowsOptimum();
    void exportsTheFlightData();
    void openingLeavesNoEmptyChartOnShow();
    void everyTabInSight();
    void editorNeverScrollsSideways();
    void firstStartFitsTheScreen();
    void czechNumberInput();
    void figure411MarksDesignPoint();
    void figure411FamilyIsEditable();
    void figure411CurvesReachEveryDesignPoint();
    void legendFollowsTheWindowsWidth();
    void legendInRowsWhereNeitherPlaceFits();
    void pictureIsSettled();
    void axisTitlesFollowTheWindowsWidth();

private:
    std::unique_ptr<ui::MainWindow> m_window;
};

void TestMainWindow::initTestCase()
{
    ascent::test::isolateSettings("tst_main_window");
    ui::AppStyle::install(); // the window as the application shows it: its tabs as wide as there
}

void TestMainWindow::init()
{
    m_window = ascent::test::openWindowOnExample41();
    QVERIFY(m_window->isVisible());
}

void TestMainWindow::opensExample41()
{
    QCOMPARE(QString::fromStdString(m_window->document()->exampleId().value_or("")), QStringLiteral("4.1"));
    const QPointF p = burnoutPoint(*m_window);
    ASCENT_COMPARE_NEAR(p.x(), 78.0, 1e-12);
    ASCENT_COMPARE_NEAR(p.y(), 1052.0345792, 1e-9);
}

// Typing "89.5" into the pitch-over angle passes through "8", a turn that crashes the rocket short of orbit:
// the Orbit tab goes off for that keystroke, and comes back as the one on show once the orbit is there again.
void TestMainWindow::chosenTabComesBackAfterAPassingEdit()
{
    QVERIFY(m_window->openFile(QStringLiteral(ASCENT_SOURCE_DIR "/examples/vanguard.ascent.json")));
    ui::SolutionChart* orbit = test::showChart(*m_window, ui::ChartKind::Orbit);
    QVERIFY(orbit && m_window->tabs()->currentWidget() == orbit);
    QLineEdit* angle = m_window->editor()->fieldEdit(QStringLiteral("pitch_over.flight_path_angle_deg"));
    angle->setFocus();
    angle->selectAll();
    QTest::keyClick(angle, Qt::Key_8);
    QVERIFY(!m_window->tabs()->isTabEnabled(m_window->tabs()->indexOf(orbit)));
    QVERIFY(m_window->tabs()->currentWidget() != orbit);
    QTest::keyClicks(angle, QStringLiteral("9.5"));
    QVERIFY(m_window->tabs()->isTabEnabled(m_window->tabs()->indexOf(orbit)));
    QCOMPARE(m_window->tabs()->currentWidget(), orbit);
}

void TestMainWindow::payloadEditMovesBurnout()
{
    QLineEdit* payload = m_window->editor()->fieldEdit(QStringLiteral("payload_mass"));
    QVERIFY(payload);
    typeInto(payload, QStringLiteral("250"));
    model::Scenario edited = model::textbookExample("4.1")->scenario;
    edited.payloadMass = 250.0;
    const model::Solution expected = model::solve(edited);
    QVERIFY(expected.ok());
    const QPointF p = burnoutPoint(*m_window);
    ASCENT_COMPARE_NEAR(p.x(), *expected.burnoutTime, 1e-12);
    ASCENT_COMPARE_NEAR(p.y(), *expected.burnoutVelocity, 1e-12);
    QVERIFY(p.y() != 1052.0345792);
    QVERIFY(m_window->isWindowModified());
}

void TestMainWindow::invalidStructuralRatioKeepsChartsFinite()
{
    QLineEdit* eps = m_window->editor()->fieldEdit(QStringLiteral("stages[0].structural_ratio"));
    QVERIFY(eps);
    const QPointF before = burnoutPoint(*m_window);
    typeInto(eps, QStringLiteral("1.5"));
    QVERIFY(!m_window->document()->solution().ok());
    QVERIFY(ui::ScenarioEditor::isMarkedInvalid(eps));
    QVERIFY2(m_window->editor()->messageText().contains(QStringLiteral("Structural ratio ε of stage 1")),
             qPrintable(m_window->editor()->messageText()));
    QVERIFY(velocityChart(*m_window)->isStale());
    QVERIFY(velocityChart(*m_window)->chart()->title().contains(QStringLiteral("stale")));
    QCOMPARE(burnoutPoint(*m_window), before); // the last valid picture stays
    QVERIFY(allSeriesFinite(*m_window));
}

void TestMainWindow::undoRestoresValueAndChart()
{
    QLineEdit* payload = m_window->editor()->fieldEdit(QStringLiteral("payload_mass"));
    typeInto(payload, QStringLiteral("300"));
    QVERIFY(burnoutPoint(*m_window).y() < 1000.0);
    m_window->action("undo")->trigger();
    ASCENT_COMPARE_NEAR(m_window->document()->scenario().payloadMass, 100.0, 1e-15);
    ASCENT_COMPARE_NEAR(burnoutPoint(*m_window).y(), 1052.0345792, 1e-9);
    QCOMPARE(payload->text(), QStringLiteral("100"));
    m_window->action("redo")->trigger();
    ASCENT_COMPARE_NEAR(m_window->document()->scenario().payloadMass, 300.0, 1e-15);
}

// A chart on a hidden tab misses the edits made meanwhile: shown while the input has an error, it draws the
// last valid solution (faded), that of the last good edit, not the one it drew before.
void TestMainWindow::hiddenChartShowsTheLastValidEdit()
{
    ui::SolutionChart* budget = m_window->charts().at(3);
    QCOMPARE(budget->kind(), ui::ChartKind::MassBudget);
    QVERIFY(m_window->tabs()->currentWidget() != budget);
    QLineEdit* payload = m_window->editor()->fieldEdit(QStringLiteral("payload_mass"));
    typeInto(payload, QStringLiteral("250"));
    QLineEdit* eps = m_window->editor()->fieldEdit(QStringLiteral("stages[0].structural_ratio"));
    typeInto(eps, QStringLiteral("1.5"));
    QVERIFY(!m_window->document()->solution().ok());
    m_window->tabs()->setCurrentWidget(budget);
    QVERIFY(budget->isStale());
    const ui::ChartTable t = budget->table();
    QCOMPARE(t.columns.at(3).numbers.size(), std::size_t(1));
    QCOMPARE(t.columns.at(3).numbers.front(), 250.0); // m_PL of the last valid edit
    QCOMPARE(t.columns.at(4).numbers.front(),
             m_window->document()->lastValidSolution().stages.front().ratios.launchMass);
}

// File → Export Flight Data: the edited scenario's samples as the command line writes them; refused, with
// the reason, while the input has an error.
void TestMainWindow::exportsTheFlightData()
{
    QMenu* file = m_window->menuBar()->actions().first()->menu();
    QVERIFY(file->actions().contains(m_window->action("exportFlightData")));
    m_window->action("example42")->trigger();
    QTemporaryDir dir;
    QString error;
    QVERIFY2(m_window->exportFlightData(dir.filePath("flight.csv"), &error), qPrintable(error));
    QVERIFY2(m_window->exportFlightData(dir.filePath("flight.json"), &error), qPrintable(error));
    QFile csv(dir.filePath("flight.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    QVERIFY(csv.readLine().startsWith("model,stage,time_s,mass_kg,"));
    QVERIFY(csv.readLine().startsWith("numerical,1,0,10000,"));
    QFile json(dir.filePath("flight.json"));
    QVERIFY(json.open(QIODevice::ReadOnly));
    QCOMPARE(QJsonDocument::fromJson(json.readAll()).object().value("title").toString(),
             QString::fromStdString(m_window->document()->scenario().title));
    typeInto(m_window->editor()->fieldEdit(QStringLiteral("payload_mass")), QStringLiteral("-1"));
    QVERIFY(!m_window->exportFlightData(dir.filePath("bad.csv"), &error));
    QVERIFY2(error.contains(QStringLiteral("error")), qPrintable(error));
    QVERIFY(!QFile::exists(dir.filePath("bad.csv")));
}

void TestMainWindow::example43ShowsOptimum()
{
    m_window->action("example43")->trigger();
    auto* staging = qobject_cast<ui::StagingChart*>(m_window->charts().at(2));
    QVERIFY(staging);
    m_window->tabs()->setCurrentWidget(staging);
    QCOMPARE(staging->optimum()->count(), 1);
    const QPointF opt = staging->optimum()->at(0);
    ASCENT_COMPARE_NEAR(opt.x(), 1214.2135623730956, 1e-9);
    ASCENT_COMPARE_NEAR(opt.y(), 6966.6853, 1e-8);
    ASCENT_COMPARE_NEAR(staging->givenSplit()->at(0).x(), 3300.0, 1e-12);
    ASCENT_COMPARE_NEAR(staging->singleStage()->at(0).y(), 4597.4306, 1e-8);
    QVERIFY(ui::sampledPoints(staging->sweep()).size() >= 1000);
}

// Example 4.3 has no mass flows, 4.1 one stage: opening either does not leave a chart that only says what
// it is missing on show; a chart that has something stays.
void TestMainWindow::openingLeavesNoEmptyChartOnShow()
{
    QCOMPARE(m_window->tabs()->currentWidget(), m_window->charts().at(0)); // V(t), h(t) of 4.1
    m_window->action("example43")->trigger();
    const auto* shown = qobject_cast<ui::SolutionChart*>(m_window->tabs()->currentWidget());
    QVERIFY(shown);
    QCOMPARE(shown->kind(), ui::ChartKind::PayloadRatioMap);      // the first tab that has something for 4.3
    m_window->tabs()->setCurrentWidget(m_window->charts().at(2)); // staging
    m_window->action("example41")->trigger();                     // one stage: no staging
    QCOMPARE(m_window->tabs()->currentWidget(), m_window->charts().at(0)); // back to V(t), h(t)
    m_window->tabs()->setCurrentWidget(m_window->charts().at(3)); // mass budget has something for every one
    m_window->action("example42")->trigger();
    QCOMPARE(m_window->tabs()->currentWidget(), m_window->charts().at(3));
}

// At 1400×900 every tab fits the bar without scroll arrows, in both languages; each tooltip has the long
// title.
void TestMainWindow::everyTabInSight()
{
    for (const char* language : {"en", "cs"}) {
        ui::Language::apply(QString::fromLatin1(language));
        QCoreApplication::processEvents();
        QTabBar* bar = m_window->tabs()->tabBar();
        const int last = bar->count() - 1;
        QVERIFY2(bar->tabRect(last).right() <= bar->width(), qPrintable(QStringLiteral("%1: %2 > %3")
                                                                            .arg(language)
                                                                            .arg(bar->tabRect(last).right())
                                                                            .arg(bar->width())));
        for (std::size_t k = 0; k < m_window->charts().size(); ++k)
            // The chart's whole title, or for a disabled tab why it has nothing to show.
            QCOMPARE(m_window->tabs()->tabToolTip(int(k)),
                     m_window->tabs()->isTabEnabled(int(k))
                         ? ui::chartTitle(m_window->charts()[k]->kind())
                         : ui::whyChartDoesNotApply(m_window->charts()[k]->kind(),
                                                    m_window->document()->solution()));
    }
    ui::Language::apply(QStringLiteral("en"));
}

// Made as small as it goes, in both languages and with Example 4.2's two stages, the window still shows the
// whole width of the editor's form: it scrolls up and down only.
void TestMainWindow::editorNeverScrollsSideways()
{
    m_window->action("example42")->trigger();
    for (const char* language : {"en", "cs"}) {
        ui::Language::apply(QString::fromLatin1(language));
        QCoreApplication::processEvents();
        m_window->resize(1, 1); // the window's minimum
        QCoreApplication::processEvents();
        const auto* form = m_window->editor()->findChild<QScrollArea*>();
        QVERIFY(form && form->widget());
        const QByteArray what = QByteArray(language) + ": form " +
                                QByteArray::number(form->widget()->width()) + " px in " +
                                QByteArray::number(form->viewport()->width()) + " px";
        QVERIFY2(!form->horizontalScrollBar()->isVisible(), what.constData());
        QVERIFY2(form->widget()->width() <= form->viewport()->width(), what.constData());
        QVERIFY2(m_window->width() < 1000, what.constData()); // still a small window
    }
    ui::Language::apply(QStringLiteral("en"));
}

// Without a saved geometry the window opens at 1400 × 900 or what the screen has room for: the offscreen
// screen is 800 × 600, like a small projector.
void TestMainWindow::firstStartFitsTheScreen()
{
    m_window.reset();
    QSettings().clear();
    ui::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QSize room = window.screen()->availableGeometry().size();
    QVERIFY(room.width() < 1400 && room.height() < 900); // else this checks nothing
    QVERIFY2(window.width() <= std::max(room.width(), window.minimumSizeHint().width()) &&
                 window.height() <= std::max(room.height(), window.minimumSizeHint().height()),
             qPrintable(QStringLiteral("%1 x %2 on %3 x %4")
                            .arg(window.width())
                            .arg(window.height())
                            .arg(room.width())
                            .arg(room.height())));
    QVERIFY(window.width() >= window.minimumSizeHint().width());
}

void TestMainWindow::czechNumberInput()
{
    m_window->action("languageCs")->trigger();
    QCoreApplication::processEvents();
    QLineEdit* eps = m_window->editor()->fieldEdit(QStringLiteral("stages[0].structural_ratio"));
    QCOMPARE(eps->text(), QStringLiteral("0,2"));
    typeInto(eps, QStringLiteral("0,25"));
    ASCENT_COMPARE_NEAR(*m_window->document()->scenario().stages[0].structuralRatio, 0.25, 1e-15);
    m_window->action("languageEn")->trigger();
    QCoreApplication::processEvents();
    QCOMPARE(eps->text(), QStringLiteral("0.25"));
}

void TestMainWindow::figure411MarksDesignPoint()
{
    auto* map = qobject_cast<ui::PayloadRatioMapChart*>(m_window->charts().at(1));
    QVERIFY(map);
    m_window->tabs()->setCurrentWidget(map);
    QCOMPARE(map->designPoints()->count(), 1);
    const QPointF p = map->designPoints()->at(0);
    ASCENT_COMPARE_NEAR(p.x(), 100.0 / 3900.0, 1e-12);           // λ = m_PL / m_1
    ASCENT_COMPARE_NEAR(p.y(), std::log(4000.0 / 880.0), 1e-12); // V_f / I_sp = ln μ
    QCOMPARE(int(map->familySeries().size()), 6);
}

void TestMainWindow::figure411FamilyIsEditable()
{
    ui::PayloadRatioFamilyDialog dialog({0.1, 0.2}, 0.5);
    auto* ok = dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    typeInto(dialog.ratiosEdit(), QStringLiteral("0.3; 0.05 0.12"));
    QVERIFY(ok->isEnabled());
    QCOMPARE(dialog.structuralRatios(), (std::vector<double>{0.05, 0.12, 0.3}));
    typeInto(dialog.maxLambdaEdit(), QStringLiteral("0.8"));
    QCOMPARE(dialog.maxPayloadRatio(), 0.8);
    typeInto(dialog.ratiosEdit(), QStringLiteral("0.3; 1.5"));
    QVERIFY(!ok->isEnabled()); // ε must lie in (0, 1)

    auto* map = qobject_cast<ui::PayloadRatioMapChart*>(m_window->charts().at(1));
    m_window->tabs()->setCurrentWidget(map);
    map->setFamily({0.05, 0.12, 0.3}, 0.8);
    QCOMPARE(int(map->familySeries().size()), 3);
    QCOMPARE(ui::sampledPoints(map->familySeries().back()).back().x(), 0.8);
    ASCENT_COMPARE_NEAR(ui::sampledPoints(map->familySeries().front()).back().y(), std::log(1.8 / 0.85),
                        1e-12);
}

void TestMainWindow::figure411CurvesReachEveryDesignPoint()
{
    // Example 4.3's first stage has λ = 0.5385, beyond the family's 0…0.5: the λ axis grows past it, and the
    // curves run to the axis's end, so the ε = 0.2 curve passes through the point.
    m_window->action("example43")->trigger();
    auto* map = qobject_cast<ui::PayloadRatioMapChart*>(m_window->charts().at(1));
    QVERIFY(map);
    m_window->tabs()->setCurrentWidget(map);
    QCoreApplication::processEvents();
    auto* lambdaAxis = qobject_cast<QValueAxis*>(map->chart()->axes(Qt::Horizontal).value(0));
    QVERIFY(lambdaAxis);
    const QList<QPointF> design = ui::sampledPoints(map->designPoints());
    QCOMPARE(design.size(), 2);
    const double firstLambda = 3500.0 / 6500.0; // the upper stack over m_1 = m_E + m_P of the first stage
    ASCENT_COMPARE_NEAR(design[0].x(), firstLambda, 1e-3);
    QVERIFY(lambdaAxis->max() > firstLambda);
    const auto& family = map->familySeries();
    const auto twenty = std::find_if(family.begin(), family.end(), [&](const QLineSeries* s) {
        return s->name().contains(QStringLiteral("0.200")) || s->name().contains(QStringLiteral("0,200"));
    });
    QVERIFY(twenty != family.end());
    for (const QLineSeries* curve : family)
        QCOMPARE(ui::sampledPoints(curve).back().x(), lambdaAxis->max());
    // The curve's own samples, read between the two around the point, give the point's height.
    const QList<QPointF> samples = ui::sampledPoints(*twenty);
    const auto after = std::find_if(samples.begin(), samples.end(),
                                    [&](const QPointF& q) { return q.x() >= design[0].x(); });
    QVERIFY(after != samples.begin() && after != samples.end());
    const QPointF a = *(after - 1), b = *after;
    const double onCurve = a.y() + (b.y() - a.y()) * (design[0].x() - a.x()) / (b.x() - a.x());
    ASCENT_COMPARE_NEAR(onCurve, design[0].y(), 1e-5);
}

// In the window the legend is placed from the event loop once a resize has settled: Example 4.2's nine V(t),
// h(t) names go in rows below the plot in a window as narrow as a 1024 x 768 screen allows, in a row at 1400.
void TestMainWindow::legendFollowsTheWindowsWidth()
{
    m_window->action("example42")->trigger();
    auto* chart = qobject_cast<ui::VelocityAltitudeChart*>(m_window->charts().at(0));
    QVERIFY(chart);
    m_window->tabs()->setCurrentWidget(chart);
    QLegend* legend = chart->chart()->legend();
    QCoreApplication::processEvents();
    QCOMPARE(legend->alignment(), Qt::AlignBottom);
    m_window->resize(973, 700);
    QTRY_VERIFY(!legend->isAttachedToChart()); // in rows below the plot
    m_window->resize(1400, 900);
    QTRY_VERIFY(legend->isAttachedToChart());
    QCOMPARE(legend->alignment(), Qt::AlignBottom);
}

namespace {

/// The names the legend shows, and whether each is whole, inside the view and clear of the plot.
QString legendProblems(ui::SolutionChart& chart)
{
    QStringList problems;
    const QRectF view(QPointF(0, 0), QSizeF(chart.viewport()->size()));
    const QRectF plot = chart.chart()->mapRectToScene(chart.chart()->plotArea());
    std::function<void(const QGraphicsItem*)> walk = [&](const QGraphicsItem* item) {
        for (const QGraphicsItem* child : item->childItems()) {
            if (const auto* text = dynamic_cast<const QGraphicsTextItem*>(child); text && text->isVisible()) {
                const QString name = text->toPlainText();
                const QRectF box = chart.mapFromScene(text->sceneBoundingRect()).boundingRect();
                if (name.isEmpty() || name.endsWith(QStringLiteral("...")) || !view.contains(box) ||
                    box.adjusted(2, 2, -2, -2).intersects(chart.mapFromScene(plot).boundingRect()))
                    problems << name;
            }
            walk(child);
        }
    };
    walk(chart.chart()->legend());
    return problems.join(QStringLiteral(" | "));
}

} // namespace

// In a narrow window (the chart beside the editor 422 px wide) the losses' two names fit neither in a row
// below the plot nor beside it: they go in rows below it, whole, and stay so through a change of language and
// of the input (the event loop lays the legend out again), and the legend goes back below in a row when the
// window is wide again, the plot as tall as before.
void TestMainWindow::legendInRowsWhereNeitherPlaceFits()
{
    m_window->action("example42")->trigger();
    ui::SolutionChart* losses = test::showChart(*m_window, ui::ChartKind::Losses);
    QVERIFY(losses);
    QLegend* legend = losses->chart()->legend();
    QTRY_VERIFY(legend->isAttachedToChart() && legend->alignment() == Qt::AlignBottom);
    const double plotHeight = losses->chart()->plotArea().height();
    m_window->resize(930, 700); // the chart 422 px wide
    QTRY_VERIFY(!legend->isAttachedToChart());
    QTRY_COMPARE(legendProblems(*losses), QString());
    m_window->action("languageCs")->trigger();
    QTRY_COMPARE(legendProblems(*losses), QString());
    QVERIFY(!legend->isAttachedToChart());
    typeInto(m_window->editor()->fieldEdit(QStringLiteral("payload_mass")), QStringLiteral("150"));
    QTRY_COMPARE(legendProblems(*losses), QString());
    m_window->action("languageEn")->trigger();
    QTRY_COMPARE(legendProblems(*losses), QString());
    m_window->resize(1400, 900);
    QTRY_VERIFY(legend->isAttachedToChart() && legend->alignment() == Qt::AlignBottom);
    QTRY_COMPARE(losses->chart()->plotArea().height(), plotHeight);
    QCOMPARE(legendProblems(*losses), QString());
}

// What --screenshot writes is the window once its charts have placed their legends and fitted their titles:
// at 800 x 600 in Czech Fig. 4-11's six names and two marks go in rows below the plot, whole, and no title
// ends in "..." (after one round of the event loop the names were cut to nothing beside their squares).
void TestMainWindow::pictureIsSettled()
{
    ui::Language::apply(QStringLiteral("cs"));
    const auto english = qScopeGuard([] { ui::Language::apply(QStringLiteral("en")); });
    ui::MainWindow window;
    QVERIFY(window.openExample(QStringLiteral("4.1")));
    ui::SolutionChart* map = test::showChart(window, ui::ChartKind::PayloadRatioMap);
    QVERIFY(map);
    const QImage picture = window.picture(QSize(800, 600));
    QCOMPARE(picture.size(), QSize(800, 600));
    QVERIFY(!map->chart()->legend()->isAttachedToChart());
    QCOMPARE(legendProblems(*map), QString());
    QStringList shortened; // the title on lines, the axis titles short or whole: none cut off with "..."
    for (const QGraphicsItem* item : map->scene()->items())
        if (const auto* text = dynamic_cast<const QGraphicsTextItem*>(item);
            text && text->isVisible() && text->toPlainText().endsWith(QStringLiteral("...")))
            shortened << text->toPlainText();
    QCOMPARE(shortened.join(QStringLiteral(" | ")), QString());
}

// The four axes of q, M, γ and L in a narrow window: every title shown is whole (short ones, or none where
// not even the symbol fits), through a change of language, and the whole titles again when wide.
void TestMainWindow::axisTitlesFollowTheWindowsWidth()
{
    QVERIFY(m_window->openFile(QStringLiteral(ASCENT_SOURCE_DIR "/examples/lifting-ascent.ascent.json")));
    ui::SolutionChart* conditions = test::showChart(*m_window, ui::ChartKind::FlightConditions);
    QVERIFY(conditions);
    const auto titles = [conditions] {
        QStringList t;
        for (const QAbstractAxis* axis : conditions->chart()->axes())
            t << (axis->isTitleVisible() ? axis->titleText() : QString());
        return t;
    };
    const auto cut = [conditions] { // titles not shown whole
        QStringList shown;
        for (const QGraphicsItem* item : conditions->scene()->items())
            if (const auto* text = dynamic_cast<const QGraphicsTextItem*>(item); text && text->isVisible())
                shown << text->toPlainText();
        QStringList missing;
        for (const QAbstractAxis* axis : conditions->chart()->axes())
            if (axis->isTitleVisible() && !shown.contains(axis->titleText()))
                missing << axis->titleText();
        return missing.join(u'|');
    };
    QTRY_COMPARE(cut(), QString());
    const QStringList wide = titles();
    QVERIFY(!wide.contains(QString()));
    m_window->resize(930, 700);
    QTRY_VERIFY(titles() != wide);
    QTRY_COMPARE(cut(), QString());
    m_window->action("languageCs")->trigger();
    QTRY_COMPARE(cut(), QString());
    QVERIFY(titles().join(u'|').contains(QStringLiteral("[°]")));
    m_window->action("languageEn")->trigger();
    QTRY_COMPARE(cut(), QString());
    m_window->resize(1400, 900);
    QTRY_COMPARE(titles(), wide);
    QTRY_COMPARE(cut(), QString());
}

QTEST_MAIN(TestMainWindow)
#include "tst_main_window.moc"
