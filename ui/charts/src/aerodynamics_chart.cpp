#include <ascent/charts/aerodynamics_chart.hpp>

#include "chart_support.hpp"
#include <ascent/document/number_format.hpp>

#include <QChart>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegend>
#include <QLineEdit>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ascent::ui {

using namespace ascent::model;

namespace {
const QColor polarColor(0x1f, 0x5f, 0xbf);
const QColor ratioColor(0xc8, 0x37, 0x1e);
const QColor optimumColor(0x1a, 0x9a, 0x3a);
constexpr int polarSamples = 1000; // drawn simplified (setPoints): samples cost little
/// The polar is drawn from C_L = 0 to this many times C_L*.
constexpr double liftRange = 2.5;

QString inputText(double value)
{
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale.toString(value, 'g', QLocale::FloatingPointShortest);
}

/// A coefficient with up to `significant` digits and no trailing zeros.
QString coefficient(double value, int significant)
{
    return QLocale().toString(value, 'g', significant);
}

bool usable(const QString& text, double& value)
{
    return parseNumber(text, value) && std::isfinite(value) && value > 0.0 && value <= 1e6;
}
} // namespace

AerodynamicsChart::AerodynamicsChart(QWidget* parent)
    : SolutionChart(parent)
{
    QChart* c = chart();
    m_dragAxis = new QValueAxis;
    m_liftAxis = new QValueAxis;
    m_ratioAxis = new QValueAxis;
    m_ratioAxis->setGridLineVisible(false);
    c->addAxis(m_dragAxis, Qt::AlignBottom);
    c->addAxis(m_ratioAxis, Qt::AlignTop);
    c->addAxis(m_liftAxis, Qt::AlignLeft);
    colourAxis(m_dragAxis, polarColor);
    colourAxis(m_ratioAxis, ratioColor);
    m_optimumLine = addLine(c, m_dragAxis, m_liftAxis, optimumColor, 1.2, Qt::DotLine);
    m_tangent = addLine(c, m_dragAxis, m_liftAxis, QColor(0x60, 0x60, 0x60), 1.4, Qt::DashLine);
    m_liftToDrag = addLine(c, m_ratioAxis, m_liftAxis, ratioColor, 2.4);
    m_hypersonicPolar = addLine(c, m_dragAxis, m_liftAxis, polarColor.lighter(135), 1.8, Qt::DashLine);
    m_polarSeries = addLine(c, m_dragAxis, m_liftAxis, polarColor, 2.6);
    m_zeroLift = addMarkers(c, m_dragAxis, m_liftAxis, QScatterSeries::MarkerShapeCircle, 9, polarColor);
    m_optimum = addMarkers(c, m_dragAxis, m_liftAxis, QScatterSeries::MarkerShapeStar, 18, optimumColor);
    m_bestRatio = addMarkers(c, m_ratioAxis, m_liftAxis, QScatterSeries::MarkerShapeStar, 18, ratioColor);
    for (QScatterSeries* m : {m_zeroLift, m_optimum, m_bestRatio})
        showSeries(c, m, true, false); // labelled where they stand
    attachTooltip(m_polarSeries, [](QPointF p) {
        return tr("C_D = %1, C_L = %2").arg(formatNumber(p.x(), 4), formatNumber(p.y(), 3));
    });
    attachTooltip(m_liftToDrag, [](QPointF p) {
        return tr("C_L/C_D = %1 at C_L = %2").arg(formatNumber(p.x(), 2), formatNumber(p.y(), 3));
    });
    c->legend()->setAlignment(Qt::AlignBottom);
    m_annotations = new Annotations(c);

    // The two parameters, in a strip above the title.
    m_panel = new QWidget(this);
    auto* column = new QVBoxLayout(m_panel); // the fields, and the note below them (narrow tabs)
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(2);
    auto* row = new QHBoxLayout;
    column->addLayout(row);
    m_zeroLiftDragLabel = new QLabel(m_panel);
    m_zeroLiftDragEdit = new QLineEdit(m_panel);
    m_inducedDragLabel = new QLabel(m_panel);
    m_inducedDragEdit = new QLineEdit(m_panel);
    for (QLineEdit* e : {m_zeroLiftDragEdit, m_inducedDragEdit}) {
        e->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        e->setFixedWidth(fontMetrics().horizontalAdvance(QStringLiteral("0000000000")));
        connect(e, &QLineEdit::textEdited, this, &AerodynamicsChart::edited);
    }
    m_zeroLiftDragLabel->setBuddy(m_zeroLiftDragEdit);
    m_inducedDragLabel->setBuddy(m_inducedDragEdit);
    row->addWidget(m_zeroLiftDragLabel);
    row->addWidget(m_zeroLiftDragEdit);
    row->addSpacing(12);
    row->addWidget(m_inducedDragLabel);
    row->addWidget(m_inducedDragEdit);
    // Where the scenario has no polar: these numbers are the student's, not the rocket's.
    m_demonstration = new QLabel(m_panel);
    m_demonstration->setObjectName(QStringLiteral("demonstrationNote"));
    row->addStretch(1);
    column->addWidget(m_demonstration);
    m_zeroLiftDragEdit->setText(inputText(m_zeroLiftDrag));
    m_inducedDragEdit->setText(inputText(m_inducedDragFactor));
    retranslate();
    placePanel();
    redraw();
    applyPalette();
}

