// MainWindow: the document's files and examples: title, open, save, recent files, settings.
#include <ascent/widgets/main_window.hpp>

#include <ascent/charts/chart_export.hpp>
#include <ascent/charts/payload_ratio_map_chart.hpp>
#include <ascent/charts/solution_chart.hpp>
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
#include <QPushButton>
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

namespace {
constexpr int maxRecentFiles = 8;
} // namespace

void MainWindow::updateTitle()
{
    // The document's name; Qt adds the application's ("— Ascent") and shows [*] while it is modified.
    QString name;
    if (!m_document->filePath().isEmpty())
        name = QFileInfo(m_document->filePath()).fileName();
    else if (m_opened == Opened::BookExample)
        name = Report::exampleTitle(m_openedExample.toStdString());
    else if (m_opened == Opened::ShippedExample)
        name = Report::scenarioTitle(m_document->scenario());
    else
        name = tr("Untitled");
    setWindowTitle(name + QStringLiteral("[*]"));
    setWindowModified(m_document->isDirty());
}

QStringList MainWindow::shippedExamples()
{
    QStringList paths;
    const QDir folder(QStringLiteral(":/examples"));
    for (const QString& name : folder.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
        if (!name.startsWith(u"example-4.")) // the book's own, in the menu above them
            paths << folder.filePath(name);
    return paths;
}

bool MainWindow::openShippedExample(const QString& path)
{
    if (!maybeSave())
        return false;
    QString error;
    if (!m_document->openCopy(path, &error)) {
        QMessageBox::warning(this, tr("Cannot open the scenario"), error);
        return false;
    }
    m_opened = Opened::ShippedExample;
    updateTitle();
    showAnApplicableChart();
    return true;
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList files = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    for (const QString& f : files) {
        QAction* a = m_recentMenu->addAction(QFileInfo(f).fileName());
        a->setToolTip(f);
        connect(a, &QAction::triggered, this, [this, f] {
            if (maybeSave())
                openFile(f);
        });
    }
    m_recentMenu->setEnabled(!files.isEmpty());
}

void MainWindow::addRecentFile(const QString& path)
{
    QSettings settings;
    QStringList files = settings.value(QStringLiteral("recentFiles")).toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > maxRecentFiles)
        files.removeLast();
    settings.setValue(QStringLiteral("recentFiles"), files);
    updateRecentMenu();
}

void MainWindow::restoreSettings()
{
    QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray())) {
        // 1400 × 900, or what the screen has room for (a 1024 × 768 projector); Qt keeps a restored
        // geometry on the screens there are.
        QSize size(1400, 900);
        if (const QScreen* s = screen())
            size = size.boundedTo(s->availableGeometry().size() * 0.95);
        resize(size);
    }
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    m_splitter->restoreState(settings.value(QStringLiteral("window/splitter")).toByteArray());
    m_tabs->setCurrentIndex(settings.value(QStringLiteral("window/tab"), 0).toInt());
    if (PayloadRatioMapChart* map = payloadRatioMap();
        map && settings.contains(QStringLiteral("fig411/structuralRatios"))) {
        std::vector<double> ratios;
        for (const QVariant& v : settings.value(QStringLiteral("fig411/structuralRatios")).toList())
            ratios.push_back(v.toDouble());
        if (!ratios.empty())
            map->setFamily(ratios, settings.value(QStringLiteral("fig411/maxPayloadRatio"), 0.5).toDouble());
    }
    const QString last = settings.value(QStringLiteral("lastScenario")).toString();
    const QString example = settings.value(QStringLiteral("lastExample"), QStringLiteral("4.1")).toString();
    if (!last.isEmpty() && QFileInfo::exists(last) && m_document->open(last))
        return;
    m_document->openExample(example.isEmpty() ? QStringLiteral("4.1") : example);
}

void MainWindow::saveSettings() const
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    settings.setValue(QStringLiteral("window/splitter"), m_splitter->saveState());
    settings.setValue(QStringLiteral("window/tab"), m_tabs->currentIndex());
    settings.setValue(QStringLiteral("lastScenario"), m_document->filePath());
    settings.setValue(QStringLiteral("lastExample"),
                      QString::fromStdString(m_document->exampleId().value_or(std::string())));
    settings.setValue(QStringLiteral("language"), Language::current());
}

