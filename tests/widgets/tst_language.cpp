// The language switches while the app runs: menus, chart axes and validation messages change at once.
#include "window_test_support.hpp"

#include <ascent/charts/velocity_altitude_chart.hpp>
#include <ascent/document/language.hpp>
#include <ascent/document/number_format.hpp>
#include <ascent/document/report.hpp>
#include <ascent/document/scenario_document.hpp>
#include <ascent/widgets/main_window.hpp>
#include <ascent/widgets/scenario_editor.hpp>
#include <ascent/widgets/worked_solution_view.hpp>

#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>

#include <QAction>
#include <QFile>
#include <QJsonObject>
#include <QLineEdit>
#include <QMenuBar>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace ascent;
using ascent::test::menuTitles;
using ascent::test::typeInto;
using ascent::test::velocityChart;

class TestLanguage : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void init();
    void languageSwitchesAtRunTime();
    void czechTextReport();
    void czechExampleTitles();
    void titlesOfTheExampleFiles();
    void czechRoundTripOfNumbers();

private:
    std::unique_ptr<ui::MainWindow> m_window;
};

void TestLanguage::initTestCase()
{
    ascent::test::isolateSettings("tst_language");
}

void TestLanguage::init()
{
    m_window = ascent::test::openWindowOnExample41();
    QVERIFY(m_window->isVisible());
}

void TestLanguage::languageSwitchesAtRunTime()
{
    const QString english = menuTitles(*m_window);
    QVERIFY(english.contains(QStringLiteral("&File")));
    auto* vchart = velocityChart(*m_window);
    const QString axisEnglish = vchart->chart()->axes(Qt::Horizontal).first()->titleText();
    m_window->action("languageCs")->trigger();
    QCoreApplication::processEvents();
    const QString czech = menuTitles(*m_window);
    QVERIFY2(czech != english && czech.contains(QStringLiteral("Soubor")), qPrintable(czech));
    const QString axisCzech = vchart->chart()->axes(Qt::Horizontal).first()->titleText();
    QVERIFY2(axisCzech != axisEnglish, qPrintable(axisCzech));
    // A validation message in Czech.
    typeInto(m_window->editor()->fieldEdit(QStringLiteral("stages[0].structural_ratio")),
             QStringLiteral("1,5"));
    const QString message = m_window->editor()->messageText();
    QVERIFY2(message.contains(
                 QStringLiteral("Konstrukční číslo ε 1. stupně musí ležet mezi 0 a 1; zadali jste 1,5")),
             qPrintable(message));
    m_window->action("languageEn")->trigger();
    QCoreApplication::processEvents();
    QCOMPARE(menuTitles(*m_window), english);
    QVERIFY(m_window->editor()->messageText().contains(
        QStringLiteral("Structural ratio ε of stage 1 must lie between 0 and 1; you entered 1.5")));
}

void TestLanguage::czechTextReport()
{
    ui::Language::apply(QStringLiteral("cs"));
    const auto e = model::textbookExample("4.1");
    const model::Solution s = model::solve(e->scenario);
    const QString text = ui::Report::text({e->scenario, s, e->id, {}});
    ui::Language::apply(QStringLiteral("en"));
    QVERIFY2(text.contains(QStringLiteral("1 052,035")) || text.contains(QStringLiteral("1\u00a0052,035")),
             qPrintable(text.left(600)));
    QVERIFY(text.contains(QStringLiteral("hmotnostní číslo")));
    QVERIFY(text.contains(QStringLiteral("dostup")));
    QVERIFY(!text.contains(QStringLiteral("burnout velocity")));
}

void TestLanguage::czechExampleTitles()
{
    // The examples' titles: the Examples menu, the window title, the editor's title field, and, once the
    // example is edited, the scenario's own title in the text report and the worked solution.
    m_window->action("languageCs")->trigger();
    QCoreApplication::processEvents();
    QVERIFY2(m_window->action("example42")->text().startsWith(QStringLiteral("Příklad 4.2:")),
             qPrintable(m_window->action("example42")->text()));
    QVERIFY2(m_window->windowTitle().startsWith(QStringLiteral("Příklad 4.1:")),
             qPrintable(m_window->windowTitle()));
    auto* title = qobject_cast<QLineEdit*>(m_window->editor()->fieldWidget(QStringLiteral("title")));
    QVERIFY(title);
    QCOMPARE(title->text(), QStringLiteral("Příklad 4.1: jednostupňová sondážní raketa"));
    model::Scenario edited = model::textbookExample("4.1")->scenario;
    edited.payloadMass = 120.0;
    const model::Solution s = model::solve(edited);
    const QString report = ui::Report::text({edited, s, std::nullopt, {}});
    QVERIFY2(report.startsWith(QStringLiteral("Příklad 4.1: jednostupňová sondážní raketa\n")),
             qPrintable(report.left(80)));
    const QString worked =
        ui::WorkedSolution::html({s, nullptr, std::nullopt, QStringLiteral("Example 4.1")});
    QVERIFY(worked.contains(QStringLiteral("<title>Příklad 4.1</title>")));
    // A title of the person's own stays as typed, and the English window says Example again.
    QCOMPARE(ui::Report::scenarioTitle("Example 4.1 with more payload"),
             QStringLiteral("Example 4.1 with more payload"));
    m_window->action("languageEn")->trigger();
    QCoreApplication::processEvents();
    QCOMPARE(title->text(), QStringLiteral("Example 4.1: single-stage sounding rocket"));
    QVERIFY(m_window->action("example42")->text().startsWith(QStringLiteral("Example 4.2:")));
}

