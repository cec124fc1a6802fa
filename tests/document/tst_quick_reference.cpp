// Help → Equations of the chapter: every equation with its number, in correct characters in both languages
// (a number like "4.22–4.25" holds an en dash, which must not come out as Latin-1 mojibake).
#include <ascent/document/language.hpp>
#include <ascent/document/quick_reference.hpp>

#include <QTest>

using namespace ascent;

class TestQuickReference : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void numbersInTheirCharacters_data()
    {
        QTest::addColumn<QString>("language");
        QTest::newRow("English") << QStringLiteral("en");
        QTest::newRow("Czech") << QStringLiteral("cs");
    }
    void numbersInTheirCharacters()
    {
        QFETCH(QString, language);
        ui::Language::apply(language);
        const QString html = ui::QuickReference::html();
        QVERIFY(html.contains(QStringLiteral("4.22–4.25")));
        QVERIFY(!html.contains(QStringLiteral("â")));
        QVERIFY(!html.contains(QChar::ReplacementCharacter));
        for (const char* number : {"4.8", "4.13", "4.87", "4.100", "4.110"})
            QVERIFY2(html.contains(QLatin1String(number)), number);
        ui::Language::apply(QStringLiteral("en"));
    }
};

QTEST_MAIN(TestQuickReference)
#include "tst_quick_reference.moc"
