// Staging: the optimiser against grid searches, the single-stage equivalent, Example 4.3.
#include "tolerance.hpp"

#include <ascent/model/mass_budget.hpp>
#include <ascent/model/rocket_equation.hpp>
#include <ascent/model/solution.hpp>
#include <ascent/model/staging.hpp>
#include <ascent/model/textbook.hpp>

#include <QTest>

using namespace ascent::model;

namespace {
Stage stage(double mass, double eps, double isp)
{
    return Stage{eps * mass, (1 - eps) * mass, isp,         std::nullopt, std::nullopt,
                 {},         std::nullopt,     std::nullopt};
}
} // namespace

class TestStaging : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void example43Optimum();
    void twoStageOptimumBeatsGrid_data();
    void twoStageOptimumBeatsGrid();
    void threeStageOptimumBeatsGrid();
    void optimumDropsUselessStage();
    void singleStageEquivalent();
    void tsiolkovskyAgainstIntegration();
    void massRatioFromRatios();
    void figure411Point();
    void sweepPeaksAtOptimum();
    void sweepEqualsBuiltVehicles();
    void optimalUpperSweepAgainstGrid();
};

void TestStaging::example43Optimum()
{
    const Solution s = solve(textbookExample("4.3")->scenario);
    QVERIFY(s.optimalStaging);
    ASCENT_COMPARE_NEAR(s.optimalStaging->stageMasses[1], 200 * (std::sqrt(50.0) - 1), 1e-12);
    ASCENT_COMPARE_NEAR(s.optimalStaging->stageMasses[0], 9800 - 200 * (std::sqrt(50.0) - 1), 1e-12);
    ASCENT_COMPARE_NEAR(s.optimalStaging->idealVelocity, 6966.6853, 1e-8);
    // With equal ε and Isp the optimum has equal payload ratios.
    ASCENT_COMPARE_NEAR(s.optimalStaging->payloadRatios[0], 0.164716, 1e-5);
    ASCENT_COMPARE_NEAR(s.optimalStaging->payloadRatios[1], 0.164716, 1e-5);
    ASCENT_COMPARE_NEAR(s.idealVelocity, 6412.6651, 1e-8);
}

void TestStaging::twoStageOptimumBeatsGrid_data()
{
    QTest::addColumn<double>("eps1");
    QTest::addColumn<double>("isp1");
    QTest::addColumn<double>("eps2");
    QTest::addColumn<double>("isp2");
    QTest::addRow("equal stages") << 0.2 << 3000.0 << 0.2 << 3000.0;
    QTest::addRow("better upper engine") << 0.1 << 2600.0 << 0.12 << 4400.0;
    QTest::addRow("heavy first stage") << 0.3 << 2800.0 << 0.08 << 3100.0;
}

void TestStaging::twoStageOptimumBeatsGrid()
{
    QFETCH(double, eps1);
    QFETCH(double, isp1);
    QFETCH(double, eps2);
    QFETCH(double, isp2);
    const Vehicle v{200.0, {stage(6000, eps1, isp1), stage(3800, eps2, isp2)}};
    const auto opt = optimalStaging(v);
    QVERIFY(opt);
    ASCENT_COMPARE_NEAR(opt->stageMasses[0] + opt->stageMasses[1], 9800.0, 1e-12);
    ASCENT_COMPARE_NEAR(idealVelocity(withStageMasses(v, opt->stageMasses)), opt->idealVelocity, 1e-12);
    double best = 0, bestM2 = 0;
    for (int k = 1; k < 98000; ++k) {
        const double m2 = 0.1 * k;
        const double dv = idealVelocity(withStageMasses(v, {9800 - m2, m2}));
        QVERIFY(dv <= opt->idealVelocity + 1e-9);
        if (dv > best)
            best = dv, bestM2 = m2;
    }
    ASCENT_COMPARE_NEAR(opt->idealVelocity, best, 1e-9);
    QVERIFY(std::abs(opt->stageMasses[1] - bestM2) < 1.0);
}

void TestStaging::threeStageOptimumBeatsGrid()
{
    const Vehicle v{100.0, {stage(20000, 0.12, 2700), stage(5000, 0.1, 3200), stage(1500, 0.15, 4200)}};
    const auto opt = optimalStaging(v);
    QVERIFY(opt);
    const double total = 26500;
    double best = 0;
    for (int i = 1; i < 400; ++i)
        for (int j = 1; i + j < 400; ++j) {
            const double m2 = total * i / 400, m3 = total * j / 400;
            const double dv = idealVelocity(withStageMasses(v, {total - m2 - m3, m2, m3}));
            QVERIFY(dv <= opt->idealVelocity + 1e-9);
            best = std::max(best, dv);
        }
    QVERIFY(opt->idealVelocity - best <
            1.0); // the grid is coarse (66 kg); the optimum lies between its nodes
    ASCENT_COMPARE_NEAR(idealVelocity(withStageMasses(v, opt->stageMasses)), opt->idealVelocity, 1e-12);
}

