// logInPlace against std::log (glibc's scalar logarithm, a separate implementation from the vector one):
// within an ulp over the whole range of doubles, near 1, and for the closed form's mass ratios; the same
// special values; every length, so that the values left after the groups of four are done too.
#include <ascent/model/logarithms.hpp>

#include <QRandomGenerator>
#include <QTest>

#include <cmath>
#include <limits>
#include <vector>

using namespace ascent::model;

namespace {
/// How many units in the last place `got` is from `want` (0 when both are the same infinity or NaN).
double ulpsApart(double got, double want)
{
    if (std::isnan(want))
        return std::isnan(got) ? 0.0 : std::numeric_limits<double>::infinity();
    if (std::isinf(want))
        return got == want ? 0.0 : std::numeric_limits<double>::infinity();
    const double ulp =
        std::nextafter(std::abs(want), std::numeric_limits<double>::infinity()) - std::abs(want);
    return std::abs(got - want) / ulp;
}

double worst(const std::vector<double>& x)
{
    std::vector<double> y = x;
    logInPlace(y);
    double most = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i)
        most = std::max(most, ulpsApart(y[i], std::log(x[i])));
    return most;
}
} // namespace

class TestLogarithms : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void wholeRange();
    void nearOne();
    void massRatios();
    void specialValues();
    void everyLength();
};

void TestLogarithms::wholeRange()
{
    QRandomGenerator random(11);
    std::vector<double> x(1 << 18);
    for (double& v : x) // every exponent of the normal range, the mantissa at random
        v = std::ldexp(1.0 + random.generateDouble(), int(random.bounded(-1022, 1024)));
    QVERIFY2(worst(x) <= 1.0, qPrintable(QString::number(worst(x))));
}

void TestLogarithms::nearOne()
{
    QRandomGenerator random(12);
    std::vector<double> x;
    for (int k = 1; k <= 52; ++k)
        for (int j = 0; j < 400; ++j) {
            const double d = std::ldexp(random.generateDouble(), -k);
            x.push_back(1.0 + d);
            x.push_back(1.0 - d);
        }
    x.push_back(1.0);
    QVERIFY2(worst(x) <= 1.0, qPrintable(QString::number(worst(x))));
    std::vector<double> one{1.0, 1.0, 1.0, 1.0, 1.0};
    logInPlace(one);
    for (double v : one)
        QCOMPARE(v, 0.0);
}

void TestLogarithms::massRatios()
{
    std::vector<double> x;
    for (int k = 0; k < 100000; ++k)
        x.push_back(1.0 + 29.0 * k / 100000.0); // μ from 1 to 30
    QVERIFY2(worst(x) <= 1.0, qPrintable(QString::number(worst(x))));
    std::vector<double> e{std::exp(1.0), 10.0, 50.0};
    logInPlace(e);
    QCOMPARE(e[0], 1.0);
    QVERIFY(std::abs(e[1] - 2.302585092994046) <= 4.5e-16);
    QVERIFY(std::abs(e[2] - 3.912023005428146) <= 4.5e-16);
}

void TestLogarithms::specialValues()
{
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<double> x{0.0,
                                -0.0,
                                -1.0,
                                -inf,
                                inf,
                                std::numeric_limits<double>::quiet_NaN(),
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::min() / 3,
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::max(),
                                1e-300,
                                1e300};
    std::vector<double> y = x;
    logInPlace(y);
    for (std::size_t i = 0; i < x.size(); ++i)
        QVERIFY2(
            ulpsApart(y[i], std::log(x[i])) <= 1.0,
            qPrintable(QStringLiteral("ln %1 = %2, std::log %3").arg(x[i]).arg(y[i]).arg(std::log(x[i]))));
    QCOMPARE(y[0], -inf);
    QVERIFY(std::isnan(y[2]));
    QCOMPARE(y[4], inf);
}

void TestLogarithms::everyLength()
{
    for (std::size_t n = 0; n <= 13; ++n) {
        std::vector<double> x(n + 2, 7.0);
        x.front() = x.back() = -5.0; // outside the span: left as they are
        logInPlace(std::span(x).subspan(1, n));
        QCOMPARE(x.front(), -5.0);
        QCOMPARE(x.back(), -5.0);
        for (std::size_t i = 1; i <= n; ++i)
            QVERIFY(ulpsApart(x[i], std::log(7.0)) <= 1.0);
    }
}

QTEST_APPLESS_MAIN(TestLogarithms)
#include "tst_logarithms.moc"
