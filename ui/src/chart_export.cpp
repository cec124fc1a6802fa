#include "ascent/ui/chart_export.hpp"

#include "ascent/ui/atomic_file.hpp"

#include "ascent/ui/font_warmup.hpp"
#include "ascent/ui/process_memory.hpp"

#include "png_encoder.hpp"
#include <ascent/model/aerodynamics.hpp>

#include <QBuffer>
#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QImage>
#include <QJsonDocument>
#include <QPainter>
#include <QSvgGenerator>
#include <QTemporaryFile>
#include <QTextStream>
#include <QThread>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>
#include <deque>
#include <string_view>
#include <utility>

#if defined(Q_OS_LINUX)
#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#endif

namespace ascent::ui {

namespace {

bool saveBytes(const QString& path, const QByteArray& bytes, QString* error)
{
    return AtomicFile::write(path, bytes, error);
}

/// Lays the chart out at the export size without showing it on a screen.
void layOut(SolutionChart& chart, QSize size)
{
    chart.setAttribute(Qt::WA_DontShowOnScreen, true);
    chart.resize(size);
    if (!chart.isVisible())
        chart.show();
    chart.chart()->resize(size);
    chart.settleLayout();
}

} // namespace

bool prepareOutputFolder(const QString& dir, QString* error)
{
    QFileInfo info(dir);
    if (info.exists() && !info.isDir()) {
        if (error)
            *error = ChartExport::tr("%1: exists and is not a folder").arg(dir);
        return false;
    }
    if (!QDir().mkpath(dir)) {
        if (error)
            *error = ChartExport::tr("%1: the folder cannot be created").arg(dir);
        return false;
    }
    QTemporaryFile probe(QDir(dir).filePath(QStringLiteral(".ascent-write-test-XXXXXX")));
    if (!probe.open()) {
        if (error)
            *error = ChartExport::tr("%1: the folder is not writable").arg(dir);
        return false;
    }
    return true;
}

QString chartCsv(const SolutionChart& chart)
{
    const ChartTable t = chart.table();
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    const QChar separator =
        locale.decimalPoint() == QStringLiteral(",") ? QLatin1Char(';') : QLatin1Char(',');
    QString out;
    QTextStream s(&out);
    for (qsizetype k = 0; k < t.headers.size(); ++k) {
        QString h = t.headers[k];
        if (h.contains(separator) || h.contains(QLatin1Char('"')))
            h = u'"' + h.replace(QLatin1Char('"'), QStringLiteral("\"\"")) + u'"';
        s << (k ? QString(separator) : QString()) << h;
    }
    s << '\n';
    std::size_t rows = 0;
    for (const auto& c : t.columns)
        rows = std::max(rows, c.size());
    for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t k = 0; k < t.columns.size(); ++k) {
            if (k)
                s << separator;
            if (r < t.columns[k].size())
                s << locale.toString(t.columns[k][r], 'g', 15);
        }
        s << '\n';
    }
    return out;
}

bool exportChart(SolutionChart& chart, const QString& path, const ExportOptions& options, QString* error)
{
    if (options.format == u"csv")
        return saveBytes(path, chartCsv(chart).toUtf8(), error);
    layOut(chart, options.size);
    if (options.format == u"svg") {
        QByteArray bytes;
        {
            QBuffer buffer(&bytes);
            QSvgGenerator svg;
            svg.setOutputDevice(&buffer);
            svg.setSize(options.size);
            svg.setViewBox(QRect(QPoint(0, 0), options.size));
            svg.setTitle(chart.wholeTitle());
            svg.setDescription(QStringLiteral("Ascent"));
            QPainter painter(&svg);
            chart.render(&painter);
        }
        return saveBytes(path, bytes, error);
    }
    return writeChartPng(renderChart(chart, options.size), path, error);
}

QImage renderChart(SolutionChart& chart, QSize size)
{
    QImage image;
    renderChart(chart, size, image);
    return image;
}

