// Thrust, effective exhaust velocity, impulse and burn time (4.15–4.25, 4.62–4.69): the forms of the book
// checked against one another, against the atmosphere, and against Examples 4.1 and 4.2.
#include "tolerance.hpp"

#include <ascent/model/atmosphere.hpp>
#include <ascent/model/propulsion.hpp>

#include <QTest>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

using namespace ascent::model;

class TestPropulsion : public QObject {
    Q_OBJECT

private slots:
    void thrustForms_data();
    void thrustForms();
    void thrustAgainstAltitude();
    void matchedNozzle();
    void textbookSpecificImpulse_data();
    void textbookSpecificImpulse();
    void burnTime_data();
    void burnTime();
    void sampledImpulse_data();
    void sampledImpulse();
    void impulseOfSmoothCurve();
    void impulseOfShortOrUnequalSpans();
    void outsideDomainIsEmpty();
};

void TestPropulsion::thrustForms_data()
{
    QTest::addColumn<double>("exhaustVelocity");
    QTest::addColumn<double>("massFlow");
    QTest::addColumn<double>("exitPressure");
    QTest::addColumn<double>("exitArea");
    QTest::addColumn<double>("altitude");

    // A first-stage engine, underexpanded at sea level, and a vacuum-optimised upper-stage engine,
    // overexpanded at sea level, in the standard atmosphere from the pad to beyond 86 km.
    for (double km : {0.0, 5.0, 11.0, 30.0, 60.0, 86.0, 150.0}) {
        QTest::addRow("booster at %g km", km) << 2900.0 << 250.0 << 70'000.0 << 0.9 << km * 1000.0;
        QTest::addRow("upper stage at %g km", km) << 4400.0 << 50.0 << 2'000.0 << 2.5 << km * 1000.0;
    }
}

void TestPropulsion::thrustForms()
{
    QFETCH(double, exhaustVelocity);
    QFETCH(double, massFlow);
    QFETCH(double, exitPressure);
    QFETCH(double, exitArea);
    QFETCH(double, altitude);

    const RocketEngine engine{exhaustVelocity, massFlow, exitPressure, exitArea};
    const double ambient = us1976(altitude).pressure;
    const double p0 = standardSeaLevelPressure;

    // (4.18) written out, at the altitude and on the pad, with the same W and pe.
    const double atAltitude = exhaustVelocity * massFlow + (exitPressure - ambient) * exitArea;
    const double onPad = exhaustVelocity * massFlow + (exitPressure - p0) * exitArea;

    ASCENT_COMPARE_NEAR(thrust(engine, ambient), atAltitude, 1e-14);
    ASCENT_COMPARE_NEAR(reactiveThrust(engine) + pressureThrust(engine, ambient), atAltitude,
                        1e-14);                                // (4.16)
    ASCENT_COMPARE_NEAR(seaLevelThrust(engine), onPad, 1e-14); // (4.24)
    // (4.23): F0 + ΔF, with ΔF in the book's form p0 Se (1 − pa/p0), is (4.18) at the altitude.
    ASCENT_COMPARE_NEAR(barometricThrustGain(exitArea, ambient), p0 * exitArea * (1.0 - ambient / p0), 1e-12);
    ASCENT_COMPARE_NEAR(thrustAtAmbientPressure(onPad, exitArea, ambient), atAltitude, 1e-13);
    // (4.20, 4.21): W_ef ṁP is the thrust, and W_ef is (4.66)'s Isp = F / ṁP.
    const auto effective = effectiveExhaustVelocity(engine, ambient);
    QVERIFY(effective);
    ASCENT_COMPARE_NEAR(thrustFromEffectiveExhaustVelocity(*effective, massFlow), atAltitude, 1e-13);
    ASCENT_COMPARE_NEAR(*effective, *specificImpulseFromThrust(atAltitude, massFlow), 1e-13);
}

