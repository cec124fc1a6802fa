// Aerodynamic forces, similarity numbers, regimes and the analytic polar (4.26–4.46), checked against hand
// values, kinetic theory and a grid search rather than against the formulas restated.
#include "tolerance.hpp"

#include <ascent/model/aerodynamics.hpp>
#include <ascent/model/atmosphere.hpp>

#include <QTest>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <vector>

using namespace ascent::model;

Q_DECLARE_METATYPE(FlowRegime)
Q_DECLARE_METATYPE(SpeedBand)
Q_DECLARE_METATYPE(std::vector<MachDrag>)

namespace {
constexpr double gasConstant = 8314.32 / 28.9644;  // R of air [J/(kg·K)]
constexpr double boltzmannConstant = 1.380622e-23; // k of the 1976 standard [J/K]
constexpr double collisionDiameter = 3.65e-10;     // σ of air molecules in the 1976 standard [m]
constexpr double degree = std::numbers::pi / 180.0;

// (C_L/C_D) of the polar written out, as a person checking the book would.
double liftToDragOfPolar(double zeroLiftDrag, double inducedDragFactor, double lift)
{
    return lift / (zeroLiftDrag + inducedDragFactor * lift * lift);
}
} // namespace

class TestAerodynamics : public QObject {
    Q_OBJECT

private slots:
    void forces_data();
    void forces();
    void machAndReynolds_data();
    void machAndReynolds();
    void outsideDomainIsEmpty();
    void knudsenFromKineticTheory_data();
    void knudsenFromKineticTheory();
    void knudsenAgainstHardSpheres();
    void boundaryLayerKnudsen_data();
    void boundaryLayerKnudsen();
    void flowRegimes_data();
    void flowRegimes();
    void speedBands_data();
    void speedBands();
    void polarOptimumByGridSearch_data();
    void polarOptimumByGridSearch();
    void polarIdentities_data();
    void polarIdentities();
    void hypersonicExponent_data();
    void hypersonicExponent();
    void hypersonicCoefficients_data();
    void hypersonicCoefficients();
    void dragTable_data();
    void dragTable();
    void sampledPolar_data();
    void sampledPolar();
    void sampledPolarOutsideDomain_data();
    void sampledPolarOutsideDomain();
};

void TestAerodynamics::forces_data()
{
    QTest::addColumn<double>("coefficient");
    QTest::addColumn<double>("density");
    QTest::addColumn<double>("speed");
    QTest::addColumn<double>("area");
    QTest::addColumn<double>("length");
    QTest::addColumn<double>("force");
    QTest::addColumn<double>("moment");

    // ½ · 1.225 · 100² = 6125 Pa.
    QTest::addRow("sea level, 100 m/s") << 0.5 << 1.225 << 100.0 << 2.0 << 3.0 << 6125.0 << 18375.0;
    QTest::addRow("thin air, 2 km/s") << 0.3 << 1e-3 << 2000.0 << 10.0 << 0.5 << 6000.0 << 3000.0;
    QTest::addRow("at rest") << 0.5 << 1.225 << 0.0 << 2.0 << 3.0 << 0.0 << 0.0;
    QTest::addRow("negative moment coefficient") << -0.1 << 0.5 << 40.0 << 1.0 << 2.0 << -40.0 << -80.0;
}

void TestAerodynamics::forces()
{
    QFETCH(double, coefficient);
    QFETCH(double, density);
    QFETCH(double, speed);
    QFETCH(double, area);
    QFETCH(double, length);
    QFETCH(double, force);
    QFETCH(double, moment);

    ASCENT_COMPARE_NEAR(aerodynamicForce(coefficient, density, speed, area), force, 1e-14);
    ASCENT_COMPARE_NEAR(aerodynamicMoment(coefficient, density, speed, area, length), moment, 1e-14);
    ASCENT_COMPARE_NEAR(dynamicPressure(density, speed) * coefficient * area, force, 1e-14);
}

