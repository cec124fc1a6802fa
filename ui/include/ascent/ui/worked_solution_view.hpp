#pragma once
// The worked solution: the scenario solved step by step as the book does it — each step with its equation
// (rich text, the book's number), the numbers substituted with units, and the result — and for the book's
// examples a check of every printed value. All numbers come from the Solution; nothing is computed here.
#include <ascent/model/solution.hpp>

#include <QString>
#include <QTextBrowser>

#include <memory>
#include <optional>
#include <string>

namespace ascent::ui {

class ScenarioDocument;

/// What the page shows.
struct WorkedSolutionInput {
    const model::Solution& solution;
    /// Shown, under a "stale" banner with the errors, while `solution` has errors.
    const model::Solution* lastValid = nullptr;
    std::optional<std::string> exampleId; ///< adds the textbook check
    QString title;                        ///< the scenario's title, where it is not an example
};

class WorkedSolutionView : public QTextBrowser {
    Q_OBJECT
public:
    /// Follows the document: re-renders on every solutionChanged. Without a document, call setInput().
    explicit WorkedSolutionView(ScenarioDocument* document = nullptr, QWidget* parent = nullptr);
    ~WorkedSolutionView() override;

    /// The page as HTML, in the current language and number format; the headless export uses it too.
    static QString html(const WorkedSolutionInput& input);

    /// Shows the input (copied) until the next change of the document.
    void setInput(const WorkedSolutionInput& input);
    /// Whether the page shows the last valid solution because the current one has errors.
    bool isStale() const { return m_stale; }

    /// Writes the page (toHtml(), UTF-8) atomically; a translated reason on failure.
    bool exportHtml(const QString& path, QString* error = nullptr) const;
    /// Prints the page to a PDF file; a translated reason on failure.
    bool exportPdf(const QString& path, QString* error = nullptr) const;
    /// The same for a page not on screen (headless).
    static bool writeHtml(const QString& html, const QString& path, QString* error = nullptr);
    static bool writePdf(const QString& html, const QString& path, QString* error = nullptr);
    /// The page as the document a PDF is printed from: laid out without shaping, as on screen
    /// (unshaped_font.hpp: the hats of m̂).
    static std::unique_ptr<QTextDocument> printedPage(const QString& html);

public Q_SLOTS:
    /// Renders again from the document (or the last input): after a change of language or number format.
    void rerender();

protected:
    void changeEvent(QEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void render();
    /// The page of the current input, rendered afresh (the widget's own may wait for the tab to show).
    QString currentHtml() const;

    ScenarioDocument* m_document = nullptr;
    model::Solution m_solution;
    std::optional<model::Solution> m_lastValid;
    std::optional<std::string> m_exampleId;
    QString m_title;
    bool m_stale = false;
    bool m_pending = false; ///< a render waits for the widget to be shown
};

} // namespace ascent::ui
