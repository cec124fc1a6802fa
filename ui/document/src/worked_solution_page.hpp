#pragma once
// The worked solution's page and the pieces its steps share: numbers and symbols as rich text, the page
// with its lettered steps and tables, samples of the curves. Private to worked_solution*.cpp.
#include <ascent/document/worked_solution.hpp>

#include <ascent/model/solution.hpp>

#include <QString>
#include <QStringList>

#include <string>
#include <utility>
#include <vector>

namespace ascent::ui::worked {

using model::Solution;
using model::StageResult;

/// A number with `significant` digits in the current language, without trailing zeros after the separator.
QString num(double x, int significant = 7);
/// A quantity: number and SI unit, kept on one line.
QString qty(double x, const char* unit, int significant = 7);
/// A symbol with a subscript, e.g. sym("m", "PL1") → m<sub>PL1</sub>.
QString sym(const char* base, const QString& subscript);
QString sym(const char* base, const char* subscript);
/// The book's ASCII symbols ("m_PL1", "V_f / V_f,1", "m̂_E") as rich text: what follows '_' up to a space is
/// the subscript.
QString symbolHtml(const std::string& symbol);
/// A symbol of stage `stage`: base, subscript prefix and the stage's number (m_PL2, μ_1).
QString indexed(const char* base, const char* prefix, int stage);
inline const QString minus = QStringLiteral(" − ");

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
std::vector<std::size_t> samplesOf(const model::FlightCurves& c, int phase, int count);
/// Samples of curves as a table's rows, each column with the same decimals so that its numbers line up at
/// the decimal separator: as many as its largest number needs for `significant` digits. A stage column
/// (the phase's number) goes second where `stageColumn` is set.
std::vector<QStringList> curveRows(const std::vector<std::pair<std::size_t, int>>& samples,
                                   const std::vector<std::pair<const std::vector<double>*, int>>& columns,
                                   bool stageColumn = false);
/// The samples of one phase, each with that phase.
std::vector<std::pair<std::size_t, int>> phaseSamples(const model::FlightCurves& c, int phase, int count);
/// The gravity the closed form uses: g0, or none.
double gravityOf(const Solution& s);

/// The steps, part by part: the given data; one stage (Example 4.1's a–k); several stages
/// (Examples 4.2, 4.3).
void givenData(Page& page, const Solution& s);
void singleStage(Page& page, const Solution& s);
void multiStage(Page& page, const Solution& s);

} // namespace ascent::ui::worked
