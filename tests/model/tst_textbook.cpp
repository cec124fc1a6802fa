// Every value the book prints in Examples 4.1–4.3, to its printed precision, and the right value where the
// book errs (independent values from the reference, computed outside this project).
#include "tolerance.hpp"

#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>

#include <QTest>

using namespace ascent::model;

class TestTextbook : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void printedValues_data();
    void printedValues();
    void completedValues_data();
    void completedValues();
    void everyPrintedValueIsChecked();
    void agreementRule_data();
    void agreementRule();
};

namespace {
std::optional<PrintedValue> find(const std::string& id, const std::string& symbol,
                                 const std::string& equation)
{
    const auto example = textbookExample(id);
    const TextbookCheck check = checkTextbook(id, solve(example->scenario));
    for (const PrintedValue& p : check.printed)
        if (p.symbol == symbol && p.equation == equation)
            return p;
    return std::nullopt;
}
} // namespace

void TestTextbook::printedValues_data()
{
    QTest::addColumn<QString>("example");
    QTest::addColumn<QString>("symbol");
    QTest::addColumn<QString>("equation");
    QTest::addColumn<QString>("printed");
    QTest::addColumn<double>("independent");
    QTest::addColumn<bool>("agrees");
    auto row = [](const char* name, const char* ex, const char* sym, const char* eq, const char* printed,
                  double value, bool agrees = true) {
        QTest::addRow("%s", name) << QString(ex) << QString::fromUtf8(sym) << QString(eq) << QString(printed)
                                  << value << agrees;
    };
    row("4.1 a) propellant mass", "4.1", "m_P", "4.73, 4.82", "3120", 3120.0);
    row("4.1 b) burn time", "4.1", "t_f", "4.99", "78", 78.0);
    row("4.1 c) burnout velocity", "4.1", "V_f", "4.100", "1052.035", 1052.0345792);
    row("4.1 d) burnout mass", "4.1", "m_f", "4.73", "880", 880.0);
    row("4.1 e) mass ratio", "4.1", "μ", "4.76", "4.54546", 50.0 / 11.0);
    row("4.1 f) burnout altitude", "4.1", "h_f", "4.104", "23795.2", 23795.19856);
    row("4.1 k) apogee (4.109)", "4.1", "h_max", "4.109", "80225", 80225.10866);
    row("4.1 k) apogee energy method: erratum", "4.1", "h_max", "4.110", "80255", 80225.10866, false);
    row("4.2 a) Isp1", "4.2", "I_sp1", "4.65", "3000", 3000.0);
    row("4.2 a) Isp2", "4.2", "I_sp2", "4.65", "2300", 2300.0);
    row("4.2 b) t_f1", "4.2", "t_f1", "4.99", "31.3600", 31.36);
    row("4.2 b) t_f2", "4.2", "t_f2", "4.99", "26.1333", 1568.0 / 60.0);
    row("4.2 b) t_f", "4.2", "t_f", "4.99", "57.4933", 31.36 + 1568.0 / 60.0);
    row("4.2 c) m_PL1", "4.2", "m_PL1", "4.88", "2160", 2160.0);
    row("4.2 c) m_PL2", "4.2", "m_PL2", "4.88", "200", 200.0);
    row("4.2 d) m_01", "4.2", "m_01", "4.88", "10000", 10000.0);
    row("4.2 d) m_02", "4.2", "m_02", "4.88", "2160", 2160.0);
    row("4.2 f) V_f1", "4.2", "V_f1", "4.96", "2653", 2652.6030445);
    row("4.2 h) V_f2", "4.2", "V_f2", "4.96", "5374", 5373.3433825);
    row("4.2 k) h_f1", "4.2", "h_f1", "4.103", "34081", 34080.82506);
    row("4.2 m) h_f2: erratum", "4.2", "h_f2", "4.103", "61465", 130786.84823, false);
    row("4.3 1c) single stage V_f,1", "4.3", "V_f,1", "4.87", "4597", 4597.4306);
    row("4.3 1d) m0", "4.3", "m_0", "4.75", "10000", 10000.0);
    row("4.3 1e) mE", "4.3", "m_E", "4.82", "1960", 1960.0);
    row("4.3 1e) m̂E", "4.3", "m̂_E", "4.75", "0.196", 0.196);
    row("4.3 1f) mP", "4.3", "m_P", "4.73", "7840", 7840.0);
    row("4.3 1f) m̂P", "4.3", "m̂_P", "4.75", "0.784", 0.784);
    row("4.3 1g) existence equation", "4.3", "m̂_E + m̂_P + m̂_PL", "4.74", "1", 1.0);
    row("4.3 2a) m1 + m2", "4.3", "m_1 + m_2", "4.73", "9800", 9800.0);
    row("4.3 2a) m2 as chosen", "4.3", "m_2", "", "3300", 3300.0);
    row("4.3 2a) m1", "4.3", "m_1", "", "6500", 6500.0);
    row("4.3 2b) m01", "4.3", "m_01", "4.88", "10000", 10000.0);
    row("4.3 2b) m02", "4.3", "m_02", "4.88", "3500", 3500.0);
    row("4.3 2c) m_PL1", "4.3", "m_PL1", "4.88", "3500", 3500.0);
    row("4.3 2c) m_PL2", "4.3", "m_PL2", "4.88", "200", 200.0);
}