void renderChart(SolutionChart& chart, QSize size, QImage& image)
{
    layOut(chart, size);
    // Opaque: the PNG is RGB, a quarter smaller to encode than RGBA.
    if (image.size() != size || image.format() != QImage::Format_RGB32)
        image = QImage(size, QImage::Format_RGB32);
    QPainter painter(&image);
    // White around the chart: drawn by the chart's backdrop with its background where it can, else filled
    // first, through the painter (a vectorised memory fill; QImage::fill converts pixel by pixel, 60
    // against 200–340 µs a 1200 × 800 image, measured side by side).
    if (!chart.coverImage(Qt::white))
        painter.fillRect(image.rect(), Qt::white);
    painter.setRenderHint(QPainter::Antialiasing);
    chart.render(&painter);
}

namespace {

/// Writes a PNG file's bytes from encodeChartPng (empty: the image could not be encoded) atomically.
bool savePng(const QByteArray& bytes, const QString& path, QString* error)
{
    if (bytes.isEmpty()) {
        if (error)
            *error = ChartExport::tr("%1: the image cannot be encoded").arg(path);
        return false;
    }
    return saveBytes(path, bytes, error);
}

} // namespace

bool writeChartPng(const QImage& image, const QString& path, QString* error)
{
    return savePng(encodeChartPng(image), path, error);
}

bool chartApplies(ChartKind kind, const model::Solution& s)
{
    const auto airAlongTheFlight = [&s] {
        return s.numerical && std::any_of(s.numerical->curves.mach.begin(), s.numerical->curves.mach.end(),
                                          [](const std::optional<double>& m) { return m.has_value(); });
    };
    switch (kind) {
    case ChartKind::VelocityAltitude:
        return s.timed;
    case ChartKind::PayloadRatioMap:
    case ChartKind::MassBudget:
        return true;
    case ChartKind::Staging:
        return s.vehicle.stages.size() >= 2;
    case ChartKind::Trajectory:
    case ChartKind::FlightHistory:
    case ChartKind::Losses:
        return s.numerical.has_value();
    case ChartKind::FlightConditions:
        return airAlongTheFlight() || s.features.pitchOver;
    case ChartKind::FlowRegime:
        return airAlongTheFlight();
    case ChartKind::Aerodynamics:
        // The polar of a stage that gives one (k or C_L*); a drag coefficient alone is no polar.
        return std::any_of(s.vehicle.stages.begin(), s.vehicle.stages.end(), model::hasPolar);
    }
    return false;
}

namespace {

/// Whether an export with these options writes the chart: the ones named, or else the ones that apply.
bool exported(ChartKind kind, const model::Solution& solution, const ExportOptions& options)
{
    return options.charts.isEmpty() ? chartApplies(kind, solution)
                                    : options.charts.contains(chartFileName(kind));
}

} // namespace

/// The kind of chart each process takes next, and whether either has failed (then the other stops too). In
/// memory the two share (an anonymous shared mapping made before the copy); lock-free atomics, which work
/// across processes.
struct ChartBatch::Shared {
    std::atomic<std::size_t> nextKind{0};
    std::atomic<bool> failed{false};
};
static_assert(std::atomic<std::size_t>::is_always_lock_free && std::atomic<bool>::is_always_lock_free);

ChartBatch::ChartBatch()
{
    // PNG: each chart is drawn here (widgets live in this thread) and encoded by a pool of the batch's own
    // while the next one is drawn. Not the global pool: Qt's raster engine hands large translucent fills
    // to it and waits, and the drawing would wait behind a whole PNG.
    m_encoders.setMaxThreadCount(std::max(1, QThread::idealThreadCount() - 1));
    // The files are written by another pool: a file is committed only once the disk has it (fdatasync,
    // 0.5-3 ms here), and an encoder waiting for that held its image, so the drawing waited for the disk
    // too (4-17 ms in an export of all examples, though the other process mostly had the core meanwhile).
    // Its threads mostly wait, so a few more than the cores.
    m_writers.setMaxThreadCount(3);
    // The images are reused from chart to chart: one for each encoder and the one drawn next, which is
    // never one still being encoded. Fresh memory is dear (a page fault per 4 KiB, see process_memory.hpp),
    // so the batch keeps no more of it than that.
    m_ring.resize(std::size_t(m_encoders.maxThreadCount()) + 1);
    m_ringEncoded.resize(m_ring.size());
}

ChartBatch::~ChartBatch()
{
    finish(nullptr);
    // Deleted by the event loop: a headless run ends without one (see main), so it spends no time tearing
    // the charts down one by one.
    for (auto& kept : m_charts)
        if (kept.second) // none kept for a chart with settings of its own
            kept.second.release()->deleteLater();
}

