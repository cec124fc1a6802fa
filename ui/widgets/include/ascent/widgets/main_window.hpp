#pragma once
// The window: the scenario editor beside the charts and the worked solution, the menus, the settings.
#include <QMainWindow>
#include <ascent/charts/solution_chart.hpp>

#include <QPointer>

#include <set>
#include <vector>

class QAction;
class QActionGroup;
class QLabel;
class QMenu;
class QSplitter;
class QTabWidget;
class QToolBar;

namespace ascent::ui {

class CompareView;
class SweepView;
class ScenarioDocument;
class ScenarioEditor;
class PayloadRatioMapChart;
class SolutionChart;
class WorkedSolutionView;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    ScenarioDocument* document() const { return m_document; }
    ScenarioEditor* editor() const { return m_editor; }
    const std::vector<SolutionChart*>& charts() const { return m_charts; }
    QTabWidget* tabs() const { return m_tabs; }
    WorkedSolutionView* workedSolution() const { return m_worked; }
    CompareView* compareView() const { return m_compare; }
    SweepView* sweepView() const { return m_sweep; }
    /// The Compare tab: its pages are compareView() and sweepView().
    QTabWidget* compareTabs() const { return m_compareTabs; }
    /// Pins the current solution as a reference run (Pin): every chart overlays it; a message says why not
    /// where it cannot be pinned.
    void pinRun();

    /// Opens a scenario file (asks about unsaved changes first); false with a message on failure.
    bool openFile(const QString& path);
    /// Opens one of the book's examples (4.1, 4.2, 4.3).
    bool openExample(const QString& id);
    /// Opens a shipped example scenario (one of shippedExamples()) as a new, untitled document.
    bool openShippedExample(const QString& path);
    /// The file name Save As proposes for a document of that title: its words in lower case ASCII joined by
    /// hyphens, with the scenario file's suffix ("example-4.2-two-stage-sounding-rocket.ascent.json").
    static QString suggestedFileName(const QString& title);
    /// Copy: the chart on show as an image and its data (tab-separated, with a header), or the worked
    /// solution as rich text, onto the clipboard.
    void copyShown();
    /// Classroom mode: full screen with the charts alone (the editor hidden until its key brings it back),
    /// or back to the window as it was.
    void setPresentation(bool on);
    /// Every sampled curve of the solution in one table (FlightData): JSON for a name ending in .json, else
    /// the machine CSV; false with a translated reason when the input has an error or the file fails.
    bool exportFlightData(const QString& path, QString* error);
    /// The shipped example scenarios beyond the book's three, embedded in the program (":/examples/…").
    static QStringList shippedExamples();
    /// The chart shown in the current tab, or nullptr when the tab is not a chart.
    SolutionChart* currentChart() const;
    /// The whole window at that size, drawn offscreen once what the event loop places has settled (legends
    /// in rows, shortened titles: a few rounds of the loop after a resize); what --screenshot writes.
    QImage picture(QSize size);

    // Actions, for tests and shortcuts.
    QAction* action(const char* name) const;

protected:
    void closeEvent(QCloseEvent* event) override;
    void changeEvent(QEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    /// After opening: where the chart on show has nothing for the new scenario (V(t) without mass flows,
    /// staging with one stage…), the first chart tab that has something takes its place.
    void showAnApplicableChart();
    void createActions();
    void createMenus();
    void retranslateUi();
    void updateExportText();
    void restoreSettings();
    void saveSettings() const;
    void updateTitle();
    void updateRecentMenu();
    void addRecentFile(const QString& path);
    void showSolution();
    void updateChart(SolutionChart* chart);
    /// The pinned runs shown and the sweep's variants, for the charts: after a pin, a rename, a run shown or
    /// hidden, a new sweep.
    void updateOverlays();

    bool maybeSave();
    void newScenario();
    void open();
    bool save();
    /// `confirm`: ask first where a field does not hold a number (save() has asked already).
    bool saveAs(bool confirm = true);
    /// Where a field's text is not a number, the file would keep the field's last value: says so and asks
    /// whether to save anyway (Cancel by default). True where nothing is amiss or the person goes on.
    bool confirmUnparsed();
    void exportChart();
    void exportFlightData();
    void exportAll();
    void setLanguage(const QString& code);
    void editPayloadRatioFamily();
    PayloadRatioMapChart* payloadRatioMap() const;
    void showEquations();
    void about();

    ScenarioDocument* m_document;
    ScenarioEditor* m_editor;
    WorkedSolutionView* m_worked;
    CompareView* m_compare;
    SweepView* m_sweep;
    QTabWidget* m_compareTabs;
    bool m_solutionComing = false; ///< the scenario changed and its solution is on its way to the views
    QToolBar* m_toolBar = nullptr;
    QSplitter* m_splitter;
    QTabWidget* m_tabs;
    /// The tab the person chose last: where a keystroke's passing scenario disabled it (a digit on the way
    /// to "89.5" that crashes the rocket), the window goes back to it once it applies again.
    QPointer<QWidget> m_chosenTab;
    bool m_switchingTab = false; ///< the window, not the person, changes the tab
    std::vector<SolutionChart*> m_charts;
    std::set<SolutionChart*> m_pendingCharts; ///< charts whose tab is hidden and whose picture is outdated
    std::vector<OverlayRun> m_overlays;       ///< the visible pinned runs, as every chart draws them
    QLabel* m_statusSolution;

    QMenu* m_fileMenu = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_editMenu = nullptr;
    QMenu* m_examplesMenu = nullptr;
    QMenu* m_viewMenu = nullptr;
    QMenu* m_languageMenu = nullptr;
    QMenu* m_helpMenu = nullptr;
    QActionGroup* m_languageGroup = nullptr;
    /// What the title bar names while the document has no file: the book's example opened (its id), a
    /// shipped example (its scenario's title), or nothing ("Untitled").
    enum class Opened { New, BookExample, ShippedExample };
    Opened m_opened = Opened::New;
    bool m_editorBeforePresentation = true;
    bool m_wasMaximized = false;
    QString m_openedExample;
};

} // namespace ascent::ui
