#include <ascent/document/worked_solution.hpp>

#include <ascent/document/atomic_file.hpp>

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

namespace ascent::ui {

using model::Solution;
using model::StageResult;

namespace {

/// A number with `significant` digits in the current language, without trailing zeros after the separator.
QString num(double x, int significant = 7)
{
    QString text = formatSignificant(x, significant);
    const QString point = QLocale().decimalPoint();
    if (text.contains(point) && !text.contains(QLatin1Char('e'), Qt::CaseInsensitive)) {
        while (text.endsWith(QLatin1Char('0')))
            text.chop(1);
        if (text.endsWith(point))
            text.chop(point.size());
    }
    return text;
}

/// A quantity: number and SI unit, kept on one line.
QString qty(double x, const char* unit, int significant = 7)
{
    return num(x, significant) + QStringLiteral("&nbsp;") + QString::fromUtf8(unit);
}

/// A symbol with a subscript, e.g. sym("m", "PL1") → m<sub>PL1</sub>.
QString sym(const char* base, const QString& subscript)
{
    return QString::fromUtf8(base) + QStringLiteral("<sub>") + subscript + QStringLiteral("</sub>");
}

QString sym(const char* base, const char* subscript)
{
    return sym(base, QString::fromUtf8(subscript));
}

/// The book's ASCII symbols ("m_PL1", "V_f / V_f,1", "m̂_E") as rich text: what follows '_' up to a space is
/// the subscript.
QString symbolHtml(const std::string& symbol)
{
    // m̂_X (m_X / m_0, 4.75) keeps its hat: the page is laid out without shaping (pageFont), where it sits on
    // the m.
    const QString s = QString::fromStdString(symbol);
    QString out;
    bool inSub = false;
    for (const QChar c : s) {
        if (c == QLatin1Char('_') && !inSub) {
            out += QStringLiteral("<sub>");
            inSub = true;
        } else if (c.isSpace() && inSub) {
            out += QStringLiteral("</sub>");
            out += c;
            inSub = false;
        } else {
            out += QString(c).toHtmlEscaped();
        }
    }
    if (inSub)
        out += QStringLiteral("</sub>");
    return out;
}

QString indexed(const char* base, const char* prefix, int stage)
{
    return sym(base, QString::fromUtf8(prefix) + QString::number(stage));
}

const QString minus = QStringLiteral(" − ");

/// The page, step by step: a), b), c) …
class Page {
public:
    void heading(const QString& text, int level = 3)
    {
        m_html += QStringLiteral("<h%1>%2</h%1>\n").arg(level).arg(text);
    }
    void paragraph(const QString& html) { m_html += QStringLiteral("<p>") + html + QStringLiteral("</p>\n"); }
    void raw(const QString& html) { m_html += html; }
    /// A numbered part of the solution ("1. One stage"): its steps are lettered from a) again, as the book's.
    void part(const QString& title)
    {
        heading(title, 4);
        m_step = 0;
    }

    /// One step: its title and equation numbers, then the equation, the substitution and the result.
    void step(const QString& title, const QString& equations, const QStringList& lines)
    {
        const QChar letter = QChar(u'a' + std::min(m_step, 25));
        ++m_step;
        m_html += QStringLiteral("<p style=\"margin-top:12px; margin-bottom:2px;\"><b>%1)</b> %2")
                      .arg(letter)
                      .arg(title);
        if (!equations.isEmpty())
            m_html += QStringLiteral(" <span style=\"color:#555555;\">(%1)</span>").arg(equations);
        m_html += QStringLiteral("</p>\n<p style=\"margin-left:28px; margin-top:2px;\">");
        m_html += lines.join(QStringLiteral("<br/>\n"));
        m_html += QStringLiteral("</p>\n");
    }

    /// A table with a header row; the first `textColumns` columns are words (left), the others numbers.
    /// Headers and numbers are never broken across lines ("stupe|ň", "1 5|68" in a narrow window): a table
    /// wider than the page scrolls instead.
    void table(const QStringList& headers, const std::vector<QStringList>& rows, int textColumns = 0)
    {
        m_html += QStringLiteral("<table border=\"1\" cellspacing=\"0\" cellpadding=\"4\" "
                                 "style=\"margin-left:28px; border-color:#999999;\">\n<tr>");
        for (const QString& h : headers)
            m_html += QStringLiteral("<th bgcolor=\"#eeeeee\" style=\"white-space:nowrap;\">") + h +
                      QStringLiteral("</th>");
        m_html += QStringLiteral("</tr>\n");
        for (const QStringList& row : rows) {
            m_html += QStringLiteral("<tr>");
            for (int c = 0; c < int(row.size()); ++c)
                m_html +=
                    (c < textColumns ? QStringLiteral("<td>")
                                     : QStringLiteral("<td align=\"right\" style=\"white-space:nowrap;\">")) +
                    row[c] + QStringLiteral("</td>");
            m_html += QStringLiteral("</tr>\n");
        }
        m_html += QStringLiteral("</table>\n");
    }

