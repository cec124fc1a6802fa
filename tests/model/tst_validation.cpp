// Every rule the physics implies, each an error naming the field; and nothing non-finite ever leaves solve().
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>

#include <QTest>

#include <cmath>
#include <limits>
#include <random>

using namespace ascent::model;

Q_DECLARE_METATYPE(ascent::model::Scenario)
Q_DECLARE_METATYPE(ascent::model::Rule)

class TestValidation : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void rules_data();
    void rules();
    void liftScenariosThatAreValid();
    void examplesAreValid();
    void pitchOverThatCannotTurnWarns();
    void vacuumFigureWithoutNozzleWarns();
    void randomScenariosStayFinite();
};

namespace {
Scenario ex(const char* id)
{
    return textbookExample(id)->scenario;
}
} // namespace

void TestValidation::rules_data()
{
    QTest::addColumn<Scenario>("scenario");
    QTest::addColumn<QString>("field");
    QTest::addColumn<Rule>("rule");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    Scenario s;

    s = ex("4.1"), s.stages[0].structuralRatio = 1.2;
    QTest::addRow("ε above 1") << s << "stages[0].structural_ratio" << Rule::OpenUnitInterval;
    s = ex("4.1"), s.stages[0].structuralRatio = 0.0;
    QTest::addRow("ε zero") << s << "stages[0].structural_ratio" << Rule::OpenUnitInterval;
    s = ex("4.1"), s.stages[0].structuralRatio = nan;
    QTest::addRow("ε NaN") << s << "stages[0].structural_ratio" << Rule::Finite;
    s = ex("4.1"), s.payloadMass = -5;
    QTest::addRow("negative payload") << s << "payload_mass" << Rule::NonNegative;
    s = ex("4.1"), s.payloadMass = inf;
    QTest::addRow("infinite payload") << s << "payload_mass" << Rule::Finite;
    s = ex("4.1"), s.launchMass = 1e12;
    QTest::addRow("huge launch mass") << s << "launch_mass" << Rule::AtMost;
    s = ex("4.1"), s.launchMass = 50;
    QTest::addRow("payload above launch mass") << s << "launch_mass" << Rule::PayloadBelowLaunchMass;
    s = ex("4.1"), s.stages[0].massFlow = 0;
    QTest::addRow("zero mass flow") << s << "stages[0].mass_flow" << Rule::Positive;
    s = ex("4.1"), s.stages[0].massFlow = 30;
    QTest::addRow("does not lift off") << s << "stages[0].mass_flow" << Rule::LiftOff;
    s = ex("4.2"), s.stages[0].thrust = 90'000;
    QTest::addRow("does not lift off, by thrust") << s << "stages[0].thrust" << Rule::LiftOff;
    s = ex("4.2"), s.stages[1].massFlow.reset();
    QTest::addRow("thrust without mass flow") << s << "stages[1].mass_flow" << Rule::MassFlowRequired;
    s = ex("4.2"), s.stages.clear();
    QTest::addRow("no stages") << s << "stages" << Rule::AtLeastOneStage;
    s = ex("4.3"), s.stages.resize(9, s.stages[0]);
    QTest::addRow("too many stages") << s << "stages" << Rule::TooManyStages;
    s = ex("4.2"), s.stages[0].emptyMass.reset(), s.stages[0].stageMass = 7840,
    s.stages[0].propellantMass = 7840;
    QTest::addRow("propellant not below stage mass")
        << s << "stages[0].propellant_mass" << Rule::PropellantBelowStageMass;
    s = ex("4.2"), s.stages[1].emptyMass = -1;
    QTest::addRow("negative empty mass") << s << "stages[1].empty_mass" << Rule::Positive;
    s = ex("4.2"), s.stages[1].propellantMass.reset();
    QTest::addRow("propellant mass missing") << s << "stages[1].propellant_mass" << Rule::MassMissing;
    s = ex("4.2"), s.stages[1].structuralRatio = 0.2;
    QTest::addRow("both mass forms") << s << "stages[1].structural_ratio" << Rule::MassConflict;
    s = ex("4.3"), s.stages[0].isp.reset();
    QTest::addRow("no propulsion") << s << "stages[0].isp" << Rule::PropulsionMissing;
    s = ex("4.3"), s.stages[0].ispSeconds = 300;
    QTest::addRow("two propulsion keys") << s << "stages[0].isp_seconds" << Rule::PropulsionConflict;
    s = ex("4.3"), s.stages[0].isp = -3000;
    QTest::addRow("negative isp") << s << "stages[0].isp" << Rule::Positive;
    s = ex("4.3"), s.launchMass = 12000;
    QTest::addRow("launch mass with two stages") << s << "launch_mass" << Rule::LaunchMassNeedsSingleStage;
    s = ex("4.1"), s.g0 = 0;
    QTest::addRow("zero g0") << s << "g0" << Rule::Positive;
    s = ex("4.1"), s.stages[0].referenceArea = -1;
    QTest::addRow("negative reference area") << s << "stages[0].reference_area" << Rule::Positive;
    s = ex("4.1"), s.stages[0].dragTable = {{1.0, 0.3}, {0.5, 0.4}};
    QTest::addRow("drag table not increasing") << s << "stages[0].drag_coefficient[1][0]" << Rule::Increasing;
    s = ex("4.1"), s.pitchOver = PitchOver{10, 120, std::nullopt};
    QTest::addRow("pitch-over angle above 90°") << s << "pitch_over.flight_path_angle_deg" << Rule::AtMost;
    s = ex("4.1"),
    s.pitchOver = PitchOver{0, 80, std::nullopt}; // at rest there is nothing to turn: it was ignored
    QTest::addRow("pitch-over at lift-off") << s << "pitch_over.time" << Rule::Positive;
    // Thrust and Isp that each pass their bounds but give the other out of bounds (4.65): named for what
    // they give, not as the bound of the key typed (a thrust "at most 100000" was Isp's bound).
    s = ex("4.2"), s.stages[0].massFlow = 1e-3;
    QTest::addRow("thrust for the mass flow gives Isp too large")
        << s << "stages[0].thrust" << Rule::DerivedIspAtMost;
    s = ex("4.1"), s.stages[0].massFlow = 1e8;
    QTest::addRow("Isp by a huge mass flow gives thrust too large")
        << s << "stages[0].mass_flow" << Rule::DerivedThrustAtMost;

    // Lift: a stage of Example 4.1 with the polar's C_D0 and S, flown through a gravity turn.
    Scenario lift = ex("4.1");
    lift.atmosphere = AtmosphereModel::Us1976;
    lift.stages[0].dragCoefficient = 0.3, lift.stages[0].referenceArea = 0.5;
    lift.stages[0].inducedDragFactor = 0.4, lift.stages[0].liftCurveSlope = 3.0;
    lift.pitchOver = PitchOver{15, 85, std::nullopt};
    lift.angleOfAttackDeg = 2.0;
    s = lift, s.stages[0].inducedDragFactor = -0.1;
    QTest::addRow("negative k") << s << "stages[0].induced_drag_factor" << Rule::NonNegative;
    s = lift, s.stages[0].inducedDragFactor = nan;
    QTest::addRow("k NaN") << s << "stages[0].induced_drag_factor" << Rule::Finite;
    s = lift, s.stages[0].inducedDragFactor.reset(), s.stages[0].optimalLiftCoefficient = 0.0;
    QTest::addRow("C_L* zero") << s << "stages[0].optimal_lift_coefficient" << Rule::Positive;
    s = lift, s.stages[0].optimalLiftCoefficient = 0.5;
    QTest::addRow("k and C_L* both") << s << "stages[0].optimal_lift_coefficient" << Rule::PolarConflict;
    s = lift, s.stages[0].liftCurveSlope = inf;
    QTest::addRow("slope infinite") << s << "stages[0].lift_curve_slope" << Rule::Finite;
    s = lift, s.stages[0].liftCurveSlope = 1e3;
    QTest::addRow("slope huge") << s << "stages[0].lift_curve_slope" << Rule::AtMost;
    s = lift, s.stages[0].hypersonicLiftConstant = -1.0, s.stages[0].hypersonicDragConstant = 1.0;
    QTest::addRow("negative A") << s << "stages[0].hypersonic_lift_constant" << Rule::NonNegative;
    s = lift, s.stages[0].hypersonicLiftConstant = 2.0;
    QTest::addRow("A without B") << s << "stages[0].hypersonic_drag_constant" << Rule::LiftKeyMissing;
    s = lift, s.stages[0].hypersonicDragConstant = 2.0;
    QTest::addRow("B without A") << s << "stages[0].hypersonic_lift_constant" << Rule::LiftKeyMissing;
    s = lift, s.stages[0].inducedDragFactor.reset();
    QTest::addRow("slope without the polar") << s << "stages[0].induced_drag_factor" << Rule::LiftKeyMissing;
    s = lift, s.stages[0].dragCoefficient.reset();
    QTest::addRow("polar without C_D0") << s << "stages[0].drag_coefficient" << Rule::LiftKeyMissing;
    s = lift, s.stages[0].referenceArea.reset();
    QTest::addRow("polar without S") << s << "stages[0].reference_area" << Rule::LiftKeyMissing;
    s = lift, s.angleOfAttackDeg = 95.0;
    QTest::addRow("α above 90°") << s << "angle_of_attack_deg" << Rule::WithinPlusMinus;
    s = lift, s.angleOfAttackDeg = -91.0;
    QTest::addRow("α below −90°") << s << "angle_of_attack_deg" << Rule::WithinPlusMinus;
    s = lift, s.angleOfAttackDeg = nan;
    QTest::addRow("α NaN") << s << "angle_of_attack_deg" << Rule::Finite;
    s = lift, s.pitchOver.reset();
    QTest::addRow("α without a gravity turn") << s << "angle_of_attack_deg" << Rule::NeedsPitchOver;
}

