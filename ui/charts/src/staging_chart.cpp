#include <ascent/charts/staging_chart.hpp>

#include "chart_support.hpp"
#include <ascent/document/number_format.hpp>

#include <QChart>
#include <QPen>

#include <algorithm>
#include <numeric>

namespace ascent::ui {

using namespace ascent::model;

StagingChart::StagingChart(QWidget* parent)
    : SolutionChart(parent)
{
    QChart* c = chart();
    m_massAxis = new QValueAxis;
    m_velocityAxis = new QValueAxis;
    c->addAxis(m_massAxis, Qt::AlignBottom);
    c->addAxis(m_velocityAxis, Qt::AlignLeft);
    m_sweep = new QLineSeries;
    m_sweep->setPen(QPen(QColor(0x1f, 0x5f, 0xbf), 2.4));
    m_optimalUpper = new QLineSeries;
    m_optimalUpper->setPen(QPen(QColor(0x1a, 0x9a, 0x3a), 1.8));
    m_single = new QLineSeries;
    QPen single(QColor(0x70, 0x70, 0x70), 1.8);
    single.setStyle(Qt::DashLine);
    m_single->setPen(single);
    m_given = new QScatterSeries;
    m_given->setMarkerShape(QScatterSeries::MarkerShapeCircle);
    m_given->setMarkerSize(12);
    m_given->setColor(QColor(0xe8, 0x8a, 0x1a));
    m_optimum = new QScatterSeries;
    m_optimum->setMarkerShape(QScatterSeries::MarkerShapeStar);
    m_optimum->setMarkerSize(20);
    m_optimum->setColor(QColor(0x1a, 0x9a, 0x3a));
    for (QXYSeries* s :
         std::initializer_list<QXYSeries*>{m_sweep, m_optimalUpper, m_single, m_given, m_optimum}) {
        c->addSeries(s);
        s->attachAxis(m_massAxis);
        s->attachAxis(m_velocityAxis);
    }
    attachTooltip(m_sweep, [](QPointF p) {
        return SolutionChart::tr("m_2 = %1 kg: ΔV = %2 m/s")
            .arg(formatNumber(p.x(), 1), formatNumber(p.y(), 1));
    });
    attachTooltip(m_optimalUpper, [](QPointF p) {
        return SolutionChart::tr("m_2 + … = %1 kg split optimally: ΔV = %2 m/s")
            .arg(formatNumber(p.x(), 1), formatNumber(p.y(), 1));
    });
    c->legend()->setAlignment(Qt::AlignBottom);
    m_annotations = new Annotations(c);
    retranslate();
    applyPalette();
}

void StagingChart::showSolution(const Solution& /*solution: shown()*/)
{
    redraw();
    setTexts(); // the title says whether staging applies
}

void StagingChart::redraw()
{
    FittedAxes fitted(chart()); // the ranges set once, with room for the marks
    const Solution& s = shown();
    m_annotations->clear();
    QList<QPointF> sweep;
    sweep.reserve(qsizetype(s.stagingCurve.size()));
    for (const StagingPoint& p : s.stagingCurve)
        sweep.append({p.upperStagesMass, p.idealVelocity});
    setPoints(m_sweep, sweep);
    QList<QPointF> optimalUpper;
    optimalUpper.reserve(qsizetype(s.optimalUpperStagingCurve.size()));
    for (const StagingPoint& p : s.optimalUpperStagingCurve)
        optimalUpper.append({p.upperStagesMass, p.idealVelocity});
    setPoints(m_optimalUpper, optimalUpper);
    m_optimalUpper->setVisible(!optimalUpper.isEmpty());
    const double total =
        std::accumulate(s.stages.begin(), s.stages.end(), 0.0,
                        [](double a, const StageResult& r) { return a + r.ratios.stageMass; });
    const double upper = s.stages.empty() ? 0.0 : total - s.stages.front().ratios.stageMass;
    QList<QPointF> given, optimum, single;
    if (s.stages.size() >= 2) {
        given.append({upper, s.idealVelocity});
        if (s.optimalStaging) {
            const auto& m = s.optimalStaging->stageMasses;
            optimum.append({std::accumulate(m.begin() + 1, m.end(), 0.0), s.optimalStaging->idealVelocity});
        }
        if (s.singleStageIdealVelocity)
            single = {{0.0, *s.singleStageIdealVelocity}, {total, *s.singleStageIdealVelocity}};
    }
    m_given->replace(given);
    m_optimum->replace(optimum);
    m_single->replace(single);
    m_single->setVisible(!single.isEmpty());
    const bool many = s.stages.size() > 2; // the mass is that of all the stages above the first
    if (!given.isEmpty())
        m_annotations->add(
            given.front(), m_given,
            (many ? tr("given: m_2 + … = %1 kg, ΔV = %2 m/s") : tr("given: m_2 = %1 kg, ΔV = %2 m/s"))
                .arg(formatNumber(given.front().x(), 1), formatNumber(given.front().y(), 1)),
            Qt::AlignBottom);
    if (!optimum.isEmpty())
        m_annotations->add(
            optimum.front(), m_optimum,
            (many ? tr("optimum: m_2 + … = %1 kg, ΔV = %2 m/s") : tr("optimum: m_2 = %1 kg, ΔV = %2 m/s"))
                .arg(formatNumber(optimum.front().x(), 1), formatNumber(optimum.front().y(), 1)));
    if (!single.isEmpty())
        m_annotations->add(single.back(), m_single,
                           tr("one stage: ΔV = %1 m/s").arg(formatNumber(single.back().y(), 1)),
                           Qt::AlignLeft | Qt::AlignBottom);
    if (!sweep.isEmpty()) {
        double lo = sweep.front().y(), hi = lo;
        for (const QPointF& p : sweep)
            lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
        for (const QPointF& p : optimalUpper)
            hi = std::max(hi, p.y());
        if (!single.isEmpty())
            lo = std::min(lo, single.front().y());
        fitAxis(m_massAxis, 0.0, total, true);
        fitAxis(m_velocityAxis, 0.0, hi * 1.05, true);
    } else {
        fitAxis(m_massAxis, 0.0, 1.0, true);
        fitAxis(m_velocityAxis, 0.0, 1.0, true);
    }
    fitted.apply();
    m_annotations->reposition();
}

ChartTable StagingChart::table() const
{
    const auto columns = [](const std::vector<StagingPoint>& points) {
        std::pair<std::vector<double>, std::vector<double>> xy;
        for (const StagingPoint& p : points)
            xy.first.push_back(p.upperStagesMass), xy.second.push_back(p.idealVelocity);
        return xy;
    };
    ChartTable t;
    auto [x, y] = columns(shown().stagingCurve);
    t.columns = {{QStringLiteral("upper_stages_mass_kg"), QStringLiteral("m_upper [kg]"), std::move(x)},
                 {QStringLiteral("ideal_velocity_m_s"), QStringLiteral("ΔV [m/s]"), std::move(y)}};
    if (!shown().optimalUpperStagingCurve.empty()) {
        auto [xo, yo] = columns(shown().optimalUpperStagingCurve);
        t.columns.push_back({QStringLiteral("optimal_upper_stages_mass_kg"),
                             QStringLiteral("m_upper optimal [kg]"), std::move(xo)});
        t.columns.push_back({QStringLiteral("optimal_ideal_velocity_m_s"), QStringLiteral("ΔV optimal [m/s]"),
                             std::move(yo)});
    }
    return t;
}

void StagingChart::retranslate()
{
    setTexts();
    if (!shown().stages.empty() && !isStale())
        redraw();
}

void StagingChart::setTexts()
{
    setChartLocale();
    QString title = shown().stages.size() >= 2
                        ? tr("Ideal velocity versus the split between the stages (same m_0, ε and I_sp)")
                        : tr("Staging needs two or more stages");
    if (isStale())
        title += tr(" — stale: the input has an error");
    setChartTitle(title);
    if (shown().stages.size() > 2)
        setAxisTitle(m_massAxis, tr("mass of the stages above the first [kg]"),
                     QStringLiteral("m_2 + … [kg]"));
    else
        setAxisTitle(m_massAxis, tr("mass of the second stage m_2 [kg]"), QStringLiteral("m_2 [kg]"));
    setAxisTitle(m_velocityAxis, tr("ideal velocity ΔV (4.13) [m/s]"), QStringLiteral("ΔV [m/s]"));
    m_sweep->setName(shown().stages.size() > 2 ? tr("ΔV, upper stages in the given proportions (4.13)")
                                               : tr("ΔV of the split (4.13)"));
    m_optimalUpper->setName(tr("ΔV, upper stages split optimally"));
    m_single->setName(tr("one stage of the same masses"));
    m_given->setName(tr("given split"));
    m_optimum->setName(tr("optimal split"));
}

std::vector<SolutionChart::OverlayCurve> StagingChart::overlayCurves(const Solution& run) const
{
    // The run's ΔV over its split and its given split, where it has stages to split.
    if (run.stages.size() < 2)
        return {};
    OverlayCurve sweep{{}, m_massAxis, m_velocityAxis, false, QStringLiteral("ΔV [m/s]")};
    for (const StagingPoint& p : run.stagingCurve)
        sweep.points.append({p.upperStagesMass, p.idealVelocity});
    double upper = 0.0;
    for (std::size_t i = 1; i < run.stages.size(); ++i)
        upper += run.stages[i].ratios.stageMass;
    OverlayCurve given{
        {{upper, run.idealVelocity}}, m_massAxis, m_velocityAxis, true, QStringLiteral("ΔV [m/s]")};
    return {sweep, given};
}

} // namespace ascent::ui
