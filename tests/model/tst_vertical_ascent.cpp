// The closed-form vertical ascent (4.96–4.110) against a numerical integration of dV/dt = F/m − g,
// dh/dt = V, dm/dt = −ṁP done here with classical Runge–Kutta, independent of the model's formulas.
#include "tolerance.hpp"

#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>
#include <ascent/model/vertical_ascent.hpp>

#include <QTest>

#include <array>
#include <cmath>

using namespace ascent::model;

namespace {

struct Flown {
    double velocity = 0.0, altitude = 0.0;
};

/// Integrates one burn with RK4 in `steps` steps: state (h, V), mass m(t) = m0 − ṁ t.
Flown integrateBurn(double m0, double mdot, double isp, double g, double duration, Flown start,
                    int steps = 20000)
{
    auto rhs = [&](double t, const std::array<double, 2>& y) {
        const double m = m0 - mdot * t;
        return std::array<double, 2>{y[1], isp * mdot / m - g}; // dh/dt = V, dV/dt = F/m − g
    };
    std::array<double, 2> y{start.altitude, start.velocity};
    const double dt = duration / steps;
    for (int k = 0; k < steps; ++k) {
        const double t = k * dt;
        const auto k1 = rhs(t, y);
        const auto k2 = rhs(t + dt / 2, {y[0] + dt / 2 * k1[0], y[1] + dt / 2 * k1[1]});
        const auto k3 = rhs(t + dt / 2, {y[0] + dt / 2 * k2[0], y[1] + dt / 2 * k2[1]});
        const auto k4 = rhs(t + dt, {y[0] + dt * k3[0], y[1] + dt * k3[1]});
        for (int i = 0; i < 2; ++i)
            y[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    return {y[1], y[0]};
}

Solution solveExample(const char* id)
{
    return solve(textbookExample(id)->scenario);
}

} // namespace

class TestVerticalAscent : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void burnoutMatchesIntegration_data();
    void burnoutMatchesIntegration();
    void curvesMatchIntegration();
    void burnStateIsBothFormulas();
    void apogeeEnergyMethodEqualsClosedForm();
    void apogeeTimeMatchesCoasting();
    void noGravityBurnoutIsIdealVelocity();
    void curvesHoldExactEvents();
    void multiStageCodeOnOneStageEqualsSingleStageFormulas();
    void lossesAddUp();
};

void TestVerticalAscent::burnoutMatchesIntegration_data()
{
    QTest::addColumn<QString>("example");
    QTest::addRow("example 4.1") << "4.1";
    QTest::addRow("example 4.2") << "4.2";
}

void TestVerticalAscent::burnoutMatchesIntegration()
{
    QFETCH(QString, example);
    const Solution s = solveExample(qPrintable(example));
    QVERIFY(s.ok());
    Flown state;
    for (const StageResult& st : s.stages) {
        state = integrateBurn(st.ratios.launchMass, *st.massFlow, st.isp, s.g0, *st.burnTime, state);
        ASCENT_COMPARE_NEAR(*st.burnoutVelocity, state.velocity, 1e-10);
        ASCENT_COMPARE_NEAR(*st.burnoutAltitude, state.altitude, 1e-10);
    }
    // Coasting to apogee, integrated too: V falls to zero at the apogee time.
    const double coast = *s.apogeeTime - *s.burnoutTime;
    const Flown top = integrateBurn(1.0, 0.0, 0.0, s.g0, coast, state, 1000);
    QVERIFY(std::abs(top.velocity) < 1e-9 * state.velocity);
    ASCENT_COMPARE_NEAR(*s.apogeeAltitude, top.altitude, 1e-10);
}

void TestVerticalAscent::curvesMatchIntegration()
{
    // Every sampled point of Example 4.2's powered flight against the integration up to that time.
    const Solution s = solveExample("4.2");
    const auto& c = s.curves;
    int checked = 0;
    for (std::size_t k = 0; k < c.time.size(); k += 7) {
        if (c.phase[k] < 0)
            continue;
        Flown state;
        for (int i = 0; i <= c.phase[k]; ++i) {
            const StageResult& st = s.stages[std::size_t(i)];
            const double tau = (i == c.phase[k]) ? c.time[k] - *st.ignitionTime : *st.burnTime;
            state = integrateBurn(st.ratios.launchMass, *st.massFlow, st.isp, s.g0, tau, state, 4000);
        }
        ASCENT_COMPARE_NEAR(c.velocity[k], state.velocity, 1e-9);
        QVERIFY(ascent::test::near(c.altitude[k], state.altitude, 1e-9, 1e-6));
        ++checked;
    }
    QVERIFY(checked > 3);
}

void TestVerticalAscent::burnStateIsBothFormulas()
{
    // One logarithm for both (4.96) and (4.102): the same numbers as each formula as the book writes it,
    // from the ignition to the burnout, from rest and from a moving start; and the time moves on by τ.
    const Burn burn{4000.0, 40.0, 1200.0, 9.80665};
    for (const AscentState start : {AscentState{}, AscentState{12.5, 830.0, 21'000.0}})
        for (const double tau : {0.0, 1e-6, 3.0, 40.0, 55.5, 75.0}) {
            const double m0 = burn.launchMass, m = m0 - burn.massFlow * tau, g = burn.gravity;
            const double velocity = start.velocity + burn.isp * std::log(m0 / m) - g * tau; // (4.96)
            const double altitude = start.altitude + start.velocity * tau +
                                    burn.isp / burn.massFlow * (m * std::log(m / m0) + burn.massFlow * tau) -
                                    0.5 * g * tau * tau; // (4.102) with V0 τ
            const AscentState now = burnState(burn, start, tau);
            QCOMPARE(now.time, start.time + tau);
            ASCENT_COMPARE_NEAR(now.velocity, velocity, 1e-13);
            QVERIFY(ascent::test::near(now.altitude, altitude, 1e-13, 1e-9));
            QCOMPARE(burnVelocity(burn, start, tau), now.velocity); // the parts of it
            QCOMPARE(burnAltitude(burn, start, tau), now.altitude);
        }
}

void TestVerticalAscent::apogeeEnergyMethodEqualsClosedForm()
{
    const Solution s = solveExample("4.1");
    ASCENT_COMPARE_NEAR(*s.apogeeAltitude, *s.apogeeAltitudeClosedForm, 1e-12); // (4.110) = (4.109)
    // And from the formulas directly, for another rocket.
    const double isp = 2500, mu = 3.2, mf = 500, mdot = 12, g = 9.80665;
    const AscentState burnout{0, burnoutVelocity(isp, mu, mf, mdot, g),
                              burnoutAltitude(isp, mu, mf, mdot, g)};
    ASCENT_COMPARE_NEAR(apogeeByEnergy(burnout, g), apogeeAltitude(isp, mu, mf, mdot, g), 1e-12);
}

void TestVerticalAscent::apogeeTimeMatchesCoasting()
{
    const Solution s = solveExample("4.1");
    const StageResult& st = s.stages[0];
    ASCENT_COMPARE_NEAR(*s.apogeeTime, apogeeTime(st.isp, st.ratios.massRatio, s.g0), 1e-12); // (4.108)
    ASCENT_COMPARE_NEAR(*s.apogeeTime, 185.2776717, 1e-9);
}

void TestVerticalAscent::noGravityBurnoutIsIdealVelocity()
{
    Scenario sc = textbookExample("4.1")->scenario;
    sc.gravity = GravityModel::None;
    const Solution s = solve(sc);
    ASCENT_COMPARE_NEAR(*s.burnoutVelocity, s.idealVelocity, 1e-12);
    QVERIFY(!s.apogeeAltitude);
    const Flown flown = integrateBurn(4000, 40, 1200, 0.0, 78, {});
    ASCENT_COMPARE_NEAR(*s.burnoutAltitude, flown.altitude, 1e-10);
}

void TestVerticalAscent::curvesHoldExactEvents()
{
    const Solution s = solveExample("4.2");
    const auto& c = s.curves;
    QCOMPARE(c.events.size(), std::size_t(3)); // two burnouts and the apogee
    for (const FlightEvent& e : c.events) {
        const auto it = std::find(c.time.begin(), c.time.end(), e.time);
        QVERIFY2(it != c.time.end(), "the event's instant is a sample");
        const auto k = std::size_t(it - c.time.begin());
        QCOMPARE(c.altitude[k], e.altitude);
    }
    QVERIFY(std::is_sorted(c.time.begin(), c.time.end()));
    QCOMPARE(c.time.front(), 0.0);
    QCOMPARE(c.time.back(), *s.apogeeTime);
    QVERIFY(c.time.size() >= 1000);
    QCOMPARE(c.phase.front(), 0);
    QCOMPARE(c.phase.back(), -1);
}

void TestVerticalAscent::multiStageCodeOnOneStageEqualsSingleStageFormulas()
{
    const Solution s = solveExample("4.1");
    const StageResult& st = s.stages[0];
    const double mu = st.ratios.massRatio, mf = st.ratios.burnoutMass;
    ASCENT_COMPARE_NEAR(*s.burnoutVelocity, burnoutVelocity(1200, mu, mf, 40, s.g0), 1e-12); // (4.100)
    ASCENT_COMPARE_NEAR(*s.burnoutAltitude, burnoutAltitude(1200, mu, mf, 40, s.g0), 1e-11); // (4.104)
}

void TestVerticalAscent::lossesAddUp()
{
    for (const char* id : {"4.1", "4.2"}) {
        const Solution s = solveExample(id);
        ASCENT_COMPARE_NEAR(s.idealVelocity - *s.burnoutVelocity, s.losses->gravity + s.losses->drag, 1e-12);
        ASCENT_COMPARE_NEAR(s.losses->gravity, s.g0 * *s.burnoutTime, 1e-12); // (4.72) with sin γ = 1
    }
}

QTEST_APPLESS_MAIN(TestVerticalAscent)
#include "tst_vertical_ascent.moc"