void TestValidation::rules()
{
    QFETCH(Scenario, scenario);
    QFETCH(QString, field);
    QFETCH(Rule, rule);
    const Solution s = solve(scenario);
    QVERIFY(!s.ok());
    QCOMPARE(QString::fromStdString(s.errors.front().field), field);
    QCOMPARE(int(s.errors.front().rule), int(rule));
}

void TestValidation::liftScenariosThatAreValid()
{
    // The edges of the lift rules are allowed: k = 0 (lift without induced drag), α = ±90°, α = 0 without a
    // turn, the polar keys without an angle of attack, a drag table as C_D0 with C_L*.
    Scenario s = ex("4.1");
    s.atmosphere = AtmosphereModel::Us1976;
    s.stages[0].dragTable = {{0.0, 0.3}, {2.0, 0.5}};
    s.stages[0].referenceArea = 0.5;
    s.stages[0].optimalLiftCoefficient = 0.6;
    QVERIFY(solve(s).ok());
    s.angleOfAttackDeg = 0.0;
    QVERIFY(solve(s).ok());
    s.stages[0].optimalLiftCoefficient.reset();
    s.stages[0].inducedDragFactor = 0.0;
    s.stages[0].liftCurveSlope = 2.0;
    s.pitchOver = PitchOver{15, 85, std::nullopt};
    for (double alpha : {90.0, -90.0, 5.0}) {
        s.angleOfAttackDeg = alpha;
        const Solution solution = solve(s);
        QVERIFY2(solution.ok(), solution.errors.empty() ? "" : solution.errors.front().field.c_str());
    }
}

