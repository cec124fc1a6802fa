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
#include <ascent/widgets/compare_view.hpp>
#include <ascent/widgets/payload_ratio_family_dialog.hpp>
#include <ascent/widgets/scenario_editor.hpp>
#include <ascent/widgets/sweep_view.hpp>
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
#include <QScopedValueRollback>
#include <QScreen>
#include <QSettings>
#include <QSpinBox>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTextBrowser>
#include <QTextDocumentFragment>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

namespace ascent::ui {

namespace {
const char* const exampleIds[] = {"4.1", "4.2", "4.3"};
} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent)
    , m_document(new ScenarioDocument(this))
{
    setObjectName(QStringLiteral("MainWindow"));
    setAcceptDrops(true);
    m_editor = new ScenarioEditor(m_document); // scrolls itself, up and down; as wide as its form needs
    m_tabs = new QTabWidget;
    m_tabs->setDocumentMode(true);
    for (ChartKind kind : allChartKinds()) {
        auto chart = makeChart(kind);
        chart->setObjectName(chartFileName(kind));
        m_charts.push_back(chart.get());
        m_tabs->addTab(chart.release(), chartTabTitle(kind));
    }
    m_worked = new WorkedSolutionView(m_document);
    m_tabs->addTab(m_worked, QString());
    m_compare = new CompareView(m_document);
    m_sweep = new SweepView(m_document);
    m_compareTabs = new QTabWidget;
    m_compareTabs->setObjectName(QStringLiteral("compareTabs"));
    m_compareTabs->setDocumentMode(true);
    m_compareTabs->addTab(m_compare, QString());
    m_compareTabs->addTab(m_sweep, QString());
    m_tabs->addTab(m_compareTabs, QString());
    m_splitter = new QSplitter;
    m_splitter->addWidget(m_editor);
    m_splitter->addWidget(m_tabs);
    m_splitter->setStretchFactor(0, 0);
    m_splitter->setStretchFactor(1, 1);
    setCentralWidget(m_splitter);
    m_statusSolution = new QLabel;
    statusBar()->addPermanentWidget(m_statusSolution);

    createActions();
    createMenus();
    m_compare->setPinAction(action("pin"));
    connect(m_document, &ScenarioDocument::pinnedRunsChanged, this, &MainWindow::updateOverlays);
    connect(m_sweep, &SweepView::overlaysChanged, this, &MainWindow::updateOverlays);
    // A new scenario's solution comes right after it: the sweep solved for it (before the window hears of
    // the solution) hands its variants to the charts with the solution, not on its own before.
    connect(m_document, &ScenarioDocument::scenarioChanged, this, [this] { m_solutionComing = true; });
    connect(m_compareTabs, &QTabWidget::currentChanged, this, &MainWindow::updateExportText);
    connect(m_document, &ScenarioDocument::solutionChanged, this, &MainWindow::showSolution);
    connect(m_tabs, &QTabWidget::currentChanged, this, &MainWindow::updateExportText);
    connect(m_tabs, &QTabWidget::currentChanged, this, [this] {
        if (!m_switchingTab)
            m_chosenTab = m_tabs->currentWidget();
    });
    connect(m_tabs, &QTabWidget::currentChanged, this, [this] {
        if (SolutionChart* c = currentChart(); c && m_pendingCharts.count(c))
            updateChart(c);
    });
    connect(m_document, &ScenarioDocument::dirtyChanged, this, &MainWindow::updateTitle);
    connect(m_document, &ScenarioDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_document, &ScenarioDocument::scenarioChanged, this, &MainWindow::updateTitle); // a title typed
    connect(m_editor, &ScenarioEditor::statusMessage, this, [this](const QString& m) {
        if (m.isEmpty())
            statusBar()->clearMessage();
        else
            statusBar()->showMessage(m);
    });
    retranslateUi();
    restoreSettings();
    showSolution();
}

MainWindow::~MainWindow() = default;

