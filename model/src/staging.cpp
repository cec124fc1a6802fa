#include "ascent/model/staging.hpp"

#include "ascent/model/mass_budget.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>

namespace ascent::model {

std::vector<double> subRocketLaunchMasses(const Vehicle& v)
{
    std::vector<double> m0(v.stages.size());
    double above = v.payloadMass;
    for (std::size_t i = v.stages.size(); i-- > 0;) {
        above += v.stages[i].stageMass();
        m0[i] = above;
    }
    return m0;
}

double idealVelocity(const Vehicle& v)
{
    const auto m0 = subRocketLaunchMasses(v);
    double sum = 0.0;
    for (std::size_t i = 0; i < v.stages.size(); ++i) {
        const double burnout = m0[i] - v.stages[i].propellantMass;
        sum += v.stages[i].isp * std::log(m0[i] / burnout); // (4.8) per stage, summed (4.13)
    }
    return sum;
}

namespace {
double structuralRatioOf(const Stage& s)
{
    return s.emptyMass / s.stageMass();
}
bool same(double a, double b)
{
    return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

} // namespace

std::optional<Vehicle> singleStageEquivalent(const Vehicle& v)
{
    if (v.stages.empty())
        return std::nullopt;
    const double eps = structuralRatioOf(v.stages.front());
    const double isp = v.stages.front().isp;
    Stage one;
    one.isp = isp;
    for (const Stage& s : v.stages) {
        if (!same(structuralRatioOf(s), eps) || !same(s.isp, isp))
            return std::nullopt;
        one.emptyMass += s.emptyMass;
        one.propellantMass += s.propellantMass;
    }
    return Vehicle{v.payloadMass, {one}};
}

Vehicle withStageMasses(const Vehicle& v, const std::vector<double>& masses)
{
    Vehicle out = v;
    for (std::size_t i = 0; i < out.stages.size() && i < masses.size(); ++i) {
        const double eps = structuralRatioOf(v.stages[i]);
        out.stages[i].emptyMass = eps * masses[i];
        out.stages[i].propellantMass = masses[i] - out.stages[i].emptyMass;
    }
    return out;
}

std::optional<StagingOptimum> optimalStaging(const Vehicle& v)
{
    const std::size_t n = v.stages.size();
    if (n == 0 || !(v.payloadMass > 0.0))
        return std::nullopt;
    const double total = subRocketLaunchMasses(v).front();
    const double logRatio =
        std::log(total / v.payloadMass); // ln(m0 / mPL), to be met by Σ ln(m0_i / m0_{i+1})

    // With the multiplier p, stage i has μ_i = (c_i p − 1)/(c_i ε_i p), and its sub-rocket grows by the
    // factor m0_i / m0_{i+1} = (1 − ε_i)(c_i p − 1)/ε_i, which is 1 (a stage of no mass) at p = 1/(c_i (1 −
    // ε_i)).
    std::vector<double> c(n), eps(n);
    for (std::size_t i = 0; i < n; ++i) {
        c[i] = v.stages[i].isp;
        eps[i] = structuralRatioOf(v.stages[i]);
    }
    std::vector<bool> active(n, true);
    auto growth = [&](std::size_t i, double p) { return (1.0 - eps[i]) * (c[i] * p - 1.0) / eps[i]; };
    auto excess = [&](double p) { // Σ ln g_i as ln Π g_i: one logarithm a step (each g_i ≥ 1; ∞ is > 0 too)
        double product = 1.0;
        for (std::size_t i = 0; i < n; ++i)
            if (active[i])
                product *= std::max(growth(i, p), 1.0);
        return std::log(product) - logRatio;
    };

    double p = 0.0;
    for (;;) {
        double lo = 0.0;
        std::size_t lowest = n;
        for (std::size_t i = 0; i < n; ++i)
            if (active[i] && 1.0 / (c[i] * (1.0 - eps[i])) > lo) {
                lo = 1.0 / (c[i] * (1.0 - eps[i]));
                lowest = i;
            }
        if (lowest == n)
            return std::nullopt;
        if (excess(lo) >= 0.0) {
            // Even with this stage at zero mass the others over-deliver: it cannot pay its way.
            active[lowest] = false;
            continue;
        }
        double hi = 2.0 * lo;
        while (excess(hi) < 0.0 && hi < 1e300)
            hi *= 2.0;
        for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
            const double mid = 0.5 * (lo + hi);
            (excess(mid) < 0.0 ? lo : hi) = mid;
        }
        p = 0.5 * (lo + hi);
        break;
    }