// A vacuum figure in air without a nozzle exit area: the thrust is the vacuum thrust all the way up (the
// flight is that of the same figure given as a sea-level one), and a warning on the stage's S_e says so.
// With S_e the flight differs (less thrust low down) and no warning; without air, or for a stage that
// ignites above about 31 km (p_a < 1 % of p_0), no warning either.
void TestValidation::vacuumFigureWithoutNozzleWarns()
{
    Scenario s = textbookExample("4.2")->scenario;
    s.atmosphere = AtmosphereModel::Us1976;
    Scenario seaLevel = s;
    s.stages[0].vacuumThrust = s.stages[0].thrust;
    s.stages[0].thrust.reset();
    const Solution bare = solve(s);
    QVERIFY(bare.ok());
    QCOMPARE(bare.warnings.size(), std::size_t(1));
    QCOMPARE(bare.warnings.front().field, std::string("stages[0].nozzle_exit_area"));
    QCOMPARE(bare.warnings.front().rule, Rule::VacuumFigureWithoutNozzle);
    const Solution same = solve(seaLevel);
    QVERIFY(bare.numerical && same.numerical);
    QCOMPARE(bare.numerical->stages.back().point.velocity,
             same.numerical->stages.back().point.velocity); // nothing changed
    s.stages[0].nozzleExitArea = 0.3;
    const Solution withNozzle = solve(s);
    QVERIFY(withNozzle.ok() && withNozzle.warnings.empty());
    QVERIFY(withNozzle.numerical->stages.back().point.velocity <
            same.numerical->stages.back().point.velocity);
    s.stages[0].nozzleExitArea.reset();
    s.atmosphere = AtmosphereModel::None;
    QVERIFY(solve(s).warnings.empty());
    // The second stage ignites at the first's burnout, 34 km up in vacuum's flight and higher in air: no
    // matter there.
    Scenario upper = seaLevel;
    upper.stages[1].vacuumThrust = upper.stages[1].thrust;
    upper.stages[1].thrust.reset();
    const Solution high = solve(upper);
    QVERIFY(high.ok());
    QVERIFY(high.numerical && high.numerical->stages.size() == 2);
    QVERIFY(high.numerical->stages[0].point.altitude > 31000.0);
    QVERIFY(high.warnings.empty());
}