QAction* MainWindow::action(const char* name) const
{
    return findChild<QAction*>(QString::fromLatin1(name));
}

SolutionChart* MainWindow::currentChart() const
{
    return qobject_cast<SolutionChart*>(m_tabs->currentWidget());
}

QImage MainWindow::picture(QSize size)
{
    setAttribute(Qt::WA_DontShowOnScreen, true);
    resize(size);
    show();
    // A chart places its legend from the event loop after a layout, which may ask for another layout; each
    // round handles what the last one posted. A round with nothing to do costs microseconds.
    for (int round = 0; round < 30; ++round)
        QCoreApplication::processEvents();
    return grab().toImage();
}

void MainWindow::createActions()
{
    auto make = [this](const char* name, QKeySequence shortcut, auto slot) {
        auto* a = new QAction(this);
        a->setObjectName(QString::fromLatin1(name));
        if (!shortcut.isEmpty())
            a->setShortcut(shortcut);
        connect(a, &QAction::triggered, this, slot);
        return a;
    };
    make("new", QKeySequence::New, [this] { newScenario(); });
    make("open", QKeySequence::Open, [this] { open(); });
    make("save", QKeySequence::Save, [this] { save(); });
    make("saveAs", QKeySequence::SaveAs, [this] { saveAs(); });
    make("exportChart", QKeySequence(Qt::CTRL | Qt::Key_E), [this] { exportChart(); });
    // Classroom: the window full screen with the charts alone; the editor comes and goes by its own key.
    auto* presentation =
        make("presentation", QKeySequence(Qt::Key_F11), [this](bool on) { setPresentation(on); });
    presentation->setCheckable(true);
    auto* editorShown = make("showEditor", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E),
                             [this](bool on) { m_editor->setVisible(on); });
    editorShown->setCheckable(true);
    editorShown->setChecked(true);
    // Ctrl+C: a field with the focus copies its own text first (line edits take the standard keys).
    make("copy", QKeySequence::Copy, [this] { copyShown(); });
    make("exportAll", QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_E), [this] { exportAll(); });
    make("pin", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P), [this] { pinRun(); });
    make("exportFlightData", {}, [this] { exportFlightData(); });
    make("quit", QKeySequence::Quit, [this] { close(); });
    QAction* undo = m_document->undoStack()->createUndoAction(this);
    undo->setObjectName(QStringLiteral("undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_document->undoStack()->createRedoAction(this);
    redo->setObjectName(QStringLiteral("redo"));
    // The platform's Redo keys and Ctrl+Y, which students coming from Windows expect everywhere.
    QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
    if (!redoKeys.contains(QKeySequence(Qt::CTRL | Qt::Key_Y)))
        redoKeys << QKeySequence(Qt::CTRL | Qt::Key_Y);
    redo->setShortcuts(redoKeys);
    int k = 0;
    for (const char* id : exampleIds) {
        const QString name = QStringLiteral("example%1").arg(QString::fromLatin1(id).remove(u'.'));
        auto* a = make(qPrintable(name), QKeySequence(Qt::CTRL | (Qt::Key_1 + k++)),
                       [this, id] { openExample(QString::fromLatin1(id)); });
        a->setObjectName(name);
    }
    make("payloadRatioFamily", {}, [this] { editPayloadRatioFamily(); });
    make("resetZoom", QKeySequence(Qt::CTRL | Qt::Key_0), [this] {
        if (SolutionChart* c = currentChart())
            c->resetZoom();
    });
    m_languageGroup = new QActionGroup(this);
    for (const QString& code : Language::available()) {
        auto* a = make(code == u"cs" ? "languageCs" : "languageEn", {}, [this, code] { setLanguage(code); });
        a->setCheckable(true);
        a->setData(code);
        m_languageGroup->addAction(a);
    }
    make("equations", QKeySequence::HelpContents, [this] { showEquations(); });
    make("about", {}, [this] { about(); });
}

void MainWindow::createMenus()
{
    m_fileMenu = menuBar()->addMenu(QString());
    m_fileMenu->addActions({action("new"), action("open")});
    m_recentMenu = m_fileMenu->addMenu(QString());
    m_fileMenu->addActions({action("save"), action("saveAs")});
    m_fileMenu->addSeparator();
    m_fileMenu->addActions({action("exportChart"), action("exportFlightData"), action("exportAll")});
    m_fileMenu->addSeparator();
    m_fileMenu->addAction(action("quit"));
    m_editMenu = menuBar()->addMenu(QString());
    m_editMenu->addActions({action("undo"), action("redo")});
    m_editMenu->addSeparator();
    m_editMenu->addAction(action("copy"));
    m_editMenu->addSeparator();
    m_editMenu->addAction(action("pin"));
    m_examplesMenu = menuBar()->addMenu(QString());
    for (const char* id : exampleIds)
        m_examplesMenu->addAction(
            action(qPrintable(QStringLiteral("example%1").arg(QString::fromLatin1(id).remove(u'.')))));
    m_examplesMenu->addSeparator();
    for (const QString& path : shippedExamples()) {
        QAction* a = m_examplesMenu->addAction(QString());
        a->setObjectName(QStringLiteral("shipped:") + QFileInfo(path).baseName());
        a->setData(path);
        connect(a, &QAction::triggered, this, [this, path] { openShippedExample(path); });
    }
    m_viewMenu = menuBar()->addMenu(QString());
    m_viewMenu->addActions({action("presentation"), action("showEditor")});
    m_viewMenu->addSeparator();
    m_viewMenu->addAction(action("resetZoom"));
    m_viewMenu->addAction(action("payloadRatioFamily"));
    m_languageMenu = menuBar()->addMenu(QString());
    m_languageMenu->addActions(m_languageGroup->actions());
    m_helpMenu = menuBar()->addMenu(QString());
    m_helpMenu->addActions({action("equations"), action("about")});
    m_toolBar = addToolBar(QString());
    m_toolBar->setObjectName(QStringLiteral("mainToolBar")); // for saveState
    m_toolBar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    m_toolBar->setMovable(false);
    m_toolBar->addActions({action("undo"), action("redo")});
    m_toolBar->addSeparator();
    m_toolBar->addActions({action("pin"), action("exportChart")});
}

void MainWindow::retranslateUi()
{
    m_fileMenu->setTitle(tr("&File"));
    m_recentMenu->setTitle(tr("Open &Recent"));
    m_editMenu->setTitle(tr("&Edit"));
    m_examplesMenu->setTitle(tr("E&xamples"));
    m_viewMenu->setTitle(tr("&View"));
    m_languageMenu->setTitle(tr("&Language"));
    m_helpMenu->setTitle(tr("&Help"));
    action("new")->setText(tr("&New"));
    action("open")->setText(tr("&Open…"));
    action("save")->setText(tr("&Save"));
    action("saveAs")->setText(tr("Save &As…"));
    updateExportText();
    action("presentation")->setText(tr("&Presentation"));
    action("presentation")
        ->setToolTip(tr("Full screen with the charts alone, for a projector (F11; Esc leaves)"));
    action("showEditor")->setText(tr("Show the &Editor"));
    action("exportAll")->setText(tr("Export A&ll…"));
    action("exportFlightData")->setText(tr("Export &Flight Data…"));
    action("exportFlightData")
        ->setToolTip(tr("Every sampled curve of the flight in one table, a row per sample (CSV or JSON)"));
    action("quit")->setText(tr("&Quit"));
    action("pin")->setText(tr("&Pin Run"));
    action("pin")->setToolTip(
        tr("Keeps the current solution as a reference run that every chart draws beside the scenario (%1)")
            .arg(action("pin")->shortcut().toString(QKeySequence::NativeText)));
    m_toolBar->setWindowTitle(tr("Tool Bar"));
    action("undo")->setText(tr("&Undo"));
    action("redo")->setText(tr("&Redo"));
    // The tool bar's buttons keep their one word: the stack names each step in the menu's text ("Undo Edit
    // payload mass m_PL"), which would widen the button and move every button after it with each edit.
    action("undo")->setIconText(tr("Undo"));
    action("redo")->setIconText(tr("Redo"));
    for (const char* id : exampleIds)
        action(qPrintable(QStringLiteral("example%1").arg(QString::fromLatin1(id).remove(u'.'))))
            ->setText(Report::exampleTitle(id));
    for (QAction* a : m_examplesMenu->actions()) {
        if (!a->objectName().startsWith(u"shipped:"))
            continue;
        // The scenario's title in the chosen language, its first sentence in the menu (the rest names the
        // sources of its figures), the whole as the tooltip.
        const ScenarioReadResult read = ScenarioFile::read(a->data().toString());
        const QString title = read.scenario ? Report::scenarioTitle(*read.scenario) : a->data().toString();
        const qsizetype stop = title.indexOf(QStringLiteral(". "));
        QString shown = stop > 0 ? title.left(stop) : title;
        if (shown.size() > 80)
            shown = shown.left(79) + u'…';
        a->setText(shown);
        a->setToolTip(title);
    }
    m_examplesMenu->setToolTipsVisible(true);
    action("resetZoom")->setText(tr("&Reset Zoom"));
    action("payloadRatioFamily")->setText(tr("Curves of &Fig. 4-11…"));
    action("languageCs")->setText(QStringLiteral("Čeština"));
    action("languageEn")->setText(QStringLiteral("English"));
    action("equations")->setText(tr("&Equations of the Chapter"));
    action("about")->setText(tr("&About Ascent"));
    for (std::size_t k = 0; k < m_charts.size(); ++k) {
        // Short titles, so that every tab is in sight at the usual window width; the whole one as tooltip.
        m_tabs->setTabText(int(k), chartTabTitle(m_charts[k]->kind()));
        m_tabs->setTabToolTip(int(k), chartTitle(m_charts[k]->kind()));
        m_charts[k]->setAccessibleName(chartTitle(m_charts[k]->kind()));
        m_charts[k]->setAccessibleDescription(
            tr("Chart. Plus and minus zoom, the arrow keys pan, Home resets."));
    }
    m_tabs->setTabText(m_tabs->indexOf(m_worked), tr("Solution", "tab"));
    m_tabs->setTabToolTip(m_tabs->indexOf(m_worked), tr("Worked solution"));
    m_tabs->setTabText(m_tabs->indexOf(m_compareTabs), tr("Compare", "tab"));
    m_tabs->setTabToolTip(
        m_tabs->indexOf(m_compareTabs),
        tr("The pinned runs and the current scenario side by side, and sweeps of a number"));
    m_compareTabs->setTabText(0, tr("Pinned runs", "tab"));
    m_compareTabs->setTabText(1, tr("Sweep", "tab"));
    m_compareTabs->setTabToolTip(1, tr("One number of the scenario varied over a range: the results "
                                       "against it, and every variant on the charts"));
    for (QAction* a : m_languageGroup->actions())
        a->setChecked(a->data().toString() == Language::current());
    updateRecentMenu();
    updateTitle();
    showSolution();
}

void MainWindow::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QMainWindow::changeEvent(event);
}

