#pragma once
// The worked solution in the window: the page of WorkedSolution (ascent/document/worked_solution.hpp) for the
// document's solution, rendered again on every change while its tab is shown.
#include <ascent/document/worked_solution.hpp>

#include <QString>
#include <QTextBrowser>

#include <memory>
#include <optional>
#include <string>

namespace ascent::ui {

class ScenarioDocument;

class WorkedSolutionView : public QTextBrowser {
    Q_OBJECT
public:
    /// Follows the document: re-renders on every solutionChanged. Without a document, call setInput().
    explicit WorkedSolutionView(ScenarioDocument* document = nullptr, QWidget* parent = nullptr);
    ~WorkedSolutionView() override;

    /// Shows the input (copied) until the next change of the document.
    void setInput(const WorkedSolutionInput& input);
    /// Whether the page shows the last valid solution because the current one has errors.
    bool isStale() const { return m_stale; }

    /// Writes the page (toHtml(), UTF-8) atomically; a translated reason on failure.
    bool exportHtml(const QString& path, QString* error = nullptr) const;
    /// Prints the page to a PDF file; a translated reason on failure.
    bool exportPdf(const QString& path, QString* error = nullptr) const;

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
