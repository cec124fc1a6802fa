// Every broken rule in words: the field path, the quantity, the rule, the numbers; in both languages.
#include <ascent/document/language.hpp>
#include <ascent/document/messages.hpp>
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>

#include <QTest>

using namespace ascent;
using model::Rule;

Q_DECLARE_METATYPE(ascent::model::Issue)

class TestMessages : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { ui::Language::apply(QStringLiteral("en")); }
    void english_data();
    void english();
    void everyRuleHasWords();
    void czech();
    void liftOffSentence();
};

void TestMessages::english_data()
{
    QTest::addColumn<model::Issue>("issue");
    QTest::addColumn<QStringList>("mustSay");
    auto row = [](const char* name, model::Issue i, QStringList say) {
        QTest::addRow("%s", name) << i << say;
    };
    row("ε", {"stages[0].structural_ratio", Rule::OpenUnitInterval, 1.2, 0},
        {"stages[0].structural_ratio", "structural ratio ε of stage 1", "between 0 and 1", "1.2"});
    row("negative payload", {"payload_mass", Rule::NonNegative, -5, 0},
        {"payload_mass", "payload mass", "-5"});
    row("zero mass flow", {"stages[1].mass_flow", Rule::Positive, 0, 0},
        {"mass flow", "stage 2", "greater than zero"});
    row("NaN", {"g0", Rule::Finite, 0, 0}, {"g0", "finite"});
    row("huge", {"launch_mass", Rule::AtMost, 1e12, 1e9}, {"launch_mass", "at most"});
    row("propellant", {"stages[0].propellant_mass", Rule::PropellantBelowStageMass, 8000, 7840},
        {"less than the stage mass", "7,840", "8,000"});
    row("no stages", {"stages", Rule::AtLeastOneStage, 0, 1}, {"at least one stage"});
    row("too many", {"stages", Rule::TooManyStages, 9, 8}, {"at most 8 stages are supported"});
    row("thrust needs mass flow", {"stages[1].mass_flow", Rule::MassFlowRequired, 0, 0}, {"thrust"});
    row("launch mass", {"launch_mass", Rule::LaunchMassNeedsSingleStage, 5, 0}, {"single stage"});
    row("angle of attack range", {"angle_of_attack_deg", Rule::WithinPlusMinus, -95, 90},
        {"angle_of_attack_deg", "angle of attack α", "−90 and 90", "-95"});
    row("k and C_L*", {"stages[1].optimal_lift_coefficient", Rule::PolarConflict, 0, 0},
        {"C_L* of stage 2", "not both"});
    row("lift without C_D0", {"stages[0].drag_coefficient", Rule::LiftKeyMissing, 0, 0},
        {"drag coefficient C_D of stage 1", "lift and polar keys"});
    row("α without a turn", {"angle_of_attack_deg", Rule::NeedsPitchOver, 5, 0}, {"pitch_over"});
    row("pitch-over falling", {"pitch_over.time", Rule::PitchOverNotFlown, 250, 0},
        {"pitch_over.time", "250", "not climbing"});
    row("vacuum figure without S_e", {"stages[0].nozzle_exit_area", Rule::VacuumFigureWithoutNozzle, 0, 0},
        {"stages[0].nozzle_exit_area", "nozzle exit area S_e of stage 1", "vacuum figure",
         "F = F_vac − p_a S_e"});
    row("Isp from thrust", {"stages[0].thrust", Rule::DerivedIspAtMost, 6e8, 1e5},
        {"thrust F of stage 1", "I_sp = F / ṁ_P", "600,000,000", "100,000"});
    row("thrust from Isp", {"stages[0].mass_flow", Rule::DerivedThrustAtMost, 1.2e11, 1e10},
        {"mass flow", "F = I_sp · ṁ_P", "10,000,000,000"});
    row("k named", {"stages[0].induced_drag_factor", Rule::NonNegative, -1, 0}, {"induced-drag factor k"});
    row("slope named", {"stages[0].lift_curve_slope", Rule::Finite, 0, 0}, {"lift-curve slope C_L^α"});
    row("A named", {"stages[0].hypersonic_lift_constant", Rule::Finite, 0, 0},
        {"hypersonic lift constant A"});
    row("B named", {"stages[0].hypersonic_drag_constant", Rule::Finite, 0, 0},
        {"hypersonic drag constant B"});
}

void TestMessages::english()
{
    QFETCH(model::Issue, issue);
    QFETCH(QStringList, mustSay);
    const QString text = ui::Messages::describe(issue);
    for (const QString& s : mustSay)
        QVERIFY2(text.contains(s), qPrintable(text + QStringLiteral(" lacks ") + s));
}

void TestMessages::everyRuleHasWords()
{
    for (int r = int(Rule::Finite); r <= int(Rule::VacuumFigureWithoutNozzle); ++r) // the first to the last
        QVERIFY2(!ui::Messages::rule({"x", Rule(r), 1, 2}).isEmpty(), qPrintable(QString::number(r)));
}

void TestMessages::czech()
{
    ui::Language::apply(QStringLiteral("cs"));
    const QString text =
        ui::Messages::describe({"stages[0].structural_ratio", Rule::OpenUnitInterval, 1.2, 0});
    ui::Language::apply(QStringLiteral("en"));
    QVERIFY2(text.contains(QStringLiteral("konstrukční číslo")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("1,2")), qPrintable(text));
    QVERIFY(text.contains(QStringLiteral("stages[0].structural_ratio")));
}

void TestMessages::liftOffSentence()
{
    model::Scenario s = model::textbookExample("4.1")->scenario;
    s.stages[0].massFlow = 30.0; // 36 kN < 39.2 kN
    const model::Solution solution = model::solve(s);
    QVERIFY(!solution.ok());
    const QString text = ui::Messages::describe(solution.errors.front());
    QVERIFY2(text.contains(QStringLiteral("does not lift off: thrust 36,000 N < weight 39,226.6 N")),
             qPrintable(text));
}

QTEST_MAIN(TestMessages)
#include "tst_messages.moc"