void MainWindow::pinRun()
{
    QString error;
    if (!m_document->pin({}, &error)) {
        statusBar()->showMessage(error, 8000);
        return;
    }
    statusBar()->showMessage(tr("Pinned as \u201c%1\u201d: the charts draw it dashed beside the scenario; "
                                "the Compare tab lists it")
                                 .arg(m_document->pinnedRuns().back().input.name),
                             8000);
}

void MainWindow::updateOverlays()
{
    m_overlays.clear();
    for (const PinnedRun& run : m_document->pinnedRuns())
        if (run.input.visible)
            m_overlays.push_back({run.input.name, run.solution, run.style});
    for (OverlayRun& variant : m_sweep->overlays())
        m_overlays.push_back(std::move(variant));
    if (m_solutionComing)
        return; // showSolution draws them with the solution
    for (SolutionChart* c : m_charts) {
        if (c == currentChart())
            c->setOverlays(m_overlays);
        else
            m_pendingCharts.insert(c);
    }
}

void MainWindow::updateChart(SolutionChart* c)
{
    if (c->overlays() != m_overlays)
        c->setOverlays(m_overlays);
    const model::Solution& s = m_document->solution();
    // Draw the last valid picture it missed, or, where the document has had none (a file with an error),
    // nothing rather than the picture of the document before …
    if (!s.ok() && (m_pendingCharts.count(c) || !m_document->hasValidSolution()))
        c->setSolution(m_document->sharedLastValidSolution());
    c->setSolution(m_document->sharedSolution()); // … and mark it stale, or draw the new one
    m_pendingCharts.erase(c);
}

