// A solve starts with the vector registers' upper halves cleared (vector_state.hpp): left in use by other
// code (Qt's raster engine does), they would halve the speed of the model's SSE arithmetic.
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>
#include <ascent/model/trajectory.hpp>
#include <ascent/model/vector_state.hpp>

#include <QTest>

#if defined(__x86_64__) && defined(__GNUC__)
#include <cpuid.h>
#endif

using namespace ascent;

namespace {

#if defined(__x86_64__) && defined(__GNUC__)
/// Whether the processor tells which state components are in use (XGETBV with ECX = 1) and has AVX.
bool canSeeInUse()
{
    unsigned a = 0, b = 0, c = 0, d = 0;
    if (!__builtin_cpu_supports("avx") || !__get_cpuid_count(0xd, 1, &a, &b, &c, &d))
        return false;
    return a & (1u << 2);
}

/// The processor's XINUSE bit for AVX: the upper halves of ymm0-15 are in use.
__attribute__((target("xsave"))) bool upperHalvesInUse()
{
    unsigned lo = 0, hi = 0;
    __asm__ volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(1));
    return lo & (1u << 2);
}

/// Leaves the upper half of ymm0 in use, as a routine returning without VZEROUPPER does. Not compiled for
/// AVX: the compiler would end it with a VZEROUPPER of its own (the assembler takes the instructions anyway).
void dirtyUpperHalves()
{
    __asm__ volatile("vpcmpeqd %%xmm1, %%xmm1, %%xmm1\n\tvinsertf128 $1, %%xmm1, %%ymm0, %%ymm0" ::
                         : "xmm0", "xmm1");
}
#endif

} // namespace

class TestVectorState : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void solveStartsCleared();
};

void TestVectorState::solveStartsCleared()
{
#if defined(__x86_64__) && defined(__GNUC__)
    if (!canSeeInUse())
        QSKIP("the processor has no AVX, or does not tell which state is in use");
    const model::Scenario s = model::textbookExample("4.2")->scenario;
    dirtyUpperHalves();
    QVERIFY(upperHalvesInUse());                                            // the check sees what it should
    const model::Solution solution = model::solve(s, {.numerical = false}); // the closed form alone
    QVERIFY(solution.ok());
    QVERIFY(!upperHalvesInUse());
    // The numerical flight as well, called on its own (ascent-bench does).
    model::Issues issues;
    const model::Vehicle vehicle = model::resolve(s, issues);
    dirtyUpperHalves();
    QVERIFY(upperHalvesInUse());
    QVERIFY(model::flyNumerically(s, vehicle, {}).has_value());
    QVERIFY(!upperHalvesInUse());
#else
    QSKIP("x86-64 only");
#endif
}

QTEST_APPLESS_MAIN(TestVectorState)
#include "tst_vector_state.moc"
