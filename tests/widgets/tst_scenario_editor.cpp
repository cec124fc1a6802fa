// ScenarioEditor driven as a person would: keystrokes into the real fields, combo boxes, buttons; checks what
// the document holds and what the form shows (texts, marks, messages, derived numbers).
#include "editor_test_support.hpp"
#include "tolerance.hpp"

#include <ascent/document/language.hpp>
#include <ascent/document/number_format.hpp>
#include <ascent/document/scenario_document.hpp>
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>
#include <ascent/widgets/scenario_editor.hpp>

#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScopeGuard>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTableWidget>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace ascent;
using ascent::test::derived;
using ascent::ui::ScenarioDocument;
using ascent::ui::ScenarioEditor;

namespace {

model::Scenario example(const char* id)
{
    return model::textbookExample(id)->scenario;
}

/// Replaces the field's text by typing, as a person does: select all, then the keys.
void typeInto(QLineEdit* edit, const QString& text)
{
    QVERIFY(edit);
    edit->setFocus();
    edit->selectAll();
    QTest::keyClicks(edit, text);
}

bool allFinite(const model::Solution& s)
{
    for (double v : s.curves.velocity)
        if (!std::isfinite(v))
            return false;
    for (double h : s.curves.altitude)
        if (!std::isfinite(h))
            return false;
    return std::isfinite(s.idealVelocity);
}

QPushButton* button(const ScenarioEditor& editor, const QString& accessibleName)
{
    for (QPushButton* b : editor.findChildren<QPushButton*>())
        if (b->accessibleName() == accessibleName)
            return b;
    return nullptr;
}

} // namespace

class TestScenarioEditor : public QObject {
    Q_OBJECT
    std::unique_ptr<ScenarioDocument> doc;
    std::unique_ptr<ScenarioEditor> editor;