void TestAerodynamics::machAndReynolds_data()
{
    QTest::addColumn<double>("speed");
    QTest::addColumn<double>("length");
    QTest::addColumn<double>("speedOfSound");
    QTest::addColumn<double>("kinematicViscosity");
    QTest::addColumn<double>("mach");
    QTest::addColumn<double>("reynolds");

    QTest::addRow("sea level, 100 m/s, 1 m")
        << 100.0 << 1.0 << 340.29 << 1.4607e-5 << 0.29386699580 << 6.8460327e6;
    QTest::addRow("11 km, Mach 2, 3 m") << 590.3 << 3.0 << 295.15 << 3.8988e-5 << 2.0 << 4.5421668e7;
    QTest::addRow("negative speed counts by magnitude") << -340.29 << 1.0 << 340.29 << 1.0 << 1.0 << 340.29;
    QTest::addRow("at rest") << 0.0 << 1.0 << 340.29 << 1.4607e-5 << 0.0 << 0.0;
}

void TestAerodynamics::machAndReynolds()
{
    QFETCH(double, speed);
    QFETCH(double, length);
    QFETCH(double, speedOfSound);
    QFETCH(double, kinematicViscosity);
    QFETCH(double, mach);
    QFETCH(double, reynolds);

    const auto m = machNumber(speed, speedOfSound);
    const auto re = reynoldsNumber(speed, length, kinematicViscosity);
    QVERIFY(m && re);
    ASCENT_COMPARE_NEAR(*m, mach, 1e-8);
    ASCENT_COMPARE_NEAR(*re, reynolds, 1e-7);
}

void TestAerodynamics::outsideDomainIsEmpty()
{
    QVERIFY(!machNumber(100.0, 0.0));
    QVERIFY(!machNumber(100.0, -1.0));
    QVERIFY(!reynoldsNumber(100.0, 1.0, 0.0));
    // The vacuum above 1000 km: us1976 reports ν = 0, so Re and (4.33) have no value and the flow is
    // molecular.
    const AtmosphereState vacuum = us1976(1200e3);
    const auto re = reynoldsNumber(7800.0, 10.0, vacuum.kinematicViscosity);
    QVERIFY(!re);
    QVERIFY(machNumber(7800.0, vacuum.speedOfSound).has_value());
    QVERIFY(!knudsenNumberFromMachReynolds(25.0, 0.0));
    QCOMPARE(flowRegime(std::optional<double>{}), FlowRegime::Molecular);
    QVERIFY(isStronglyRarefied(std::nullopt));
    QVERIFY(!knudsenNumber(1e-7, 0.0));
    QVERIFY(!boundaryLayerKnudsenNumber(1e-3, 1.0, 0.0));
    QVERIFY(!liftToDragRatio(0.5, 0.0));
    QVERIFY(!optimalLiftCoefficient(0.02, 0.0));
    QVERIFY(!maxLiftToDragRatio(0.0, 0.1));
    QVERIFY(!inducedDragFactorFromOptimum(0.02, 0.0));
    QVERIFY(!polarDragCoefficientFromOptimum(0.02, 0.0, 0.3));
}

void TestAerodynamics::knudsenFromKineticTheory_data()
{
    QTest::addColumn<double>("altitude");
    QTest::addColumn<double>("speed");
    QTest::addColumn<double>("length");

    QTest::addRow("sea level, 250 m/s, 1.2 m") << 0.0 << 250.0 << 1.2;
    QTest::addRow("11 km, 600 m/s, 3.7 m") << 11000.0 << 600.0 << 3.7;
    QTest::addRow("30 km, 1500 m/s, 0.05 m") << 30000.0 << 1500.0 << 0.05;
    QTest::addRow("60 km, 3000 m/s, 10 m") << 60000.0 << 3000.0 << 10.0;
    QTest::addRow("79 km, 7000 m/s, 1e-3 m") << 79000.0 << 7000.0 << 1e-3;
}

void TestAerodynamics::knudsenFromKineticTheory()
{
    QFETCH(double, altitude);
    QFETCH(double, speed);
    QFETCH(double, length);

    // Kinetic theory of a gas of hard spheres with the viscosity μ: λm = (μ/ρ) √(π / (2 R T)). Kn = λm / l
    // (4.32) has to equal √(πκ/2) M / Re (4.33) built from the model's a and ν.
    const AtmosphereState air = us1976(altitude);
    const double meanFreePath = air.dynamicViscosity / air.density *
                                std::sqrt(std::numbers::pi / (2.0 * gasConstant * air.temperature));
    const auto direct = knudsenNumber(meanFreePath, length);
    const auto mach = machNumber(speed, air.speedOfSound);
    const auto reynolds = reynoldsNumber(speed, length, air.kinematicViscosity);
    QVERIFY(direct && mach && reynolds);
    const auto fromSimilarity = knudsenNumberFromMachReynolds(*mach, *reynolds);
    QVERIFY(fromSimilarity);
    ASCENT_COMPARE_NEAR(*fromSimilarity, *direct, 1e-12);
}