void ChartBatch::finishOne()
{
    const QString e = m_writing.front().result();
    m_writing.pop_front();
    if (m_error.isEmpty())
        m_error = e;
}

bool ChartBatch::goingOn()
{
    while (!m_writing.empty() && m_writing.front().isFinished())
        finishOne(); // a file of an earlier chart that failed stops the batch here
    if (!m_error.isEmpty() && m_shared)
        m_shared->failed = true;
    // A copy that has ended without saying that it did its part (killed): this process stops too.
    if (m_copyPid > 0 && !m_copyEnded && readCopy(false) && !m_copySaid.startsWith('+'))
        m_shared->failed = true;
    return m_error.isEmpty() && !(m_shared && m_shared->failed);
}

bool ChartBatch::draw(ChartKind kind, const std::shared_ptr<const model::Solution>& solution,
                      const QDir& folder, const ExportOptions& options,
                      const std::vector<const SolutionChart*>& viewSettingsFrom)
{
    // One chart of a kind draws every scenario of the batch (a chart drawn again draws what a new one would:
    // tst_chart_lines), unless it keeps settings of its own beyond the solution.
    std::unique_ptr<SolutionChart>& kept = m_charts[kind];
    std::unique_ptr<SolutionChart> made; // for this scenario only
    if (!kept) {
        made = makeChart(kind);
        if (!made->hasViewSettings())
            kept = std::move(made);
    }
    SolutionChart* chart = made ? made.get() : kept.get();
    for (const SolutionChart* from : viewSettingsFrom)
        if (from && from->kind() == kind)
            chart->copyViewSettings(*from);
    chart->setSolution(solution);
    const QString path = folder.filePath(chartFileName(kind) + u'.' + options.format);
    if (options.format != u"png")
        return exportChart(*chart, path, options, &m_error);
    // The image drawn next was last drawn ring-size charts ago: free once that one is encoded (its file
    // may still be being written).
    const std::size_t slot = m_drawn++ % m_ring.size();
    m_ringEncoded[slot].waitForFinished(); // at once for a default-constructed future
    if (!goingOn())
        return false;
    QImage& image = m_ring[slot];
    renderChart(*chart, options.size, image);
    const QImage* source = &image; // untouched here until its encoding is finished
    if (m_encodeHere)
        m_ringEncoded[slot] = QtFuture::makeReadyFuture(encodeChartPng(*source));
    else
        m_ringEncoded[slot] = QtConcurrent::run(&m_encoders, [source] { return encodeChartPng(*source); });
    m_writing.push_back(m_ringEncoded[slot].then(&m_writers, [path](const QByteArray& bytes) {
        QString e;
        savePng(bytes, path, &e);
        return e;
    }));
    return true;
}

void ChartBatch::writeReports(const ReportInput& input, std::shared_ptr<const model::Solution> solution,
                              const QDir& folder)
{
    // Made and written beside the drawing as well, from copies of their own (the texts took 1-1.5 ms a
    // scenario, and each file's commit waits for the disk): Report, the translators and QLocale are safe to
    // use from another thread.
    m_writing.push_back(QtConcurrent::run(
        &m_writers, [scenario = input.scenario, solution = std::move(solution), exampleId = input.exampleId,
                     warnings = input.warnings, jsonPath = folder.filePath(QStringLiteral("report.json")),
                     textPath = folder.filePath(QStringLiteral("report.txt"))] {
            const ReportInput own{scenario, *solution, exampleId, warnings};
            QString e;
            if (saveBytes(jsonPath, QJsonDocument(Report::json(own)).toJson(QJsonDocument::Indented), &e))
                saveBytes(textPath, Report::text(own).toUtf8(), &e);
            return e;
        }));
}

bool ChartBatch::add(const ReportInput& input, const QString& dir, const ExportOptions& options,
                     const std::vector<const SolutionChart*>& viewSettingsFrom)
{
    return addAll({{input, dir}}, options, Processes::One, viewSettingsFrom);
}

