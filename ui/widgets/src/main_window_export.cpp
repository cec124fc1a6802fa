// MainWindow: what leaves the window: export, copy, and the presentation on a projector.
#include <ascent/widgets/main_window.hpp>

#include <ascent/charts/sweep_chart.hpp>
#include <ascent/widgets/compare_view.hpp>
#include <ascent/widgets/sweep_view.hpp>

#include <ascent/charts/chart_export.hpp>
#include <ascent/charts/payload_ratio_map_chart.hpp>
#include <ascent/charts/solution_chart.hpp>
#include <ascent/document/atomic_file.hpp>
#include <ascent/document/flight_data.hpp>
#include <ascent/document/language.hpp>
#include <ascent/document/messages.hpp>
#include <ascent/document/quick_reference.hpp>
#include <ascent/document/report.hpp>
#include <ascent/document/scenario_document.hpp>
#include <ascent/document/scenario_file.hpp>
#include <ascent/widgets/payload_ratio_family_dialog.hpp>
#include <ascent/widgets/scenario_editor.hpp>
#include <ascent/widgets/worked_solution_view.hpp>

#include <ascent/model/textbook.hpp>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGuiApplication>
#include <QImage>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QScreen>
#include <QSettings>
#include <QSpinBox>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTextBrowser>
#include <QTextDocumentFragment>
#include <QUndoStack>
#include <QVBoxLayout>

namespace ascent::ui {

void MainWindow::updateExportText()
{
    // Named for what they act on: the worked solution on its tab, else the chart.
    const bool worked = m_tabs->currentWidget() == m_worked;
    const bool compare =
        m_tabs->currentWidget() == m_compareTabs && m_compareTabs->currentWidget() == m_compare;
    action("exportChart")
        ->setText(worked    ? tr("&Export Worked Solution…")
                  : compare ? tr("&Export Comparison…")
                            : tr("&Export Chart…"));
    action("copy")->setText(worked    ? tr("&Copy Worked Solution")
                            : compare ? tr("&Copy Comparison")
                                      : tr("&Copy Chart"));
}

void MainWindow::setPresentation(bool on)
{
    action("presentation")->setChecked(on);
    if (on) {
        m_editorBeforePresentation = m_editor->isVisible();
        m_wasMaximized = isMaximized();
        m_editor->setVisible(false);
        showFullScreen();
    } else {
        m_editor->setVisible(m_editorBeforePresentation);
        if (m_wasMaximized)
            showMaximized();
        else
            showNormal();
    }
    action("showEditor")->setChecked(m_editor->isVisible());
}

void MainWindow::keyPressEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_Escape && action("presentation")->isChecked()) {
        setPresentation(false);
        return;
    }
    QMainWindow::keyPressEvent(event);
}

void MainWindow::copyShown()
{
    auto* data = new QMimeData;
    if (SolutionChart* chart = currentChart()) {
        data->setImageData(chart->grab().toImage());
        data->setText(chartTsv(*chart));
    } else if (m_tabs->currentWidget() == m_worked) {
        if (m_worked->textCursor().hasSelection()) { // the part chosen
            data->setHtml(m_worked->textCursor().selection().toHtml());
            data->setText(m_worked->textCursor().selectedText());
        } else {
            data->setHtml(m_worked->toHtml());
            data->setText(m_worked->toPlainText());
        }
    } else if (m_tabs->currentWidget() == m_compareTabs && m_compareTabs->currentWidget() == m_compare) {
        data->setText(toTsv(m_compare->data()));
    } else if (m_tabs->currentWidget() == m_compareTabs) { // the sweep: its chart and its table
        data->setImageData(m_sweep->chart()->grab().toImage());
        data->setText(chartTsv(*m_sweep->chart()));
    } else {
        delete data;
        return;
    }
    QGuiApplication::clipboard()->setMimeData(data);
    statusBar()->showMessage(tr("Copied to the clipboard"), 4000);
}

namespace {
/// Asks for the export size; false when cancelled.
bool askSize(QWidget* parent, QSize& size)
{
    QDialog dialog(parent);
    dialog.setWindowTitle(MainWindow::tr("Export Size"));
    auto* form = new QFormLayout(&dialog);
    auto* width = new QSpinBox;
    auto* height = new QSpinBox;
    for (QSpinBox* s : {width, height}) {
        s->setRange(16, 10000);
        s->setSuffix(MainWindow::tr(" px"));
    }
    width->setValue(size.width());
    height->setValue(size.height());
    width->setAccessibleName(MainWindow::tr("Width in pixels"));
    height->setAccessibleName(MainWindow::tr("Height in pixels"));
    form->addRow(MainWindow::tr("&Width:"), width);
    form->addRow(MainWindow::tr("&Height:"), height);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    form->addRow(buttons);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted)
        return false;
    size = QSize(width->value(), height->value());
    return true;
}
} // namespace