// A pitch-over after the rocket has fallen back (a vertical flight's apogee of Example 4.1 is at 185 s) turns
// nothing: the solve goes on, vertical, and says so in a warning naming the field; before the apogee no
// warning.
void TestValidation::pitchOverThatCannotTurnWarns()
{
    Scenario s = textbookExample("4.1")->scenario;
    s.pitchOver = PitchOver{250, 80, std::nullopt};
    const Solution late = solve(s);
    QVERIFY(late.ok());
    QCOMPARE(late.warnings.size(), std::size_t(1));
    QCOMPARE(late.warnings.front().field, std::string("pitch_over.time"));
    QCOMPARE(late.warnings.front().rule, Rule::PitchOverNotFlown);
    QVERIFY(late.numerical && !late.numerical->pitchOverTime);
    s.pitchOver = PitchOver{100, 80, std::nullopt};
    const Solution early = solve(s);
    QVERIFY(early.ok() && early.warnings.empty());
    QVERIFY(early.numerical && early.numerical->pitchOverTime);
}

void TestValidation::examplesAreValid()
{
    for (const TextbookExample& e : textbookExamples())
        QVERIFY2(solve(e.scenario).ok(), e.id.c_str());
}

void TestValidation::randomScenariosStayFinite()
{
    std::mt19937_64 random(42);
    const double specials[] = {0.0,
                               -1.0,
                               1e-300,
                               1e300,
                               std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::infinity(),
                               1e-9,
                               0.5,
                               1.0,
                               1e9};
    auto value = [&]() -> std::optional<double> {
        switch (random() % 4) {
        case 0:
            return std::nullopt;
        case 1:
            return specials[random() % std::size(specials)];
        default:
            return std::exp(std::uniform_real_distribution<double>(-5, 12)(random));
        }
    };
    int valid = 0;
    for (int n = 0; n < 20000; ++n) {
        Scenario s;
        s.samples = 50;
        s.gravity = GravityModel(random() % 2);
        s.payloadMass = value().value_or(0.0);
        if (random() % 5 == 0)
            s.launchMass = value();
        const int stages = int(random() % 4);
        for (int i = 0; i < stages; ++i) {
            StageInput st;
            st.emptyMass = value();
            st.propellantMass = value();
            st.stageMass = random() % 2 ? value() : std::nullopt;
            st.structuralRatio =
                random() % 2 ? std::optional<double>(std::uniform_real_distribution<>(-0.1, 1.1)(random))
                             : std::nullopt;
            st.isp = value();
            st.massFlow = value();
            s.stages.push_back(st);
        }
        const Solution sol = solve(s);
        if (!sol.ok())
            continue;
        ++valid;
        auto finite = [](const std::optional<double>& x) { return !x || std::isfinite(*x); };
        QVERIFY(std::isfinite(sol.idealVelocity));
        QVERIFY(finite(sol.burnoutVelocity) && finite(sol.burnoutAltitude) && finite(sol.apogeeAltitude));
        for (double x : sol.curves.altitude)
            QVERIFY(std::isfinite(x));
        for (double x : sol.curves.velocity)
            QVERIFY(std::isfinite(x));
    }
    QVERIFY(valid > 100);
}

QTEST_APPLESS_MAIN(TestValidation)
#include "tst_validation.moc"
