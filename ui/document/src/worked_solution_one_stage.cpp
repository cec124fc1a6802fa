// The worked solution of one stage, step by step as the book solves Example 4.1.
#include "worked_solution_page.hpp"

#include <ascent/document/messages.hpp>
#include <ascent/document/number_format.hpp>
#include <ascent/document/report.hpp>
#include <ascent/document/unshaped_font.hpp>

#include <ascent/model/mass_budget.hpp>
#include <ascent/model/textbook.hpp>
#include <ascent/model/units.hpp>

#include <QBuffer>
#include <QDir>
#include <QFont>
#include <QPageSize>
#include <QPdfWriter>
#include <QTextDocument>

#include <algorithm>
#include <cmath>
#include <vector>

namespace ascent::ui::worked {

// ---------------------------------------------------------------------------------------------------------
// One stage: Example 4.1's steps.

void singleStage(Page& page, const Solution& s)
{
    const StageResult& r = s.stages.front();
    const double g = gravityOf(s);
    const double m0 = r.ratios.launchMass, mf = r.ratios.burnoutMass, mu = r.ratios.massRatio;
    const double eps = r.ratios.structuralRatio, lambda = r.ratios.payloadRatio;
    const QString mP = sym("m", "P"), m0s = sym("m", "0"), mfs = sym("m", "f"), mPL = sym("m", "PL");
    const QString Isp = sym("I", "sp"), mdot = sym("ṁ", "P"), g0 = sym("g", "0"), tf = sym("t", "f");
    const QString Vf = sym("V", "f"), hf = sym("h", "f"), hmax = sym("h", "max"), tmax = sym("t", "max");

    page.heading(WorkedSolution::tr("Solution"));
    page.step(WorkedSolution::tr("Propellant mass"), QStringLiteral("4.73, 4.82"),
              {mP + QStringLiteral(" = (1 − ε)(") + m0s + minus + mPL + QStringLiteral(")"),
               QStringLiteral("= (1 − %1)(%2 − %3)")
                   .arg(num(eps, 6), qty(m0, "kg"), qty(r.budget.payloadMass, "kg")),
               QStringLiteral("= <b>%1</b>").arg(qty(r.budget.propellantMass, "kg"))});
    const bool timed = s.timed && r.massFlow && r.burnTime;
    if (timed)
        page.step(
            WorkedSolution::tr("Burn time"), QStringLiteral("4.99"),
            {tf + QStringLiteral(" = ") + mP + QStringLiteral(" / ") + mdot,
             QStringLiteral("= %1 / %2").arg(qty(r.budget.propellantMass, "kg"), qty(*r.massFlow, "kg/s")),
             QStringLiteral("= <b>%1</b>").arg(qty(*r.burnTime, "s"))});
    if (timed && s.burnoutVelocity) {
        page.step(WorkedSolution::tr("Burnout velocity"), QStringLiteral("4.100"),
                  {Vf + QStringLiteral(" = ") + Isp + QStringLiteral(" ln μ − ") + g0 + QStringLiteral(" (") +
                       mfs + QStringLiteral(" / ") + mdot + QStringLiteral(")(μ − 1)"),
                   QStringLiteral("= %1 · ln %2 − %3 · (%4 / %5)(%2 − 1)")
                       .arg(qty(r.isp, "m/s"), num(mu, 6), qty(g, "m/s²", 6), qty(mf, "kg"),
                            qty(*r.massFlow, "kg/s")),
                   QStringLiteral("= <b>%1</b>").arg(qty(*s.burnoutVelocity, "m/s"))});
    } else {
        page.step(WorkedSolution::tr("Ideal velocity (no losses)"), QStringLiteral("4.8"),
                  {QStringLiteral("ΔV = ") + Isp + QStringLiteral(" ln (") + m0s + QStringLiteral(" / ") +
                       mfs + QStringLiteral(") = ") + Isp + QStringLiteral(" ln μ"),
                   QStringLiteral("= %1 · ln %2").arg(qty(r.isp, "m/s"), num(mu, 6)),
                   QStringLiteral("= <b>%1</b>").arg(qty(r.idealVelocity, "m/s"))});
    }
    page.step(WorkedSolution::tr("Burnout mass"), QStringLiteral("4.73"),
              {mfs + QStringLiteral(" = ") + m0s + minus + mP,
               QStringLiteral("= %1 − %2").arg(qty(m0, "kg"), qty(r.budget.propellantMass, "kg")),
               QStringLiteral("= <b>%1</b>").arg(qty(mf, "kg"))});
    page.step(WorkedSolution::tr("Mass ratio"), QStringLiteral("4.76, 4.86"),
              {QStringLiteral("μ = ") + m0s + QStringLiteral(" / ") + mfs +
                   QStringLiteral(" = %1 / %2 = <b>%3</b>").arg(qty(m0, "kg"), qty(mf, "kg"), num(mu, 6)),
               QStringLiteral("λ = ") + mPL + QStringLiteral(" / (") + sym("m", "E") + QStringLiteral(" + ") +
                   mP + QStringLiteral(") = %1, ε = %2").arg(num(lambda, 6), num(eps, 6)),
               QStringLiteral("μ = (1 + λ) / (ε + λ) = (1 + %1) / (%2 + %1) = %3")
                   .arg(num(lambda, 6), num(eps, 6), num(mu, 6))});
    if (!timed || !s.burnoutAltitude)
        return;

    page.step(
        WorkedSolution::tr("Burnout altitude"), QStringLiteral("4.104"),
        {hf + QStringLiteral(" = ") + Isp + QStringLiteral(" (") + mfs + QStringLiteral(" / ") + mdot +
             QStringLiteral(")(μ − 1 − ln μ) − ½ ") + g0 + QStringLiteral(" (") + mfs +
             QStringLiteral(" / ") + mdot + QStringLiteral(")<sup>2</sup> (μ − 1)<sup>2</sup>"),
         QStringLiteral(
             "= %1 · (%2 / %3)(%4 − 1 − ln %4) − ½ · %5 · (%2 / %3)<sup>2</sup> (%4 − 1)<sup>2</sup>")
             .arg(qty(r.isp, "m/s"), qty(mf, "kg"), qty(*r.massFlow, "kg/s"), num(mu, 6), qty(g, "m/s²", 6)),
         QStringLiteral("= <b>%1</b>").arg(qty(*s.burnoutAltitude, "m"))});
    page.step(WorkedSolution::tr("Velocity during the burn, 0 ≤ t ≤ t<sub>f</sub>"),
              QStringLiteral("4.96, 4.97"),
              {QStringLiteral("V(t) = ") + Isp + QStringLiteral(" ln [") + m0s + QStringLiteral(" / (") +
                   m0s + minus + mdot + QStringLiteral(" t)] − ") + g0 + QStringLiteral(" t"),
               QStringLiteral("= %1 · ln [%2 / (%2 − %3 · t)] − %4 · t")
                   .arg(qty(r.isp, "m/s"), qty(m0, "kg"), qty(*r.massFlow, "kg/s"), qty(g, "m/s²", 6))});
    page.step(WorkedSolution::tr("Altitude during the burn, 0 ≤ t ≤ t<sub>f</sub>"), QStringLiteral("4.103"),
              {QStringLiteral("h(t) = (") + Isp + QStringLiteral(" / ") + mdot + QStringLiteral(") [(") +
                   m0s + minus + mdot + QStringLiteral(" t) ln ((") + m0s + minus + mdot +
                   QStringLiteral(" t) / ") + m0s + QStringLiteral(") + ") + mdot +
                   QStringLiteral(" t] − ½ ") + g0 + QStringLiteral(" t<sup>2</sup>"),
               QStringLiteral(
                   "= (%1 / %2) [(%3 − %2 · t) ln ((%3 − %2 · t) / %3) + %2 · t] − ½ · %4 · t<sup>2</sup>")
                   .arg(qty(r.isp, "m/s"), qty(*r.massFlow, "kg/s"), qty(m0, "kg"), qty(g, "m/s²", 6))});
    const std::vector<std::pair<const std::vector<double>*, int>> tVh{
        {&s.curves.time, 6}, {&s.curves.velocity, 7}, {&s.curves.altitude, 7}};
    std::vector<QStringList> rows = curveRows(phaseSamples(s.curves, 0, 7), tVh);
    page.table({WorkedSolution::tr("t [s]"), WorkedSolution::tr("V [m/s]"), WorkedSolution::tr("h [m]")},
               rows);

    if (g <= 0.0 || !s.apogeeAltitude || !s.apogeeTime) {
        page.paragraph(
            WorkedSolution::tr("Without gravity the rocket keeps its burnout velocity: there is no apogee."));
        return;
    }
    const double vf = *s.burnoutVelocity, hfv = *s.burnoutAltitude, tfv = *r.burnTime;
    page.step(
        WorkedSolution::tr("Velocity while coasting, t &gt; t<sub>f</sub>"), QStringLiteral("4.105"),
        {QStringLiteral("V(t) = ") + Vf + minus + g0 + QStringLiteral(" (t − ") + tf + QStringLiteral(")"),
         QStringLiteral("= %1 − %2 · (t − %3)").arg(qty(vf, "m/s"), qty(g, "m/s²", 6), qty(tfv, "s"))});
    page.step(WorkedSolution::tr("Altitude while coasting, t &gt; t<sub>f</sub>"), QStringLiteral("4.106"),
              {QStringLiteral("h(t) = ") + hf + QStringLiteral(" + ") + Vf + QStringLiteral(" (t − ") + tf +
                   QStringLiteral(") − ½ ") + g0 + QStringLiteral(" (t − ") + tf +
                   QStringLiteral(")<sup>2</sup>"),
               QStringLiteral("= %1 + %2 · (t − %3) − ½ · %4 · (t − %3)<sup>2</sup>")
                   .arg(qty(hfv, "m"), qty(vf, "m/s"), qty(tfv, "s"), qty(g, "m/s²", 6))});
    rows = curveRows(phaseSamples(s.curves, -1, 7), tVh);
    page.table({WorkedSolution::tr("t [s]"), WorkedSolution::tr("V [m/s]"), WorkedSolution::tr("h [m]")},
               rows);

    QStringList apogee;
    if (s.apogeeAltitudeClosedForm)
        apogee << hmax + QStringLiteral(" = ") + Isp + QStringLiteral(" (") + mfs + QStringLiteral(" / ") +
                      mdot + QStringLiteral(")(μ − 1 − μ ln μ) + (") + Isp +
                      QStringLiteral(" ln μ)<sup>2</sup> / (2 ") + g0 + QStringLiteral(")")
               << QStringLiteral(
                      "= %1 · (%2 / %3)(%4 − 1 − %4 · ln %4) + (%1 · ln %4)<sup>2</sup> / (2 · %5)")
                      .arg(qty(r.isp, "m/s"), qty(mf, "kg"), qty(*r.massFlow, "kg/s"), num(mu, 6),
                           qty(g, "m/s²", 6))
               << QStringLiteral("= <b>%1</b>").arg(qty(*s.apogeeAltitudeClosedForm, "m"));
    apogee << WorkedSolution::tr("check by the energy method (4.110):")
           << hmax + QStringLiteral(" = ") + Vf + QStringLiteral("<sup>2</sup> / (2 ") + g0 +
                  QStringLiteral(") + ") + hf
           << QStringLiteral("= (%1)<sup>2</sup> / (2 · %2) + %3")
                  .arg(qty(vf, "m/s"), qty(g, "m/s²", 6), qty(hfv, "m"))
           << QStringLiteral("= <b>%1</b>").arg(qty(*s.apogeeAltitude, "m"));
    page.step(WorkedSolution::tr("Apogee (absolute ceiling)"), QStringLiteral("4.109, 4.110"), apogee);
    page.step(WorkedSolution::tr("Time of apogee"), QStringLiteral("4.108"),
              {tmax + QStringLiteral(" = (") + Isp + QStringLiteral(" / ") + g0 +
                   QStringLiteral(") ln μ = ") + tf + QStringLiteral(" + ") + Vf + QStringLiteral(" / ") + g0,
               QStringLiteral("= (%1 / %2) · ln %3").arg(qty(r.isp, "m/s"), qty(g, "m/s²", 6), num(mu, 6)),
               QStringLiteral("= <b>%1</b>").arg(qty(*s.apogeeTime, "s"))});
}

} // namespace ascent::ui::worked