void MainWindow::exportChart()
{
    SolutionChart* chart = currentChart();
    if (m_tabs->currentWidget() == m_compareTabs && m_compareTabs->currentWidget() == m_compare) {
        m_compare->exportCsvAsked();
        return;
    }
    if (m_tabs->currentWidget() == m_compareTabs)
        chart = m_sweep->chart(); // exported as it is: it draws the sweep, not one solution
    if (!chart) {
        // The worked solution tab exports as HTML or PDF.
        const QString path = QFileDialog::getSaveFileName(this, tr("Export Worked Solution"), QString(),
                                                          tr("PDF (*.pdf);;HTML (*.html)"));
        if (path.isEmpty())
            return;
        QString error;
        const bool ok = path.endsWith(QStringLiteral(".html"), Qt::CaseInsensitive)
                            ? m_worked->exportHtml(path, &error)
                            : m_worked->exportPdf(path, &error);
        if (!ok)
            QMessageBox::warning(this, tr("Export failed"), error);
        return;
    }
    // Two CSV files: the same bytes in every language for scripts, and one for a spreadsheet in the
    // window's language (Czech: ';' between fields and decimal commas).
    const QString spreadsheet = tr("CSV for a spreadsheet, numbers as this language writes them (*.csv)");
    QString selected;
    QString path = QFileDialog::getSaveFileName(
        this, tr("Export Chart"), chartFileName(chart->kind()) + ".png",
        tr("PNG image (*.png);;SVG drawing (*.svg);;CSV data for scripts (*.csv)") + QStringLiteral(";;") +
            spreadsheet,
        &selected);
    if (path.isEmpty())
        return;
    ExportOptions options;
    if (QFileInfo(path).suffix().isEmpty()) // the type chosen in the dialog, where the name has none
        path += selected.contains(QStringLiteral("*.svg"))   ? QStringLiteral(".svg")
                : selected.contains(QStringLiteral("*.csv")) ? QStringLiteral(".csv")
                                                             : QStringLiteral(".png");
    options.format = QFileInfo(path).suffix().toLower();
    if (options.format != u"png" && options.format != u"svg" && options.format != u"csv")
        options.format = QStringLiteral("png");
    if (options.format == u"csv" && selected == spreadsheet)
        options.format = QStringLiteral("csv-local");
    QSettings settings;
    options.size = settings.value(QStringLiteral("export/size"), QSize(1200, 800)).toSize();
    if (!options.format.startsWith(u"csv") && !askSize(this, options.size))
        return;
    settings.setValue(QStringLiteral("export/size"), options.size);
    if (chart->kind() == ChartKind::Sweep) {
        QString error;
        if (!ui::exportChart(*chart, path, options, &error))
            QMessageBox::warning(this, tr("Export failed"), error);
        else
            statusBar()->showMessage(tr("Exported %1").arg(QFileInfo(path).fileName()), 5000);
        return;
    }
    // Export from a fresh chart so that the window's zoom and size do not change the file.
    auto copy = makeChart(chart->kind());
    copy->copyViewSettings(*chart);
    copy->setOverlays(m_overlays); // the pinned runs shown
    copy->setSolution(m_document->hasValidSolution() ? m_document->sharedLastValidSolution()
                                                     : m_document->sharedSolution());
    QString error;
    if (!ui::exportChart(*copy, path, options, &error))
        QMessageBox::warning(this, tr("Export failed"), error);
    else
        statusBar()->showMessage(tr("Exported %1").arg(QFileInfo(path).fileName()), 5000);
}

void MainWindow::exportFlightData()
{
    QString selected;
    QString path =
        QFileDialog::getSaveFileName(this, tr("Export Flight Data"), QStringLiteral("flight-data.csv"),
                                     tr("CSV data for scripts (*.csv);;JSON data (*.json)"), &selected);
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty()) // the type chosen in the dialog, where the name has none
        path +=
            selected.contains(QStringLiteral("*.json")) ? QStringLiteral(".json") : QStringLiteral(".csv");
    QString error;
    if (!exportFlightData(path, &error))
        QMessageBox::warning(this, tr("Export failed"), error);
    else
        statusBar()->showMessage(tr("Exported %1").arg(QFileInfo(path).fileName()), 5000);
}

bool MainWindow::exportFlightData(const QString& path, QString* error)
{
    if (!m_document->solution().ok()) {
        if (error)
            *error = tr("The input has an error; correct it first.");
        return false;
    }
    const ReportInput input{m_document->scenario(), m_document->solution(), m_document->exampleId(),
                            m_document->readWarnings()};
    const bool json = QFileInfo(path).suffix().compare(u"json", Qt::CaseInsensitive) == 0;
    return AtomicFile::write(path, json ? FlightData::json(input) : FlightData::csv(input.solution), error);
}

void MainWindow::exportAll()
{
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export All into Folder"));
    if (dir.isEmpty())
        return;
    if (!m_document->solution().ok()) {
        QMessageBox::warning(this, tr("Export failed"), tr("The input has an error; correct it first."));
        return;
    }
    ExportOptions options;
    options.size = QSettings().value(QStringLiteral("export/size"), QSize(1200, 800)).toSize();
    const ReportInput input{m_document->scenario(), m_document->solution(), m_document->exampleId(),
                            m_document->readWarnings()};
    QString error;
    if (!ui::exportAll(input, dir, options, &error, {m_charts.begin(), m_charts.end()}, m_overlays) ||
        !m_worked->exportHtml(dir + "/worked-solution.html", &error) ||
        !m_worked->exportPdf(dir + "/worked-solution.pdf", &error))
        QMessageBox::warning(this, tr("Export failed"), error);
    else
        statusBar()->showMessage(tr("Exported every chart and the report into %1").arg(dir), 5000);
}

} // namespace ascent::ui
