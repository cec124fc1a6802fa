#include <ascent/charts/payload_ratio_map_chart.hpp>

#include <ascent/model/staging.hpp>

#include "chart_support.hpp"
#include <ascent/document/number_format.hpp>

#include <ascent/model/rocket_equation.hpp>

#include <QChart>
#include <QLocale>
#include <QPainter>
#include <QPainterPath>
#include <QPen>

#include <algorithm>
#include <cmath>

namespace ascent::ui {

using namespace ascent::model;

namespace {
constexpr const char* stageEpsilonProperty = "ascentStageEpsilon"; // ε of a stage's own curve

/// A cross as the marker image of a scatter series (Qt Charts has no cross shape).
QImage crossImage(QColor color, int size)
{
    QImage image(size, size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(color, size / 6.0, Qt::SolidLine, Qt::RoundCap));
    const double m = size * 0.15;
    p.drawLine(QPointF(m, m), QPointF(size - m, size - m));
    p.drawLine(QPointF(m, size - m), QPointF(size - m, m));
    return image;
}

QList<QPointF> sampleCurve(double eps, double maxLambda, int samples)
{
    QList<QPointF> points;
    points.reserve(samples);
    for (int k = 0; k < samples; ++k) {
        const double lambda = maxLambda * k / (samples - 1);
        points.append({lambda, finalVelocityPerIsp(lambda, eps)}); // (4.87)
    }
    return points;
}
} // namespace

PayloadRatioMapChart::PayloadRatioMapChart(QWidget* parent)
    : SolutionChart(parent)
{
    QChart* c = chart();
    m_lambdaAxis = new QValueAxis;
    m_ratioAxis = new QValueAxis;
    c->addAxis(m_lambdaAxis, Qt::AlignBottom);
    c->addAxis(m_ratioAxis, Qt::AlignLeft);
    m_design = new QScatterSeries;
    m_design->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
    m_design->setMarkerSize(16);
    m_design->setBrush(crossImage(Qt::black, 16));
    m_design->setPen(Qt::NoPen);
    m_book = new QScatterSeries;
    m_book->setMarkerShape(QScatterSeries::MarkerShapeCircle);
    m_book->setMarkerSize(11);
    m_book->setBrush(Qt::white);
    m_book->setPen(QPen(QColor(0x50, 0x50, 0x50), 2.0));
    m_single = new QScatterSeries;
    m_single->setMarkerShape(QScatterSeries::MarkerShapeRotatedRectangle);
    m_single->setMarkerSize(13);
    m_single->setBrush(Qt::white);
    m_single->setPen(QPen(QColor(0x7a, 0x4f, 0x9a), 2.0));
    m_annotations = new Annotations(c);
    c->legend()->setAlignment(Qt::AlignRight);
    rebuildFamily();
    applyPalette();
}

void PayloadRatioMapChart::setFamily(std::vector<double> eps, double maxLambda)
{
    eps.erase(std::remove_if(eps.begin(), eps.end(), [](double e) { return !(e > 0.0 && e < 1.0); }),
              eps.end());
    std::sort(eps.begin(), eps.end());
    eps.erase(std::unique(eps.begin(), eps.end()), eps.end());
    m_family = std::move(eps);
    m_maxPayloadRatio = std::clamp(std::isfinite(maxLambda) ? maxLambda : 0.5, 0.01, 100.0);
    rebuildFamily();
}

void PayloadRatioMapChart::rebuildFamily()
{
    // The family depends only on ε and the λ range, not on the solution: computed here once per change.
    for (QLineSeries* s : m_curves)
        chart()->removeSeries(s), delete s;
    m_curves.clear();
    for (QScatterSeries* marks : {m_design, m_book, m_single})
        if (chart()->series().contains(marks))
            chart()->removeSeries(marks);
    for (std::size_t k = 0; k < m_family.size(); ++k) {
        auto* s = new QLineSeries;
        QPen pen(
            QColor::fromHsv(int(220 - 200.0 * k / std::max<std::size_t>(1, m_family.size() - 1)), 200, 190));
        pen.setWidthF(2.0);
        s->setPen(pen);
        chart()->addSeries(s);
        s->attachAxis(m_lambdaAxis);
        s->attachAxis(m_ratioAxis);
        setPoints(s, sampleCurve(m_family[k], m_maxPayloadRatio, m_samples));
        const double eps = m_family[k];
        attachTooltip(s, [eps](QPointF p) {
            return SolutionChart::tr("ε = %1, λ = %2: V_f / I_sp = %3")
                .arg(formatNumber(eps, 3), formatNumber(p.x(), 4), formatNumber(p.y(), 4));
        });
        m_curves.push_back(s);
    }
    m_familyEnd = m_maxPayloadRatio;
    for (QScatterSeries* marks : {m_book, m_single, m_design}) {
        chart()->addSeries(marks);
        marks->attachAxis(m_lambdaAxis);
        marks->attachAxis(m_ratioAxis);
    }
    retranslate();
}

void PayloadRatioMapChart::showSolution(const Solution& /*solution: shown()*/)
{
    redraw();
}

void PayloadRatioMapChart::redraw()
{
    FittedAxes fitted(chart()); // the ranges set once, with room for the marks
    const Solution& s = shown();
    for (QLineSeries* c : m_stageCurves)
        chart()->removeSeries(c), delete c;
    m_stageCurves.clear();
    m_annotations->clear();
    QList<QPointF> points;
    double maxLambda = m_maxPayloadRatio, maxY = 0.0;
    for (const StageResult& st : s.stages) {
        const MassRatios& r = st.ratios;
        points.append({r.payloadRatio, finalVelocityPerIsp(r.payloadRatio, r.structuralRatio)});
        maxLambda = std::max(maxLambda, std::min(r.payloadRatio * 1.1, 100.0));
        maxY = std::max(maxY, points.back().y());
    }
    const double lambdaEnd = fitAxis(m_lambdaAxis, 0.0, maxLambda, true).y();
    // Each curve is highest at λ = 0, V_f / I_sp = ln(1 / ε) (4.87); the plot shows up to 6 of it.
    for (const double e : m_family)
        maxY = std::max(maxY, std::min(-std::log(e), 6.0));
    for (std::size_t i = 0; i < s.stages.size(); ++i) {
        const MassRatios& r = s.stages[i].ratios;
        if (std::none_of(m_family.begin(), m_family.end(),
                         [&](double e) { return std::abs(e - r.structuralRatio) < 1e-9; })) {
            auto* curve = new QLineSeries;
            QPen pen(Qt::black);
            pen.setStyle(Qt::DashLine);
            pen.setWidthF(1.6);
            curve->setPen(pen);
            curve->setName(tr("ε = %1 (stage %2)").arg(formatNumber(r.structuralRatio, 3)).arg(i + 1));
            chart()->addSeries(curve);
            curve->attachAxis(m_lambdaAxis);
            curve->attachAxis(m_ratioAxis);
            curve->setProperty(stageEpsilonProperty, r.structuralRatio);
            m_stageCurves.push_back(curve); // sampled once the λ axis has its range, below
        }
    }
    m_design->replace(points);
    // The point the book marks: ε = 0.1, λ = 0.05, so μ = 7 and V_f = 3 000 ln 7 = 5 837.73 m/s (4.87).
    constexpr double bookEps = 0.1, bookLambda = 0.05, bookIsp = 3000.0;
    const bool bookShown =
        lambdaEnd >= bookLambda &&
        std::any_of(m_family.begin(), m_family.end(), [](double e) { return std::abs(e - bookEps) < 1e-9; });
    QList<QPointF> book;
    if (bookShown)
        book.append({bookLambda, finalVelocityPerIsp(bookLambda, bookEps)});
    m_book->replace(book);
    m_book->setVisible(bookShown);
    if (bookShown)
        m_annotations->add(book.front(), m_book,
                           tr("the book's point, λ = %1, ε = %2: ΔV = %3 m/s at I_sp = %4 m/s")
                               .arg(formatNumber(bookLambda, 2), formatNumber(bookEps, 1),
                                    formatNumber(bookIsp * book.front().y(), 2), formatNumber(bookIsp, 0)),
                           Qt::AlignRight | Qt::AlignBottom);
    // Two or more stages that share I_sp and ε, as one stage of the same masses (Example 4.3's comparison):
    // λ = m_PL / Σ m_i on the same ε curve, its ΔV the solution's (4.13 for one stage).
    QList<QPointF> single;
    std::optional<model::Vehicle> one;
    if (s.stages.size() > 1 && s.singleStageIdealVelocity)
        one = model::singleStageEquivalent(s.vehicle);
    if (one) {
        const model::Stage& st = one->stages.front();
        const double stageMass = st.emptyMass + st.propellantMass;
        const double lambda = one->payloadMass / stageMass, eps = st.emptyMass / stageMass;
        single.append({lambda, finalVelocityPerIsp(lambda, eps)});
        maxY = std::max(maxY, single.back().y());
        m_annotations->add(single.front(), m_single,
                           tr("one stage of the same masses: λ = %1, ΔV = %2 m/s")
                               .arg(formatNumber(lambda, 4), formatNumber(*s.singleStageIdealVelocity, 1)),
                           Qt::AlignLeft | Qt::AlignBottom);
    }
    m_single->replace(single);
    m_single->setVisible(!single.isEmpty());
    for (std::size_t i = 0; i < s.stages.size(); ++i) {
        const StageResult& st = s.stages[i];
        const QString who = s.stages.size() > 1 ? tr("stage %1: ").arg(i + 1) : QString();
        m_annotations->add(points[qsizetype(i)], m_design,
                           tr("%1λ = %2, ε = %3, ΔV = %4 m/s")
                               .arg(who, formatNumber(st.ratios.payloadRatio, 4),
                                    formatNumber(st.ratios.structuralRatio, 3),
                                    formatNumber(st.idealVelocity, 1)));
    }
    fitAxis(m_ratioAxis, 0.0, maxY, true);
    fitted.apply();
    // The curves run to the end of the λ axis as it is now: one a design point beyond the family's range
    // extends (a point at λ = 0.54 sits on its ε curve, not beyond its end), and the room FittedAxes leaves
    // past the last tick for a marker near it. The family is sampled again only when that end moves.
    const double widened = m_lambdaAxis->max(); // past the tick by the room, or by a hair (FittedAxes)
    const double axisEnd = widened > lambdaEnd * (1.0 + 1e-6) ? widened : lambdaEnd;
    if (axisEnd != m_familyEnd) {
        for (std::size_t k = 0; k < m_curves.size(); ++k)
            setPoints(m_curves[k], sampleCurve(m_family[k], axisEnd, m_samples));
        m_familyEnd = axisEnd;
    }
    for (QLineSeries* curve : m_stageCurves)
        setPoints(curve, sampleCurve(curve->property(stageEpsilonProperty).toDouble(), axisEnd, m_samples));
    m_annotations->reposition();
}

ChartTable PayloadRatioMapChart::table() const
{
    ChartTable t;
    t.columns.push_back({QStringLiteral("payload_ratio"), QStringLiteral("λ")});
    if (!m_curves.empty())
        for (const QPointF& p : sampledPoints(m_curves.front()))
            t.columns.front().numbers.push_back(p.x());
    for (std::size_t k = 0; k < m_curves.size(); ++k) {
        DataColumn column{QStringLiteral("ideal_velocity_over_isp_eps_%1").arg(m_family[k]),
                          QStringLiteral("ΔV/I_sp, ε = %1").arg(QLocale().toString(m_family[k]))};
        for (const QPointF& p : sampledPoints(m_curves[k]))
            column.numbers.push_back(p.y());
        t.columns.push_back(std::move(column));
    }
    return t;
}

void PayloadRatioMapChart::retranslate()
{
    setChartLocale();
    QString title = tr("Ideal velocity per specific impulse V_f / I_sp = ln((1 + λ) / (ε + λ)), (4.87)");
    if (isStale())
        title += tr(" — stale: the input has an error");
    setChartTitle(title);
    setAxisTitle(m_lambdaAxis, tr("payload ratio λ = m_PL / (m_E + m_P) [1]"), QStringLiteral("λ [1]"));
    m_ratioAxis->setTitleText(tr("V_f / I_sp [1]"));
    for (std::size_t k = 0; k < m_curves.size(); ++k)
        m_curves[k]->setName(tr("ε = %1").arg(formatNumber(m_family[k], 3)));
    m_design->setName(tr("design point"));
    m_book->setName(tr("Fig. 4-11 of the book"));
    m_single->setName(tr("one stage of the same masses"));
    if (!shown().stages.empty() && !isStale())
        redraw();
}

std::vector<SolutionChart::OverlayCurve> PayloadRatioMapChart::overlayCurves(const Solution& run) const
{
    // The run's design points (λ_i, V_f / I_sp of each stage).
    OverlayCurve points{{}, m_lambdaAxis, m_ratioAxis, true, QStringLiteral("V_f / I_sp")};
    for (const StageResult& st : run.stages)
        points.points.append(
            {st.ratios.payloadRatio, finalVelocityPerIsp(st.ratios.payloadRatio, st.ratios.structuralRatio)});
    return {points};
}

} // namespace ascent::ui