void TestStaging::optimumDropsUselessStage()
{
    // A second stage with a poor engine and a heavy structure does not pay for its mass.
    const Vehicle v{10.0, {stage(900, 0.1, 4000), stage(90, 0.6, 500)}};
    const auto opt = optimalStaging(v);
    QVERIFY(opt);
    QCOMPARE(opt->stageMasses[1], 0.0);
    ASCENT_COMPARE_NEAR(opt->idealVelocity, idealVelocity(4000, 1000, 10 + 0.1 * 990), 1e-12);
}

void TestStaging::singleStageEquivalent()
{
    const Solution s = solve(textbookExample("4.3")->scenario);
    ASCENT_COMPARE_NEAR(*s.singleStageIdealVelocity, -3000 * std::log(0.2 + 0.8 * 0.02), 1e-12); // step 1 c)
    Scenario different = textbookExample("4.3")->scenario;
    different.stages[1].isp = 3500.0;
    QVERIFY(!solve(different).singleStageIdealVelocity);
}

void TestStaging::tsiolkovskyAgainstIntegration()
{
    // Meshchersky (4.5) without external forces: m dV/dt = W ṁ; integrate over the mass.
    const double w = 2800, m0 = 5000, mf = 1400;
    const int steps = 200000;
    double v = 0;
    const double dm = (m0 - mf) / steps;
    for (int k = 0; k < steps; ++k) {
        const double m = m0 - (k + 0.5) * dm; // midpoint rule on dV = W dm / m
        v += w * dm / m;
    }
    ASCENT_COMPARE_NEAR(idealVelocity(w, m0, mf), v, 1e-9);
}

void TestStaging::massRatioFromRatios()
{
    // (4.86) against the masses themselves.
    const MassRatios r = ratiosOf({300.0, 2700.0, 150.0});
    ASCENT_COMPARE_NEAR(ascent::model::massRatioFromRatios(r.payloadRatio, r.structuralRatio), r.massRatio,
                        1e-14);
    ASCENT_COMPARE_NEAR(r.emptyFraction + r.propellantFraction + r.payloadFraction, 1.0, 1e-15); // (4.74)
    ASCENT_COMPARE_NEAR(emptyMassFromPropellant(2700, r.structuralRatio), 300, 1e-14);           // (4.84)
    ASCENT_COMPARE_NEAR(payloadMassFromPropellant(2700, r.payloadRatio, r.structuralRatio), 150,
                        1e-14);                                              // (4.85)
    ASCENT_COMPARE_NEAR(payloadRatioFromFraction(0.02), 0.02 / 0.98, 1e-14); // (4.81)
}

void TestStaging::figure411Point()
{
    ASCENT_COMPARE_NEAR(3000 * finalVelocityPerIsp(0.05, 0.1), 5837.73, 1e-6);
}

void TestStaging::sweepPeaksAtOptimum()
{
    const Solution s = solve(textbookExample("4.3")->scenario);
    QCOMPARE(int(s.stagingCurve.size()), 1000);
    auto best = std::max_element(s.stagingCurve.begin(), s.stagingCurve.end(),
                                 [](auto a, auto b) { return a.idealVelocity < b.idealVelocity; });
    QVERIFY(std::abs(best->upperStagesMass - s.optimalStaging->stageMasses[1]) < 9800.0 / 1000);
    QVERIFY(best->idealVelocity <= s.optimalStaging->idealVelocity);
}

void TestStaging::sweepEqualsBuiltVehicles()
{
    // The sweep's direct sum against vehicles built with those masses, for three different stages.
    const Vehicle v{100.0, {stage(20000, 0.12, 2700), stage(5000, 0.1, 3200), stage(1500, 0.15, 4200)}};
    const auto sweep = stagingSweep(v, 257);
    QCOMPARE(int(sweep.size()), 257);
    for (const StagingPoint& p : sweep) {
        const double x = p.upperStagesMass;
        const Vehicle built = withStageMasses(v, {26500 - x, x * 5000 / 6500, x * 1500 / 6500});
        ASCENT_COMPARE_NEAR(p.idealVelocity, idealVelocity(built), 1e-12);
    }
}