void MainWindow::showSolution()
{
    m_solutionComing = false;
    // Only the chart in view is redrawn at once; the others when their tab is shown (the live-edit budget
    // is one frame, and a hidden chart costs as much as a visible one).
    for (SolutionChart* c : m_charts) {
        if (c == currentChart())
            updateChart(c);
        else
            m_pendingCharts.insert(c);
    }
    const model::Solution& s = m_document->solution();
    // A tab whose chart has nothing to show for this scenario is disabled, the reason as its tooltip (while
    // the input has an error, the tabs stay as they were). The polar's is never: without a polar of the
    // scenario it shows a demonstration.
    if (s.ok()) {
        std::vector<QString> whys;
        for (const SolutionChart* c : m_charts)
            whys.push_back(c->kind() == ChartKind::Aerodynamics ? QString()
                                                                : whyChartDoesNotApply(c->kind(), s));
        // The tab on show about to go off: the first that has something takes its place (not merely the
        // next, where a disabled tab's bar would go).
        const QScopedValueRollback switching(m_switchingTab, true);
        const auto shown = std::find(m_charts.begin(), m_charts.end(), currentChart());
        if (shown != m_charts.end() && !whys[std::size_t(shown - m_charts.begin())].isEmpty())
            for (std::size_t k = 0; k < m_charts.size(); ++k)
                if (whys[k].isEmpty()) {
                    m_tabs->setCurrentWidget(m_charts[k]);
                    break;
                }
        for (std::size_t k = 0; k < m_charts.size(); ++k) {
            m_tabs->setTabEnabled(int(k), whys[k].isEmpty());
            m_tabs->setTabToolTip(int(k), whys[k].isEmpty() ? chartTitle(m_charts[k]->kind()) : whys[k]);
        }
        // Back to the tab chosen, where it applies again.
        const auto chosen = std::find(m_charts.begin(), m_charts.end(), m_chosenTab.data());
        if (chosen != m_charts.end() && whys[std::size_t(chosen - m_charts.begin())].isEmpty() &&
            m_tabs->currentWidget() != m_chosenTab)
            m_tabs->setCurrentWidget(m_chosenTab);
    }
    if (s.ok()) {
        QString text = tr("ΔV = %1 m/s").arg(QLocale().toString(s.idealVelocity, 'f', 1));
        if (s.apogeeAltitude)
            text += tr(", h_max = %1 km").arg(QLocale().toString(*s.apogeeAltitude / 1000.0, 'f', 2));
        // Which model the numbers come from: with air, a turn or inverse-square gravity the numerical
        // flight's, which V(t), h(t) (the closed form) does not show.
        if (s.primaryModel == model::FlightModel::Numerical)
            text += tr(" (numerical flight)");
        // Whether the rocket reaches orbit, in words, where the gravity is a central one.
        if (s.orbit)
            text +=
                s.orbit->escapes ? tr("; escapes the Earth")
                : s.orbit->reachesOrbit
                    ? tr("; reaches orbit: perigee %1 km, apogee of the orbit %2 km")
                          .arg(QLocale().toString(s.orbit->perigeeAltitude / 1000.0, 'f', 0),
                               QLocale().toString(*s.orbit->apogeeAltitude / 1000.0, 'f', 0))
                : s.orbit->perigeeAltitude < 0.0
                    ? tr("; does not reach orbit: its orbit runs into the Earth (%1 m/s in space, %2 of the "
                         "circular velocity)")
                          .arg(QLocale().toString(s.orbit->inertialVelocity, 'f', 0),
                               QLocale().toString(
                                   100.0 * s.orbit->inertialVelocity / s.orbit->circularVelocity, 'f', 0) +
                                   QStringLiteral(" %"))
                    : tr("; does not reach orbit: its perigee, %1 km, is below %2 km")
                          .arg(QLocale().toString(s.orbit->perigeeAltitude / 1000.0, 'f', 0),
                               QLocale().toString(model::orbitPerigeeFloor / 1000.0, 'f', 0));
        m_statusSolution->setText(text);
    } else if (!s.errors.empty()) {
        // The first problem in plain words, where it is always in sight (the editor lists them all).
        m_statusSolution->setText(Messages::explain(s.errors.front()));
    } else {
        m_statusSolution->setText(tr("input has an error"));
    }
}

