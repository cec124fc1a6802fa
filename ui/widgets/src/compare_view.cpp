#include <ascent/widgets/compare_view.hpp>

#include <ascent/charts/solution_chart.hpp>
#include <ascent/document/atomic_file.hpp>
#include <ascent/document/comparison.hpp>
#include <ascent/document/messages.hpp>
#include <ascent/document/number_format.hpp>
#include <ascent/document/scenario_document.hpp>

#include <QAction>
#include <QEvent>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace ascent::ui {

namespace {

/// A run's line as the charts draw it: its colour and dash, for the list (the legend of the Compare tab).
QIcon styleIcon(int style)
{
    QPixmap pixmap(36, 14);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    painter.setRenderHint(QPainter::Antialiasing);
    QPen pen = overlayPen(style);
    pen.setWidthF(2.4);
    painter.setPen(pen);
    painter.drawLine(QPointF(1, 7), QPointF(35, 7));
    return QIcon(pixmap);
}

} // namespace

CompareView::CompareView(ScenarioDocument* document, QWidget* parent)
    : QWidget(parent)
    , m_document(document)
{
    setObjectName(QStringLiteral("compare"));
    m_pin = new QToolButton;
    m_pin->setToolButtonStyle(Qt::ToolButtonTextOnly);
    m_restore = new QPushButton;
    m_restore->setObjectName(QStringLiteral("restoreRun"));
    m_remove = new QPushButton;
    m_remove->setObjectName(QStringLiteral("removeRun"));
    m_removeAll = new QPushButton;
    m_removeAll->setObjectName(QStringLiteral("removeAllRuns"));
    m_export = new QPushButton;
    m_export->setObjectName(QStringLiteral("exportComparison"));
    m_runsTitle = new QLabel;
    m_hint = new QLabel;
    m_hint->setWordWrap(true);
    m_runs = new QListWidget;
    m_runs->setObjectName(QStringLiteral("pinnedRuns"));
    m_runs->setIconSize(QSize(36, 14));
    m_runs->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                            QAbstractItemView::SelectedClicked);
    m_runsTitle->setBuddy(m_runs);
    m_table = new QTableWidget;
    m_table->setObjectName(QStringLiteral("comparisonTable"));
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionMode(QAbstractItemView::ContiguousSelection);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);

    // The table over the whole width, the runs and what acts on them below it: the tab beside the editor
    // is about 500 px wide at 1024 × 700.
    auto* actions = new QVBoxLayout; // one column: as wide as its widest button, in either language
    for (QWidget* button : std::initializer_list<QWidget*>{m_pin, m_restore, m_remove, m_removeAll, m_export})
        actions->addWidget(button);
    actions->addStretch(1);
    m_pin->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    auto* runs = new QVBoxLayout;
    runs->addWidget(m_runsTitle);
    runs->addWidget(m_runs, 1);
    auto* bottom = new QHBoxLayout;
    bottom->addLayout(runs, 1);
    bottom->addLayout(actions, 0);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_hint);
    layout->addWidget(m_table, 1);
    layout->addLayout(bottom, 0);
    // As tall as its buttons beside it: the table above has the rest.
    m_runs->setMinimumHeight(m_runs->fontMetrics().height() * 3);
    m_runs->setMaximumHeight(m_runs->fontMetrics().height() * 6 + 12);
    m_runs->setMinimumWidth(120); // not the width of a list's default size hint: the tab fits 800 px
    m_hint->setMinimumWidth(120);
    m_table->verticalHeader()->setVisible(false);
    m_table->setWordWrap(true);
    connect(m_runs, &QListWidget::itemChanged, this, &CompareView::runEdited);
    connect(m_runs, &QListWidget::currentRowChanged, this, [this](int row) {
        m_restore->setEnabled(row >= 0);
        m_remove->setEnabled(row >= 0);
    });
    connect(m_restore, &QPushButton::clicked, this, [this] {
        if (const int run = selectedRun(); run >= 0)
            m_document->restorePinned(run);
    });
    connect(m_remove, &QPushButton::clicked, this, [this] {
        if (const int run = selectedRun(); run >= 0)
            m_document->removePinned(run);
    });
    connect(m_removeAll, &QPushButton::clicked, this, [this] { m_document->clearPinned(); });
    connect(m_export, &QPushButton::clicked, this, &CompareView::exportCsvAsked);
    connect(m_document, &ScenarioDocument::pinnedRunsChanged, this, [this] {
        refreshRuns();
        refreshTable();
    });
    connect(m_document, &ScenarioDocument::solutionChanged, this, &CompareView::refreshTable);
    retranslate();
    refreshRuns();
}