// The curve of the upper stages split optimally, against a grid search of that split at each of its masses;
// its top is the optimum of the whole vehicle, and it never lies below the curve of the given proportions.
void TestStaging::optimalUpperSweepAgainstGrid()
{
    const Vehicle v{100.0, {stage(20000, 0.12, 2700), stage(5000, 0.1, 3200), stage(1500, 0.15, 4200)}};
    const double total = 26500;
    const auto curve = optimalUpperStagingSweep(v, 1000);
    QCOMPARE(int(curve.size()), 1000);
    const auto given = stagingSweep(v, 1000);
    for (std::size_t k = 0; k < curve.size(); k += 37) {
        const double upper = curve[k].upperStagesMass;
        QVERIFY(upper > 0.0 && upper < total);
        QVERIFY(k == 0 || upper > curve[k - 1].upperStagesMass);
        double best = 0.0;                // the split of `upper` between stages 2 and 3, on a grid of 4000
        for (int j = 0; j <= 4000; ++j) { // an upper stage of no mass included
            const double m2 = upper * j / 4000;
            best = std::max(best, idealVelocity(withStageMasses(v, {total - upper, m2, upper - m2})));
        }
        QVERIFY2(
            curve[k].idealVelocity >= best - 1e-9 && curve[k].idealVelocity - best < 0.01,
            qPrintable(
                QStringLiteral("%1 kg: %2 against %3").arg(upper).arg(curve[k].idealVelocity).arg(best)));
        // The given proportions at the same mass (the nearest sample) are a split too, so never better.
        const auto near = std::min_element(given.begin(), given.end(), [upper](auto a, auto b) {
            return std::abs(a.upperStagesMass - upper) < std::abs(b.upperStagesMass - upper);
        });
        const double proportions =
            idealVelocity(withStageMasses(v, {total - upper, upper * 5000 / 6500, upper * 1500 / 6500}));
        QVERIFY(curve[k].idealVelocity >= proportions - 1e-9);
        // The curve of the given proportions at its nearest sample (26.5 kg apart at most) lies no higher,
        // give or take what 26.5 kg moves it.
        const double slope =
            std::abs((near + 1 < given.end() ? (near + 1)->idealVelocity : near->idealVelocity) -
                     (near > given.begin() ? (near - 1)->idealVelocity : near->idealVelocity));
        QVERIFY2(near->idealVelocity <= curve[k].idealVelocity + slope + 1e-9,
                 qPrintable(QStringLiteral("%1 kg").arg(upper)));
    }
    const auto opt = optimalStaging(v);
    const auto top = std::max_element(curve.begin(), curve.end(),
                                      [](auto a, auto b) { return a.idealVelocity < b.idealVelocity; });
    QVERIFY(top->idealVelocity <= opt->idealVelocity + 1e-9);
    QVERIFY(opt->idealVelocity - top->idealVelocity < 1e-3);
    ASCENT_COMPARE_NEAR(top->upperStagesMass, opt->stageMasses[1] + opt->stageMasses[2], 1e-2);
    // solve() keeps 250 samples of it: their polyline passes within 0.1 % of the curve's span of 1000 (a
    // pixel of a chart 800 px high is 0.15 %).
    const auto coarse = optimalUpperStagingSweep(v, 250);
    const double span = top->idealVelocity - curve.front().idealVelocity;
    for (const StagingPoint& p : curve) {
        const auto after =
            std::lower_bound(coarse.begin() + 1, coarse.end() - 1, p.upperStagesMass,
                             [](const StagingPoint& a, double m) { return a.upperStagesMass < m; });
        const auto before = after - 1;
        const double t = std::clamp((p.upperStagesMass - before->upperStagesMass) /
                                        (after->upperStagesMass - before->upperStagesMass),
                                    0.0, 1.0);
        const double drawn = before->idealVelocity + t * (after->idealVelocity - before->idealVelocity);
        if (p.upperStagesMass >= coarse.front().upperStagesMass &&
            p.upperStagesMass <= coarse.back().upperStagesMass)
            QVERIFY2(
                std::abs(drawn - p.idealVelocity) < 1e-3 * span,
                qPrintable(
                    QStringLiteral("%1 kg: %2 m/s off").arg(p.upperStagesMass).arg(drawn - p.idealVelocity)));
    }
    QVERIFY(optimalUpperStagingSweep(Vehicle{100.0, {stage(20000, 0.12, 2700), stage(5000, 0.1, 3200)}}, 100)
                .empty());
}

QTEST_APPLESS_MAIN(TestStaging)
#include "tst_staging.moc"
