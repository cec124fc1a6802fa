#include "ascent/ui/chart_export.hpp"

#include "ascent/ui/atomic_file.hpp"

#include "png_encoder.hpp"
#include <ascent/model/aerodynamics.hpp>

#include <QBuffer>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QJsonDocument>
#include <QPainter>
#include <QSvgGenerator>
#include <QTemporaryFile>
#include <QTextStream>
#include <QThread>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>

#include <deque>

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
    // White through the painter: its fill is a vectorised memory fill, QImage::fill converts pixel by pixel
    // (60 against 200–340 µs a 1200 × 800 image, measured side by side).
    painter.fillRect(image.rect(), Qt::white);
    painter.setRenderHint(QPainter::Antialiasing);
    chart.render(&painter);
}

bool writeChartPng(const QImage& image, const QString& path, QString* error)
{
    const QByteArray bytes = encodeChartPng(image);
    if (bytes.isEmpty()) {
        if (error)
            *error = ChartExport::tr("%1: the image cannot be encoded").arg(path);
        return false;
    }
    return saveBytes(path, bytes, error);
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

ChartBatch::ChartBatch()
{
    // PNG: each chart is drawn here (widgets live in this thread) and encoded and written by a pool of the
    // batch's own while the next one is drawn. Not the global pool: Qt's raster engine hands large
    // translucent fills to it and waits, and the drawing would wait behind a whole PNG.
    m_encoders.setMaxThreadCount(std::max(1, QThread::idealThreadCount() - 1));
    // The images are reused from chart to chart: one for each encoder and the one drawn next, which is
    // never one still being encoded. Fresh memory is dear (a page fault per 4 KiB, see process_memory.hpp),
    // so the batch keeps no more of it than that.
    m_ring.resize(std::size_t(m_encoders.maxThreadCount()) + 1);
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
    const QString e = m_writing.front().done.result();
    m_imagesWritten -= m_writing.front().image;
    m_writing.pop_front();
    if (m_error.isEmpty())
        m_error = e;
}

bool ChartBatch::add(const ReportInput& input, const QString& dir, const ExportOptions& options,
                     const std::vector<const SolutionChart*>& viewSettingsFrom)
{
    while (!m_writing.empty() && m_writing.front().done.isFinished())
        finishOne(); // a file of an earlier scenario that failed stops the batch here
    if (!m_error.isEmpty())
        return false;
    if (!prepareOutputFolder(dir, &m_error))
        return false;
    const QDir folder(dir);
    for (ChartKind kind : allChartKinds()) {
        if (!exported(kind, input.solution, options))
            continue;
        // One chart of a kind draws every example of the batch (a chart drawn again draws what a new one
        // would: tst_chart_lines), unless it keeps settings of its own beyond the solution.
        std::unique_ptr<SolutionChart>& kept = m_charts[kind];
        std::unique_ptr<SolutionChart> made; // for this example only
        if (!kept) {
            made = makeChart(kind);
            if (!made->hasViewSettings())
                kept = std::move(made);
        }
        SolutionChart* chart = made ? made.get() : kept.get();
        for (const SolutionChart* from : viewSettingsFrom)
            if (from && from->kind() == kind)
                chart->copyViewSettings(*from);
        chart->setSolution(input.solution);
        const QString path = folder.filePath(chartFileName(kind) + u'.' + options.format);
        if (options.format != u"png") {
            if (!exportChart(*chart, path, options, &m_error))
                return false;
            continue;
        }
        // The image drawn next was last drawn ring-size charts ago: free once fewer are being written.
        while (m_imagesWritten >= m_ring.size())
            finishOne();
        if (!m_error.isEmpty())
            return false;
        QImage& image = m_ring[m_drawn++ % m_ring.size()];
        renderChart(*chart, options.size, image);
        const QImage* source = &image; // untouched here until its future is finished
        m_writing.push_back({QtConcurrent::run(&m_encoders,
                                               [source, path] {
                                                   QString e;
                                                   writeChartPng(*source, path, &e);
                                                   return e;
                                               }),
                             true});
        ++m_imagesWritten;
    }
    // The reports are written beside the drawing as well: each file's commit waits for the disk (1-2 ms).
    m_writing.push_back(
        {QtConcurrent::run(&m_encoders,
                           [json = QJsonDocument(Report::json(input)).toJson(QJsonDocument::Indented),
                            text = Report::text(input).toUtf8(),
                            jsonPath = folder.filePath(QStringLiteral("report.json")),
                            textPath = folder.filePath(QStringLiteral("report.txt"))] {
                               QString e;
                               if (saveBytes(jsonPath, json, &e))
                                   saveBytes(textPath, text, &e);
                               return e;
                           }),
         false});
    return true;
}

bool ChartBatch::finish(QString* error)
{
    while (!m_writing.empty())
        finishOne();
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
