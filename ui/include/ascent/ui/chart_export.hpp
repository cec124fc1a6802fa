#pragma once
// Writing charts and reports to files: the window's Export and the headless --export-charts share this.
#include "ascent/ui/charts/solution_chart.hpp"
#include "ascent/ui/report.hpp"

#include <QDir>
#include <QFuture>
#include <QImage>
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
    QString format = QStringLiteral("png"); ///< png | svg | csv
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

/// The chart's CSV text in the current language (Czech: ';' between fields and decimal commas).
QString chartCsv(const SolutionChart& chart);

/// One scenario of a batch and the folder its files go to.
struct BatchScenario {
    ReportInput input;
    QString dir;
    /// input.solution where the caller keeps it so: shared by the charts as it is (else they share a copy).
    std::shared_ptr<const model::Solution> solution = {};
};

/// Exports of several scenarios whose PNG files are encoded and written by a thread pool while the next chart
/// is drawn (the headless --example all is one batch). With addAll() and `TwoProcesses`, the charts are
/// drawn by two processes on two cores: this one and a copy of it made with fork() before the first chart
/// (Qt's set-up and the font configuration are shared, not made again); each takes the next kind of chart
/// not yet taken (through memory the two share) and draws it for every scenario. The copy is made only
/// where it can draw safely: this process runs a single thread at that point (a copy has only the calling
/// thread, so a thread pool's workers would be missing and a lock another thread holds would never be
/// released), draws offscreen, has no socket open but stdin, stdout and stderr (no display or D-Bus
/// connection shared), and has two cores or more. Otherwise everything is drawn here. The copy ends by
/// writing '+' or '-' and its error through a pipe: a copy that ends without either (killed) fails the batch.
class ChartBatch {
public:
    enum class Processes { One, TwoProcesses };
    ChartBatch();
    ChartBatch(const ChartBatch&) = delete;
    ChartBatch& operator=(const ChartBatch&) = delete;
    /// Waits for the files still being written, and for the copy.
    ~ChartBatch();
    /// Draws the charts of one scenario into `dir` as exportAll() describes; the last PNG files may still be
    /// being written on return. False once anything failed (the reason comes from finish()).
    bool add(const ReportInput& input, const QString& dir, const ExportOptions& options,
             const std::vector<const SolutionChart*>& viewSettingsFrom = {});
    /// The same for several scenarios: their folders first, then the charts kind by kind (one chart of a
    /// kind draws each scenario in turn), the reports written by this process meanwhile.
    bool addAll(const std::vector<BatchScenario>& scenarios, const ExportOptions& options,
                Processes processes = Processes::One,
                const std::vector<const SolutionChart*>& viewSettingsFrom = {});
    /// Waits for every file, the copy's too; false with the first translated reason when something was not
    /// written.
    bool finish(QString* error);

private:
    struct Shared; ///< what this process and its copy share: the next kind to take, whether one failed
    /// Draws the chart of `kind` for one scenario and writes its file or hands it to the encoders.
    bool draw(ChartKind kind, const std::shared_ptr<const model::Solution>& solution, const QDir& folder,
              const ExportOptions& options, const std::vector<const SolutionChart*>& viewSettingsFrom);
    void writeReports(const ReportInput& input, std::shared_ptr<const model::Solution> solution,
                      const QDir& folder);
    /// Makes the copy where it can draw safely (see the class); nothing otherwise.
    void startCopy();
    /// In the copy: waits for its files, tells this process its error, and ends the copy.
    [[noreturn]] void endCopy();
    /// In this process: reads what the copy has written so far, or with `wait` until it ends; whether it has
    /// ended.
    bool readCopy(bool wait);
    /// In this process: waits for the copy to end; its error becomes the batch's unless it has one already.
    void waitForCopy();
    /// Files written so far collected; whether the batch goes on (no error here nor in the copy).
    bool goingOn();
    /// Waits for the file written longest ago; its error becomes the batch's unless it has one already.
    void finishOne();
    QThreadPool m_encoders; ///< PNG encoding, beside the drawing
    QThreadPool m_writers;  ///< the files' writing and commits (waits for the disk, see the constructor)
    /// Each file being written, in the order it was handed over: the translated reason it failed, empty
    /// when written.
    std::deque<QFuture<QString>> m_writing;
    std::vector<QImage> m_ring;
    std::vector<QFuture<QByteArray>> m_ringEncoded; ///< each image's last encoding (its PNG bytes)
    std::size_t m_drawn = 0;
    bool m_encodeHere = false; ///< each image encoded by the drawing thread (see addAll), else by the pool
    QString m_error;
    std::map<ChartKind, std::unique_ptr<SolutionChart>> m_charts; ///< one of each kind, drawn again
    Shared* m_shared = nullptr;                                   ///< while there is a copy
    bool m_isCopy = false;                                        ///< this process is the copy
    int m_copyPid = -1;                                           ///< in the process that made the copy
    int m_copyPipe = -1;      ///< the copy's error: written by the copy, read by the process that made it
    QStringList m_copyDrew;   ///< in the copy: folder/chart of what it drew (said with ASCENT_DEBUG)
    bool m_copyEnded = false; ///< the copy's end of the pipe is closed: it has ended
    QByteArray m_copySaid;    ///< what the copy wrote: '+', or '-' and the reason it failed
};

/// Every chart that applies to the solution (all of `options.charts` when that is given) plus report.json
/// and report.txt into `dir`. PNG files are encoded and written by the thread pool while the next chart is
/// drawn. Each chart takes the view settings of the chart
/// of its kind in `viewSettingsFrom` (the window's, see SolutionChart::copyViewSettings); the headless
/// export has none.
bool exportAll(const ReportInput& input, const QString& dir, const ExportOptions& options, QString* error,
               const std::vector<const SolutionChart*>& viewSettingsFrom = {});

} // namespace ascent::ui