    void open(const char* id)
    {
        doc = std::make_unique<ScenarioDocument>();
        QVERIFY(doc->openExample(QString::fromLatin1(id)));
        editor = std::make_unique<ScenarioEditor>(doc.get());
        editor->resize(720, 900);
        editor->show();
        QVERIFY(QTest::qWaitForWindowExposed(editor.get()));
    }

private Q_SLOTS:
    void init() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }
    void cleanup()
    {
        editor.reset();
        doc.reset();
        QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    }

    void showsTheExample()
    {
        open("4.1");
        QCOMPARE(editor->fieldEdit(QStringLiteral("payload_mass"))->text(), QStringLiteral("100"));
        QCOMPARE(editor->fieldEdit(QStringLiteral("launch_mass"))->text(), QStringLiteral("4000"));
        QCOMPARE(editor->fieldEdit(QStringLiteral("stages[0].structural_ratio"))->text(),
                 QStringLiteral("0.2"));
        QCOMPARE(editor->fieldEdit(QStringLiteral("stages[0].isp"))->text(), QStringLiteral("1200"));
        QCOMPARE(editor->fieldEdit(QStringLiteral("stages[0].mass_flow"))->text(), QStringLiteral("40"));
        QCOMPARE(editor->massFormBox(0)->currentIndex(), int(ScenarioEditor::MassForm::StageMassAndRatio));
        QCOMPARE(editor->stageTable()->rowCount(), 1);
        QVERIFY(editor->messageText().isEmpty());
        // Derived numbers, read from the model's solution.
        const model::Solution& s = doc->solution();
        QCOMPARE(derived(*editor, QStringLiteral("μ ="), 1),
                 ui::formatNumber(s.stages[0].ratios.massRatio, 5));
        QCOMPARE(derived(*editor, QStringLiteral("V_f"), 0), ui::formatNumber(*s.burnoutVelocity, 2));
        QCOMPARE(derived(*editor, QStringLiteral("t_f"), 1), ui::formatNumber(78.0, 3));
    }

    // The round Earth and the launch site from the editor: typed, undone, refused out of range with the
    // field's words, and the site's fields enabled where there is an orbit (inverse-square gravity).
    void roundEarthAndLaunchSite()
    {
        doc = std::make_unique<ScenarioDocument>();
        QString error;
        QVERIFY2(doc->open(QStringLiteral(ASCENT_SOURCE_DIR "/examples/gravity-turn.ascent.json"), &error),
                 qPrintable(error));
        editor = std::make_unique<ScenarioEditor>(doc.get());
        editor->resize(720, 900);
        editor->show();
        QVERIFY(QTest::qWaitForWindowExposed(editor.get()));
        QCOMPARE(doc->scenario().gravity, model::GravityModel::InverseSquare);
        auto* roundEarth = qobject_cast<QCheckBox*>(editor->fieldWidget(QStringLiteral("earth_curvature")));
        QCOMPARE(roundEarth->accessibleName(), QStringLiteral("Round Earth"));
        QVERIFY(roundEarth && roundEarth->isChecked()); // the default with inverse-square gravity
        QLineEdit* latitude = editor->fieldEdit(QStringLiteral("launch_site.latitude_deg"));
        QLineEdit* azimuth = editor->fieldEdit(QStringLiteral("launch_site.azimuth_deg"));
        QVERIFY(latitude && azimuth && latitude->isEnabled() && azimuth->isEnabled());
        QVERIFY(latitude->text().isEmpty() && !doc->scenario().launchSite);
        const double eastward = doc->solution().orbit->inertialVelocity;

        typeInto(latitude, QStringLiteral("28.5"));
        QCOMPARE(doc->scenario().launchSite, std::optional(model::LaunchSite{28.5, 90.0}));
        QCOMPARE(azimuth->text(), QStringLiteral("90")); // the default it took, shown
        typeInto(azimuth, QStringLiteral("0"));
        QCOMPARE(doc->scenario().launchSite, std::optional(model::LaunchSite{28.5, 0.0}));
        QVERIFY(doc->solution().orbit->inertialVelocity < eastward); // due north: no eastward gain
        doc->undoStack()->undo();
        QCOMPARE(doc->scenario().launchSite, std::optional(model::LaunchSite{28.5, 90.0}));

        typeInto(latitude, QStringLiteral("95"));
        QVERIFY(!doc->solution().ok());
        QVERIFY2(editor->messageText().contains(QStringLiteral("latitude")),
                 qPrintable(editor->messageText()));
        typeInto(latitude, QStringLiteral("28.5"));
        QVERIFY(doc->solution().ok());

        // A flat Earth, explicitly: earth_curvature false; back on, the default again (no key).
        QTest::mouseClick(roundEarth, Qt::LeftButton, {}, QPoint(8, roundEarth->height() / 2));
        QCOMPARE(doc->scenario().earthCurvature, std::optional(false));
        QVERIFY(!doc->scenario().roundEarth());
        QVERIFY(editor->fieldEdit(QStringLiteral("earth_radius"))->isEnabled()); // still in g(h) and GM
        QTest::mouseClick(roundEarth, Qt::LeftButton, {}, QPoint(8, roundEarth->height() / 2));
        QCOMPARE(doc->scenario().earthCurvature, std::optional<bool>());

        // Constant gravity has no orbit: the site's fields are disabled.
        auto* gravity = qobject_cast<QComboBox*>(editor->fieldWidget(QStringLiteral("gravity")));
        QVERIFY(gravity);
        gravity->setCurrentIndex(int(model::GravityModel::Constant));
        QVERIFY(!latitude->isEnabled() && !azimuth->isEnabled());
        QVERIFY(!roundEarth->isChecked());
    }

    // A field whose text is not a number keeps what was typed while other fields are edited (it was
    // overwritten by the last valid prefix, "33" for "33,7", and that was saved); an undo replaces it.
    void unparsedTextSurvivesOtherEdits()
    {
        open("4.2");
        QLineEdit* g0 = editor->fieldEdit(QStringLiteral("g0"));
        typeInto(g0, QStringLiteral("9,8x"));
        QCOMPARE(g0->text(), QStringLiteral("9,8x"));
        QVERIFY(!editor->messageText().isEmpty());
        typeInto(editor->fieldEdit(QStringLiteral("payload_mass")), QStringLiteral("250"));
        QCOMPARE(doc->scenario().payloadMass, 250.0);
        QCOMPARE(g0->text(), QStringLiteral("9,8x")); // still the person's text, still marked
        QVERIFY(!editor->messageText().isEmpty());
        // An undo shows the document as it was: the field's value, no longer marked.
        while (doc->undoStack()->canUndo())
            doc->undoStack()->undo();
        QCOMPARE(g0->text(), ui::formatNumber(doc->scenario().g0, 5).remove(u','));
        QVERIFY(editor->messageText().isEmpty());
    }

    void longTitleReadsFromItsBeginning()
    {
        doc = std::make_unique<ScenarioDocument>();
        QString error;
        QVERIFY2(doc->open(QStringLiteral(ASCENT_SOURCE_DIR "/examples/lifting-ascent.ascent.json"), &error),
                 qPrintable(error));
        editor = std::make_unique<ScenarioEditor>(doc.get());
        editor->show();
        QVERIFY(QTest::qWaitForWindowExposed(editor.get()));
        QLineEdit* title = editor->fieldEdit(QStringLiteral("title"));
        const QString whole = QString::fromStdString(doc->scenario().title);
        QCOMPARE(title->text(), whole);
        QVERIFY(title->fontMetrics().horizontalAdvance(whole) > title->width()); // longer than the field
        QCOMPARE(title->cursorPosition(), 0);
    }

    void typingAPayloadResolves()
    {
        open("4.1");
        QLineEdit* payload = editor->fieldEdit(QStringLiteral("payload_mass"));
        typeInto(payload, QStringLiteral("250"));
        model::Scenario edited = example("4.1");
        edited.payloadMass = 250.0;
        const model::Solution expected = model::solve(edited);
        QCOMPARE(doc->scenario(), edited);
        QCOMPARE(*doc->solution().burnoutVelocity, *expected.burnoutVelocity);
        QCOMPARE(payload->text(), QStringLiteral("250"));
        QCOMPARE(doc->undoStack()->count(), 1); // three keystrokes, one undo step
        QCOMPARE(derived(*editor, QStringLiteral("V_f"), 0), ui::formatNumber(*expected.burnoutVelocity, 2));
        QCOMPARE(derived(*editor, QStringLiteral("m_PL"), 1), ui::formatNumber(250.0, 1));

        doc->undoStack()->undo();
        QCOMPARE(payload->text(), QStringLiteral("100"));
        QCOMPARE(derived(*editor, QStringLiteral("V_f"), 0), ui::formatNumber(1052.0345792, 2));
    }

    void derivedNumbersFollowEveryKeystroke()
    {
        open("4.1");
        QLineEdit* flow = editor->fieldEdit(QStringLiteral("stages[0].mass_flow"));
        flow->setFocus();
        flow->selectAll();
        QTest::keyClick(flow, Qt::Key_6);
        QCOMPARE(doc->scenario().stages[0].massFlow, std::optional<double>(6.0));
        QTest::keyClick(flow, Qt::Key_0);
        QCOMPARE(doc->scenario().stages[0].massFlow, std::optional<double>(60.0));
        QCOMPARE(derived(*editor, QStringLiteral("t_f"), 1), ui::formatNumber(3120.0 / 60.0, 3));
        QCOMPARE(flow->cursorPosition(), 2);
        QCOMPARE(doc->undoStack()->count(), 1);
    }

    /// Every number of the derived table whole in its column and every row of the editor's tables whole in
    /// its table, as Qt would size them afresh, whatever happened since they were sized: numbers grown or
    /// shrunk by an edit, the numbers of an invalid input (italic), another language or font, a stage added
    /// and taken back.
    void tablesFitTheirContents()
    {
        open("4.2"); // the masses of its stages given: the payload scales the launch mass
        QTableWidget* table = editor->derivedTable();
        const QAbstractItemView* view = table; // its size hints are public there
        const auto fits = [&](const char* after) {
            for (int c = 0; c < table->columnCount(); ++c) {
                const int need =
                    std::max(view->sizeHintForColumn(c), table->horizontalHeader()->sectionSizeHint(c));
                QVERIFY2(table->columnWidth(c) == need,
                         qPrintable(QStringLiteral("%1: column %2 is %3 px, sized afresh %4")
                                        .arg(QLatin1String(after))
                                        .arg(c)
                                        .arg(table->columnWidth(c))
                                        .arg(need)));
            }
            for (int r = 0; r < table->rowCount(); ++r) {
                const int need =
                    std::max(view->sizeHintForRow(r), table->verticalHeader()->sectionSizeHint(r));
                QVERIFY2(table->rowHeight(r) == need,
                         qPrintable(QStringLiteral("%1: row %2 is %3 px, sized afresh %4")
                                        .arg(QLatin1String(after))
                                        .arg(r)
                                        .arg(table->rowHeight(r))
                                        .arg(need)));
            }
            QVERIFY2(table->height() >= 2 * table->frameWidth() + table->horizontalHeader()->height() +
                                            table->verticalHeader()->length(),
                     after);
            // The stage tables too: every row whole in view, as tall as Qt would make it afresh.
            for (QTableWidget* stages : {editor->stageTable(), editor->airTable(), editor->liftTable()}) {
                const QAbstractItemView* v = stages;
                QCOMPARE(stages->rowCount(), int(doc->scenario().stages.size()));
                for (int r = 0; r < stages->rowCount(); ++r)
                    QVERIFY2(stages->rowHeight(r) ==
                                 std::max(v->sizeHintForRow(r), stages->verticalHeader()->sectionSizeHint(r)),
                             qPrintable(QStringLiteral("%1: %2, row %3")
                                            .arg(QLatin1String(after), stages->accessibleName())
                                            .arg(r)));
                QVERIFY2(
                    stages->verticalHeader()->length() <= stages->viewport()->height(),
                    qPrintable(QStringLiteral("%1: %2").arg(QLatin1String(after), stages->accessibleName())));
            }
        };
        fits("opened");
        QLineEdit* payload = editor->fieldEdit(QStringLiteral("payload_mass"));
        const auto widths = [&] {
            QList<int> w;
            for (int c = 0; c < table->columnCount(); ++c)
                w << table->columnWidth(c);
            return w;
        };
        const QList<int> before = widths();
        typeInto(payload, QStringLiteral("45678"));
        QVERIFY(doc->solution().ok());
        fits("a payload of five digits");
        QVERIFY2(widths() != before, "numbers of other widths"); // the apogee falls from 1 603 km
        typeInto(payload, QStringLiteral("200"));
        fits("the payload back at 200");
        typeInto(payload, QStringLiteral("-5"));
        QVERIFY(!doc->solution().ok());
        fits("invalid input, the last valid numbers in italics");
        typeInto(payload, QStringLiteral("200"));
        QVERIFY(doc->solution().ok());
        fits("valid again");
        QLocale::setDefault(QLocale(QLocale::Czech));
        QEvent change(QEvent::LanguageChange);
        QApplication::sendEvent(editor.get(), &change);
        fits("in Czech");
        QFont larger = editor->font();
        larger.setPointSizeF(larger.pointSizeF() * 1.5);
        editor->setFont(larger);
        fits("a larger font");
        QPushButton* add = button(*editor, QStringLiteral("Add stage"));
        QVERIFY(add);
        add->click();
        QCOMPARE(table->columnCount(), 1 + int(doc->scenario().stages.size()));
        fits("a stage added");
        doc->undoStack()->undo();
        QCOMPARE(table->columnCount(), 1 + int(doc->scenario().stages.size()));
        fits("the stage taken back");
    }

    void invalidStructuralRatioIsMarked()
    {
        open("4.1");
        QSignalSpy status(editor.get(), &ScenarioEditor::statusMessage);
        QLineEdit* eps = editor->fieldEdit(QStringLiteral("stages[0].structural_ratio"));
        QVERIFY(!ScenarioEditor::isMarkedInvalid(eps));
        typeInto(eps, QStringLiteral("1.5"));
        QCOMPARE(doc->scenario().stages[0].structuralRatio, std::optional<double>(1.5));
        QVERIFY(!doc->solution().ok());
        QVERIFY(ScenarioEditor::isMarkedInvalid(eps));
        QVERIFY(!eps->styleSheet().isEmpty());
        // In plain words, the book's symbol and the stage counted from 1, and no file key.
        const QString said =
            QStringLiteral("Structural ratio ε of stage 1 must lie between 0 and 1; you entered 1.5");
        QCOMPARE(eps->accessibleDescription(), said);
        QVERIFY(eps->toolTip().endsWith(said));
        QCOMPARE(editor->messageText(), said);
        QVERIFY(editor->findChild<QLabel*>() != nullptr);
        QVERIFY(!status.isEmpty());
        QCOMPARE(status.last().at(0).toString(), said);
        // Nothing else is marked, and the last valid solution stays finite.
        QVERIFY(!ScenarioEditor::isMarkedInvalid(editor->fieldEdit(QStringLiteral("payload_mass"))));
        QVERIFY(doc->lastValidSolution().ok());
        QVERIFY(allFinite(doc->lastValidSolution()));
        ASCENT_COMPARE_NEAR(*doc->lastValidSolution().burnoutVelocity, 1052.0345792, 1e-9);
        QCOMPARE(derived(*editor, QStringLiteral("V_f"), 0),
                 ui::formatNumber(1052.0345792, 2)); // stale, shown

        typeInto(eps, QStringLiteral("0.3"));
        QVERIFY(doc->solution().ok());
        QVERIFY(!ScenarioEditor::isMarkedInvalid(eps));
        QVERIFY(editor->messageText().isEmpty());
        QCOMPARE(status.last().at(0).toString(), QString());
    }

    // An emptied required field says it is required; a click on a problem in the list moves the focus to
    // its field; no message in the window names a file key.
    // The launch mass shows m_0 for every scenario: typed where it defines the stage (Example 4.1), else the
    // derived one, read-only, with the reason in its tooltip, and typing there changes nothing.
    void launchMassShownForEveryScenario()
    {
        open("4.2");
        QLineEdit* launch = editor->fieldEdit(QStringLiteral("launch_mass"));
        QVERIFY(launch);
        QVERIFY(launch->isReadOnly());
        QCOMPARE(launch->text(), QStringLiteral("10000"));
        QVERIFY(launch->toolTip().contains(QStringLiteral("(4.74)")));
        const model::Scenario before = doc->scenario();
        typeInto(launch, QStringLiteral("12000"));
        QVERIFY(doc->scenario() == before);
        QVERIFY(editor->messageText().isEmpty());
        typeInto(editor->fieldEdit(QStringLiteral("payload_mass")), QStringLiteral("300"));
        QCOMPARE(launch->text(), QStringLiteral("10100")); // follows the masses

        open("4.1");
        launch = editor->fieldEdit(QStringLiteral("launch_mass"));
        QVERIFY(!launch->isReadOnly());
        QCOMPARE(launch->text(), QStringLiteral("4000"));
        typeInto(launch, QStringLiteral("4500"));
        QCOMPARE(doc->scenario().launchMass, std::optional<double>(4500.0));
        QVERIFY(doc->solution().ok());
    }

    void problemsListLeadsToTheField()
    {
        open("4.2");
        QLineEdit* payload = editor->fieldEdit(QStringLiteral("payload_mass"));
        QLineEdit* empty = editor->fieldEdit(QStringLiteral("stages[0].empty_mass"));
        QVERIFY(payload && empty);
        typeInto(empty, QStringLiteral("-5"));
        payload->setFocus();
        payload->selectAll();
        QTest::keyClick(payload, Qt::Key_Backspace); // emptied
        QCOMPARE(editor->messageText().split(u'\n'),
                 (QStringList{
                     QStringLiteral("Payload mass m_PL is required"),
                     QStringLiteral("Empty mass m_E of stage 1 must be greater than zero; you entered -5")}));
        QLabel* list = editor->messagesLabel();
        QVERIFY(list->isVisible());
        QVERIFY(list->text().contains(QStringLiteral("href=\"payload_mass\"")));
        QVERIFY(list->text().contains(QStringLiteral("href=\"stages[0].empty_mass\"")));
        empty->setFocus();
        Q_EMIT list->linkActivated(QStringLiteral("payload_mass")); // what a click on the problem sends
        QCOMPARE(QApplication::focusWidget(), payload);
    }

    void textThatIsNoNumberIsMarked()
    {
        open("4.1");
        QLineEdit* payload = editor->fieldEdit(QStringLiteral("payload_mass"));
        typeInto(payload, QStringLiteral("1x"));
        QVERIFY(ScenarioEditor::isMarkedInvalid(payload));
        QCOMPARE(editor->messageText(),
                 QStringLiteral("Payload mass m_PL must be a number; you entered “1x”"));
        QCOMPARE(doc->scenario().payloadMass, 1.0); // "1" was a number; "1x" changed nothing
        // Typed on, still no number: the message quotes what the field shows, not the keystroke before.
        QSignalSpy status(editor.get(), &ScenarioEditor::statusMessage);
        QTest::keyClicks(payload, QStringLiteral("yz"));
        QCOMPARE(editor->messageText(),
                 QStringLiteral("Payload mass m_PL must be a number; you entered “1xyz”"));
        QVERIFY(!status.isEmpty());
        QCOMPARE(status.last().at(0).toString(), editor->messageText()); // the status bar's line
        QTest::keyClick(payload, Qt::Key_Backspace);
        QTest::keyClick(payload, Qt::Key_Backspace);
        QCOMPARE(payload->text(), QStringLiteral("1x"));
        QTest::keyClick(payload, Qt::Key_Backspace);
        QVERIFY(!ScenarioEditor::isMarkedInvalid(payload));
        QVERIFY(editor->messageText().isEmpty());
    }

    void numbersInTheLanguageOfTheUser_data()
    {
        QTest::addColumn<QLocale>("locale");
        QTest::addColumn<QString>("typed");
        QTest::addColumn<QString>("shown");
        QTest::addRow("english 0.25")
            << QLocale(QLocale::English) << QStringLiteral("0.25") << QStringLiteral("0.2");
        QTest::addRow("czech 0,25") << QLocale(QLocale::Czech) << QStringLiteral("0,25")
                                    << QStringLiteral("0,2");
        QTest::addRow("czech 0.25") << QLocale(QLocale::Czech) << QStringLiteral("0.25")
                                    << QStringLiteral("0,2");
    }

    void numbersInTheLanguageOfTheUser()
    {
        QFETCH(QLocale, locale);
        QFETCH(QString, typed);
        QFETCH(QString, shown);
        QLocale::setDefault(locale);
        open("4.1");
        QLineEdit* eps = editor->fieldEdit(QStringLiteral("stages[0].structural_ratio"));
        QCOMPARE(eps->text(), shown);
        typeInto(eps, typed);
        QCOMPARE(doc->scenario().stages[0].structuralRatio, std::optional<double>(0.25));
        QVERIFY(!ScenarioEditor::isMarkedInvalid(eps));
        QCOMPARE(eps->text(), typed); // as typed, not rewritten
        QCOMPARE(doc->undoStack()->count(), 1);
        QCOMPARE(derived(*editor, QStringLiteral("ε,"), 1), ui::formatNumber(0.25, 5, locale));
    }

    /// A derived row's name goes on lines between its words, never inside its formula: beside an operator
    /// ("F / (m_0 | g_0)" read on two lines), inside brackets or between a symbol and its unit; in both
    /// languages, Czech's names the longer.
    void derivedRowNamesKeepFormulasWhole()
    {
        const auto english = qScopeGuard([] { ui::Language::apply(QStringLiteral("en")); });
        for (const char* language : {"cs", "en"}) {
            ui::Language::apply(QString::fromLatin1(language));
            open("4.2");
            QTableWidget* table = editor->derivedTable();
            int broken = 0;
            for (int r = 0; r < table->rowCount(); ++r) {
                const QStringList lines = table->verticalHeaderItem(r)->text().split(u'\n');
                broken += lines.size() > 1;
                for (const QString& line : lines) {
                    const QString where =
                        QStringLiteral("%1: \"%2\" in \"%3\"")
                            .arg(QLatin1String(language), line, table->verticalHeaderItem(r)->text());
                    QVERIFY2(line.count(u'(') == line.count(u')'), qPrintable(where));
                    for (const QString op : {QStringLiteral("/"), QStringLiteral("=")})
                        QVERIFY2(!line.startsWith(op) && !line.endsWith(op), qPrintable(where));
                    QVERIFY2(!(line.size() > 1 && line[0] == u'(' && line[1].isLetter()), qPrintable(where));
                }
            }
            QVERIFY(broken > 0); // long names do go on lines
        }
    }

    void languageChangeReformatsNumbers()
    {
        open("4.1");
        QLineEdit* eps = editor->fieldEdit(QStringLiteral("stages[0].structural_ratio"));
        QCOMPARE(eps->text(), QStringLiteral("0.2"));
        QLocale::setDefault(QLocale(QLocale::Czech));
        QEvent change(QEvent::LanguageChange);
        QApplication::sendEvent(editor.get(), &change);
        QCOMPARE(eps->text(), QStringLiteral("0,2"));
        QCOMPARE(derived(*editor, QStringLiteral("V_f"), 0), QStringLiteral("1\u00a0052,03"));
    }

    void addRemoveAndMoveStages()
    {
        open("4.1");
        QPushButton* add = button(*editor, QStringLiteral("Add stage"));
        QPushButton* remove = button(*editor, QStringLiteral("Remove stage"));
        QVERIFY(add && remove);
        QTest::mouseClick(add, Qt::LeftButton);
        QCOMPARE(doc->scenario().stages.size(), std::size_t(2));
        QVERIFY(!doc->scenario().launchMass); // m0 goes with one stage only; the stage keeps its mass
        QCOMPARE(editor->stageTable()->rowCount(), 2);
        ASCENT_COMPARE_NEAR(*doc->scenario().stages[0].stageMass, 3900.0, 1e-12);
        QCOMPARE(doc->undoStack()->count(), 1);
        // A copy of the 3900 kg stage on top is too heavy for the first stage's 48 kN.
        QVERIFY(!doc->solution().ok());
        QCOMPARE(doc->solution().errors.front().rule, model::Rule::LiftOff);
        QVERIFY(ScenarioEditor::isMarkedInvalid(editor->fieldEdit(QStringLiteral("stages[0].mass_flow"))));

        // A lighter second stage, then swap them.
        typeInto(editor->fieldEdit(QStringLiteral("stages[1].stage_mass")), QStringLiteral("500"));
        QCOMPARE(doc->scenario().stages[1].stageMass, std::optional<double>(500.0));
        QVERIFY2(doc->solution().ok(), qPrintable(editor->messageText()));
        QVERIFY(!ScenarioEditor::isMarkedInvalid(editor->fieldEdit(QStringLiteral("stages[0].mass_flow"))));
        editor->stageTable()->selectRow(1);
        QTest::mouseClick(button(*editor, QStringLiteral("Move stage down the stack")), Qt::LeftButton);
        QCOMPARE(doc->scenario().stages[0].stageMass, std::optional<double>(500.0));
        QCOMPARE(editor->fieldEdit(QStringLiteral("stages[0].stage_mass"))->text(), QStringLiteral("500"));
        QCOMPARE(editor->fieldEdit(QStringLiteral("stages[1].stage_mass"))->text(), QStringLiteral("3900"));

        editor->stageTable()->selectRow(0);
        QTest::mouseClick(remove, Qt::LeftButton);
        QCOMPARE(doc->scenario().stages.size(), std::size_t(1));
        QCOMPARE(doc->scenario().stages[0].stageMass, std::optional<double>(3900.0));
        QCOMPARE(editor->stageTable()->rowCount(), 1);

        // Undo all the way back to the example, the form following.
        while (doc->undoStack()->canUndo())
            doc->undoStack()->undo();
        QCOMPARE(doc->scenario(), example("4.1"));
        QCOMPARE(editor->stageTable()->rowCount(), 1);
        QCOMPARE(editor->fieldEdit(QStringLiteral("launch_mass"))->text(), QStringLiteral("4000"));
        QVERIFY(editor->fieldEdit(QStringLiteral("stages[0].stage_mass"))->text().isEmpty());
    }

    void switchingTheMassFormKeepsTheStage()
    {
        open("4.2");
        const double before = *doc->solution().burnoutAltitude;
        QComboBox* form = editor->massFormBox(0);
        QCOMPARE(form->currentIndex(), int(ScenarioEditor::MassForm::EmptyAndPropellant));
        // The forms read in words in the list that opens; the cell, too narrow for them, shows the symbols,
        // which the item's tooltip pairs with the words.
        QCOMPARE(form->itemText(0), QStringLiteral("empty + propellant"));
        QCOMPARE(form->itemText(1), QStringLiteral("stage mass + ε"));
        QCOMPARE(form->itemText(2), QStringLiteral("stage mass + propellant"));
        QCOMPARE(form->itemData(1, Qt::ToolTipRole).toString(), QStringLiteral("stage mass + ε (m_i, ε)"));
        QVERIFY(form->sizeHint().width() < form->fontMetrics().horizontalAdvance(form->itemText(2)));
        form->setCurrentIndex(int(ScenarioEditor::MassForm::StageMassAndRatio));
        const model::StageInput& in = doc->scenario().stages[0];
        QCOMPARE(in.stageMass, std::optional<double>(7840.0));
        ASCENT_COMPARE_NEAR(*in.structuralRatio, 0.2, 1e-12);
        QVERIFY(!in.emptyMass && !in.propellantMass);
        QCOMPARE(editor->fieldEdit(QStringLiteral("stages[0].stage_mass"))->text(), QStringLiteral("7840"));
        QCOMPARE(editor->fieldEdit(QStringLiteral("stages[0].structural_ratio"))->text(),
                 QStringLiteral("0.2"));
        ASCENT_COMPARE_NEAR(*doc->solution().burnoutAltitude, before, 1e-11);
        doc->undoStack()->undo();
        QCOMPARE(form->currentIndex(), int(ScenarioEditor::MassForm::EmptyAndPropellant));
        QCOMPARE(editor->fieldEdit(QStringLiteral("stages[0].empty_mass"))->text(), QStringLiteral("1568"));
    }

    void ispUnitToggle()
    {
        open("4.1");
        const double before = *doc->solution().burnoutVelocity;
        QComboBox* propulsion = editor->propulsionBox(0);
        propulsion->setCurrentIndex(int(ScenarioEditor::Propulsion::IspSeconds));
        QVERIFY(doc->scenario().stages[0].ispSeconds);
        QVERIFY(!doc->scenario().stages[0].isp);
        ASCENT_COMPARE_NEAR(*doc->scenario().stages[0].ispSeconds, 1200.0 / model::standardGravity, 1e-9);
        QLineEdit* value = editor->fieldEdit(QStringLiteral("stages[0].isp_seconds"));
        QVERIFY(value);
        QCOMPARE(value->text(), QStringLiteral("122.3659456"));
        ASCENT_COMPARE_NEAR(*doc->solution().burnoutVelocity, before, 1e-8);
        QVERIFY(value->toolTip().contains(QStringLiteral("seconds")));

        typeInto(value, QStringLiteral("300"));
        ASCENT_COMPARE_NEAR(doc->solution().stages[0].isp, 300.0 * model::standardGravity, 1e-15);

        propulsion->setCurrentIndex(int(ScenarioEditor::Propulsion::Thrust));
        ASCENT_COMPARE_NEAR(*doc->scenario().stages[0].thrust, 300.0 * model::standardGravity * 40.0, 1e-9);
        QVERIFY(editor->fieldEdit(QStringLiteral("stages[0].thrust")));
    }

    // The vacuum figures, the coast before ignition and the steered pitch-over from the editor's own cells.
    void vacuumCoastAndSteeredTurnFields()
    {
        open("4.2");
        // S_e on stage 1 in the air: the sea-level thrust switched to the vacuum one keeps the engine,
        // F_vac = F_0 + p_0 S_e, and so the flight.
        QComboBox* atmosphere = editor->atmosphereBox();
        atmosphere->setCurrentIndex(int(model::AtmosphereModel::Us1976));
        typeInto(editor->fieldEdit(QStringLiteral("stages[0].nozzle_exit_area")), QStringLiteral("0.5"));
        const double before = *doc->solution().burnoutVelocity;
        QComboBox* propulsion = editor->propulsionBox(0);
        propulsion->setCurrentIndex(int(ScenarioEditor::Propulsion::VacuumThrust));
        const model::StageInput& in = doc->scenario().stages[0];
        QVERIFY(!in.thrust);
        ASCENT_COMPARE_NEAR(*in.vacuumThrust, 600'000.0 + model::standardSeaLevelPressure * 0.5, 1e-12);
        QLineEdit* value = editor->fieldEdit(QStringLiteral("stages[0].vacuum_thrust"));
        QVERIFY(value && value->toolTip().contains(QStringLiteral("F_vac")));
        QCOMPARE(propulsion->currentText(), QStringLiteral("F_vac (N)"));
        // Too long for its cell: the leading digits show, not the last ones ("205.087").
        QVERIFY(!value->hasFocus());
        QCOMPARE(value->cursorPosition(), 0);
        typeInto(value, QStringLiteral("643205.087"));
        QCOMPARE(value->cursorPosition(), 10);
        editor->fieldEdit(QStringLiteral("payload_mass"))->setFocus();
        QCOMPARE(value->cursorPosition(), 0);
        typeInto(value, QStringLiteral("650662.5")); // the engine again: F_0 + p_0 S_e
        ASCENT_COMPARE_NEAR(*doc->solution().burnoutVelocity, before, 1e-9);
        propulsion->setCurrentIndex(int(ScenarioEditor::Propulsion::VacuumIspSeconds));
        ASCENT_COMPARE_NEAR(
            *doc->scenario().stages[0].ispVacuumSeconds,
            (600'000.0 + model::standardSeaLevelPressure * 0.5) / 200.0 / model::standardGravity, 1e-9);
        propulsion->setCurrentIndex(int(ScenarioEditor::Propulsion::Thrust)); // back to the sea-level figure
        ASCENT_COMPARE_NEAR(*doc->scenario().stages[0].thrust, 600'000.0, 1e-9);
        // A vacuum figure with S_e emptied: nothing would change with altitude, and the list under the form
        // and the status bar say so.
        propulsion->setCurrentIndex(int(ScenarioEditor::Propulsion::VacuumThrust));
        QSignalSpy status(editor.get(), &ScenarioEditor::statusMessage);
        QLineEdit* exitArea = editor->fieldEdit(QStringLiteral("stages[0].nozzle_exit_area"));
        exitArea->setFocus();
        exitArea->selectAll();
        QTest::keyClick(exitArea, Qt::Key_Backspace);
        QVERIFY(!doc->scenario().stages[0].nozzleExitArea);
        const QString warning = QStringLiteral(
            "Nozzle exit area S_e of stage 1 is not given, yet the stage's propulsion is a vacuum "
            "figure");
        QVERIFY2(editor->messageText().startsWith(warning), qPrintable(editor->messageText()));
        QVERIFY(!status.isEmpty() && status.last().at(0).toString().startsWith(warning));
        typeInto(editor->fieldEdit(QStringLiteral("stages[0].nozzle_exit_area")), QStringLiteral("0.5"));
        QVERIFY(editor->messageText().isEmpty());
        QVERIFY(status.last().at(0).toString().isEmpty());
        propulsion->setCurrentIndex(int(ScenarioEditor::Propulsion::Thrust));

        // The coast: no cell to type into on the first stage, one on the second.
        QLineEdit* firstCoast = editor->fieldEdit(QStringLiteral("stages[0].coast_before"));
        QLineEdit* coast = editor->fieldEdit(QStringLiteral("stages[1].coast_before"));
        QVERIFY(firstCoast && coast);
        QVERIFY(!firstCoast->isEnabled());
        QVERIFY(coast->isEnabled() && coast->toolTip().contains(QStringLiteral("coasts")));
        QCOMPARE(editor->airTable()->horizontalHeaderItem(3)->data(Qt::UserRole).toString(),
                 QStringLiteral("coast t_c (s)"));
        typeInto(coast, QStringLiteral("15"));
        QCOMPARE(doc->scenario().stages[1].coastBefore, std::optional<double>(15.0));
        ASCENT_COMPARE_NEAR(*doc->solution().stages[1].ignitionTime, 6272.0 / 200.0 + 15.0, 1e-12);

        // The steered pitch-over: too short is said in words next to the field, a longer one flies.
        QTest::mouseClick(editor->pitchOverBox(), Qt::LeftButton, {},
                          QPoint(8, editor->pitchOverBox()->height() / 2));
        QLineEdit* duration = editor->fieldEdit(QStringLiteral("pitch_over.duration"));
        QVERIFY(duration && duration->isEnabled() && duration->text().isEmpty());
        typeInto(duration, QStringLiteral("0.01"));
        QVERIFY(!doc->solution().ok());
        QCOMPARE(doc->solution().errors.front().rule, model::Rule::TurnNotFeasible);
        QVERIFY(editor->messagesLabel()->text().contains(QStringLiteral("too fast")));
        typeInto(duration, QStringLiteral("8"));
        QVERIFY(doc->solution().ok());
        QVERIFY(doc->solution().losses->steering > 0.0);
        duration->setFocus();
        duration->selectAll();
        QTest::keyClick(duration, Qt::Key_Backspace); // emptied: the turn at once again
        QVERIFY(duration->text().isEmpty());
        QVERIFY(!doc->scenario().pitchOver->duration);
        QCOMPARE(doc->solution().losses->steering, 0.0);
    }

    void dimensionlessMode()
    {
        open("4.1");
        QSignalSpy spy(editor.get(), &ScenarioEditor::dimensionlessChanged);
        QTest::mouseClick(editor->dimensionlessBox(), Qt::LeftButton, {},
                          QPoint(8, editor->dimensionlessBox()->height() / 2));
        QVERIFY(editor->isDimensionless());
        QCOMPARE(spy.count(), 1);
        QCOMPARE(doc->scenario().stages.size(), std::size_t(1));
        QLineEdit* lambda = editor->fieldEdit(QStringLiteral("payload_ratio"));
        QVERIFY(lambda && lambda->isVisible());
        QVERIFY(!editor->stageTable()->isVisible());
        // The book's point on Fig. 4-11: ε = 0.1, λ = 0.05, I_sp = 3000 m/s gives V_f = 3000 ln 7.
        typeInto(lambda, QStringLiteral("0.05"));
        typeInto(editor->fieldEdit(QStringLiteral("stages[0].structural_ratio")), QStringLiteral("0.1"));
        typeInto(editor->fieldEdit(QStringLiteral("stages[0].isp")), QStringLiteral("3000"));
        const model::Solution& s = doc->solution();
        QVERIFY(s.ok());
        ASCENT_COMPARE_NEAR(s.stages[0].ratios.payloadRatio, 0.05, 1e-12);
        ASCENT_COMPARE_NEAR(s.stages[0].ratios.structuralRatio, 0.1, 1e-12);
        ASCENT_COMPARE_NEAR(s.idealVelocity, 3000.0 * std::log(7.0), 1e-12);
        ASCENT_COMPARE_NEAR(*s.burnoutVelocity, 3000.0 * std::log(7.0), 1e-12);

        typeInto(lambda, QStringLiteral("-0.5"));
        QVERIFY(!doc->solution().ok());
        QVERIFY(ScenarioEditor::isMarkedInvalid(lambda));
        QVERIFY(editor->isDimensionless());

        // Undo past the switch: the form is the ordinary one again.
        while (doc->undoStack()->canUndo())
            doc->undoStack()->undo();
        QVERIFY(!editor->isDimensionless());
        QVERIFY(!editor->dimensionlessBox()->isChecked());
        QVERIFY(editor->stageTable()->isVisible());
    }

    void dimensionlessRoundTrip_data()
    {
        QTest::addColumn<QString>("source"); // a book example's id, or a shipped file
        for (const char* id : {"4.1", "4.2", "4.3"})
            QTest::addRow("example %s", id) << QString::fromLatin1(id);
        const QDir examples(QStringLiteral(ASCENT_SOURCE_DIR "/examples"));
        for (const QString& name : examples.entryList({QStringLiteral("*.json")}, QDir::Files))
            QTest::addRow("%s", qPrintable(name)) << examples.filePath(name);
    }

    // Ticking Dimensionless and unticking it gives back exactly the rocket that was there, with nothing
    // left to undo; after an edit in the mode as well, as one more undo step.
    void dimensionlessRoundTrip()
    {
        QFETCH(QString, source);
        doc = std::make_unique<ScenarioDocument>();
        QVERIFY(source.endsWith(u".json") ? doc->open(source) : doc->openExample(source));
        editor = std::make_unique<ScenarioEditor>(doc.get());
        editor->resize(720, 900);
        editor->show();
        QVERIFY(QTest::qWaitForWindowExposed(editor.get()));
        const model::Scenario original = doc->scenario();
        const auto click = [this] {
            QTest::mouseClick(editor->dimensionlessBox(), Qt::LeftButton, {},
                              QPoint(8, editor->dimensionlessBox()->height() / 2));
        };
        click();
        QVERIFY(editor->isDimensionless());
        click();
        QVERIFY(!editor->isDimensionless());
        QVERIFY(doc->scenario() == original);
        QCOMPARE(doc->undoStack()->index(), 0);
        QVERIFY(!doc->isDirty());
        QVERIFY(editor->stageTable()->isVisible());

        click();
        typeInto(editor->fieldEdit(QStringLiteral("payload_ratio")), QStringLiteral("0.2"));
        const model::Scenario explored = doc->scenario();
        QVERIFY(!(explored == original));
        click();
        QVERIFY(doc->scenario() == original);
        doc->undoStack()->undo(); // back into the exploration
        QVERIFY(doc->scenario() == explored);
    }

    void gravityCombo()
    {
        open("4.1");
        auto* gravity = qobject_cast<QComboBox*>(editor->fieldWidget(QStringLiteral("gravity")));
        QVERIFY(gravity);
        QCOMPARE(gravity->currentIndex(), int(model::GravityModel::Constant));
        gravity->setCurrentIndex(int(model::GravityModel::None));
        QCOMPARE(doc->scenario().gravity, model::GravityModel::None);
        QVERIFY(!editor->fieldEdit(QStringLiteral("g0"))->isEnabled());
        QVERIFY(!doc->solution().apogeeAltitude);
        doc->undoStack()->undo();
        QCOMPARE(gravity->currentIndex(), int(model::GravityModel::Constant));
    }

    void everyControlIsDescribed()
    {
        open("4.2");
        QList<QWidget*> controls;
        for (QLineEdit* w : editor->findChildren<QLineEdit*>())
            controls << w;
        for (QComboBox* w : editor->findChildren<QComboBox*>())
            controls << w;
        for (QPushButton* w : editor->findChildren<QPushButton*>())
            controls << w;
        for (QCheckBox* w : editor->findChildren<QCheckBox*>())
            controls << w;
        QVERIFY(controls.size() > 20);
        for (QWidget* w : controls) {
            QVERIFY2(!w->accessibleName().isEmpty(), qPrintable(w->metaObject()->className()));
            QVERIFY2(!w->toolTip().isEmpty(), qPrintable(w->accessibleName()));
        }
        QVERIFY(
            editor->fieldEdit(QStringLiteral("stages[0].propellant_mass"))->toolTip().contains(u"(4.73)"));
        QVERIFY(editor->fieldEdit(QStringLiteral("stages[1].thrust"))->toolTip().contains(u"(4.65)"));
        QVERIFY(editor->fieldEdit(QStringLiteral("stages[1].thrust"))->accessibleName().contains(u"Stage 2"));
    }

    void tabWalksThroughTheForm()
    {
        open("4.2");
        QApplication::setActiveWindow(editor.get());
        if (!QTest::qWaitForWindowActive(editor.get()))
            QSKIP("The platform does not activate windows.");
        QLineEdit* payload = editor->fieldEdit(QStringLiteral("payload_mass"));
        payload->setFocus();
        QTest::keyClick(payload, Qt::Key_Tab);
        QCOMPARE(QApplication::focusWidget(), editor->fieldWidget(QStringLiteral("launch_mass")));
        QWidget* flow = editor->fieldEdit(QStringLiteral("stages[0].mass_flow"));
        flow->setFocus();
        QTest::keyClick(flow, Qt::Key_Tab);
        QCOMPARE(QApplication::focusWidget()->accessibleName(), editor->massFormBox(1)->accessibleName());
        QCOMPARE(QApplication::focusWidget(), editor->massFormBox(1));
        QCOMPARE(editor->stageTable()->selectionModel()->selectedRows().front().row(), 1);
        // Focus into a cell stays in that cell (a current cell's widget would otherwise take it).
        QWidget* flow1 = editor->fieldEdit(QStringLiteral("stages[0].mass_flow"));
        flow1->setFocus();
        QCOMPARE(QApplication::focusWidget(), flow1);
        QCOMPARE(editor->stageTable()->selectionModel()->selectedRows().front().row(), 0);
    }

    void stageTablesFitTheEditor_data()
    {
        QTest::addColumn<int>("width");
        QTest::addRow("the main window's default editor width") << 502;
        QTest::addRow("wider") << 720;
    }

    void stageTablesFitTheEditor()
    {
        QFETCH(int, width);
        open("4.2");
        editor->resize(width, 900);
        for (int i = 0; i < 2; ++i)
            QTest::mouseClick(button(*editor, QStringLiteral("Add stage")), Qt::LeftButton);
        QCOMPARE(editor->stageTable()->rowCount(), 4);
        QCoreApplication::processEvents();
        // One scroll bar at most, the form's own vertical one: no table and not the form scrolls sideways.
        const auto* form = editor->findChild<QScrollArea*>();
        QVERIFY(form);
        QVERIFY(!form->horizontalScrollBar()->isVisible());
        for (const QTableWidget* table : {editor->stageTable(), editor->airTable(), editor->liftTable()}) {
            const QByteArray name = table->accessibleName().toUtf8();
            QVERIFY2(!table->horizontalScrollBar()->isVisible(), name);
            QVERIFY2(!table->verticalScrollBar()->isVisible(), name);
            QVERIFY2(table->horizontalHeader()->length() <= table->viewport()->width(), name);
            QVERIFY2(table->verticalHeader()->length() <= table->viewport()->height(), name);
            for (int c = 0; c < table->columnCount(); ++c) {
                const QTableWidgetItem* header = table->horizontalHeaderItem(c);
                QVERIFY2(header && header->toolTip().size() > header->text().size(), name);
                for (int row = 0; row < table->rowCount(); ++row) {
                    const QWidget* cell = table->cellWidget(row, c);
                    QVERIFY2(cell && cell->width() <= table->horizontalHeader()->sectionSize(c), name);
                    QVERIFY2(cell->width() >= cell->minimumWidth(), name);
                }
            }
        }
    }

    void externalChangesDoNotFightTheTypist()
    {
        open("4.1");
        QLineEdit* payload = editor->fieldEdit(QStringLiteral("payload_mass"));
        typeInto(payload, QStringLiteral("250.0"));
        QCOMPARE(payload->text(), QStringLiteral("250.0")); // not rewritten to "250"
        QCOMPARE(payload->cursorPosition(), 5);
        QVERIFY(doc->openExample(QStringLiteral("4.2")));
        QCOMPARE(payload->text(), QStringLiteral("200"));
        QCOMPARE(editor->stageTable()->rowCount(), 2);
        QCOMPARE(editor->fieldEdit(QStringLiteral("launch_mass"))->text(),
                 QStringLiteral("10000")); // derived
        QVERIFY(editor->fieldEdit(QStringLiteral("launch_mass"))->isReadOnly());
    }
};

QTEST_MAIN(TestScenarioEditor)
#include "tst_scenario_editor.moc"