void CompareView::setPinAction(QAction* pin)
{
    m_pin->setDefaultAction(pin);
    retranslate(); // the hint names its key
}

int CompareView::selectedRun() const
{
    const QListWidgetItem* item = m_runs->currentItem();
    return item && item->isSelected() ? m_runs->row(item) : -1;
}

void CompareView::runEdited(QListWidgetItem* item)
{
    if (m_filling)
        return;
    const int run = m_runs->row(item);
    const QString name = item->text().trimmed();
    if (name.isEmpty()) { // a run keeps a name: the edit is undone
        refreshRuns();
        return;
    }
    m_document->renamePinned(run, name);
    m_document->setPinnedVisible(run, item->checkState() == Qt::Checked);
}

void CompareView::refreshRuns()
{
    // Items are changed in place where the runs are as many (a rename, a box ticked: called from the item's
    // own signal, which must not delete it), made anew otherwise.
    const auto& pinned = m_document->pinnedRuns();
    const int selected = m_runs->currentRow();
    m_filling = true;
    if (m_runs->count() != int(pinned.size())) {
        m_runs->clear();
        for (std::size_t k = 0; k < pinned.size(); ++k) {
            auto* item = new QListWidgetItem;
            item->setFlags(item->flags() | Qt::ItemIsEditable | Qt::ItemIsUserCheckable);
            m_runs->addItem(item);
        }
    }
    for (std::size_t k = 0; k < pinned.size(); ++k) {
        QListWidgetItem* item = m_runs->item(int(k));
        const PinnedRun& run = pinned[k];
        if (item->text() != run.input.name)
            item->setText(run.input.name);
        const Qt::CheckState state = run.input.visible ? Qt::Checked : Qt::Unchecked;
        if (item->checkState() != state)
            item->setCheckState(state);
        item->setIcon(styleIcon(run.style));
        item->setToolTip(tr("Double-click to rename; the box shows or hides the run on the charts"));
    }
    m_filling = false;
    const int count = m_runs->count();
    if (selected >= 0 && count > 0 && m_runs->currentRow() < 0)
        m_runs->setCurrentRow(std::min(selected, count - 1));
    m_restore->setEnabled(m_runs->currentRow() >= 0);
    m_remove->setEnabled(m_runs->currentRow() >= 0);
    m_removeAll->setEnabled(count > 0);
    m_hint->setVisible(count == 0);
}

DataTable CompareView::data() const
{
    std::vector<ComparedRun> runs{{tr("current scenario"), &m_document->solution()}};
    for (const PinnedRun& run : m_document->pinnedRuns())
        runs.push_back({run.input.name, run.solution.get()});
    return Comparison::table(runs);
}

void CompareView::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    if (m_tablePending)
        refreshTable();
}