void TestAerodynamics::knudsenAgainstHardSpheres()
{
    // The standard's own mean free path, λ = 1 / (√2 π σ² n) with n = p / (k T), comes from a collision
    // diameter rather than the viscosity; the two kinetic models agree to a few per cent at sea level.
    const AtmosphereState air = us1976(0.0);
    const double numberDensity = air.pressure / (boltzmannConstant * air.temperature);
    const double hardSpheres = 1.0 / (std::numbers::sqrt2 * std::numbers::pi * collisionDiameter *
                                      collisionDiameter * numberDensity);
    ASCENT_COMPARE_NEAR(hardSpheres, 6.6332e-8, 1e-4); // the standard's table, 0 km
    const double length = 1.0;
    const auto kn = knudsenNumberFromMachReynolds(*machNumber(300.0, air.speedOfSound),
                                                  *reynoldsNumber(300.0, length, air.kinematicViscosity));
    QVERIFY(kn);
    ASCENT_COMPARE_NEAR(*kn * length, hardSpheres, 0.05);
}

void TestAerodynamics::boundaryLayerKnudsen_data()
{
    QTest::addColumn<double>("knudsen");
    QTest::addColumn<double>("length");
    QTest::addColumn<double>("thickness");
    QTest::addColumn<double>("expected");

    QTest::addRow("thin layer on a long body") << 1e-4 << 10.0 << 0.01 << 0.1;
    QTest::addRow("layer as thick as the body") << 0.3 << 1.0 << 1.0 << 0.3;
    QTest::addRow("zero Kn") << 0.0 << 5.0 << 0.2 << 0.0;
}

void TestAerodynamics::boundaryLayerKnudsen()
{
    QFETCH(double, knudsen);
    QFETCH(double, length);
    QFETCH(double, thickness);
    QFETCH(double, expected);
    const auto kn = boundaryLayerKnudsenNumber(knudsen, length, thickness);
    QVERIFY(kn);
    ASCENT_COMPARE_NEAR(*kn, expected, 1e-14);
}

void TestAerodynamics::flowRegimes_data()
{
    QTest::addColumn<double>("knudsen");
    QTest::addColumn<FlowRegime>("regime");
    QTest::addColumn<bool>("stronglyRarefied");

    QTest::addRow("0") << 0.0 << FlowRegime::Continuum << false;
    QTest::addRow("0.005") << 0.005 << FlowRegime::Continuum << false;
    QTest::addRow("0.01 exactly") << 0.01 << FlowRegime::Continuum << false;
    QTest::addRow("just above 0.01") << 0.0100001 << FlowRegime::Slip << false;
    QTest::addRow("0.3") << 0.3 << FlowRegime::Slip << false;
    QTest::addRow("1 exactly") << 1.0 << FlowRegime::Slip << false;
    QTest::addRow("just above 1") << 1.000001 << FlowRegime::Molecular << false;
    QTest::addRow("10 exactly") << 10.0 << FlowRegime::Molecular << false;
    QTest::addRow("just above 10") << 10.00001 << FlowRegime::Molecular << true;
    QTest::addRow("1e6") << 1e6 << FlowRegime::Molecular << true;
}

void TestAerodynamics::flowRegimes()
{
    QFETCH(double, knudsen);
    QFETCH(FlowRegime, regime);
    QFETCH(bool, stronglyRarefied);
    QCOMPARE(flowRegime(knudsen), regime);
    QCOMPARE(flowRegime(std::optional<double>(knudsen)), regime);
    QCOMPARE(isStronglyRarefied(knudsen), stronglyRarefied);
}