bool MainWindow::maybeSave()
{
    if (!m_document->isDirty())
        return true;
    const auto answer =
        QMessageBox::warning(this, tr("Unsaved changes"), tr("The scenario has changed. Save the changes?"),
                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::newScenario()
{
    if (!maybeSave())
        return;
    m_opened = Opened::New;
    m_document->newScenario();
    updateTitle();
}

void MainWindow::open()
{
    if (!maybeSave())
        return;
    // The current file's folder, else the shipped examples' (installed beside the program, or the source
    // tree's in a build).
    QString folder = QFileInfo(m_document->filePath()).absolutePath();
    if (m_document->filePath().isEmpty()) {
        folder.clear();
        for (const QString& candidate :
             {QCoreApplication::applicationDirPath() + QStringLiteral("/../share/ascent/examples"),
              QStringLiteral(ASCENT_SOURCE_EXAMPLES)})
            if (QFileInfo(candidate).isDir()) {
                folder = QDir::cleanPath(candidate);
                break;
            }
    }
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open Scenario"), folder, tr("Ascent scenarios (*.ascent.json *.json);;All files (*)"));
    if (!path.isEmpty())
        openFile(path);
}

bool MainWindow::openFile(const QString& path)
{
    QString error;
    if (!m_document->open(path, &error)) {
        statusBar()->showMessage(error);
        QMessageBox::warning(this, tr("Cannot open the scenario"), error);
        return false;
    }
    if (path != u"-")
        addRecentFile(path);
    m_opened = Opened::New; // named by its file, or Untitled for standard input
    updateTitle();
    showAnApplicableChart();
    const QStringList warnings = m_document->readWarnings();
    statusBar()->showMessage(warnings.isEmpty() ? tr("Opened %1")
                                                      .arg(path == u"-" ? ScenarioFile::tr("standard input")
                                                                        : QFileInfo(path).fileName())
                                                : warnings.join(u"; "),
                             8000);
    return true;
}

void MainWindow::showAnApplicableChart()
{
    const model::Solution& s = m_document->solution();
    const SolutionChart* shown = currentChart();
    if (!s.ok() || !shown || chartApplies(shown->kind(), s))
        return;
    for (SolutionChart* chart : m_charts)
        if (chartApplies(chart->kind(), s)) {
            m_tabs->setCurrentWidget(chart);
            return;
        }
}

bool MainWindow::openExample(const QString& id)
{
    if (!maybeSave())
        return false;
    if (!m_document->openExample(id))
        return false;
    m_opened = Opened::BookExample;
    m_openedExample = id;
    updateTitle();
    showAnApplicableChart();
    statusBar()->showMessage(Report::exampleTitle(id.toStdString()), 5000);
    return true;
}

bool MainWindow::confirmUnparsed()
{
    const QStringList unparsed = m_editor->unparsedFields();
    if (unparsed.isEmpty())
        return true;
    QMessageBox box(QMessageBox::Warning, tr("Fields that are not numbers"),
                    tr("The file would keep the last number of these fields, not what they show:"),
                    QMessageBox::Save | QMessageBox::Cancel, this);
    box.setInformativeText(unparsed.join(u'\n'));
    box.button(QMessageBox::Save)->setText(tr("Save Anyway"));
    box.setDefaultButton(QMessageBox::Cancel);
    box.setObjectName(QStringLiteral("unparsedFieldsBox"));
    return box.exec() == QMessageBox::Save;
}

bool MainWindow::save()
{
    if (!confirmUnparsed())
        return false;
    if (m_document->filePath().isEmpty())
        return saveAs(false);
    QString error;
    if (!m_document->save(&error)) {
        QMessageBox::warning(this, tr("Cannot save the scenario"), error);
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(m_document->filePath()).fileName()), 5000);
    return true;
}

QString MainWindow::suggestedFileName(const QString& title)
{
    QString name;
    for (const QChar c : title.normalized(QString::NormalizationForm_KD)) {
        if (c.isMark())
            continue; // the accent of a decomposed letter: "á" is "a"
        if (c.isLetterOrNumber() && c.unicode() < 128)
            name += c.toLower();
        else if (c == u'.' && !name.isEmpty() && name.back().isDigit())
            name += c; // "4.2"
        else if (!name.isEmpty() && name.back() != u'-')
            name += u'-';
    }
    while (name.endsWith(u'-') || name.endsWith(u'.'))
        name.chop(1);
    if (name.size() > 60)
        name = name.left(60).section(u'-', 0, -2);
    return (name.isEmpty() ? QStringLiteral("scenario") : name) + QStringLiteral(".ascent.json");
}

bool MainWindow::saveAs(bool confirm)
{
    if (confirm && !confirmUnparsed())
        return false;
    // The document's own file, else a name made from its title in the folder saved to last (or Documents).
    QString proposed = m_document->filePath();
    if (proposed.isEmpty()) {
        const QString folder = QSettings()
                                   .value(QStringLiteral("lastSaveFolder"),
                                          QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation))
                                   .toString();
        proposed = QDir(folder).filePath(suggestedFileName(Report::scenarioTitle(m_document->scenario())));
    }
    QString path = QFileDialog::getSaveFileName(this, tr("Save Scenario"), proposed,
                                                tr("Ascent scenarios (*.ascent.json);;JSON files (*.json)"));
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".ascent.json"); // the desktop knows this suffix as a scenario file
    QString error;
    if (!m_document->saveAs(path, &error)) {
        QMessageBox::warning(this, tr("Cannot save the scenario"), error);
        return false;
    }
    addRecentFile(path);
    QSettings().setValue(QStringLiteral("lastSaveFolder"), QFileInfo(path).absolutePath());
    return true;
}

} // namespace ascent::ui