void CompareView::refreshTable()
{
    if (!isVisible()) {
        m_tablePending = true;
        return;
    }
    m_tablePending = false;
    const std::vector<ComparisonQuantity> quantities = Comparison::quantities();
    const model::Solution& current = m_document->solution();
    const auto& pinned = m_document->pinnedRuns();
    // The quantity, then a column a run, the current scenario first; a row a quantity, then the model the
    // numbers come from.
    const int columns = 2 + int(pinned.size());
    const int rows = int(quantities.size()) + 1;
    m_table->setColumnCount(columns);
    m_table->setRowCount(rows);
    QStringList headers{tr("quantity; (run − current)"), tr("current scenario")};
    for (const PinnedRun& run : pinned)
        headers << run.input.name;
    m_table->setHorizontalHeaderLabels(headers);
    const auto cell = [this](int row, int column, const QString& text, const QString& tip = {}) {
        QTableWidgetItem* item = m_table->item(row, column);
        if (!item) {
            item = new QTableWidgetItem;
            m_table->setItem(row, column, item);
        }
        item->setText(text);
        item->setToolTip(tip);
        item->setTextAlignment(column == 0 ? Qt::AlignLeft | Qt::AlignVCenter
                                           : Qt::AlignRight | Qt::AlignVCenter);
    };
    for (int r = 0; r < int(quantities.size()); ++r) {
        const ComparisonQuantity& q = quantities[std::size_t(r)];
        const QString unit = q.unit == u"m"    ? QStringLiteral("km")
                             : q.unit == u"Pa" ? QStringLiteral("kPa")
                                               : q.unit;
        cell(r, 0, QStringLiteral("%1 [%2]").arg(q.label, unit));
    }
    cell(rows - 1, 0, tr("numbers from"));
    for (int c = 1; c < columns; ++c) {
        const model::Solution* s = c == 1 ? &current : pinned[std::size_t(c - 2)].solution.get();
        const bool ok = s && s->ok();
        const QString error = ok || !s ? QString() : Messages::explain(s->errors.front());
        for (int r = 0; r < int(quantities.size()); ++r) {
            const ComparisonQuantity& q = quantities[std::size_t(r)];
            // Altitudes in km and pressures in kPa, as the charts and the status bar give them (the CSV keeps
            // metres and pascals).
            const bool thousands = q.unit == u"m" || q.unit == u"Pa";
            const double scale = thousands ? 1000.0 : 1.0;
            const int decimals = thousands ? 2 : q.decimals;
            const double v = ok ? q.value(*s).value_or(NAN) / scale : NAN;
            const double base = current.ok() ? q.value(current).value_or(NAN) / scale : NAN;
            if (!ok) {
                cell(r, c, r == 0 ? tr("error") : QString(), error);
                continue;
            }
            if (!std::isfinite(v)) {
                cell(r, c, QStringLiteral("—"), tr("does not apply to this run"));
                continue;
            }
            QString text = formatNumber(v, decimals);
            // The difference to the current scenario, signed, where both have the number.
            if (c > 1 && std::isfinite(base)) {
                const double d = v - base;
                const QString shown = formatNumber(std::abs(d), decimals);
                const bool zero = shown == formatNumber(0.0, decimals);
                text += QStringLiteral("\n(%1%2)")
                            .arg(zero      ? QString()
                                 : d < 0.0 ? QStringLiteral("−")
                                           : QStringLiteral("+"),
                                 shown);
            }
            cell(r, c, text, c > 1 ? tr("in brackets: the difference to the current scenario") : QString());
        }
        cell(rows - 1, c, ok ? Comparison::model(*s) : QString(), error);
    }
    // The quantities' names wrap in a column of a third of the table; the numbers take what they need.
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Interactive);
    m_table->setColumnWidth(0, std::max(140, m_table->viewport()->width() / 3));
    m_table->resizeRowsToContents();
}

bool CompareView::exportCsv(const QString& path, CsvDialect dialect, QString* error) const
{
    return AtomicFile::write(path, toCsv(data(), dialect).toUtf8(), error);
}

void CompareView::exportCsvAsked()
{
    const QString spreadsheet = tr("CSV for a spreadsheet, numbers as this language writes them (*.csv)");
    QString selected;
    QString path = QFileDialog::getSaveFileName(
        this, tr("Export the Comparison"), QStringLiteral("comparison.csv"),
        tr("CSV data for scripts (*.csv)") + QStringLiteral(";;") + spreadsheet, &selected);
    if (path.isEmpty())
        return;
    QString error;
    if (!exportCsv(path, selected == spreadsheet ? CsvDialect::Local : CsvDialect::Machine, &error))
        QMessageBox::warning(this, tr("Export failed"), error);
}

void CompareView::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        refreshTable();
    }
    QWidget::changeEvent(event);
}

void CompareView::retranslate()
{
    m_restore->setText(tr("&Make Current"));
    m_restore->setToolTip(tr("Makes the chosen run the scenario again (one undo step); it stays pinned"));
    m_remove->setText(tr("Re&move"));
    m_removeAll->setText(tr("Remove A&ll"));
    m_export->setText(tr("Export CS&V…"));
    m_runsTitle->setText(tr("Pinned runs:"));
    // The key as the action has it, where the window has given its action.
    const QAction* pin = m_pin->defaultAction();
    m_hint->setText(tr("Pin the current scenario (Pin Run, %2) to keep it as a reference: change the "
                       "scenario, and every chart draws the pinned runs beside it, dashed, and this table "
                       "compares their results. Up to %1 runs; they are saved with the file.")
                        .arg(maxPinnedRuns)
                        .arg(pin ? pin->shortcut().toString(QKeySequence::NativeText) : QString()));
    m_runs->setAccessibleName(tr("Pinned runs"));
    m_table->setAccessibleName(tr("Comparison of the results"));
}

} // namespace ascent::ui