void TestPropulsion::thrustAgainstAltitude()
{
    // Climbing, the thrust grows by exactly Se Δp and reaches F0 + p0 Se in vacuum (above 1000 km).
    const RocketEngine engine{2900.0, 250.0, 70'000.0, 0.9};
    const double padThrust = seaLevelThrust(engine);
    double previous = padThrust;
    for (int km = 1; km <= 1010; ++km) {
        const double pressure = us1976(km * 1000.0).pressure;
        const double f = thrustAtAmbientPressure(padThrust, engine.nozzleExitArea, pressure);
        QVERIFY2(f >= previous, qPrintable(QString::number(km)));
        previous = f;
    }
    ASCENT_COMPARE_NEAR(previous, padThrust + standardSeaLevelPressure * engine.nozzleExitArea, 1e-15);
    // Below sea level (pa > p0) the gain is negative.
    QVERIFY(barometricThrustGain(engine.nozzleExitArea, 1.1 * standardSeaLevelPressure) < 0.0);
}

void TestPropulsion::matchedNozzle()
{
    // With pe = pa the pressure term vanishes: W_ef = W (the remark after (4.67)).
    const RocketEngine engine{3100.0, 120.0, 26'000.0, 1.4};
    QCOMPARE(*effectiveExhaustVelocity(engine, 26'000.0), 3100.0);
    QCOMPARE(pressureThrust(engine, 26'000.0), 0.0);
    QVERIFY(*effectiveExhaustVelocity(engine, 0.0) > 3100.0);
    QVERIFY(*effectiveExhaustVelocity(engine, standardSeaLevelPressure) < 3100.0);
}

void TestPropulsion::textbookSpecificImpulse_data()
{
    QTest::addColumn<double>("thrust");
    QTest::addColumn<double>("massFlow");
    QTest::addColumn<double>("isp");

    QTest::addRow("example 4.2 stage 1: 600 kN / 200 kg/s") << 600'000.0 << 200.0 << 3000.0;
    QTest::addRow("example 4.2 stage 2: 138 kN / 60 kg/s") << 138'000.0 << 60.0 << 2300.0;
    QTest::addRow("example 4.1: 1200 m/s at 40 kg/s") << 48'000.0 << 40.0 << 1200.0;
}

void TestPropulsion::textbookSpecificImpulse()
{
    QFETCH(double, thrust);
    QFETCH(double, massFlow);
    QFETCH(double, isp);

    ASCENT_COMPARE_NEAR(*specificImpulseFromThrust(thrust, massFlow), isp, 1e-15);
    // (4.64) over a 10 s burn: I / mP with I = F Δt and mP = ṁP Δt.
    const double duration = 10.0;
    ASCENT_COMPARE_NEAR(*specificImpulseFromTotal(totalImpulse(thrust, duration), massFlow * duration), isp,
                        1e-15);
}

void TestPropulsion::burnTime_data()
{
    QTest::addColumn<double>("isp");
    QTest::addColumn<double>("massFlow");
    QTest::addColumn<double>("launchMass");
    QTest::addColumn<double>("burnoutMass");
    QTest::addColumn<double>("printed");

    // The book's t_f: 78 s (Example 4.1), 31.3600 s and 26.1333 s (Example 4.2).
    QTest::addRow("example 4.1") << 1200.0 << 40.0 << 4000.0 << 880.0 << 78.0;
    QTest::addRow("example 4.2 stage 1") << 3000.0 << 200.0 << 10'000.0 << 3728.0 << 31.36;
    QTest::addRow("example 4.2 stage 2") << 2300.0 << 60.0 << 2160.0 << 592.0 << 26.1333;
}

void TestPropulsion::burnTime()
{
    QFETCH(double, isp);
    QFETCH(double, massFlow);
    QFETCH(double, launchMass);
    QFETCH(double, burnoutMass);
    QFETCH(double, printed);

    const double thrust = isp * massFlow; // (4.65)
    const auto duration = burnTimeAtConstantThrust(isp, thrust, launchMass, burnoutMass);
    QVERIFY(duration);
    // (4.69) is the propellant mass over the mass flow.
    ASCENT_COMPARE_NEAR(*duration, (launchMass - burnoutMass) / massFlow, 1e-14);
    QVERIFY(std::abs(*duration - printed) <= 1e-4);
}

void TestPropulsion::sampledImpulse_data()
{
    QTest::addColumn<std::vector<double>>("time");
    QTest::addColumn<std::vector<double>>("thrust");
    QTest::addColumn<double>("impulse");

    // Example 4.2's first stage: 600 kN for 31.36 s, sampled unevenly.
    QTest::addRow("constant, uneven samples") << std::vector<double>{0.0, 0.5, 3.0, 10.0, 10.1, 31.36}
                                              << std::vector<double>(6, 600'000.0) << 600'000.0 * 31.36;
    QTest::addRow("constant, two samples")
        << std::vector<double>{2.0, 80.0} << std::vector<double>{48'000.0, 48'000.0} << 48'000.0 * 78.0;
    // The trapezoid rule is exact on a straight line: ramp from 0 to 100 kN over 20 s.
    QTest::addRow("linear ramp") << std::vector<double>{0.0, 1.0, 7.0, 20.0}
                                 << std::vector<double>{0.0, 5'000.0, 35'000.0, 100'000.0} << 1'000'000.0;
}

void TestPropulsion::sampledImpulse()
{
    QFETCH(std::vector<double>, time);
    QFETCH(std::vector<double>, thrust);
    QFETCH(double, impulse);
    ASCENT_COMPARE_NEAR(totalImpulse(time, thrust), impulse, 1e-14);
}

void TestPropulsion::impulseOfSmoothCurve()
{
    // F(t) = F_max sin(π t / T) over one burn: I = 2 F_max T / π; the trapezoid rule converges as 1/n².
    constexpr double peak = 500'000.0;
    constexpr double duration = 60.0;
    constexpr std::size_t intervals = 20'000;
    std::vector<double> time(intervals + 1);
    std::vector<double> thrust(intervals + 1);
    for (std::size_t i = 0; i <= intervals; ++i) {
        time[i] = duration * double(i) / double(intervals);
        thrust[i] = peak * std::sin(std::numbers::pi * time[i] / duration);
    }
    ASCENT_COMPARE_NEAR(totalImpulse(time, thrust), 2.0 * peak * duration / std::numbers::pi, 1e-8);
}

void TestPropulsion::impulseOfShortOrUnequalSpans()
{
    const std::vector<double> none;
    const std::vector<double> one{5.0};
    QCOMPARE(totalImpulse(none, none), 0.0);
    QCOMPARE(totalImpulse(one, one), 0.0);
    // Only the pairs both spans have: the third time has no thrust.
    const std::vector<double> time{0.0, 1.0, 2.0};
    const std::vector<double> thrust{10.0, 10.0};
    QCOMPARE(totalImpulse(time, thrust), 10.0);
}

void TestPropulsion::outsideDomainIsEmpty()
{
    const RocketEngine stopped{3000.0, 0.0, 50'000.0, 1.0};
    QVERIFY(!effectiveExhaustVelocity(stopped, 0.0));
    QVERIFY(!specificImpulseFromThrust(1000.0, 0.0));
    QVERIFY(!specificImpulseFromThrust(1000.0, -2.0));
    QVERIFY(!specificImpulseFromTotal(1e6, 0.0));
    QVERIFY(!burnTimeAtConstantThrust(3000.0, 0.0, 1000.0, 400.0));
    // Pressure terms need no division: a zero sea-level pressure is fine.
    QCOMPARE(barometricThrustGain(2.0, 0.0, 0.0), 0.0);
}

QTEST_APPLESS_MAIN(TestPropulsion)
#include "tst_propulsion.moc"