void TestTextbook::printedValues()
{
    QFETCH(QString, example);
    QFETCH(QString, symbol);
    QFETCH(QString, equation);
    QFETCH(QString, printed);
    QFETCH(double, independent);
    QFETCH(bool, agrees);
    const auto value = find(example.toStdString(), symbol.toStdString(), equation.toStdString());
    QVERIFY2(value, "the example has no such printed value");
    QCOMPARE(QString::fromStdString(value->printed), printed);
    QCOMPARE(value->agrees, agrees);
    QCOMPARE(value->erratum != Erratum::None, !agrees);
    // The computed value is the right one, to the reference's precision (8 significant digits at least).
    ASCENT_COMPARE_NEAR(value->computed, independent, 1e-8);
}

void TestTextbook::completedValues_data()
{
    QTest::addColumn<QString>("example");
    QTest::addColumn<QString>("symbol");
    QTest::addColumn<QString>("equation");
    QTest::addColumn<double>("independent");
    auto row = [](const char* ex, const char* sym, const char* eq, double value) {
        QTest::addRow("%s %s", ex, sym) << QString(ex) << QString::fromUtf8(sym) << QString(eq) << value;
    };
    row("4.1", "t_max", "4.108", 185.2776717);
    row("4.2", "h_max", "4.110", 1602890.936);
    row("4.2", "t_max", "4.105", 605.42187);
    // The book's numbers: μ_i (4.89) and λ_i (4.91) for the lower stages, μ_n (4.90) and λ_n (4.92) for the
    // top one, m_Ei from ε_i (4.93) and ε_n (4.94).
    row("4.3", "λ", "4.81", 1.0 / 49.0);
    row("4.3", "m_E1", "4.93", 1300.0);
    row("4.3", "m_P1", "4.73", 5200.0);
    row("4.3", "m_E2", "4.94", 660.0);
    row("4.3", "m_P2", "4.73", 2640.0);
    row("4.3", "μ_1", "4.89", 10000.0 / 4800.0);
    row("4.3", "μ_2", "4.90", 3500.0 / 860.0);
    row("4.3", "λ_1", "4.91", 3500.0 / 6500.0);
    row("4.3", "λ_2", "4.92", 200.0 / 3300.0);
    row("4.3", "V_f", "4.13", 6412.6651);
    row("4.3", "m_2,opt", "", 1214.2136);
    row("4.3", "V_f,opt", "4.13", 6966.6853);
}

void TestTextbook::completedValues()
{
    QFETCH(QString, example);
    QFETCH(QString, symbol);
    QFETCH(QString, equation);
    QFETCH(double, independent);
    const auto e = textbookExample(example.toStdString());
    const TextbookCheck check = checkTextbook(e->id, solve(e->scenario));
    for (const CompletedValue& c : check.completed)
        if (QString::fromStdString(c.symbol) == symbol) {
            QCOMPARE(QString::fromStdString(c.equation), equation);
            ASCENT_COMPARE_NEAR(c.computed, independent, 1e-7);
            return;
        }
    QFAIL("no such completed value");
}

void TestTextbook::everyPrintedValueIsChecked()
{
    // 8 values in 4.1, 13 in 4.2, 14 in 4.3: the rows above cover every one of them.
    const int expected[] = {8, 13, 14};
    int k = 0;
    for (const TextbookExample& e : textbookExamples()) {
        const Solution s = solve(e.scenario);
        QVERIFY(s.ok());
        QCOMPARE(int(checkTextbook(e.id, s).printed.size()), expected[k++]);
    }
}

void TestTextbook::agreementRule_data()
{
    QTest::addColumn<QString>("printed");
    QTest::addColumn<double>("computed");
    QTest::addColumn<bool>("agrees");
    QTest::addRow("one unit up") << "5374" << 5373.0 << true;
    QTest::addRow("0.66 below") << "5374" << 5373.34 << true;
    QTest::addRow("past one unit") << "5374" << 5372.9 << false;
    QTest::addRow("rounded up last digit") << "4.54546" << 4.5454545 << true;
    QTest::addRow("decimals count") << "31.3600" << 31.3601 << true;
    QTest::addRow("decimals count, off") << "31.3600" << 31.3602 << false;
    QTest::addRow("one digit wrong") << "80255" << 80225.1 << false;
}

void TestTextbook::agreementRule()
{
    QFETCH(QString, printed);
    QFETCH(double, computed);
    QFETCH(bool, agrees);
    QCOMPARE(agreesWithPrinted(printed.toStdString(), computed), agrees);
}

QTEST_APPLESS_MAIN(TestTextbook)
#include "tst_textbook.moc"