void TestAerodynamics::speedBands_data()
{
    QTest::addColumn<double>("mach");
    QTest::addColumn<SpeedBand>("band");

    QTest::addRow("0") << 0.0 << SpeedBand::Incompressible;
    QTest::addRow("0.49") << 0.49 << SpeedBand::Incompressible;
    QTest::addRow("0.5") << 0.5 << SpeedBand::Subsonic;
    QTest::addRow("0.79") << 0.79 << SpeedBand::Subsonic;
    QTest::addRow("0.8") << 0.8 << SpeedBand::Transonic;
    QTest::addRow("1.0") << 1.0 << SpeedBand::Transonic;
    QTest::addRow("1.19") << 1.19 << SpeedBand::Transonic;
    QTest::addRow("1.2") << 1.2 << SpeedBand::Supersonic;
    QTest::addRow("4.99") << 4.99 << SpeedBand::Supersonic;
    QTest::addRow("5") << 5.0 << SpeedBand::Hypersonic;
    QTest::addRow("25") << 25.0 << SpeedBand::Hypersonic;
    QTest::addRow("-2 by magnitude") << -2.0 << SpeedBand::Supersonic;
}

void TestAerodynamics::speedBands()
{
    QFETCH(double, mach);
    QFETCH(SpeedBand, band);
    QCOMPARE(speedBand(mach), band);
}

void TestAerodynamics::polarOptimumByGridSearch_data()
{
    QTest::addColumn<double>("zeroLiftDrag");
    QTest::addColumn<double>("inducedDragFactor");

    QTest::addRow("supersonic aircraft, C_D0 0.02, k 0.25") << 0.02 << 0.25;
    QTest::addRow("slender launcher, C_D0 0.3, k 0.8") << 0.3 << 0.8;
    QTest::addRow("glider-like, C_D0 0.015, k 0.04") << 0.015 << 0.04;
    QTest::addRow("blunt, C_D0 0.9, k 2") << 0.9 << 2.0;
}

void TestAerodynamics::polarOptimumByGridSearch()
{
    QFETCH(double, zeroLiftDrag);
    QFETCH(double, inducedDragFactor);

    // The best L/D over a fine grid of C_L, found without (4.38) or (4.43).
    const double top = 5.0 * std::sqrt(zeroLiftDrag / inducedDragFactor) + 1.0;
    constexpr int points = 2'000'000;
    double bestLift = 0.0;
    double bestRatio = 0.0;
    for (int i = 0; i <= points; ++i) {
        const double lift = top * i / points;
        const double ratio = liftToDragOfPolar(zeroLiftDrag, inducedDragFactor, lift);
        if (ratio > bestRatio) {
            bestRatio = ratio;
            bestLift = lift;
        }
    }
    const auto optimum = optimalLiftCoefficient(zeroLiftDrag, inducedDragFactor);
    const auto maximum = maxLiftToDragRatio(zeroLiftDrag, inducedDragFactor);
    QVERIFY(optimum && maximum);
    ASCENT_COMPARE_NEAR(*maximum, bestRatio, 1e-10);
    ASCENT_COMPARE_NEAR(*optimum, bestLift, 1e-5);
}

void TestAerodynamics::polarIdentities_data()
{
    QTest::addColumn<double>("zeroLiftDrag");
    QTest::addColumn<double>("inducedDragFactor");

    QTest::addRow("C_D0 0.02, k 0.25") << 0.02 << 0.25;
    QTest::addRow("C_D0 0.3, k 0.8") << 0.3 << 0.8;
    QTest::addRow("C_D0 0.9, k 2") << 0.9 << 2.0;
}

void TestAerodynamics::polarIdentities()
{
    QFETCH(double, zeroLiftDrag);
    QFETCH(double, inducedDragFactor);

    const double optimum = *optimalLiftCoefficient(zeroLiftDrag, inducedDragFactor);
    // (4.41) by evaluating (4.35) at C_L*: the induced drag equals the zero-lift drag there.
    ASCENT_COMPARE_NEAR(polarDragCoefficient(zeroLiftDrag, inducedDragFactor, optimum), 2.0 * zeroLiftDrag,
                        1e-14);
    ASCENT_COMPARE_NEAR(dragCoefficientAtOptimum(zeroLiftDrag), 2.0 * zeroLiftDrag, 1e-15);
    // (4.39) undoes (4.38).
    ASCENT_COMPARE_NEAR(*inducedDragFactorFromOptimum(zeroLiftDrag, optimum), inducedDragFactor, 1e-14);
    // (4.43) is (4.36) at the optimum.
    ASCENT_COMPARE_NEAR(*liftToDragRatio(optimum, 2.0 * zeroLiftDrag),
                        *maxLiftToDragRatio(zeroLiftDrag, inducedDragFactor), 1e-14);
    // (4.40) is (4.35) with k eliminated, at any C_L.
    for (double lift : {-1.0, 0.0, 0.1, 0.5 * optimum, optimum, 2.0, 7.5}) {
        ASCENT_COMPARE_NEAR(*polarDragCoefficientFromOptimum(zeroLiftDrag, optimum, lift),
                            zeroLiftDrag + inducedDragFactor * lift * lift, 1e-13);
    }
}