void TestLanguage::titlesOfTheExampleFiles()
{
    // A file may give its title in other languages ("titles"); the shipped examples give Czech ones. Shown
    // in the editor, the text report and the worked solution of a Czech window, English again in English.
    QVERIFY(m_window->openFile(QStringLiteral(ASCENT_SOURCE_DIR "/examples/gravity-turn.ascent.json")));
    const model::Scenario opened = m_window->document()->scenario();
    const std::string czech = opened.titles.at("cs");
    QCOMPARE(czech, std::string("Dvoustupňová raketa z příkladu 4.2 v gravitačním obratu"));
    auto* title = qobject_cast<QLineEdit*>(m_window->editor()->fieldWidget(QStringLiteral("title")));
    QVERIFY(title);
    QCOMPARE(title->text(), QString::fromStdString(opened.title));
    m_window->action("languageCs")->trigger();
    QCoreApplication::processEvents();
    QCOMPARE(title->text(), QString::fromStdString(czech));
    const model::Solution& s = m_window->document()->solution();
    const QString report = ui::Report::text({opened, s, std::nullopt, {}});
    QVERIFY2(report.startsWith(QString::fromStdString(czech) + u'\n'), qPrintable(report.left(80)));
    // The JSON report keeps the file's title and its translations, whatever the window's language.
    const QJsonObject json = ui::Report::json({opened, s, std::nullopt, {}});
    QCOMPARE(json.value(QStringLiteral("title")).toString(), QString::fromStdString(opened.title));
    QCOMPARE(json.value(QStringLiteral("titles")).toObject().value(QStringLiteral("cs")).toString(),
             QString::fromStdString(czech));
    QTemporaryDir dir;
    const QString page = dir.filePath(QStringLiteral("worked.html"));
    QVERIFY(m_window->workedSolution()->exportHtml(page));
    QFile html(page);
    QVERIFY(html.open(QIODevice::ReadOnly));
    QVERIFY(QString::fromUtf8(html.readAll()).contains(QString::fromStdString(czech)));
    m_window->action("languageEn")->trigger();
    QCoreApplication::processEvents();
    QCOMPARE(title->text(), QString::fromStdString(opened.title));

    // A title typed in the editor is the person's in every language: the file's translations go with it.
    typeInto(title, QStringLiteral("My gravity turn"));
    QVERIFY(m_window->document()->scenario().titles.empty());
    m_window->action("languageCs")->trigger();
    QCoreApplication::processEvents();
    QCOMPARE(title->text(), QStringLiteral("My gravity turn"));
    m_window->document()->undoStack()->undo();
    QCOMPARE(title->text(), QString::fromStdString(czech));
    m_window->action("languageEn")->trigger();
    QCoreApplication::processEvents();
}

void TestLanguage::czechRoundTripOfNumbers()
{
    ui::Language::apply(QStringLiteral("cs"));
    const QLocale cs;
    for (double x : {0.2, 1052.0345792, 80225.10866, 1e-7, 123456789.25}) {
        double back = 0;
        QVERIFY(ui::parseNumber(ui::formatSignificant(x, 12), back));
        QVERIFY2(std::abs(back - x) <= 1e-11 * std::abs(x), qPrintable(ui::formatSignificant(x, 12)));
    }
    double typed = 0;
    QVERIFY(ui::parseNumber(QStringLiteral("0,25"), typed));
    QCOMPARE(typed, 0.25);
    QVERIFY(ui::parseNumber(QStringLiteral("0.25"), typed)); // a dot typed in Czech is accepted too
    QCOMPARE(typed, 0.25);
    // A value that rounds to zero is zero, without a sign (a loss of -1e-12 m/s read "-0,000").
    QCOMPARE(ui::formatNumber(-1e-12, 3), QStringLiteral("0,000"));
    QCOMPARE(ui::formatNumber(-0.0, 1), QStringLiteral("0,0"));
    QCOMPARE(ui::formatNumber(-0.0004, 3), QStringLiteral("0,000"));
    QCOMPARE(ui::formatNumber(-0.0006, 3), QStringLiteral("-0,001"));
    QCOMPARE(ui::formatNumber(-0.4, 0), QStringLiteral("0"));
    ui::Language::apply(QStringLiteral("en"));
}

QTEST_MAIN(TestLanguage)
#include "tst_language.moc"