bool ChartBatch::addAll(const std::vector<BatchScenario>& scenarios, const ExportOptions& options,
                        Processes processes, const std::vector<const SolutionChart*>& viewSettingsFrom)
{
    if (!goingOn())
        return false;
    std::vector<QDir> folders;
    for (const BatchScenario& s : scenarios) {
        if (!prepareOutputFolder(s.dir, &m_error))
            return false;
        folders.emplace_back(s.dir);
    }
    // One copy of each solution that the charts drawing it share (not one a chart).
    std::vector<std::shared_ptr<const model::Solution>> solutions;
    for (const BatchScenario& s : scenarios)
        solutions.push_back(s.solution && s.solution.get() == &s.input.solution
                                ? s.solution
                                : std::make_shared<const model::Solution>(s.input.solution));
    // The kinds to draw, each with the scenarios it is drawn for, in the order of the window's tabs.
    std::vector<std::pair<ChartKind, std::vector<std::size_t>>> kinds;
    for (ChartKind kind : allChartKinds()) {
        std::vector<std::size_t> drawnFor;
        for (std::size_t i = 0; i < scenarios.size(); ++i)
            if (exported(kind, scenarios[i].input.solution, options))
                drawnFor.push_back(i);
        if (!drawnFor.empty())
            kinds.emplace_back(kind, std::move(drawnFor));
    }
    // A copy where it has a kind to take, made before the first chart. Made after it, the copy would share
    // what the first chart set up (its fonts, Qt Charts' first use), but the other core would idle while it
    // is drawn: 173 against 161 ms (median of 30 interleaved runs).
    if (processes == Processes::TwoProcesses && !m_shared && kinds.size() >= 2) {
        finishReadingFontConfiguration(); // its thread would keep the copy from being made
        startCopy();
        // Two processes keep two cores busy: there each encodes its charts itself, between drawing them, in
        // one image. An encoder beside the drawing took a second image, 4 MB of memory new to the process
        // (a 2 MiB page costs 0.1 ms here, and up to 3 ms where the machine has not used that memory
        // lately): 99 against 108 ms on such memory, the same otherwise (medians of 20 interleaved runs).
        // With more cores the encoders have cores of their own.
        if (m_shared && m_drawn == 0 && QThread::idealThreadCount() <= 2) {
            m_encodeHere = true;
            m_ring.resize(1);
            m_ringEncoded.resize(1);
        }
    }
    // The reports by this process, first: written while the charts are drawn (at the end, their commits
    // were the last thing the export waited for).
    if (!m_isCopy)
        for (std::size_t i = 0; i < scenarios.size(); ++i)
            writeReports(scenarios[i].input, solutions[i], folders[i]);
    std::size_t nextHere = 0;
    const auto take = [&] { return m_shared ? m_shared->nextKind.fetch_add(1) : nextHere++; };
    for (std::size_t k = take(); k < kinds.size(); k = take()) {
        for (std::size_t i : kinds[k].second) {
            if (!goingOn())
                break;
            if (m_isCopy)
                m_copyDrew << QDir(scenarios[i].dir).dirName() + u'/' + chartFileName(kinds[k].first);
            if (!draw(kinds[k].first, solutions[i], folders[i], options, viewSettingsFrom)) {
                goingOn(); // tells the other process
                break;
            }
        }
    }
    if (m_isCopy)
        endCopy();
    return goingOn();
}

namespace {

/// Whether a copy of this process made now by fork() could go on drawing (see ChartBatch).
bool copyCanDraw()
{
#if defined(Q_OS_LINUX)
    const QString platform = QGuiApplication::platformName();
    if (platform != u"offscreen" && platform != u"minimal")
        return false;
    if (QThread::idealThreadCount() < 2)
        return false; // one core: a copy would only add its faults and its start

    const auto entries = [](const char* folder, const auto& counts) {
        DIR* dir = opendir(folder);
        if (!dir)
            return -1;
        int n = 0;
        while (const dirent* entry = readdir(dir))
            n += entry->d_name[0] != '.' && counts(dirfd(dir), entry->d_name);
        closedir(dir);
        return n;
    };
    if (entries("/proc/self/task", [](int, const char*) { return true; }) != 1)
        return false;
    // No socket open either, but for standard input and output (streams the two may share as they share
    // stderr): a connection (a platform theme's display or D-Bus) shared by the two would carry both one's
    // and the other's messages.
    return entries("/proc/self/fd", [](int at, const char* name) {
               if (std::atoi(name) <= 2)
                   return false;
               char target[64];
               const ssize_t n = readlinkat(at, name, target, sizeof target - 1);
               return n > 0 && std::string_view(target, std::size_t(n)).starts_with("socket:");
           }) == 0;
#else
    return false;
#endif
}

} // namespace

