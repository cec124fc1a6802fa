// The U.S. Standard Atmosphere 1976 against the standard's printed tables, and its pressure against an
// independent integration of hydrostatic equilibrium in geometric altitude.
#include "tolerance.hpp"

#include <ascent/model/atmosphere.hpp>
#include <ascent/model/units.hpp>

#include <QTest>

#include <cmath>
#include <limits>

using namespace ascent::model;

namespace {

constexpr double universalGasConstant = 8314.32; // R* [J/(kmol·K)], the standard's value
constexpr double seaLevelMolarMass = 28.9644;    // M0 [kg/kmol]
constexpr double earthRadius = 6'356'766.0;      // r0 [m]

// Geometric altitude of a geopotential altitude: the inverse of H = r0 z / (r0 + z).
double geometricOf(double geopotential)
{
    return earthRadius * geopotential / (earthRadius - geopotential);
}

// Gravity falling off with the square of the distance from the centre, as the standard's geopotential
// assumes.
double gravityAt(double geometricAltitude)
{
    const double ratio = earthRadius / (earthRadius + geometricAltitude);
    return standardGravity * ratio * ratio;
}

// Whether `actual` rounds to the printed table value: within half a unit of its last printed digit.
bool agreesWithTable(double actual, const QString& printed, QString& why)
{
    const qsizetype e = printed.indexOf(QLatin1Char('e'), 0, Qt::CaseInsensitive);
    const QString mantissa = e < 0 ? printed : printed.left(e);
    const int exponent = e < 0 ? 0 : printed.mid(e + 1).toInt();
    const qsizetype point = mantissa.indexOf(QLatin1Char('.'));
    const int decimals = point < 0 ? 0 : int(mantissa.size() - point - 1);
    const double unit = std::pow(10.0, exponent - decimals);
    const double value = printed.toDouble();
    why =
        QStringLiteral("%1 printed as %2 (half unit %3)").arg(actual, 0, 'g', 10).arg(printed).arg(unit / 2);
    return std::isfinite(actual) && std::abs(actual - value) <= 0.5 * unit * (1.0 + 1e-9);
}

#define ASCENT_COMPARE_TABLE(actual, printed)                                                                \
    do {                                                                                                     \
        QString why_;                                                                                        \
        QVERIFY2(agreesWithTable((actual), (printed), why_),                                                 \
                 qPrintable(QStringLiteral(#actual ": ") + why_));                                           \
    } while (false)

} // namespace

class TestAtmosphere : public QObject {
    Q_OBJECT

private slots:
    void geometricTable_data();
    void geometricTable();
    void layerBases_data();
    void layerBases();
    void geopotentialAltitude_data();
    void geopotentialAltitude();
    void hydrostaticIntegration_data();
    void hydrostaticIntegration();
    void idealGasAndSound_data();
    void idealGasAndSound();
    void monotoneAndContinuous();
    void belowSeaLevel_data();
    void belowSeaLevel();
    void aboveTop_data();
    void aboveTop();
    void upperAtmosphere();
};

void TestAtmosphere::geometricTable_data()
{
    // The standard's Table I (geometric altitude), digits as printed there.
    QTest::addColumn<double>("altitude");
    QTest::addColumn<QString>("temperature");
    QTest::addColumn<QString>("pressure");
    QTest::addColumn<QString>("density");
    QTest::addColumn<QString>("speedOfSound");
    QTest::addColumn<QString>("viscosity");
    QTest::addColumn<QString>("kinematicViscosity");

    QTest::addRow("0 km") << 0.0 << "288.150"
                          << "1.01325e5"
                          << "1.2250"
                          << "340.29"
                          << "1.7894e-5"
                          << "1.4607e-5";
    QTest::addRow("1 km") << 1000.0 << "281.651"
                          << "8.9876e4"
                          << "1.1117"
                          << "336.43"
                          << "1.7579e-5"
                          << "1.5813e-5";
    QTest::addRow("5 km") << 5000.0 << "255.676"
                          << "5.4048e4"
                          << "7.3643e-1"
                          << "320.55"
                          << "1.6282e-5"
                          << "2.2110e-5";
    QTest::addRow("11 km") << 11000.0 << "216.774"
                           << "2.2700e4"
                           << "3.6480e-1"
                           << "295.15"
                           << "1.4223e-5"
                           << "3.8988e-5";
    QTest::addRow("20 km") << 20000.0 << "216.650"
                           << "5.5293e3"
                           << "8.8910e-2"
                           << "295.07"
                           << "1.4216e-5"
                           << "1.5989e-4";
    QTest::addRow("32 km") << 32000.0 << "228.490"
                           << "8.8906e2"
                           << "1.3555e-2"
                           << "303.02"
                           << "1.4859e-5"
                           << "1.0962e-3";
    QTest::addRow("47 km") << 47000.0 << "269.684"
                           << "1.1585e2"
                           << "1.4965e-3"
                           << "329.21"
                           << "1.6989e-5"
                           << "1.1352e-2";
    QTest::addRow("51 km") << 51000.0 << "270.650"
                           << "7.0458e1"
                           << "9.0690e-4"
                           << "329.80"
                           << "1.7037e-5"
                           << "1.8786e-2";
    QTest::addRow("71 km") << 71000.0 << "216.846"
                           << "4.4796e0"
                           << "7.1965e-5"
                           << "295.20"
                           << "1.4227e-5"
                           << "1.9769e-1";
    // Above 80 km the kinetic temperature is T_M · M/M0; sound speed and density go with T_M.
    QTest::addRow("86 km") << 86000.0 << "186.87"
                           << "3.7338e-1"
                           << "6.958e-6"
                           << "274.10"
                           << "1.2529e-5"
                           << "1.8007e0";
}

void TestAtmosphere::geometricTable()
{
    QFETCH(double, altitude);
    QFETCH(QString, temperature);
    QFETCH(QString, pressure);
    QFETCH(QString, density);
    QFETCH(QString, speedOfSound);
    QFETCH(QString, viscosity);
    QFETCH(QString, kinematicViscosity);

    const AtmosphereState state = us1976(altitude);
    ASCENT_COMPARE_TABLE(state.temperature, temperature);
    ASCENT_COMPARE_TABLE(state.pressure, pressure);
    ASCENT_COMPARE_TABLE(state.density, density);
    ASCENT_COMPARE_TABLE(state.speedOfSound, speedOfSound);
    ASCENT_COMPARE_TABLE(state.dynamicViscosity, viscosity);
    ASCENT_COMPARE_TABLE(state.kinematicViscosity, kinematicViscosity);
}

void TestAtmosphere::layerBases_data()
{
    // The defining layer bases are geopotential altitudes; their widely printed values.
    QTest::addColumn<double>("geopotential");
    QTest::addColumn<QString>("temperature");
    QTest::addColumn<QString>("pressure");
    QTest::addColumn<QString>("density");

    QTest::addRow("H = 0") << 0.0 << "288.15"
                           << "101325"
                           << "1.2250";
    QTest::addRow("H = 11 km") << 11000.0 << "216.65"
                               << "22632.1"
                               << "0.363918";
    QTest::addRow("H = 20 km") << 20000.0 << "216.65"
                               << "5474.89"
                               << "0.088035";
    QTest::addRow("H = 32 km") << 32000.0 << "228.65"
                               << "868.019"
                               << "0.013225";
    QTest::addRow("H = 47 km") << 47000.0 << "270.65"
                               << "110.906"
                               << "0.001428";
    QTest::addRow("H = 51 km") << 51000.0 << "270.65"
                               << "66.9389"
                               << "0.000862";
    QTest::addRow("H = 71 km") << 71000.0 << "214.65"
                               << "3.95642"
                               << "0.000064";
    // T_M = 186.946 K here; the kinetic temperature is smaller by M/M0 = 0.999579.
    QTest::addRow("H = 84.852 km") << 84852.0 << "186.87"
                                   << "0.3734"
                                   << "6.958e-6";
}

void TestAtmosphere::layerBases()
{
    QFETCH(double, geopotential);
    QFETCH(QString, temperature);
    QFETCH(QString, pressure);
    QFETCH(QString, density);

    // Just above the base, so that the rounding of the inverse altitude cannot fall into the layer below.
    const AtmosphereState state = us1976(geometricOf(geopotential) + 1e-6);
    ASCENT_COMPARE_TABLE(state.temperature, temperature);
    ASCENT_COMPARE_TABLE(state.pressure, pressure);
    ASCENT_COMPARE_TABLE(state.density, density);
}

void TestAtmosphere::geopotentialAltitude_data()
{
    QTest::addColumn<double>("geometric");
    QTest::addColumn<double>("geopotential");

    QTest::addRow("sea level") << 0.0 << 0.0;
    QTest::addRow("11 km geopotential") << 11019.067832 << 11000.0;
    QTest::addRow("84.852 km geopotential") << 85999.9529 << 84852.0;
    QTest::addRow("11 km geometric") << 11000.0 << 10980.998045;
    QTest::addRow("negative taken as 0") << -500.0 << 0.0;
}

void TestAtmosphere::geopotentialAltitude()
{
    QFETCH(double, geometric);
    QFETCH(double, geopotential);
    ASCENT_COMPARE_NEAR(ascent::model::geopotentialAltitude(geometric), geopotential, 1e-9);
}

void TestAtmosphere::hydrostaticIntegration_data()
{
    QTest::addColumn<double>("bottom");
    QTest::addColumn<double>("top");

    QTest::addRow("troposphere") << 0.0 << 11000.0;
    QTest::addRow("11-20 km, isothermal") << geometricOf(11000.0) << geometricOf(20000.0);
    QTest::addRow("20-32 km") << geometricOf(20000.0) << geometricOf(32000.0);
    QTest::addRow("32-47 km") << geometricOf(32000.0) << geometricOf(47000.0);
    QTest::addRow("47-51 km, isothermal") << geometricOf(47000.0) << geometricOf(51000.0);
    QTest::addRow("51-71 km") << geometricOf(51000.0) << geometricOf(71000.0);
    QTest::addRow("71-80 km") << geometricOf(71000.0) << 80000.0;
    QTest::addRow("80-86 km, falling molecular weight") << 80000.0 << 86000.0;
    QTest::addRow("whole range") << 0.0 << 86000.0;
}

void TestAtmosphere::hydrostaticIntegration()
{
    QFETCH(double, bottom);
    QFETCH(double, top);

    // dp/dz = −ρ g(z) with ρ = p / (R T): p is integrated by RK4 in geometric altitude with gravity falling
    // off as 1/r², so the model's geopotential shortcut is checked, not restated. Below 80 km the ideal gas
    // uses the temperature; above, where the molecular weight falls, the model's own ρ/p.
    const double gasConstant = universalGasConstant / seaLevelMolarMass;
    const auto densityPerPressure = [&](double z) {
        const AtmosphereState state = us1976(z);
        return z <= 80000.0 ? 1.0 / (gasConstant * state.temperature) : state.density / state.pressure;
    };
    const auto slope = [&](double z, double p) { return -p * gravityAt(z) * densityPerPressure(z); };

    const int steps = int(std::ceil((top - bottom) / 1.0));
    const double h = (top - bottom) / steps;
    double p = us1976(bottom).pressure;
    for (int i = 0; i < steps; ++i) {
        const double z = bottom + i * h;
        const double k1 = slope(z, p);
        const double k2 = slope(z + h / 2, p + h / 2 * k1);
        const double k3 = slope(z + h / 2, p + h / 2 * k2);
        const double k4 = slope(z + h, p + h * k3);
        p += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    ASCENT_COMPARE_NEAR(us1976(top).pressure, p, 1e-9);
}

void TestAtmosphere::idealGasAndSound_data()
{
    QTest::addColumn<double>("altitude");
    for (double km : {0.0, 3.3, 11.0, 25.0, 40.0, 49.0, 60.0, 75.0, 79.9})
        QTest::addRow("%g km", km) << km * 1000.0;
}

void TestAtmosphere::idealGasAndSound()
{
    QFETCH(double, altitude);
    // Below 80 km the molecular weight is M0: ρ = p / (R T), a = √(κ R T), ν = μ / ρ, Sutherland's μ.
    const double gasConstant = universalGasConstant / seaLevelMolarMass;
    const AtmosphereState s = us1976(altitude);
    ASCENT_COMPARE_NEAR(s.density, s.pressure / (gasConstant * s.temperature), 1e-12);
    ASCENT_COMPARE_NEAR(s.speedOfSound, std::sqrt(1.4 * gasConstant * s.temperature), 1e-12);
    ASCENT_COMPARE_NEAR(s.dynamicViscosity, 1.458e-6 * std::pow(s.temperature, 1.5) / (s.temperature + 110.4),
                        1e-12);
    ASCENT_COMPARE_NEAR(s.kinematicViscosity, s.dynamicViscosity / s.density, 1e-12);
}

void TestAtmosphere::monotoneAndContinuous()
{
    AtmosphereState previous = us1976(0.0);
    for (int metres = 50; metres <= 86000; metres += 50) {
        const AtmosphereState s = us1976(metres);
        QVERIFY2(s.pressure < previous.pressure, qPrintable(QString::number(metres)));
        QVERIFY2(s.density < previous.density, qPrintable(QString::number(metres)));
        QVERIFY(std::abs(s.temperature - previous.temperature) < 0.35);
        previous = s;
    }
    // No jump across a layer base.
    for (double base : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0}) {
        const double z = geometricOf(base);
        const AtmosphereState below = us1976(z - 1e-4);
        const AtmosphereState above = us1976(z + 1e-4);
        ASCENT_COMPARE_NEAR(above.pressure, below.pressure, 1e-7);
        ASCENT_COMPARE_NEAR(above.temperature, below.temperature, 1e-7);
    }
}

void TestAtmosphere::belowSeaLevel_data()
{
    QTest::addColumn<double>("altitude");
    QTest::addRow("-1 m") << -1.0;
    QTest::addRow("-5 km") << -5000.0;
    QTest::addRow("-inf") << -std::numeric_limits<double>::infinity();
    QTest::addRow("NaN") << std::numeric_limits<double>::quiet_NaN();
}

void TestAtmosphere::belowSeaLevel()
{
    QFETCH(double, altitude);
    QCOMPARE(us1976(altitude), us1976(0.0));
}

void TestAtmosphere::aboveTop_data()
{
    QTest::addColumn<double>("altitude");
    QTest::addRow("1000.001 km") << 1000001.0;
    QTest::addRow("2000 km") << 2e6;
    QTest::addRow("+inf") << std::numeric_limits<double>::infinity();
}

void TestAtmosphere::aboveTop()
{
    QFETCH(double, altitude);
    const AtmosphereState top = us1976(us1976TopAltitude);
    const AtmosphereState s = us1976(altitude);
    QCOMPARE(s.pressure, 0.0);
    QCOMPARE(s.density, 0.0);
    QCOMPARE(s.kinematicViscosity, 0.0);
    QCOMPARE(s.temperature, top.temperature);
    QCOMPARE(s.speedOfSound, top.speedOfSound);
    QCOMPARE(s.dynamicViscosity, top.dynamicViscosity);
    QVERIFY(top.pressure > 0.0 && top.density > 0.0);
}

// Above 86 km: the standard's table at its rows, nothing jumps at 86 km, and every pair of adjacent rows
// obeys hydrostatic equilibrium, ln(p1/p2) = ∫ g ρ/p dz with g = g0 (r0/(r0 + z))², to the accuracy of the
// log-linear interpolation (about 2 %; a wrong digit in the copy of the table shows as much more).
void TestAtmosphere::upperAtmosphere()
{
    int count = 0;
    const UpperAtmosphereRow* rows = upperAtmosphereTable(&count);
    QCOMPARE(rows[0].altitude, us1976LayersTopAltitude);
    QCOMPARE(rows[count - 1].altitude, us1976TopAltitude);
    const AtmosphereState below = us1976(us1976LayersTopAltitude),
                          above = us1976(us1976LayersTopAltitude + 1e-3);
    for (auto [a, b] : {std::pair{below.pressure, above.pressure},
                        {below.density, above.density},
                        {below.temperature, above.temperature},
                        {below.speedOfSound, above.speedOfSound}})
        QVERIFY2(std::abs(a - b) <= 1e-5 * a, qPrintable(QStringLiteral("%1 vs %2").arg(a).arg(b)));
    // The layers' own 86 km agrees with the table's row there to its rounding.
    QVERIFY(std::abs(below.pressure / rows[0].pressure - 1.0) < 1e-3);
    QVERIFY(std::abs(below.density / rows[0].density - 1.0) < 1e-3);
    for (int k = 1; k < count; ++k) {
        const AtmosphereState s = us1976(rows[k].altitude);
        QCOMPARE(s.temperature, rows[k].temperature);
        ASCENT_COMPARE_NEAR(s.pressure, rows[k].pressure, 1e-12 * rows[k].pressure);
        ASCENT_COMPARE_NEAR(s.density, rows[k].density, 1e-12 * rows[k].density);
        QVERIFY(std::isfinite(s.speedOfSound) && s.speedOfSound > 0.0 && s.kinematicViscosity > 0.0);
    }
    constexpr double r0 = 6356766.0;
    for (int k = 0; k + 1 < count; ++k) {
        const UpperAtmosphereRow& a = rows[k];
        const UpperAtmosphereRow& b = rows[k + 1];
        double integral = 0.0;
        const int n = 400;
        for (int i = 0; i < n; ++i) {
            const double f = (i + 0.5) / n, z = a.altitude + f * (b.altitude - a.altitude);
            const AtmosphereState s = us1976(z);
            integral += standardGravity * std::pow(r0 / (r0 + z), 2) * s.density / s.pressure *
                        (b.altitude - a.altitude) / n;
        }
        const double expected = std::log(a.pressure / b.pressure);
        QVERIFY2(std::abs(integral - expected) < 0.03 * expected,
                 qPrintable(QStringLiteral("%1-%2 km: %3 vs %4")
                                .arg(a.altitude / 1e3)
                                .arg(b.altitude / 1e3)
                                .arg(integral)
                                .arg(expected)));
    }
    // Pressure and density fall all the way up; the speed of sound rises with the lighter gas.
    double p = us1976(86e3).pressure, rho = us1976(86e3).density;
    for (double z = 87e3; z <= us1976TopAltitude; z += 1e3) {
        const AtmosphereState s = us1976(z);
        QVERIFY(s.pressure < p && s.density < rho);
        p = s.pressure, rho = s.density;
    }
    QVERIFY(us1976(1e6).speedOfSound > us1976(200e3).speedOfSound);
}

QTEST_APPLESS_MAIN(TestAtmosphere)
#include "tst_atmosphere.moc"