    QString html() const { return m_html; }

private:
    QString m_html;
    int m_step = 0;
};

/// Up to `count` evenly spread samples of the curves in one phase (a stage's burn, or −1 for coasting).
std::vector<std::size_t> samplesOf(const model::FlightCurves& c, int phase, int count)
{
    std::vector<std::size_t> in;
    for (std::size_t k = 0; k < c.time.size() && k < c.phase.size(); ++k)
        if (c.phase[k] == phase)
            in.push_back(k);
    if (int(in.size()) <= count)
        return in;
    std::vector<std::size_t> out;
    for (int j = 0; j < count; ++j)
        out.push_back(in[std::size_t(j) * (in.size() - 1) / std::size_t(count - 1)]);
    return out;
}

/// Samples of curves as a table's rows, each column with the same decimals so that its numbers line up at
/// the decimal separator: as many as its largest number needs for `significant` digits. A stage column
/// (the phase's number) goes second where `stageColumn` is set.
std::vector<QStringList> curveRows(const std::vector<std::pair<std::size_t, int>>& samples,
                                   const std::vector<std::pair<const std::vector<double>*, int>>& columns,
                                   bool stageColumn = false)
{
    std::vector<int> decimals;
    for (const auto& [values, significant] : columns) {
        double largest = 0.0;
        for (const auto& sample : samples)
            if (sample.first < values->size() && std::isfinite((*values)[sample.first]))
                largest = std::max(largest, std::abs((*values)[sample.first]));
        const int digitsBeforePoint = largest >= 1.0 ? int(std::floor(std::log10(largest))) + 1 : 1;
        decimals.push_back(std::clamp(significant - digitsBeforePoint, 0, 9));
    }
    std::vector<QStringList> rows;
    for (const auto& [k, phase] : samples) {
        QStringList row;
        for (std::size_t c = 0; c < columns.size(); ++c) {
            const std::vector<double>& values = *columns[c].first;
            row << (k < values.size() ? formatNumber(values[k], decimals[c]) : QStringLiteral("—"));
            if (c == 0 && stageColumn)
                row << QString::number(phase + 1);
        }
        rows.push_back(row);
    }
    return rows;
}

/// The samples of one phase, each with that phase.
std::vector<std::pair<std::size_t, int>> phaseSamples(const model::FlightCurves& c, int phase, int count)
{
    std::vector<std::pair<std::size_t, int>> out;
    for (std::size_t k : samplesOf(c, phase, count))
        out.emplace_back(k, phase);
    return out;
}

double gravityOf(const Solution& s)
{
    return s.gravity == model::GravityModel::None ? 0.0 : s.g0;
}

void givenData(Page& page, const Solution& s)
{
    page.heading(WorkedSolution::tr("Given"));
    const double g = gravityOf(s);
    QStringList items;
    items << sym("m", "PL") + QStringLiteral(" = ") + qty(s.vehicle.payloadMass, "kg");
    items << sym("m", "0") + QStringLiteral(" = ") + qty(s.launchMass, "kg");
    if (s.gravity == model::GravityModel::None)
        items << WorkedSolution::tr("no gravity (g = 0): the ideal velocity only");
    else
        items << sym("g", "0") + QStringLiteral(" = ") + qty(g, "m/s²", 6);
    page.paragraph(items.join(QStringLiteral(", ")));
    QStringList headers{WorkedSolution::tr("stage"),           sym("m", "E") + QStringLiteral(" [kg]"),
                        sym("m", "P") + QStringLiteral(" [kg]"),   QStringLiteral("ε"),
                        sym("I", "sp") + QStringLiteral(" [m/s]"), sym("I", "sp") + QStringLiteral(" [s]")};
    const bool flow =
        std::any_of(s.stages.begin(), s.stages.end(), [](const StageResult& r) { return r.massFlow; });
    if (flow)
        headers << QStringLiteral("F [N]") << sym("ṁ", "P") + QStringLiteral(" [kg/s]");
    std::vector<QStringList> rows;
    for (std::size_t i = 0; i < s.stages.size(); ++i) {
        const StageResult& r = s.stages[i];
        QStringList row{QString::number(i + 1),
                        num(r.budget.emptyMass),
                        num(r.budget.propellantMass),
                        num(r.ratios.structuralRatio, 6),
                        num(r.isp),
                        num(r.isp / model::standardGravity, 6)};
        if (flow)
            row << (r.thrust ? num(*r.thrust) : QStringLiteral("—"))
                << (r.massFlow ? num(*r.massFlow) : QStringLiteral("—"));
        rows.push_back(row);
    }
    page.table(headers, rows);
}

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
    page.step(WorkedSolution::tr("Altitude during the burn, 0 ≤ t ≤ t<sub>f</sub>"),
              QStringLiteral("4.103"),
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
    page.table(
        {WorkedSolution::tr("t [s]"), WorkedSolution::tr("V [m/s]"), WorkedSolution::tr("h [m]")},
        rows);

    if (g <= 0.0 || !s.apogeeAltitude || !s.apogeeTime) {
        page.paragraph(WorkedSolution::tr(
            "Without gravity the rocket keeps its burnout velocity: there is no apogee."));
        return;
    }
    const double vf = *s.burnoutVelocity, hfv = *s.burnoutAltitude, tfv = *r.burnTime;
    page.step(
        WorkedSolution::tr("Velocity while coasting, t &gt; t<sub>f</sub>"), QStringLiteral("4.105"),
        {QStringLiteral("V(t) = ") + Vf + minus + g0 + QStringLiteral(" (t − ") + tf + QStringLiteral(")"),
         QStringLiteral("= %1 − %2 · (t − %3)").arg(qty(vf, "m/s"), qty(g, "m/s²", 6), qty(tfv, "s"))});
    page.step(
        WorkedSolution::tr("Altitude while coasting, t &gt; t<sub>f</sub>"), QStringLiteral("4.106"),
        {QStringLiteral("h(t) = ") + hf + QStringLiteral(" + ") + Vf + QStringLiteral(" (t − ") + tf +
             QStringLiteral(") − ½ ") + g0 + QStringLiteral(" (t − ") + tf + QStringLiteral(")<sup>2</sup>"),
         QStringLiteral("= %1 + %2 · (t − %3) − ½ · %4 · (t − %3)<sup>2</sup>")
             .arg(qty(hfv, "m"), qty(vf, "m/s"), qty(tfv, "s"), qty(g, "m/s²", 6))});
    rows = curveRows(phaseSamples(s.curves, -1, 7), tVh);
    page.table(
        {WorkedSolution::tr("t [s]"), WorkedSolution::tr("V [m/s]"), WorkedSolution::tr("h [m]")},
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

// ---------------------------------------------------------------------------------------------------------
// n stages: Example 4.2's steps (vertical ascent) or Example 4.3's (masses and ideal velocity).

void subRocketMasses(Page& page, const Solution& s)
{
    const int n = int(s.stages.size());
    QStringList payload;
    for (int i = 1; i <= n; ++i) {
        const StageResult& r = s.stages[std::size_t(i - 1)];
        QString line = indexed("m", "PL", i) + QStringLiteral(" = ") + sym("m", "PL");
        QString numbers = qty(s.vehicle.payloadMass, "kg");
        for (int k = i + 1; k <= n; ++k) {
            line += QStringLiteral(" + ") + indexed("m", "", k);
            numbers += QStringLiteral(" + ") + qty(s.stages[std::size_t(k - 1)].ratios.stageMass, "kg");
        }
        line += QStringLiteral(" = ") + numbers +
                QStringLiteral(" = <b>%1</b>").arg(qty(r.budget.payloadMass, "kg"));
        payload << line;
    }
    page.step(WorkedSolution::tr("Payload of each sub-rocket: everything above its stage"),
              QStringLiteral("4.88"), payload);

    QStringList launch;
    for (int i = 1; i <= n; ++i) {
        const StageResult& r = s.stages[std::size_t(i - 1)];
        launch << indexed("m", "0", i) + QStringLiteral(" = ") + indexed("m", "", i) + QStringLiteral(" + ") +
                      indexed("m", "PL", i) +
                      QStringLiteral(" = %1 + %2 = <b>%3</b>")
                          .arg(qty(r.ratios.stageMass, "kg"), qty(r.budget.payloadMass, "kg"),
                               qty(r.ratios.launchMass, "kg"));
        launch << indexed("m", "f", i) + QStringLiteral(" = ") + indexed("m", "E", i) +
                      QStringLiteral(" + ") + indexed("m", "PL", i) +
                      QStringLiteral(" = %1 + %2 = <b>%3</b>")
                          .arg(qty(r.budget.emptyMass, "kg"), qty(r.budget.payloadMass, "kg"),
                               qty(r.ratios.burnoutMass, "kg"));
    }
    // μ_i, λ_i and ε_i go with the masses, so that the letters of the later steps are the book's.
    QStringList& ratios = launch;
    for (int i = 1; i <= n; ++i) {
        const StageResult& r = s.stages[std::size_t(i - 1)];
        ratios << indexed("μ", "", i) + QStringLiteral(" = ") + indexed("m", "0", i) + QStringLiteral(" / ") +
                      indexed("m", "f", i) +
                      QStringLiteral(" = <b>%1</b>, ").arg(num(r.ratios.massRatio, 6)) + indexed("λ", "", i) +
                      QStringLiteral(" = ") + indexed("m", "PL", i) + QStringLiteral(" / ") +
                      indexed("m", "", i) + QStringLiteral(" = %1, ").arg(num(r.ratios.payloadRatio, 6)) +
                      indexed("ε", "", i) + QStringLiteral(" = ") + indexed("m", "E", i) +
                      QStringLiteral(" / ") + indexed("m", "", i) +
                      QStringLiteral(" = %1").arg(num(r.ratios.structuralRatio, 6));
    }
    ratios << WorkedSolution::tr(
        "check: μ<sub>i</sub> = (1 + λ<sub>i</sub>) / (ε<sub>i</sub> + λ<sub>i</sub>) (4.95)");
    page.step(
        WorkedSolution::tr("Launch and burnout mass of each sub-rocket, its mass ratio, payload ratio "
                               "and structural ratio"),
        QStringLiteral("4.73, 4.88–4.94"), launch);
}

void optimalSplit(Page& page, const Solution& s);

/// The ideal velocity of the stages together (4.13): `velocity` = Σ I_sp,i ln μ_i, the numbers, the result.
QStringList stagesVelocity(const Solution& s, const QString& velocity)
{
    QString sum, numbers;
    for (std::size_t i = 0; i < s.stages.size(); ++i) {
        const StageResult& r = s.stages[i];
        if (i > 0) {
            sum += QStringLiteral(" + ");
            numbers += QStringLiteral(" + ");
        }
        sum += indexed("I", "sp", int(i) + 1) + QStringLiteral(" ln ") + indexed("μ", "", int(i) + 1);
        numbers += QStringLiteral("%1 · ln %2").arg(qty(r.isp, "m/s"), num(r.ratios.massRatio, 6));
    }
    return {velocity + QStringLiteral(" = ") + sum, QStringLiteral("= ") + numbers,
            QStringLiteral("= <b>%1</b>").arg(qty(s.idealVelocity, "m/s"))};
}

void idealVelocityAndStaging(Page& page, const Solution& s)
{
    // Without gravity the ideal velocity is the final one, V_f as the book names it (and optimalSplit).
    QStringList lines =
        stagesVelocity(s, s.gravity == model::GravityModel::None ? sym("V", "f") : QStringLiteral("ΔV"));
    if (s.losses && s.burnoutVelocity && s.gravity != model::GravityModel::None)
        lines << WorkedSolution::tr("the gravity loss is ΔV − V<sub>f</sub> = %1 (4.72)")
                     .arg(qty(s.losses->gravity, "m/s"));
    page.step(WorkedSolution::tr("Ideal velocity of the stages together (no gravity, no drag)"),
              QStringLiteral("4.13"), lines);

    if (s.singleStageIdealVelocity) {
        page.step(WorkedSolution::tr("The same masses as a single stage"), QStringLiteral("4.87"),
                  {sym("V", "f,1") + QStringLiteral(" = −") + sym("I", "sp") +
                       QStringLiteral(" ln [ε + (1 − ε) ") + sym("m", "PL") + QStringLiteral(" / ") +
                       sym("m", "0") + QStringLiteral("]"),
                   QStringLiteral("= <b>%1</b>").arg(qty(*s.singleStageIdealVelocity, "m/s"))});
    }
    optimalSplit(page, s);
}

/// Beyond the book: the split of the same stage mass with the greatest ideal velocity.
void optimalSplit(Page& page, const Solution& s)
{
    if (s.optimalStaging) {
        const model::StagingOptimum& o = *s.optimalStaging;
        QStringList lines;
        // Without gravity the ideal velocity is the final one, V_f as the book names it.
        const bool noGravity = s.gravity == model::GravityModel::None;
        const QString velocity = noGravity ? sym("V", "f") : QStringLiteral("ΔV");
        lines << WorkedSolution::tr(
                     "the split of the same stage mass that maximises %1 (Lagrange multipliers):")
                     .arg(velocity);
        for (std::size_t i = 0; i < o.stageMasses.size(); ++i) {
            QString line = indexed("m", "", int(i) + 1) + QStringLiteral(" = ") + qty(o.stageMasses[i], "kg");
            if (i < o.massRatios.size())
                line += QStringLiteral(", ") + indexed("μ", "", int(i) + 1) + QStringLiteral(" = ") +
                        num(o.massRatios[i], 6);
            if (i < o.payloadRatios.size())
                line += QStringLiteral(", ") + indexed("λ", "", int(i) + 1) + QStringLiteral(" = ") +
                        num(o.payloadRatios[i], 6);
            lines << line;
        }
        lines << (noGravity ? sym("V", "f,opt") : QStringLiteral("ΔV<sub>opt</sub>")) +
                     QStringLiteral(" = <b>%1</b>").arg(qty(o.idealVelocity, "m/s"));
        page.step(WorkedSolution::tr("Optimal split between the stages"), QStringLiteral("4.13"), lines);
    }
}

/// The empty mass of each stage by its ε (4.82; the book's 4.93 for the lower stages, 4.94 for the top one),
/// then its propellant as the rest of the stage (4.73): two steps.
void emptyAndPropellantMasses(Page& page, const Solution& s)
{
    const int n = int(s.stages.size());
    QStringList empty, propellant;
    for (int i = 1; i <= n; ++i) {
        const StageResult& r = s.stages[std::size_t(i - 1)];
        empty << indexed("m", "E", i) + QStringLiteral(" = ") + indexed("ε", "", i) + QStringLiteral(" ") +
                     indexed("m", "", i) +
                     QStringLiteral(" = %1 · %2 = <b>%3</b>")
                         .arg(num(r.ratios.structuralRatio, 6), qty(r.ratios.stageMass, "kg"),
                              qty(r.budget.emptyMass, "kg"));
        propellant << indexed("m", "P", i) + QStringLiteral(" = ") + indexed("m", "", i) + minus +
                          indexed("m", "E", i) +
                          QStringLiteral(" = %1 − %2 = <b>%3</b>")
                              .arg(qty(r.ratios.stageMass, "kg"), qty(r.budget.emptyMass, "kg"),
                                   qty(r.budget.propellantMass, "kg"));
    }
    page.step(WorkedSolution::tr("Empty mass of each stage"), QStringLiteral("4.82, 4.93, 4.94"), empty);
    page.step(WorkedSolution::tr("Propellant mass of each stage"), QStringLiteral("4.73"), propellant);
}

/// Example 4.3's steps: the same launch mass, payload, ε and Isp as one stage (part 1, a–g), then split
/// into the scenario's stages (part 2), and the two final velocities compared.
void comparedWithOneStage(Page& page, const Solution& s)
{
    const int n = int(s.stages.size());
    const StageResult& bottom = s.stages.front();
    double emptyMass = 0.0, propellantMass = 0.0;
    for (const StageResult& r : s.stages) {
        emptyMass += r.budget.emptyMass;
        propellantMass += r.budget.propellantMass;
    }
    const model::MassRatios one = model::ratiosOf({emptyMass, propellantMass, s.vehicle.payloadMass});
    const double eps = bottom.ratios.structuralRatio, isp = bottom.isp, mPLv = s.vehicle.payloadMass;
    const double m0v = one.launchMass;
    const QString m0 = sym("m", "0"), mPL = sym("m", "PL"), mE = sym("m", "E"), mP = sym("m", "P");
    const QString hatPL = sym("m̂", "PL"), hatE = sym("m̂", "E"), hatP = sym("m̂", "P");
    const QString Isp = sym("I", "sp");
    // Without gravity the ideal velocity is the final velocity, V_f as the book writes it; with gravity but
    // no burn times the loss is unknown and the velocity is the ideal ΔV.
    const bool noGravity = s.gravity == model::GravityModel::None;
    const QString V1 = noGravity ? sym("V", "f,1") : QStringLiteral("ΔV<sub>1</sub>");
    const QString Vn = noGravity ? sym("V", "f") : QStringLiteral("ΔV");

    page.part(WorkedSolution::tr("1. The same rocket as a single stage"));
    page.step(WorkedSolution::tr("Mass ratio from the payload fraction"),
              QStringLiteral("4.75, 4.81, 4.86"),
              {hatPL + QStringLiteral(" = ") + mPL + QStringLiteral(" / ") + m0 +
                   QStringLiteral(" = %1 / %2 = %3")
                       .arg(qty(mPLv, "kg"), qty(m0v, "kg"), num(one.payloadFraction, 6)),
               QStringLiteral("λ = ") + hatPL + QStringLiteral(" / (1 − ") + hatPL +
                   QStringLiteral(") = %1").arg(num(one.payloadRatio, 6)),
               QStringLiteral("μ = (1 + λ) / (ε + λ) = 1 / [ε + (1 − ε) ") + hatPL +
                   QStringLiteral("] = 1 / [%1 + (1 − %1) · %2] = <b>%3</b>")
                       .arg(num(eps, 6), num(one.payloadFraction, 6), num(one.massRatio, 6))});
    page.step(noGravity ? WorkedSolution::tr("Final velocity in terms of ε and the payload fraction")
                        : WorkedSolution::tr("Ideal velocity in terms of ε and the payload fraction"),
              QStringLiteral("4.87"),
              {V1 + QStringLiteral(" = ") + Isp + QStringLiteral(" ln μ = ") + Isp +
               QStringLiteral(" ln {1 / [ε + (1 − ε) ") + hatPL + QStringLiteral("]} = −") + Isp +
               QStringLiteral(" ln [ε + (1 − ε) ") + hatPL + QStringLiteral("]")});
    page.step(noGravity ? WorkedSolution::tr("Final velocity of the single stage")
                        : WorkedSolution::tr("Ideal velocity of the single stage"),
              QStringLiteral("4.87"),
              {V1 + QStringLiteral(" = −%1 · ln [%2 + (1 − %2) · %3]")
                        .arg(qty(isp, "m/s"), num(eps, 6), num(one.payloadFraction, 6)),
               QStringLiteral("= <b>%1</b>").arg(qty(*s.singleStageIdealVelocity, "m/s"))});
    // The book has the launch mass from the payload and its fraction; without a payload that is 0 / 0, and
    // the masses of the stages give it (4.73), as they give it in any case here.
    const QString stagesSum = mE + QStringLiteral(" + ") + mP + QStringLiteral(" + ") + mPL +
                              QStringLiteral(" = %1 + %2 + %3 = ")
                                  .arg(qty(emptyMass, "kg"), qty(propellantMass, "kg"), qty(mPLv, "kg"));
    page.step(WorkedSolution::tr("Launch mass"),
              mPLv > 0.0 ? QStringLiteral("4.75") : QStringLiteral("4.73"),
              mPLv > 0.0 ? QStringList{m0 + QStringLiteral(" = ") + mPL + QStringLiteral(" / ") + hatPL +
                                       QStringLiteral(" = %1 / %2 = <b>%3</b>")
                                           .arg(qty(mPLv, "kg"), num(one.payloadFraction, 6), qty(m0v, "kg"))}
                         : QStringList{m0 + QStringLiteral(" = ") + stagesSum +
                                       QStringLiteral("<b>%1</b>").arg(qty(m0v, "kg"))});
    page.step(WorkedSolution::tr("Empty mass and empty fraction"), QStringLiteral("4.82, 4.75"),
              {mE + QStringLiteral(" = ε (") + m0 + minus + mPL +
                   QStringLiteral(") = %1 · (%2 − %3) = <b>%4</b>")
                       .arg(num(eps, 6), qty(m0v, "kg"), qty(mPLv, "kg"), qty(emptyMass, "kg")),
               hatE + QStringLiteral(" = ") + mE + QStringLiteral(" / ") + m0 +
                   QStringLiteral(" = %1 / %2 = <b>%3</b>")
                       .arg(qty(emptyMass, "kg"), qty(m0v, "kg"), num(one.emptyFraction, 6))});
    page.step(WorkedSolution::tr("Propellant mass and propellant fraction"), QStringLiteral("4.73, 4.75"),
              {mP + QStringLiteral(" = ") + m0 + minus + mE + minus + mPL +
                   QStringLiteral(" = %1 − %2 − %3 = <b>%4</b>")
                       .arg(qty(m0v, "kg"), qty(emptyMass, "kg"), qty(mPLv, "kg"), qty(propellantMass, "kg")),
               hatP + QStringLiteral(" = ") + mP + QStringLiteral(" / ") + m0 +
                   QStringLiteral(" = %1 / %2 = <b>%3</b>")
                       .arg(qty(propellantMass, "kg"), qty(m0v, "kg"), num(one.propellantFraction, 6))});
    const double sum = one.emptyFraction + one.propellantFraction + one.payloadFraction;
    page.step(WorkedSolution::tr("Existence equation, a check of the masses"), QStringLiteral("4.74"),
              {hatE + QStringLiteral(" + ") + hatP + QStringLiteral(" + ") + hatPL +
                   QStringLiteral(" = %1 + %2 + %3 = <b>%4</b>")
                       .arg(num(one.emptyFraction, 6), num(one.propellantFraction, 6),
                            num(one.payloadFraction, 6), num(sum, 9)),
               std::abs(sum - 1.0) <= 1e-9
                   ? WorkedSolution::tr("The masses of the rocket add up.")
                   : WorkedSolution::tr("The masses of the rocket do not add up.")});

    page.part(WorkedSolution::tr("2. The same masses in %n stages", nullptr, n));
    QString split = indexed("m", "", 1), splitNumbers = qty(s.stages[0].ratios.stageMass, "kg");
    for (int i = 2; i <= n; ++i) {
        split += QStringLiteral(" + ") + indexed("m", "", i);
        splitNumbers += QStringLiteral(" + ") + qty(s.stages[std::size_t(i - 1)].ratios.stageMass, "kg");
    }
    QStringList splitLines{
        m0 + minus + mPL +
            QStringLiteral(" = %1 − %2 = <b>%3</b>")
                .arg(qty(m0v, "kg"), qty(mPLv, "kg"), qty(one.stageMass, "kg")),
        split + QStringLiteral(" = ") + splitNumbers +
            (n == 2 ? QString() : QStringLiteral(" = <b>%1</b>").arg(qty(one.stageMass, "kg")))};
    if (n == 2)
        splitLines
            << WorkedSolution::tr("the scenario chooses %1; then %2")
                   .arg(QStringLiteral("<b>") + indexed("m", "", 2) + QStringLiteral(" = ") +
                            qty(s.stages[1].ratios.stageMass, "kg") + QStringLiteral("</b>"),
                        indexed("m", "", 1) + QStringLiteral(" = ") + qty(one.stageMass, "kg") + minus +
                            qty(s.stages[1].ratios.stageMass, "kg") +
                            QStringLiteral(" = <b>%1</b>").arg(qty(s.stages[0].ratios.stageMass, "kg")));
    page.step(WorkedSolution::tr("Split of the stage mass"), QStringLiteral("4.73"), splitLines);

    QStringList launch;
    for (int i = 1; i <= n; ++i) {
        const StageResult& r = s.stages[std::size_t(i - 1)];
        if (i == 1)
            launch << indexed("m", "0", 1) + QStringLiteral(" = ") + m0 +
                          QStringLiteral(" = <b>%1</b>").arg(qty(r.ratios.launchMass, "kg"));
        else
            launch << indexed("m", "0", i) + QStringLiteral(" = ") + indexed("m", "0", i - 1) + minus +
                          indexed("m", "", i - 1) +
                          QStringLiteral(" = %1 − %2 = <b>%3</b>")
                              .arg(qty(s.stages[std::size_t(i - 2)].ratios.launchMass, "kg"),
                                   qty(s.stages[std::size_t(i - 2)].ratios.stageMass, "kg"),
                                   qty(r.ratios.launchMass, "kg"));
    }
    page.step(WorkedSolution::tr("Launch mass of each sub-rocket"), QStringLiteral("4.73, 4.88"), launch);

    QStringList payload;
    for (int i = 1; i <= n; ++i) {
        const StageResult& r = s.stages[std::size_t(i - 1)];
        QString line = indexed("m", "PL", i) + QStringLiteral(" = ") + mPL;
        QString numbers = qty(mPLv, "kg");
        for (int k = i + 1; k <= n; ++k) {
            line += QStringLiteral(" + ") + indexed("m", "", k);
            numbers += QStringLiteral(" + ") + qty(s.stages[std::size_t(k - 1)].ratios.stageMass, "kg");
        }
        line += i < n ? QStringLiteral(" = ") + numbers : QString();
        line += QStringLiteral(" = <b>%1</b>").arg(qty(r.budget.payloadMass, "kg"));
        if (i < n)
            line += QStringLiteral(" ≡ ") + indexed("m", "0", i + 1);
        payload << line;
    }
    page.step(WorkedSolution::tr("Payload of each sub-rocket: everything above its stage"),
              QStringLiteral("4.88"), payload);

    emptyAndPropellantMasses(page, s);

    QStringList ratios;
    for (int i = 1; i <= n; ++i) {
        const StageResult& r = s.stages[std::size_t(i - 1)];
        ratios << indexed("μ", "", i) + QStringLiteral(" = ") + indexed("m", "0", i) +
                      QStringLiteral(" / (") + indexed("m", "0", i) + minus + indexed("m", "P", i) +
                      QStringLiteral(") = %1 / %2 = <b>%3</b>, ")
                          .arg(qty(r.ratios.launchMass, "kg"), qty(r.ratios.burnoutMass, "kg"),
                               num(r.ratios.massRatio, 6)) +
                      indexed("λ", "", i) + QStringLiteral(" = ") + indexed("m", "PL", i) +
                      QStringLiteral(" / ") + indexed("m", "", i) +
                      QStringLiteral(" = %1").arg(num(r.ratios.payloadRatio, 6));
    }
    ratios << WorkedSolution::tr(
        "check: μ<sub>i</sub> = (1 + λ<sub>i</sub>) / (ε<sub>i</sub> + λ<sub>i</sub>) (4.95)");
    page.step(WorkedSolution::tr("Mass ratio and payload ratio of each sub-rocket"),
              QStringLiteral("4.89–4.92"), ratios);

    page.step(noGravity ? WorkedSolution::tr("Final velocity of the %n stages together", nullptr, n)
                        : WorkedSolution::tr("Ideal velocity of the %n stages together", nullptr, n),
              QStringLiteral("4.13"), stagesVelocity(s, Vn));
    const double gain = s.idealVelocity / *s.singleStageIdealVelocity;
    page.step(
        WorkedSolution::tr("One stage against %n stages", nullptr, n), QString(),
        {Vn + QStringLiteral(" / ") + V1 +
             QStringLiteral(" = %1 / %2 = <b>%3</b>")
                 .arg(qty(s.idealVelocity, "m/s"), qty(*s.singleStageIdealVelocity, "m/s"), num(gain, 5)),
         gain >= 1.0 ? WorkedSolution::tr("The same masses in %n stages reach %1 % more.", nullptr, n)
                           .arg(formatNumber(100.0 * (gain - 1.0), 1))
                     : WorkedSolution::tr("The same masses in %n stages reach %1 % less.", nullptr, n)
                           .arg(formatNumber(100.0 * (1.0 - gain), 1))});
    optimalSplit(page, s);
}

void multiStage(Page& page, const Solution& s)
{
    const int n = int(s.stages.size());
    const double g = gravityOf(s);
    const QString g0 = sym("g", "0");
    page.heading(WorkedSolution::tr("Solution"));
    const bool timed =
        s.timed && std::all_of(s.stages.begin(), s.stages.end(), [](const StageResult& r) {
            return r.massFlow && r.burnTime && r.burnoutVelocity && r.burnoutAltitude && r.thrust;
        });
    if (!timed && s.singleStageIdealVelocity) {
        comparedWithOneStage(page, s);
        return;
    }
    if (!timed) {
        emptyAndPropellantMasses(page, s);
        subRocketMasses(page, s);
        idealVelocityAndStaging(page, s);
        return;
    }

    QStringList isp, burn;
    for (int i = 1; i <= n; ++i) {
        const StageResult& r = s.stages[std::size_t(i - 1)];
        isp << indexed("I", "sp", i) + QStringLiteral(" = ") + indexed("F", "", i) + QStringLiteral(" / ") +
                   indexed("ṁ", "P", i) +
                   QStringLiteral(" = %1 / %2 = <b>%3</b>")
                       .arg(qty(*r.thrust, "N"), qty(*r.massFlow, "kg/s"), qty(r.isp, "m/s"));
        burn << indexed("t", "f", i) + QStringLiteral(" = ") + indexed("m", "P", i) + QStringLiteral(" / ") +
                    indexed("ṁ", "P", i) +
                    QStringLiteral(" = %1 / %2 = <b>%3</b>")
                        .arg(qty(r.budget.propellantMass, "kg"), qty(*r.massFlow, "kg/s"),
                             qty(*r.burnTime, "s"));
    }
    if (s.burnoutTime)
        burn << sym("t", "f") + QStringLiteral(" = Σ ") + sym("t", "fi") +
                    QStringLiteral(" = <b>%1</b>").arg(qty(*s.burnoutTime, "s"));
    page.step(WorkedSolution::tr("Specific impulse of each stage"), QStringLiteral("4.65"), isp);
    page.step(WorkedSolution::tr("Burn time of each stage"), QStringLiteral("4.99"), burn);
    subRocketMasses(page, s);

    // V_i(t) and V_fi, stage by stage: each starts from the velocity the stage below left it with.
    for (int i = 1; i <= n; ++i) {
        const StageResult& r = s.stages[std::size_t(i - 1)];
        const double start = *r.ignitionTime;
        const double v0 = i > 1 ? *s.stages[std::size_t(i - 2)].burnoutVelocity : 0.0;
        const QString tau = i > 1 ? QStringLiteral("(t − ") + indexed("t", "f", i - 1) + QStringLiteral(")")
                                  : QStringLiteral("t");
        const QString tauNum = i > 1 ? QStringLiteral("(t − %1)").arg(qty(start, "s")) : QStringLiteral("t");
        const QString v0s = i > 1 ? indexed("V", "f", i - 1) + QStringLiteral(" + ") : QString();
        const QString v0n = i > 1 ? qty(v0, "m/s") + QStringLiteral(" + ") : QString();
        page.step(WorkedSolution::tr("Velocity during the burn of stage %1").arg(i),
                  QStringLiteral("4.96, 4.97"),
                  {indexed("V", "", i) + QStringLiteral("(t) = ") + v0s + indexed("I", "sp", i) +
                       QStringLiteral(" ln [") + indexed("m", "0", i) + QStringLiteral(" / (") +
                       indexed("m", "0", i) + minus + indexed("ṁ", "P", i) + QStringLiteral(" ") + tau +
                       QStringLiteral(")] − ") + g0 + QStringLiteral(" ") + tau,
                   QStringLiteral("= %1%2 · ln [%3 / (%3 − %4 · %5)] − %6 · %5")
                       .arg(v0n, qty(r.isp, "m/s"), qty(r.ratios.launchMass, "kg"), qty(*r.massFlow, "kg/s"),
                            tauNum, qty(g, "m/s²", 6))});
        page.step(WorkedSolution::tr("Burnout velocity of stage %1").arg(i),
                  QStringLiteral("4.96, 4.100"),
                  {indexed("V", "f", i) + QStringLiteral(" = ") + v0s + indexed("I", "sp", i) +
                       QStringLiteral(" ln ") + indexed("μ", "", i) + minus + g0 + QStringLiteral(" ") +
                       indexed("t", "f", i),
                   QStringLiteral("= %1%2 · ln %3 − %4 · %5")
                       .arg(v0n, qty(r.isp, "m/s"), num(r.ratios.massRatio, 6), qty(g, "m/s²", 6),
                            qty(*r.burnTime, "s")),
                   QStringLiteral("= <b>%1</b>").arg(qty(*r.burnoutVelocity, "m/s"))});
    }
    std::vector<std::pair<std::size_t, int>> powered;
    for (int i = 0; i < n; ++i)
        for (const auto& sample : phaseSamples(s.curves, i, 4))
            powered.push_back(sample);
    std::vector<QStringList> rows = curveRows(powered, {{&s.curves.time, 6}, {&s.curves.velocity, 7}}, true);
    page.step(WorkedSolution::tr("Velocity during the powered flight"), QString(),
              {WorkedSolution::tr("from the formulas above:")});
    page.table(
        {WorkedSolution::tr("t [s]"), WorkedSolution::tr("stage"), WorkedSolution::tr("V [m/s]")},
        rows);

    // h_i(t) and h_fi: the start altitude, the height from the start velocity, and the burn's own gain.
    for (int i = 1; i <= n; ++i) {
        const StageResult& r = s.stages[std::size_t(i - 1)];
        const double start = *r.ignitionTime;
        const QString tau = i > 1 ? QStringLiteral("(t − ") + indexed("t", "f", i - 1) + QStringLiteral(")")
                                  : QStringLiteral("t");
        const QString tauNum = i > 1 ? QStringLiteral("(t − %1)").arg(qty(start, "s")) : QStringLiteral("t");
        QString h0s, h0n, h0f, h0fn;
        if (i > 1) {
            const StageResult& below = s.stages[std::size_t(i - 2)];
            h0s = indexed("h", "f", i - 1) + QStringLiteral(" + ") + indexed("V", "f", i - 1) +
                  QStringLiteral(" ") + tau + QStringLiteral(" + ");
            h0n = qty(*below.burnoutAltitude, "m") + QStringLiteral(" + ") +
                  qty(*below.burnoutVelocity, "m/s") + QStringLiteral(" · ") + tauNum + QStringLiteral(" + ");
            h0f = indexed("h", "f", i - 1) + QStringLiteral(" + ") + indexed("V", "f", i - 1) +
                  QStringLiteral(" ") + indexed("t", "f", i) + QStringLiteral(" + ");
            h0fn = qty(*below.burnoutAltitude, "m") + QStringLiteral(" + ") +
                   qty(*below.burnoutVelocity, "m/s") + QStringLiteral(" · ") + qty(*r.burnTime, "s") +
                   QStringLiteral(" + ");
        }
        const QString m0 = indexed("m", "0", i), md = indexed("ṁ", "P", i), I = indexed("I", "sp", i);
        const QString m =
            QStringLiteral("(") + m0 + minus + md + QStringLiteral(" ") + tau + QStringLiteral(")");
        page.step(
            WorkedSolution::tr("Altitude during the burn of stage %1").arg(i), QStringLiteral("4.103"),
            {indexed("h", "", i) + QStringLiteral("(t) = ") + h0s + QStringLiteral("(") + I +
                 QStringLiteral(" / ") + md + QStringLiteral(") [") + m + QStringLiteral(" ln (") + m +
                 QStringLiteral(" / ") + m0 + QStringLiteral(") + ") + md + QStringLiteral(" ") + tau +
                 QStringLiteral("] − ½ ") + g0 + QStringLiteral(" ") + tau + QStringLiteral("<sup>2</sup>"),
             QStringLiteral("= %1(%2 / %3) [(%4 − %3 · %5) ln ((%4 − %3 · %5) / %4) + %3 · %5] − ½ · %6 · "
                            "%5<sup>2</sup>")
                 .arg(h0n, qty(r.isp, "m/s"), qty(*r.massFlow, "kg/s"), qty(r.ratios.launchMass, "kg"),
                      tauNum, qty(g, "m/s²", 6))});
        QStringList burnout{
            indexed("h", "f", i) + QStringLiteral(" = ") + h0f + QStringLiteral("(") + I +
                QStringLiteral(" / ") + md + QStringLiteral(") [") + indexed("m", "f", i) +
                QStringLiteral(" ln (") + indexed("m", "f", i) + QStringLiteral(" / ") + m0 +
                QStringLiteral(") + ") + m0 + minus + indexed("m", "f", i) + QStringLiteral("] − ½ ") + g0 +
                QStringLiteral(" ") + indexed("t", "f", i) + QStringLiteral("<sup>2</sup>"),
            QStringLiteral("= %1(%2 / %3) [%4 · ln (%4 / %5) + %5 − %4] − ½ · %6 · (%7)<sup>2</sup>")
                .arg(h0fn, qty(r.isp, "m/s"), qty(*r.massFlow, "kg/s"), qty(r.ratios.burnoutMass, "kg"),
                     qty(r.ratios.launchMass, "kg"), qty(g, "m/s²", 6), qty(*r.burnTime, "s")),
            QStringLiteral("= <b>%1</b>").arg(qty(*r.burnoutAltitude, "m"))};
        if (i > 1)
            burnout << WorkedSolution::tr(
                           "The term %1 is the height the stage gains from the velocity it starts with.")
                           .arg(indexed("V", "f", i - 1) + QStringLiteral(" ") + indexed("t", "f", i));
        page.step(WorkedSolution::tr("Burnout altitude of stage %1").arg(i), QStringLiteral("4.103"),
                  burnout);
    }
    rows = curveRows(powered, {{&s.curves.time, 6}, {&s.curves.altitude, 7}}, true);
    page.step(WorkedSolution::tr("Altitude during the powered flight"), QString(),
              {WorkedSolution::tr("from the formulas above:")});
    page.table(
        {WorkedSolution::tr("t [s]"), WorkedSolution::tr("stage"), WorkedSolution::tr("h [m]")},
        rows);

    if (g > 0.0 && s.apogeeAltitude && s.apogeeTime && s.burnoutVelocity && s.burnoutAltitude &&
        s.burnoutTime) {
        const QString Vf = sym("V", "f"), hf = sym("h", "f"), tf = sym("t", "f");
        QStringList lines{QStringLiteral("V(t) = ") + Vf + minus + g0 + QStringLiteral(" (t − ") + tf +
                              QStringLiteral("), h(t) = ") + hf + QStringLiteral(" + ") + Vf +
                              QStringLiteral(" (t − ") + tf + QStringLiteral(") − ½ ") + g0 +
                              QStringLiteral(" (t − ") + tf + QStringLiteral(")<sup>2</sup>"),
                          sym("t", "max") + QStringLiteral(" = ") + tf + QStringLiteral(" + ") + Vf +
                              QStringLiteral(" / ") + g0 +
                              QStringLiteral(" = %1 + %2 / %3 = <b>%4</b>")
                                  .arg(qty(*s.burnoutTime, "s"), qty(*s.burnoutVelocity, "m/s"),
                                       qty(g, "m/s²", 6), qty(*s.apogeeTime, "s")),
                          sym("h", "max") + QStringLiteral(" = ") + Vf +
                              QStringLiteral("<sup>2</sup> / (2 ") + g0 + QStringLiteral(") + ") + hf +
                              QStringLiteral(" = (%1)<sup>2</sup> / (2 · %2) + %3 = <b>%4</b>")
                                  .arg(qty(*s.burnoutVelocity, "m/s"), qty(g, "m/s²", 6),
                                       qty(*s.burnoutAltitude, "m"), qty(*s.apogeeAltitude, "m"))};
        if (s.gravity == model::GravityModel::Constant && *s.apogeeAltitude > 0.05 * model::earthMeanRadius)
            lines << WorkedSolution::tr(
                "At this height gravity is well below g<sub>0</sub>; inverse-square gravity gives a more "
                "realistic apogee.");
        page.step(WorkedSolution::tr("Coasting to the apogee"), QStringLiteral("4.105, 4.106, 4.110"),
                  lines);
    }
    idealVelocityAndStaging(page, s);
}

// ---------------------------------------------------------------------------------------------------------
// The book's printed values.

QString printedInLocale(const std::string& printed)
{
    const QString text = QString::fromStdString(printed);
    bool ok = false;
    const double value = QLocale::c().toDouble(text, &ok);
    if (!ok)
        return text.toHtmlEscaped();
    const int dot = int(text.indexOf(QLatin1Char('.')));
    return formatNumber(value, dot < 0 ? 0 : int(text.size()) - dot - 1);
}

int decimalsOf(const std::string& printed)
{
    const auto dot = printed.find('.');
    return dot == std::string::npos ? 0 : int(printed.size() - dot - 1);
}

void textbookCheck(Page& page, const std::string& id, const Solution& s)
{
    const model::TextbookCheck check = model::checkTextbook(id, s);
    if (check.printed.empty() && check.completed.empty())
        return;
    page.heading(WorkedSolution::tr("Textbook check"));
    page.paragraph(WorkedSolution::tr(
        "Every value the book prints, against the value computed here. A printed value agrees when "
        "it is within one unit of its last digit."));
    page.raw(QStringLiteral(
        "<table border=\"1\" cellspacing=\"0\" cellpadding=\"4\" style=\"border-color:#999999;\">"
        "\n<tr>"));
    const QString headers[] = {WorkedSolution::tr("step"),    WorkedSolution::tr("quantity"),
                               WorkedSolution::tr("symbol"),  WorkedSolution::tr("equation"),
                               WorkedSolution::tr("printed"), WorkedSolution::tr("computed"),
                               WorkedSolution::tr("agrees")};
    for (const QString& h : headers)
        page.raw(QStringLiteral("<th bgcolor=\"#eeeeee\" style=\"white-space:nowrap;\">%1</th>").arg(h));
    page.raw(QStringLiteral("</tr>\n"));
    for (const model::PrintedValue& p : check.printed) {
        const bool erratum = p.erratum != model::Erratum::None;
        const QString bg = erratum    ? QStringLiteral(" bgcolor=\"#fff3cd\"")
                           : p.agrees ? QString()
                                      : QStringLiteral(" bgcolor=\"#fdecea\"");
        const QString unit =
            p.unit.empty() ? QString() : QStringLiteral("&nbsp;") + QString::fromStdString(p.unit);
        page.raw(
            QStringLiteral("<tr%1><td style=\"white-space:nowrap;\">%2)</td><td>%3</td><td>%4</td>"
                           "<td style=\"white-space:nowrap;\">%5</td>"
                           "<td align=\"right\" style=\"white-space:nowrap;\">%6</td>"
                           "<td align=\"right\" style=\"white-space:nowrap;\">%7</td>"
                           "<td style=\"white-space:nowrap;\">%8</td></tr>\n")
                .arg(bg, QString::fromStdString(p.step).toHtmlEscaped(),
                     Report::quantityName(p.quantity).toHtmlEscaped(), symbolHtml(p.symbol),
                     p.equation.empty()
                         ? QString()
                         : QStringLiteral("(%1)").arg(QString::fromStdString(p.equation)).toHtmlEscaped(),
                     printedInLocale(p.printed) + unit,
                     formatNumber(p.computed, decimalsOf(p.printed) + 3) + unit,
                     p.agrees ? WorkedSolution::tr("✓ yes") : WorkedSolution::tr("✗ no")));
        if (erratum)
            page.raw(QStringLiteral("<tr%1><td colspan=\"7\">%2</td></tr>\n")
                         .arg(bg, Report::erratumText(p.erratum).toHtmlEscaped()));
    }
    for (const model::MiscitedEquation& m : check.miscited)
        page.raw(QStringLiteral("<tr bgcolor=\"#fff3cd\"><td colspan=\"7\">%1</td></tr>\n")
                     .arg(Report::miscitedText(m).toHtmlEscaped()));
    page.raw(QStringLiteral("</table>\n"));
    if (check.completed.empty())
        return;
    page.heading(WorkedSolution::tr("Not printed in the book, computed here"), 4);
    std::vector<QStringList> rows;
    for (const model::CompletedValue& c : check.completed) {
        const QString unit =
            c.unit.empty() ? QString() : QStringLiteral("&nbsp;") + QString::fromStdString(c.unit);
        rows.push_back(
            {Report::quantityName(c.quantity).toHtmlEscaped(), symbolHtml(c.symbol),
             c.equation.empty() ? QString() : QStringLiteral("(%1)").arg(QString::fromStdString(c.equation)),
             num(c.computed, 8) + unit});
    }
    page.table({WorkedSolution::tr("quantity"), WorkedSolution::tr("symbol"),
                WorkedSolution::tr("equation"), WorkedSolution::tr("computed")},
               rows, 3);
}

/// The solution as the book's closed form has it: its headline numbers are the numerical flight's where
/// that is the primary model (drag, a gravity turn, ...), and the steps put them into the formulas of a
/// vertical flight without air.
Solution closedFormOf(const Solution& s)
{
    Solution c = s;
    if (s.primaryModel == model::FlightModel::Numerical && s.closedForm) {
        c.burnoutTime = s.closedForm->burnoutTime;
        c.burnoutVelocity = s.closedForm->burnoutVelocity;
        c.burnoutAltitude = s.closedForm->burnoutAltitude;
        c.apogeeAltitude = s.closedForm->apogeeAltitude;
        c.apogeeTime = s.closedForm->apogeeTime;
        c.losses = s.closedForm->losses;
    }
    return c;
}

/// Where the numerical flight is the primary model: what it takes into account and gives, beside the steps.
void numericalNote(Page& page, const Solution& s)
{
    if (s.primaryModel != model::FlightModel::Numerical || !s.numerical)
        return;
    QStringList gives;
    if (s.burnoutVelocity)
        gives << sym("V", "f") + QStringLiteral(" = ") + qty(*s.burnoutVelocity, "m/s");
    if (s.burnoutAltitude)
        gives << sym("h", "f") + QStringLiteral(" = ") + qty(*s.burnoutAltitude, "m");
    if (s.apogeeAltitude && s.apogeeTime)
        gives << WorkedSolution::tr("%1 at %2")
                     .arg(sym("h", "max") + QStringLiteral(" = ") + qty(*s.apogeeAltitude, "m"),
                          sym("t", "max") + QStringLiteral(" = ") + qty(*s.apogeeTime, "s"));
    page.paragraph(
        WorkedSolution::tr(
            "The steps below are the book's closed form: a vertical flight in constant gravity "
            "g<sub>0</sub>, "
            "without air. This scenario has more (%1), which only the numerical trajectory (4.55, 4.56) "
            "takes "
            "into account; it gives %2. The report, the status bar and the charts of the flight show those.")
            .arg(Report::numericalReasons(s.features).join(QStringLiteral(", ")).toHtmlEscaped(),
                 gives.join(QStringLiteral(", "))));
}

void solutionBody(Page& page, const Solution& solved, const std::optional<std::string>& exampleId)
{
    const Solution s = closedFormOf(solved);
    givenData(page, s);
    numericalNote(page, solved);
    if (s.stages.size() == 1)
        singleStage(page, s);
    else
        multiStage(page, s);
    if (exampleId)
        textbookCheck(page, *exampleId, solved);
}

} // namespace

QString WorkedSolution::html(const WorkedSolutionInput& in)
{
    Page page;
    const QString title = in.exampleId         ? Report::exampleTitle(*in.exampleId)
                          : in.title.isEmpty() ? tr("Worked solution")
                                               : Report::scenarioTitle(in.title.toStdString());
    page.heading(title.toHtmlEscaped(), 2);
    const Solution* shown = &in.solution;
    if (!in.solution.ok()) {
        shown = in.lastValid && in.lastValid->ok() ? in.lastValid : nullptr;
        QString banner =
            QStringLiteral("<table width=\"100%\" cellpadding=\"8\" bgcolor=\"#fdecea\" "
                           "style=\"border-color:#c62828;\" border=\"1\" cellspacing=\"0\"><tr><td>");
        banner += QStringLiteral("<b>%1</b> ").arg(tr("Stale."));
        banner += shown ? tr("The input has errors; below is the solution of the last valid input.")
                        : tr("The input has errors; there is nothing to solve yet.");
        banner += QStringLiteral("<ul>");
        for (const model::Issue& issue : in.solution.errors)
            banner += QStringLiteral("<li>%1</li>").arg(Messages::describe(issue).toHtmlEscaped());
        banner += QStringLiteral("</ul></td></tr></table>\n");
        page.raw(banner);
    }
    if (shown) {
        solutionBody(page, *shown, shown == &in.solution ? in.exampleId : std::nullopt);
        if (!shown->warnings.empty()) {
            QString list = QStringLiteral("<ul>");
            for (const model::Issue& issue : shown->warnings)
                list += QStringLiteral("<li>%1</li>").arg(Messages::describe(issue).toHtmlEscaped());
            page.heading(tr("Warnings"), 4);
            page.raw(list + QStringLiteral("</ul>\n"));
        }
    }
    return QStringLiteral(
               "<html><head><meta charset=\"utf-8\"/><title>%1</title></head><body>\n%2</body></html>\n")
        .arg(title.toHtmlEscaped(), page.html());
}

bool WorkedSolution::writeHtml(const QString& html, const QString& path, QString* error)
{
    QTextDocument document;
    document.setHtml(html);
    return AtomicFile::write(path, document.toHtml().toUtf8(), error);
}

std::unique_ptr<QTextDocument> WorkedSolution::printedPage(const QString& html)
{
    auto document = std::make_unique<QTextDocument>();
    document->setDefaultFont(unshaped(document->defaultFont()));
    document->setHtml(html);
    return document;
}

bool WorkedSolution::writePdf(const QString& html, const QString& path, QString* error)
{
    // Drawn into memory first and saved like every other file: an export that fails leaves the old PDF as
    // it was (QPrinter wrote straight into the file, which had to be opened, and so emptied, beforehand).
    QByteArray bytes;
    {
        QBuffer buffer(&bytes);
        buffer.open(QIODevice::WriteOnly);
        QPdfWriter pdf(&buffer);
        pdf.setResolution(1200);
        pdf.setPageSize(QPageSize(QPageSize::A4));
        pdf.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
        pdf.setCreator(QStringLiteral("Ascent"));
        const std::unique_ptr<QTextDocument> document = printedPage(html);
        pdf.setTitle(document->metaInformation(QTextDocument::DocumentTitle)); // a PDF viewer's window title
        document->print(&pdf);
    }
    if (bytes.isEmpty()) {
        if (error)
            *error = tr("Cannot write %1 as PDF.").arg(QDir::toNativeSeparators(path));
        return false;
    }
    return AtomicFile::write(path, bytes, error);
}

} // namespace ascent::ui
