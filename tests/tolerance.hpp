#pragma once
// Comparison of doubles for tests: relative tolerance with an absolute floor, since QCOMPARE on doubles
// (qFuzzyCompare) cannot compare against zero.
#include <QTest>
#include <cmath>

namespace ascent::test {
inline bool near(double actual, double expected, double relative, double absolute = 1e-12)
{
    return std::isfinite(actual) &&
           std::abs(actual - expected) <= std::max(absolute, relative * std::abs(expected));
}
} // namespace ascent::test

#define ASCENT_COMPARE_NEAR(actual, expected, relative)                                                      \
    do {                                                                                                     \
        const double a_ = (actual), e_ = (expected);                                                         \
        if (!ascent::test::near(a_, e_, (relative)))                                                         \
            QFAIL(qPrintable(QStringLiteral("%1 = %2, expected %3 (rel. tol. %4)")                           \
                                 .arg(QStringLiteral(#actual))                                               \
                                 .arg(a_, 0, 'g', 17)                                                        \
                                 .arg(e_, 0, 'g', 17)                                                        \
                                 .arg(double(relative))));                                                   \
    } while (false)