    StagingOptimum opt;
    opt.stageMasses.assign(n, 0.0);
    opt.massRatios.assign(n, 1.0);
    opt.payloadRatios.assign(n, 0.0);
    // Build the sub-rockets from the payload up, then scale so the launch mass is met exactly.
    std::vector<double> m0(n + 1);
    m0[n] = v.payloadMass;
    for (std::size_t i = n; i-- > 0;)
        m0[i] = m0[i + 1] * (active[i] ? std::max(growth(i, p), 1.0) : 1.0);
    const double scale = (total - v.payloadMass) / (m0[0] - v.payloadMass);
    double above = v.payloadMass;
    for (std::size_t i = n; i-- > 0;) {
        const double stage = (m0[i] - m0[i + 1]) * scale;
        opt.stageMasses[i] = stage;
        const double launch = above + stage;
        const double burnout = above + eps[i] * stage;
        opt.massRatios[i] = launch / burnout;
        opt.payloadRatios[i] = stage > 0.0 ? above / stage : 0.0;
        opt.idealVelocity += c[i] * std::log(opt.massRatios[i]);
        above = launch;
    }
    return opt;
}

std::vector<StagingPoint> stagingSweep(const Vehicle& v, int samples)
{
    std::vector<StagingPoint> out;
    const std::size_t n = v.stages.size();
    if (n < 2 || samples < 2)
        return out;
    double upper = 0.0;
    for (std::size_t i = 1; i < n; ++i)
        upper += v.stages[i].stageMass();
    const double total = upper + v.stages[0].stageMass();
    std::vector<double> share(n), eps(n); // an upper stage's part of the upper mass; ε of each stage
    for (std::size_t i = 0; i < n; ++i) {
        share[i] = i == 0 ? 1.0 : v.stages[i].stageMass() / upper;
        eps[i] = structuralRatioOf(v.stages[i]);
    }
    // The same sum as idealVelocity(withStageMasses(…)), (4.8) per sub-rocket, without building vehicles:
    // this runs on every keystroke. Stage by stage from the top, each over all samples as one array
    // expression (Eigen vectorises the divisions and the logarithms).
    const Eigen::Index m = samples;
    // Interior points: no stage of zero mass.
    const Eigen::ArrayXd x = total * (Eigen::ArrayXd::LinSpaced(m, 0.0, double(m - 1)) + 0.5) / samples;
    Eigen::ArrayXd above = Eigen::ArrayXd::Constant(m, v.payloadMass), dv = Eigen::ArrayXd::Zero(m);
    for (std::size_t i = n; i-- > 0;) {
        // The first stage has the rest, total − x.
        const Eigen::ArrayXd stage = i == 0 ? Eigen::ArrayXd(total - x) : Eigen::ArrayXd(share[i] * x);
        const Eigen::ArrayXd launch = above + stage;
        dv += v.stages[i].isp * (launch / (launch - (1.0 - eps[i]) * stage)).log(); // (4.8)
        above = launch;
    }
    out.resize(std::size_t(m));
    for (Eigen::Index k = 0; k < m; ++k)
        out[std::size_t(k)] = {x[k], dv[k]};
    return out;
}

std::vector<StagingPoint> optimalUpperStagingSweep(const Vehicle& v, int samples)
{
    std::vector<StagingPoint> out;
    const std::size_t n = v.stages.size();
    if (n < 3 || samples < 2 || !(v.payloadMass > 0.0))
        return out;
    const double total = subRocketLaunchMasses(v).front() - v.payloadMass; // Σ m_i
    std::vector<double> c(n), eps(n);
    for (std::size_t i = 0; i < n; ++i) {
        c[i] = v.stages[i].isp;
        eps[i] = structuralRatioOf(v.stages[i]);
    }
    // For the upper stages alone, as in optimalStaging(): at the multiplier p stage i's sub-rocket grows by
    // g_i(p) = (1 − ε_i)(c_i p − 1)/ε_i (a stage of no mass below g_i = 1); their mass is mPL (Π g_i − 1).
    // As a p − b: a = (1 − ε) c / ε, b = (1 − ε) / ε (no division a sample).
    std::vector<double> a(n), b(n);
    for (std::size_t i = 0; i < n; ++i) {
        a[i] = (1.0 - eps[i]) * c[i] / eps[i];
        b[i] = (1.0 - eps[i]) / eps[i];
    }
    auto growth = [&](std::size_t i, double p) { return std::max(a[i] * p - b[i], 1.0); };
    auto upperLaunch = [&](double p) {
        double m = v.payloadMass;
        for (std::size_t i = 1; i < n; ++i)
            m *= growth(i, p);
        return m;
    };
    double pLow = std::numeric_limits<double>::infinity(); // below it every upper stage has no mass
    for (std::size_t i = 1; i < n; ++i)
        pLow = std::min(pLow, 1.0 / (c[i] * (1.0 - eps[i])));
    if (!std::isfinite(pLow) || !(pLow > 0.0))
        return out;
    // pHigh: the upper stages take the whole stage mass (the first has none).
    const double whole = v.payloadMass + total;
    double lo = pLow, hi = 2.0 * pLow;
    while (upperLaunch(hi) < whole && hi < 1e300)
        hi *= 2.0;
    for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
        const double mid = 0.5 * (lo + hi);
        (upperLaunch(mid) < whole ? lo : hi) = mid;
    }
    const double pHigh = 0.5 * (lo + hi);
    // Stage by stage from the top, each over all samples as one array expression.
    const Eigen::Index m = samples;
    const Eigen::ArrayXd p =
        pLow + (pHigh - pLow) * (Eigen::ArrayXd::LinSpaced(m, 0.0, double(m - 1)) + 0.5) / samples;
    Eigen::ArrayXd above = Eigen::ArrayXd::Constant(m, v.payloadMass), dv = Eigen::ArrayXd::Zero(m);
    for (std::size_t i = n; i-- > 1;) {
        // The sub-rocket grows by max(a p − b, 1); its mass ratio is launch / (above + ε (launch − above)).
        const Eigen::ArrayXd launch = above * (a[i] * p - b[i]).max(1.0);
        dv += c[i] * (launch / (above + eps[i] * (launch - above))).log(); // (4.8)
        above = launch;
    }
    // The first stage takes the rest, while there is some.
    out.reserve(std::size_t(m));
    for (Eigen::Index k = 0; k < m && whole - above[k] > 0.0; ++k) {
        const double ratio = whole / (whole - (1.0 - eps[0]) * (whole - above[k]));
        out.push_back({above[k] - v.payloadMass, dv[k] + c[0] * std::log(ratio)});
    }
    return out;
}

} // namespace ascent::model