void TestAerodynamics::hypersonicExponent_data()
{
    QTest::addColumn<double>("maxLiftToDrag");
    QTest::addColumn<double>("exponent");

    QTest::addRow("(L/D)max 0") << 0.0 << 2.235;
    QTest::addRow("(L/D)max 1.5") << 1.5 << 2.091495;
    QTest::addRow("(L/D)max 2.5") << 2.5 << 1.995825;
    QTest::addRow("(L/D)max 4") << 4.0 << 1.85232;
    QTest::addRow("beyond the fit, kept at 0") << 30.0 << 0.0;
}

void TestAerodynamics::hypersonicExponent()
{
    QFETCH(double, maxLiftToDrag);
    QFETCH(double, exponent);
    ASCENT_COMPARE_NEAR(hypersonicInducedDragExponent(maxLiftToDrag), exponent, 1e-14);
}

void TestAerodynamics::hypersonicCoefficients_data()
{
    QTest::addColumn<double>("angleDeg");
    QTest::addColumn<double>("lift");
    QTest::addColumn<double>("drag");

    // A = 2, B = 2, C_D0 = 0.05.
    QTest::addRow("0°") << 0.0 << 0.0 << 0.05;
    QTest::addRow("30°") << 30.0 << 0.375 << 0.3;
    QTest::addRow("45°") << 45.0 << 0.5 << 0.05 + 2.0 * std::pow(std::sqrt(0.5), 3);
    QTest::addRow("90°") << 90.0 << 0.0 << 2.05;
    QTest::addRow("-30°, lift odd, drag even") << -30.0 << -0.375 << 0.3;
}

void TestAerodynamics::hypersonicCoefficients()
{
    QFETCH(double, angleDeg);
    QFETCH(double, lift);
    QFETCH(double, drag);
    ASCENT_COMPARE_NEAR(hypersonicLiftCoefficient(2.0, angleDeg * degree), lift, 1e-14);
    ASCENT_COMPARE_NEAR(hypersonicDragCoefficient(0.05, 2.0, angleDeg * degree), drag, 1e-14);

    // With n = 2 the hypersonic induced drag is the one of (4.35).
    ASCENT_COMPARE_NEAR(hypersonicInducedDragCoefficient(0.3, lift, 2.0), 0.3 * lift * lift, 1e-14);
}

void TestAerodynamics::dragTable_data()
{
    QTest::addColumn<std::vector<MachDrag>>("table");
    QTest::addColumn<double>("mach");
    QTest::addColumn<double>("drag");

    const std::vector<MachDrag> launcher{{0.0, 0.30}, {0.8, 0.35}, {1.2, 0.60}, {3.0, 0.40}, {6.0, 0.30}};
    QTest::addRow("below the table") << launcher << -1.0 << 0.30;
    QTest::addRow("first row") << launcher << 0.0 << 0.30;
    QTest::addRow("between 0 and 0.8") << launcher << 0.4 << 0.325;
    QTest::addRow("on a row") << launcher << 0.8 << 0.35;
    QTest::addRow("transonic rise") << launcher << 1.0 << 0.475;
    QTest::addRow("just below a row") << launcher << 1.2 - 1e-12 << 0.60;
    QTest::addRow("supersonic fall") << launcher << 2.1 << 0.50;
    QTest::addRow("last row") << launcher << 6.0 << 0.30;
    QTest::addRow("beyond the table") << launcher << 25.0 << 0.30;
    QTest::addRow("single row") << std::vector<MachDrag>{{2.0, 0.42}} << 0.3 << 0.42;
    QTest::addRow("empty table") << std::vector<MachDrag>{} << 1.0 << 0.0;
    const std::vector<MachDrag> step{{0.0, 0.2}, {1.0, 0.2}, {1.0, 0.5}, {2.0, 0.5}};
    QTest::addRow("step: before") << step << 0.999 << 0.2;
    QTest::addRow("step: at") << step << 1.0 << 0.5;
    QTest::addRow("step: after") << step << 1.5 << 0.5;
}