void AerodynamicsChart::placePanel()
{
    m_panel->adjustSize();
    m_panel->move(12, 6);
    m_panel->raise();
    QMargins margins = chart()->margins();
    margins.setTop(m_panel->height() + 10);
    chart()->setMargins(margins);
}

void AerodynamicsChart::resizeEvent(QResizeEvent* event)
{
    SolutionChart::resizeEvent(event);
    placePanel();
}

void AerodynamicsChart::setPolarParameters(double zeroLiftDrag, double inducedDragFactor)
{
    if (!(std::isfinite(zeroLiftDrag) && zeroLiftDrag > 0.0 && std::isfinite(inducedDragFactor) &&
          inducedDragFactor > 0.0))
        return;
    m_zeroLiftDrag = zeroLiftDrag;
    m_inducedDragFactor = inducedDragFactor;
    m_inputValid = true;
    m_zeroLiftDragEdit->setText(inputText(zeroLiftDrag));
    m_inducedDragEdit->setText(inputText(inducedDragFactor));
    for (QLineEdit* e : {m_zeroLiftDragEdit, m_inducedDragEdit})
        e->setStyleSheet(QString());
    redraw();
    retranslate();
}

void AerodynamicsChart::copyViewSettings(const SolutionChart& other)
{
    if (const auto* a = qobject_cast<const AerodynamicsChart*>(&other))
        setPolarParameters(a->zeroLiftDrag(), a->inducedDragFactor());
}

void AerodynamicsChart::edited()
{
    double zeroLift = 0.0, induced = 0.0;
    const bool zeroLiftOk = usable(m_zeroLiftDragEdit->text(), zeroLift);
    const bool inducedOk = usable(m_inducedDragEdit->text(), induced);
    const QString bad =
        QStringLiteral("QLineEdit { border: 2px solid #c62828; background-color: #fdecea; color: #000000; }");
    m_zeroLiftDragEdit->setStyleSheet(zeroLiftOk ? QString() : bad);
    m_inducedDragEdit->setStyleSheet(inducedOk ? QString() : bad);
    m_inputValid = zeroLiftOk && inducedOk;
    if (m_inputValid) {
        m_zeroLiftDrag = zeroLift;
        m_inducedDragFactor = induced;
        m_sourceStage = -1; // typed: no longer the stage's polar
        redraw();
    }
    retranslate();
}

void AerodynamicsChart::changeEvent(QEvent* event)
{
    // The numbers in the new language's format, unless the person is in the middle of a wrong one.
    if (event->type() == QEvent::LanguageChange && m_inputValid) {
        m_zeroLiftDragEdit->setText(inputText(m_zeroLiftDrag));
        m_inducedDragEdit->setText(inputText(m_inducedDragFactor));
    }
    SolutionChart::changeEvent(event);
}