PayloadRatioMapChart* MainWindow::payloadRatioMap() const
{
    for (SolutionChart* c : m_charts)
        if (auto* map = qobject_cast<PayloadRatioMapChart*>(c))
            return map;
    return nullptr;
}

void MainWindow::editPayloadRatioFamily()
{
    PayloadRatioMapChart* map = payloadRatioMap();
    if (!map)
        return;
    PayloadRatioFamilyDialog dialog(map->family(), map->maxPayloadRatio(), this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    map->setFamily(dialog.structuralRatios(), dialog.maxPayloadRatio());
    map->setSolution(m_document->hasValidSolution() ? m_document->sharedLastValidSolution()
                                                    : m_document->sharedSolution());
    QSettings settings;
    QVariantList ratios;
    for (double e : map->family())
        ratios << e;
    settings.setValue(QStringLiteral("fig411/structuralRatios"), ratios);
    settings.setValue(QStringLiteral("fig411/maxPayloadRatio"), map->maxPayloadRatio());
}

void MainWindow::setLanguage(const QString& code)
{
    Language::apply(code); // installs the translators: every widget gets a LanguageChange event
    QSettings().setValue(QStringLiteral("language"), code);
}

void MainWindow::showEquations()
{
    auto* dialog = new QDialog(this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(tr("Equations of the chapter"));
    auto* layout = new QVBoxLayout(dialog);
    auto* browser = new QTextBrowser;
    browser->setObjectName(QStringLiteral("quickReference"));
    browser->setHtml(QuickReference::html());
    layout->addWidget(browser);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
    layout->addWidget(buttons);
    dialog->resize(760, 720);
    dialog->show();
}

void MainWindow::about()
{
    QMessageBox::about(
        this, tr("About Ascent"),
        tr("<h3>Ascent %1</h3><p>A calculator and plotter for the dynamics of rocket flight: mass "
           "budget, Tsiolkovsky's equation, vertical ascent, staging.</p><p>It accompanies chapter 4 "
           "of the Czech university textbook on space-flight mechanics, \"Active motion of space "
           "bodies. Dynamics of rocket motion\", and uses its symbols and equation numbers.</p>"
           "<p>License: GPL-3.0-or-later.</p>")
            .arg(QStringLiteral(ASCENT_VERSION)));
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    saveSettings();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.front().isLocalFile() && maybeSave())
        openFile(urls.front().toLocalFile());
}

} // namespace ascent::ui