void TestAerodynamics::dragTable()
{
    QFETCH(std::vector<MachDrag>, table);
    QFETCH(double, mach);
    QFETCH(double, drag);
    ASCENT_COMPARE_NEAR(dragCoefficientAt(table, mach), drag, 1e-10);
}

void TestAerodynamics::sampledPolar_data()
{
    QTest::addColumn<double>("zeroLiftDrag");
    QTest::addColumn<double>("inducedDragFactor");
    QTest::addColumn<double>("maxLift");
    QTest::addColumn<int>("samples");
    QTest::addColumn<int>("points");

    QTest::addRow("Fig. 4-5 like, 201 points") << 0.02 << 0.25 << 1.0 << 201 << 201;
    QTest::addRow("launcher, 1000 points") << 0.3 << 0.8 << 2.0 << 1000 << 1000;
    QTest::addRow("negative maximum taken by magnitude") << 0.3 << 0.8 << -2.0 << 50 << 50;
    QTest::addRow("one sample asked, two given") << 0.02 << 0.25 << 1.0 << 1 << 2;
}

void TestAerodynamics::sampledPolar()
{
    QFETCH(double, zeroLiftDrag);
    QFETCH(double, inducedDragFactor);
    QFETCH(double, maxLift);
    QFETCH(int, samples);
    QFETCH(int, points);

    const PolarCurve curve = samplePolar(zeroLiftDrag, inducedDragFactor, maxLift, samples);
    QCOMPARE(int(curve.liftCoefficient.size()), points);
    QCOMPARE(int(curve.dragCoefficient.size()), points);
    QCOMPARE(int(curve.liftToDrag.size()), points);
    QCOMPARE(curve.liftCoefficient.front(), 0.0);
    ASCENT_COMPARE_NEAR(curve.liftCoefficient.back(), std::abs(maxLift), 1e-15);

    double bestSampled = 0.0;
    for (std::size_t i = 0; i < curve.liftCoefficient.size(); ++i) {
        const double lift = curve.liftCoefficient[i];
        ASCENT_COMPARE_NEAR(curve.dragCoefficient[i], zeroLiftDrag + inducedDragFactor * lift * lift, 1e-14);
        ASCENT_COMPARE_NEAR(curve.liftToDrag[i], liftToDragOfPolar(zeroLiftDrag, inducedDragFactor, lift),
                            1e-14);
        if (i > 0)
            QVERIFY(curve.liftCoefficient[i] > curve.liftCoefficient[i - 1]);
        bestSampled = std::max(bestSampled, curve.liftToDrag[i]);
    }
    // No sample beats the analytic optimum, and the optimum point lies on the curve.
    QVERIFY(bestSampled <= curve.maxLiftToDrag * (1.0 + 1e-14));
    ASCENT_COMPARE_NEAR(curve.optimalDragCoefficient,
                        zeroLiftDrag +
                            inducedDragFactor * curve.optimalLiftCoefficient * curve.optimalLiftCoefficient,
                        1e-14);
    ASCENT_COMPARE_NEAR(curve.maxLiftToDrag, curve.optimalLiftCoefficient / curve.optimalDragCoefficient,
                        1e-14);
}

void TestAerodynamics::sampledPolarOutsideDomain_data()
{
    QTest::addColumn<double>("zeroLiftDrag");
    QTest::addColumn<double>("inducedDragFactor");

    QTest::addRow("no zero-lift drag") << 0.0 << 0.25;
    QTest::addRow("no induced drag") << 0.02 << 0.0;
    QTest::addRow("negative factor") << 0.02 << -1.0;
    QTest::addRow("NaN") << std::nan("") << 0.25;
}

void TestAerodynamics::sampledPolarOutsideDomain()
{
    QFETCH(double, zeroLiftDrag);
    QFETCH(double, inducedDragFactor);
    QCOMPARE(samplePolar(zeroLiftDrag, inducedDragFactor, 1.0, 100), PolarCurve{});
}

QTEST_APPLESS_MAIN(TestAerodynamics)
#include "tst_aerodynamics.moc"
