#pragma once
// Writing charts and reports to files: the window's Export and the headless --export-charts share this.
#include <ascent/charts/solution_chart.hpp>
#include <ascent/document/report.hpp>

#include <QDir>
#include <QFuture>
#include <QImage>
#include <QJsonObject>
#include <QSize>
#include <QString>
#include <QThreadPool>

#include <deque>
#include <map>
#include <memory>
#include <vector>

namespace ascent::ui {

struct ExportOptions {
    QSize size{1200, 800};
    QString format = QStringLiteral("png"); ///< png | svg | csv | csv-local
    QStringList charts;                     ///< file names of the charts to write (chartFileName); empty: all
};

class ChartExport {
    Q_DECLARE_TR_FUNCTIONS(ChartExport)
};

/// Creates the folder if needed and checks it can be written; a translated reason otherwise.
bool prepareOutputFolder(const QString& dir, QString* error);

/// Renders the chart at the given size into `path` (PNG, SVG) or writes its data (CSV).
bool exportChart(SolutionChart& chart, const QString& path, const ExportOptions& options, QString* error);

/// The chart drawn at the given size on white, as it is exported. Widgets: call from the GUI thread. The
/// chart is an export's from then on: its backdrop draws the margin white (SolutionChart::coverImage).
QImage renderChart(SolutionChart& chart, QSize size);
/// The same into `image`, which keeps its memory when it already has that size.
void renderChart(SolutionChart& chart, QSize size, QImage& image);

/// Encodes the image as PNG and writes it atomically; a translated reason otherwise. Any thread.
bool writeChartPng(const QImage& image, const QString& path, QString* error);

/// Whether the chart has something to show for the solution: the flow regime needs an atmosphere along the
/// flight, staging two stages, V(t) the mass flows, and so on. Where it has not, the chart says why in its
/// title; "Export all" and --export-charts leave it out unless it is asked for by name.
bool chartApplies(ChartKind kind, const model::Solution& solution);

/// Why the chart has nothing to show for the solution, in words of the current language; empty where it
/// applies (chartApplies).
QString whyChartDoesNotApply(ChartKind kind, const model::Solution& solution);

/// The chart's CSV text: by default the same in every language (keys with units as the header, '.'
/// decimals); CsvDialect::Local for a spreadsheet in the current language (Czech: ';' and decimal commas).
QString chartCsv(const SolutionChart& chart, CsvDialect dialect = CsvDialect::Machine);

/// The chart's data as tab-separated text with a header line, numbers in the current language without
/// grouping: what Copy puts on the clipboard for a spreadsheet.
QString chartTsv(const SolutionChart& chart);

/// One scenario of a batch and the folder its files go to.
struct BatchScenario {
    ReportInput input;
    QString dir;
    /// input.solution where the caller keeps it so: shared by the charts as it is (else they share a copy).
    std::shared_ptr<const model::Solution> solution = {};
    /// Runs every chart draws beside this one (--compare, the window's pinned runs).
    std::vector<OverlayRun> overlays = {};
    /// Keys report.json carries beside the report's own ("comparison" of --compare, "sweep" of --sweep).
    QJsonObject reportKeys = {};
};

/// Exports of several scenarios (the headless --example all is one batch). Charts are drawn here, one after
/// another (widgets live in the GUI thread); their PNG files and the reports are encoded and written by a
/// thread pool of the batch's own meanwhile. Every file is written whole or not at all (AtomicFile).
class ChartBatch {
public:
    ChartBatch();
    ChartBatch(const ChartBatch&) = delete;
    ChartBatch& operator=(const ChartBatch&) = delete;
    /// Waits for the files still being written.
    ~ChartBatch();
    /// Draws the charts of one scenario into `dir` as exportAll() describes; the last files may still be
    /// being written on return. False once anything failed (the reason comes from finish()).
    bool add(const ReportInput& input, const QString& dir, const ExportOptions& options,
             const std::vector<const SolutionChart*>& viewSettingsFrom = {});
    /// The same for several scenarios: their folders first, then the charts kind by kind (one chart of a
    /// kind draws each scenario in turn).
    bool addAll(const std::vector<BatchScenario>& scenarios, const ExportOptions& options,
                const std::vector<const SolutionChart*>& viewSettingsFrom = {});
    /// Waits for every file; false with the first translated reason when something was not written.
    bool finish(QString* error);

private:
    /// Draws the chart of `kind` for one scenario and writes its file or hands it to the pool.
    bool draw(ChartKind kind, const std::shared_ptr<const model::Solution>& solution,
              const std::vector<OverlayRun>& overlays, const QDir& folder, const ExportOptions& options,
              const std::vector<const SolutionChart*>& viewSettingsFrom);
    void writeReports(const ReportInput& input, std::shared_ptr<const model::Solution> solution,
                      const QJsonObject& reportKeys, const QDir& folder);
    /// Files written so far collected; whether the batch goes on (nothing has failed).
    bool goingOn();
    /// Waits for the file handed over longest ago; its error becomes the batch's unless it has one already.
    void finishOne();
    QThreadPool m_encoders; ///< PNG encoding and the files' writing, beside the drawing
    /// Each file being written, in the order it was handed over: the translated reason it failed, empty
    /// when written.
    std::deque<QFuture<QString>> m_writing;
    std::vector<QImage> m_ring;
    std::vector<QFuture<QString>> m_ringEncoded; ///< each image's last encoding and writing
    std::size_t m_drawn = 0;
    QString m_error;
    std::map<ChartKind, std::unique_ptr<SolutionChart>> m_charts; ///< one of each kind, drawn again
};

/// Every chart that applies to the solution (all of `options.charts` when that is given) plus report.json
/// and report.txt into `dir`. PNG files are encoded and written by a thread pool while the next chart is
/// drawn. Each chart takes the view settings of the chart
/// of its kind in `viewSettingsFrom` (the window's, see SolutionChart::copyViewSettings); the headless
/// export has none.
bool exportAll(const ReportInput& input, const QString& dir, const ExportOptions& options, QString* error,
               const std::vector<const SolutionChart*>& viewSettingsFrom = {},
               const std::vector<OverlayRun>& overlays = {});

} // namespace ascent::ui