void AerodynamicsChart::showSolution(const Solution& solution)
{
    if (!solution.ok())
        return; // the last valid polar stays
    const std::vector<Stage>& stages = solution.vehicle.stages;
    for (std::size_t i = 0; i < stages.size(); ++i) {
        if (!hasPolar(stages[i]))
            continue;
        // The polar at low speed: C_D0 at M = 0 of a table, k as given or from C_L* (4.39).
        const double zeroLift = zeroLiftDragCoefficientOf(stages[i], 0.0);
        const double induced = inducedDragFactorOf(stages[i], 0.0);
        if (!(zeroLift > 0.0 && induced > 0.0))
            break; // no optimum to draw (4.38): the typed polar stays
        const auto applied = std::make_tuple(int(i), zeroLift, induced);
        if (m_appliedPolar != applied) {
            m_appliedPolar = applied;
            setPolarParameters(zeroLift, induced);
            m_sourceStage = int(i);
            retranslate();
        }
        return;
    }
    if (m_sourceStage >= 0) { // the scenario's polar is gone: keep its numbers, typed from now on
        m_sourceStage = -1;
        m_appliedPolar.reset();
        retranslate();
    }
}

void AerodynamicsChart::redraw()
{
    FittedAxes fitted(chart()); // the ranges set once, with room for the marks
    const double optimum = optimalLiftCoefficient(m_zeroLiftDrag, m_inducedDragFactor).value_or(0.0);
    m_polar = samplePolar(m_zeroLiftDrag, m_inducedDragFactor, liftRange * optimum, polarSamples);
    const PolarCurve& p = m_polar;
    m_annotations->clear();
    QList<QPointF> polar, ratio;
    for (std::size_t k = 0; k < p.liftCoefficient.size(); ++k) {
        polar.append({p.dragCoefficient[k], p.liftCoefficient[k]});
        ratio.append({p.liftToDrag[k], p.liftCoefficient[k]});
    }
    setPoints(m_polarSeries, polar);
    setPoints(m_liftToDrag, ratio);
    // Above M = 5 the induced drag grows with a power n of C_L fitted to (C_L/C_D)max (4.44); the flight
    // keeps (4.35), as the book does, so this curve is for comparison only.
    m_hypersonicDrag.clear();
    QList<QPointF> hypersonic;
    if (!polar.isEmpty()) {
        const double n = hypersonicInducedDragExponent(p.maxLiftToDrag);
        for (const double lift : p.liftCoefficient) {
            m_hypersonicDrag.push_back(m_zeroLiftDrag +
                                       hypersonicInducedDragCoefficient(m_inducedDragFactor, lift, n));
            hypersonic.append({m_hypersonicDrag.back(), lift});
        }
    }
    setPoints(m_hypersonicPolar, hypersonic);
    nameHypersonicPolar();
    if (polar.isEmpty()) {
        for (QXYSeries* s :
             std::initializer_list<QXYSeries*>{m_tangent, m_optimumLine, m_optimum, m_bestRatio, m_zeroLift})
            s->clear();
        return;
    }
    const double liftMax = p.liftCoefficient.back();
    const double dragMax = std::max(p.dragCoefficient.back(), m_hypersonicDrag.back());
    const double optimalLift = p.optimalLiftCoefficient;
    // The tangent from the origin touches the polar at the optimum: its slope is (C_L/C_D)max (4.42).
    setPoints(m_tangent, {{0.0, 0.0}, {liftMax / p.maxLiftToDrag, liftMax}});
    setPoints(m_optimumLine, {{0.0, optimalLift}, {dragMax * 1.05, optimalLift}});
    setPoints(m_optimum, {{p.optimalDragCoefficient, optimalLift}});
    setPoints(m_bestRatio, {{p.maxLiftToDrag, optimalLift}});
    setPoints(m_zeroLift, {{m_zeroLiftDrag, 0.0}});
    m_annotations->add({p.optimalDragCoefficient, optimalLift}, m_optimum,
                       tr("C_L* = √(C_D0/k) = %1, C_D* = 2 C_D0 = %2 (4.38, 4.41)")
                           .arg(coefficient(optimalLift, 3), coefficient(p.optimalDragCoefficient, 3)),
                       Qt::AlignRight | Qt::AlignBottom);
    m_annotations->add({p.maxLiftToDrag, optimalLift}, m_bestRatio,
                       tr("(C_L/C_D)max = C_L*/(2 C_D0) = %1 (4.43)").arg(coefficient(p.maxLiftToDrag, 4)),
                       Qt::AlignLeft);
    m_annotations->add({m_zeroLiftDrag, 0.0}, m_zeroLift, tr("C_D0 = %1").arg(coefficient(m_zeroLiftDrag, 3)),
                       Qt::AlignRight);
    fitAxis(m_dragAxis, 0.0, dragMax * 1.05, true);
    fitAxis(m_liftAxis, 0.0, liftMax * 1.02, true);
    fitAxis(m_ratioAxis, 0.0, p.maxLiftToDrag * 1.05, true);
    fitted.apply();
    m_annotations->reposition();
}

