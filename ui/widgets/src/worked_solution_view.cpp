#include <ascent/widgets/worked_solution_view.hpp>

#include <ascent/document/report.hpp>
#include <ascent/document/scenario_document.hpp>
#include <ascent/document/unshaped_font.hpp>

#include <QEvent>
#include <QScrollBar>

namespace ascent::ui {

using model::Solution;

WorkedSolutionView::WorkedSolutionView(ScenarioDocument* document, QWidget* parent)
    : QTextBrowser(parent)
    , m_document(document)
{
    setOpenLinks(false);
    setAccessibleName(WorkedSolution::tr("Worked solution"));
    QTextBrowser::document()->setDefaultFont(unshaped(font()));
    if (m_document)
        connect(m_document, &ScenarioDocument::solutionChanged, this, &WorkedSolutionView::rerender);
    rerender();
}

WorkedSolutionView::~WorkedSolutionView() = default;

void WorkedSolutionView::setInput(const WorkedSolutionInput& input)
{
    m_solution = input.solution;
    m_lastValid = input.lastValid ? std::optional<Solution>(*input.lastValid) : std::nullopt;
    m_exampleId = input.exampleId;
    m_title = input.title;
    render();
}

void WorkedSolutionView::rerender()
{
    if (m_document) {
        m_solution = m_document->solution();
        m_lastValid = m_document->hasValidSolution()
                          ? std::optional<Solution>(m_document->lastValidSolution())
                          : std::nullopt;
        m_exampleId = m_document->exampleId();
        m_title = Report::scenarioTitle(m_document->scenario());
    }
    render();
}

void WorkedSolutionView::render()
{
    m_stale = !m_solution.ok();
    if (parentWidget() && !isVisible()) {
        // A hidden tab (or a window not shown yet): laying out the page costs more than everything else of a
        // keystroke together (callgrind, ascent-bench live_edit), so it waits until the tab is shown.
        m_pending = true;
        return;
    }
    m_pending = false;
    const WorkedSolutionInput input{m_solution, m_lastValid ? &*m_lastValid : nullptr, m_exampleId, m_title};
    // Re-rendering while a person types must not throw them back to the top of the page.
    const int position = verticalScrollBar()->value();
    setHtml(WorkedSolution::html(input));
    verticalScrollBar()->setValue(position);
}

QString WorkedSolutionView::currentHtml() const
{
    return WorkedSolution::html({m_solution, m_lastValid ? &*m_lastValid : nullptr, m_exampleId, m_title});
}

bool WorkedSolutionView::exportHtml(const QString& path, QString* error) const
{
    return WorkedSolution::writeHtml(currentHtml(), path, error);
}

bool WorkedSolutionView::exportPdf(const QString& path, QString* error) const
{
    return WorkedSolution::writePdf(currentHtml(), path, error);
}

void WorkedSolutionView::showEvent(QShowEvent* event)
{
    QTextBrowser::showEvent(event);
    if (m_pending)
        render();
}

void WorkedSolutionView::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange) {
        setAccessibleName(WorkedSolution::tr("Worked solution"));
        rerender();
    }
    QTextBrowser::changeEvent(event);
    if (event->type() == QEvent::FontChange) // QTextEdit has just given the page the widget's font
        document()->setDefaultFont(unshaped(font()));
}

} // namespace ascent::ui
