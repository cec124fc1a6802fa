#pragma once
// The Compare tab: the runs pinned beside the current scenario, to rename, show or hide, remove or make
// current again, and their key results side by side with the differences to the current scenario.
#include <ascent/document/data_table.hpp>

#include <QWidget>

class QAction;
class QLabel;
class QListWidget;
class QListWidgetItem;
class QPushButton;
class QTableWidget;
class QToolButton;

namespace ascent::ui {

class ScenarioDocument;

class CompareView : public QWidget {
    Q_OBJECT
public:
    explicit CompareView(ScenarioDocument* document, QWidget* parent = nullptr);

    /// The window's Pin action, as the first button of the view.
    void setPinAction(QAction* pin);
    QListWidget* runList() const { return m_runs; }
    QTableWidget* table() const { return m_table; }
    /// The comparison shown: the current scenario first, then every pinned run (Comparison::table).
    DataTable data() const;
    /// Writes data() as CSV; a translated reason on failure.
    bool exportCsv(const QString& path, CsvDialect dialect, QString* error = nullptr) const;
    /// Asks for a file and exports the comparison there.
    void exportCsvAsked();

protected:
    void changeEvent(QEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void retranslate();
    /// The list of runs from the document's pinned runs.
    void refreshRuns();
    /// The table from the current solution and the pinned runs (at once where the tab is shown, else when
    /// it is: a live edit does not fill a hidden table).
    void refreshTable();
    void runEdited(QListWidgetItem* item);
    int selectedRun() const;

    ScenarioDocument* m_document;
    QToolButton* m_pin;
    QPushButton* m_restore;
    QPushButton* m_remove;
    QPushButton* m_removeAll;
    QPushButton* m_export;
    QLabel* m_runsTitle;
    QLabel* m_hint;
    QListWidget* m_runs;
    QTableWidget* m_table;
    bool m_filling = false;      ///< the list is being filled: its item changes are not edits
    bool m_tablePending = false; ///< the table is out of date while hidden
};

} // namespace ascent::ui
