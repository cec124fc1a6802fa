#pragma once
// The worked solution: the scenario solved step by step as the book does it — each step with its equation
// (rich text, the book's number), the numbers substituted with units, and the result — and for the book's
// examples a check of every printed value. All numbers come from the Solution; nothing is computed here.
#include <ascent/model/solution.hpp>

#include <QCoreApplication>
#include <QString>
#include <QTextDocument>

#include <memory>
#include <optional>
#include <string>

namespace ascent::ui {

/// What the page shows.
struct WorkedSolutionInput {
    const model::Solution& solution;
    /// Shown, under a "stale" banner with the errors, while `solution` has errors.
    const model::Solution* lastValid = nullptr;
    std::optional<std::string> exampleId; ///< adds the textbook check
    QString title;                        ///< the scenario's title, where it is not an example
};

class WorkedSolution {
    Q_DECLARE_TR_FUNCTIONS(WorkedSolution)
public:
    /// The page as HTML, in the current language and number format.
    static QString html(const WorkedSolutionInput& input);
    /// Writes the page as HTML (QTextDocument::toHtml(), UTF-8) atomically; a translated reason on failure.
    static bool writeHtml(const QString& html, const QString& path, QString* error = nullptr);
    /// Prints the page to a PDF file (A4), atomically; a translated reason on failure.
    static bool writePdf(const QString& html, const QString& path, QString* error = nullptr);
    /// The page as the document a PDF is printed from: laid out without shaping, as on screen
    /// (unshaped_font.hpp: the hats of m̂).
    static std::unique_ptr<QTextDocument> printedPage(const QString& html);
};

} // namespace ascent::ui