void AerodynamicsChart::nameHypersonicPolar()
{
    m_hypersonicPolar->setName(
        tr("hypersonic polar C_D0 + k |C_L|^n, n = %1 (4.44)")
            .arg(formatNumber(hypersonicInducedDragExponent(m_polar.maxLiftToDrag), 3)));
}

ChartTable AerodynamicsChart::table() const
{
    ChartTable t;
    t.columns = {
        {QStringLiteral("lift_coefficient"), QStringLiteral("C_L"), m_polar.liftCoefficient},
        {QStringLiteral("drag_coefficient"), QStringLiteral("C_D"), m_polar.dragCoefficient},
        {QStringLiteral("lift_to_drag"), QStringLiteral("C_L/C_D"), m_polar.liftToDrag},
        {QStringLiteral("hypersonic_drag_coefficient"), tr("C_D hypersonic (4.44)"), m_hypersonicDrag}};
    return t;
}

void AerodynamicsChart::retranslate()
{
    setChartLocale();
    // The polar is not computed from the scenario, so an input error does not make it stale.
    chart()->setOpacity(1.0);
    QString title = tr("Analytic polar C_D = C_D0 + k C_L² (4.35) with C_D0 = %1, k = %2, and C_L/C_D (4.36)")
                        .arg(coefficient(m_zeroLiftDrag, 3), coefficient(m_inducedDragFactor, 3));
    if (m_sourceStage >= 0)
        title += tr(" — the polar of stage %1").arg(m_sourceStage + 1);
    m_demonstration->setText(tr("a demonstration: the scenario has no polar of its own"));
    m_demonstration->setVisible(m_sourceStage < 0);
    if (m_panel->isVisible())
        placePanel();
    if (!m_inputValid)
        title += tr(" — C_D0 and k must be numbers greater than zero");
    setChartTitle(title);
    setAxisTitle(m_dragAxis, tr("drag coefficient C_D"), QStringLiteral("C_D"));
    setAxisTitle(m_liftAxis, tr("lift coefficient C_L"), QStringLiteral("C_L"));
    setAxisTitle(m_ratioAxis, tr("lift-to-drag ratio C_L/C_D"), QStringLiteral("C_L/C_D"));
    m_polarSeries->setName(tr("polar C_D(C_L) (4.35)"));
    nameHypersonicPolar();
    m_liftToDrag->setName(tr("C_L/C_D (4.36)"));
    m_tangent->setName(tr("tangent from the origin, slope (C_L/C_D)max"));
    m_optimumLine->setName(tr("C_L = C_L*"));
    m_optimum->setName(tr("optimum C_L*, C_D* (4.38, 4.41)"));
    m_bestRatio->setName(tr("(C_L/C_D)max (4.43)"));
    m_zeroLift->setName(tr("zero-lift drag C_D0"));
    m_zeroLiftDragLabel->setText(tr("Zero-lift drag C_&D0"));
    m_inducedDragLabel->setText(tr("Induced-drag factor &k"));
    m_zeroLiftDragEdit->setAccessibleName(tr("Zero-lift drag coefficient C_D0"));
    m_zeroLiftDragEdit->setToolTip(
        tr("Zero-lift drag coefficient C_D0 of the analytic polar, greater than 0, (4.35); taken from the "
           "lowest stage with induced_drag_factor or optimal_lift_coefficient, and typed here to explore"));
    m_inducedDragEdit->setAccessibleName(tr("Induced-drag factor k"));
    m_inducedDragEdit->setToolTip(
        tr("Induced-drag factor k of the analytic polar C_D = C_D0 + k C_L², greater than 0, (4.35, 4.39)"));
    if (!m_polar.liftCoefficient.empty())
        redraw();
    placePanel();
}

} // namespace ascent::ui