void ChartBatch::startCopy()
{
#if defined(Q_OS_LINUX)
    if (!copyCanDraw())
        return;
    void* memory = mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (memory == MAP_FAILED)
        return;
    int ends[2];
    if (pipe2(ends, O_CLOEXEC) != 0) {
        munmap(memory, sizeof(Shared));
        return;
    }
    auto* shared = new (memory) Shared;
    std::fflush(nullptr); // output still buffered would be written by both
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) { // everything drawn here
        close(ends[0]);
        close(ends[1]);
        munmap(memory, sizeof(Shared));
        return;
    }
    m_shared = shared;
    unshareHeap(); // in both
    if (pid == 0) {
        m_isCopy = true;
        close(ends[0]);
        m_copyPipe = ends[1];
        // Ends with the process that made it, should that one be killed (its files are written whole or not
        // at all either way).
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent)
            _exit(1);
    } else {
        close(ends[1]);
        m_copyPid = pid;
        m_copyPipe = ends[0];
        qDebug("ascent: the charts are drawn by two processes (%d and %d)", int(getpid()), int(pid));
    }
#endif
}

void ChartBatch::endCopy()
{
#if defined(Q_OS_LINUX)
    while (!m_writing.empty())
        finishOne();
    qDebug("ascent: the copy drew %s", qPrintable(m_copyDrew.join(QStringLiteral(", "))));
    // '+' when its part is written, else '-' and the reason: the process that made it reads an end without
    // either as the copy's death (its exit status may be gone: SIGCHLD ignored reaps it unseen).
    const QByteArray said = (m_error.isEmpty() ? QByteArray("+") : "-" + m_error.toUtf8());
    for (qsizetype at = 0; at < said.size();) {
        const ssize_t n = ::write(m_copyPipe, said.constData() + at, std::size_t(said.size() - at));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            break;
        at += n;
    }
    // Out without tearing anything down: the objects are the other process's as well (see main).
    _exit(m_error.isEmpty() ? 0 : 1);
#else
    std::abort(); // no copy is made here
#endif
}

bool ChartBatch::readCopy(bool wait)
{
#if defined(Q_OS_LINUX)
    for (;;) {
        if (!wait) {
            pollfd ready{m_copyPipe, POLLIN, 0};
            if (poll(&ready, 1, 0) <= 0)
                return false; // nothing yet
        }
        char buffer[512];
        const ssize_t n = ::read(m_copyPipe, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) { // the copy's end closed (or the pipe failed): it has ended
            m_copyEnded = true;
            return true;
        }
        m_copySaid.append(buffer, n);
    }
#else
    Q_UNUSED(wait);
    return true;
#endif
}

void ChartBatch::waitForCopy()
{
#if defined(Q_OS_LINUX)
    if (m_copyPid < 0)
        return;
    if (!m_copyEnded)
        readCopy(true);
    close(m_copyPipe);
    // Reaped; its status says nothing its record does not (and is lost where SIGCHLD is ignored).
    while (waitpid(m_copyPid, nullptr, 0) < 0 && errno == EINTR) {
    }
    if (m_error.isEmpty() && !m_copySaid.startsWith('+')) {
        m_error = m_copySaid.startsWith('-') && m_copySaid.size() > 1
                      ? QString::fromUtf8(m_copySaid.mid(1))
                      : ChartExport::tr(
                            "a process drawing the charts ended unexpectedly: some of them were not written");
    }
    munmap(m_shared, sizeof(Shared));
    m_shared = nullptr;
    m_copyPid = -1;
    m_copyPipe = -1;
    m_copyEnded = false;
    m_copySaid.clear();
#endif
}

bool ChartBatch::finish(QString* error)
{
    while (!m_writing.empty())
        finishOne();
    waitForCopy();
    if (!m_error.isEmpty() && error)
        *error = m_error;
    return m_error.isEmpty();
}

bool exportAll(const ReportInput& input, const QString& dir, const ExportOptions& options, QString* error,
               const std::vector<const SolutionChart*>& viewSettingsFrom)
{
    ChartBatch batch;
    const bool added = batch.add(input, dir, options, viewSettingsFrom);
    return batch.finish(error) && added;
}

} // namespace ascent::ui
