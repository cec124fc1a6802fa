#include <ascent/charts/chart_export.hpp>

#include <ascent/document/atomic_file.hpp>

#include "png_encoder.hpp"
#include <ascent/model/aerodynamics.hpp>

#include <QBuffer>
#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QPainter>
#include <QPalette>
#include <QStyle>
#include <QStyleFactory>
#include <QSvgGenerator>
#include <QTemporaryFile>
#include <QTextStream>
#include <QThread>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>

#include <deque>
#include <memory>
#include <utility>

namespace ascent::ui {

namespace {

bool saveBytes(const QString& path, const QByteArray& bytes, QString* error)
{
    return AtomicFile::write(path, bytes, error);
}

/// The palette every export is drawn in, whatever the desktop's theme: Fusion's light one (white base).
const QPalette& exportPalette()
{
    static const QPalette light = [] {
        const std::unique_ptr<QStyle> fusion(QStyleFactory::create(QStringLiteral("fusion")));
        QPalette p = fusion ? fusion->standardPalette() : QPalette(QColor(0xef, 0xef, 0xef));
        p.setColor(QPalette::Base, Qt::white);
        return p;
    }();
    return light;
}

/// Lays the chart out at the export size without showing it on a screen, in the light palette.
void layOut(SolutionChart& chart, QSize size)
{
    if (chart.palette() != exportPalette())
        chart.setPalette(exportPalette());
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

QString chartCsv(const SolutionChart& chart, CsvDialect dialect)
{
    return toCsv(chart.table(), dialect);
}

QString chartTsv(const SolutionChart& chart)
{
    return toTsv(chart.table());
}

bool exportChart(SolutionChart& chart, const QString& path, const ExportOptions& options, QString* error)
{
    if (options.format == u"csv" || options.format == u"csv-local")
        return saveBytes(
            path,
            chartCsv(chart, options.format == u"csv" ? CsvDialect::Machine : CsvDialect::Local).toUtf8(),
            error);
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
    painter.fillRect(image.rect(), Qt::white); // around the chart's rounded background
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
    case ChartKind::Orbit:
        return s.orbit.has_value();
    case ChartKind::FlightConditions:
        return airAlongTheFlight() || s.features.pitchOver;
    case ChartKind::FlowRegime:
        return airAlongTheFlight();
    case ChartKind::Aerodynamics:
        // The polar of a stage that gives one (k or C_L*); a drag coefficient alone is no polar.
        return std::any_of(s.vehicle.stages.begin(), s.vehicle.stages.end(), model::hasPolar);
    case ChartKind::Sweep: // drawn from a sweep, not from one solution
        return false;
    }
    return false;
}

QString whyChartDoesNotApply(ChartKind kind, const model::Solution& s)
{
    if (chartApplies(kind, s))
        return {};
    switch (kind) {
    case ChartKind::VelocityAltitude:
        return ChartExport::tr("V(t) and h(t) need the propellant mass flow ṁ_P of every stage.");
    case ChartKind::Staging:
        return ChartExport::tr("Staging needs two stages or more.");
    case ChartKind::Trajectory:
    case ChartKind::FlightHistory:
    case ChartKind::Losses:
        return ChartExport::tr("This chart needs the numerical flight: every stage needs its propellant mass "
                               "flow ṁ_P.");
    case ChartKind::Orbit:
        return ChartExport::tr(
            "The orbit needs inverse-square gravity and a numerical flight that reaches its "
            "final burnout.");
    case ChartKind::FlightConditions:
        return ChartExport::tr("The flight conditions need an atmosphere (US 1976) along the flight, or a "
                               "gravity turn.");
    case ChartKind::FlowRegime:
        return ChartExport::tr("The flow regime needs an atmosphere (US 1976) along the flight.");
    case ChartKind::Aerodynamics:
        return ChartExport::tr("No stage gives a polar (k or C_L*).");
    case ChartKind::Sweep:
        return ChartExport::tr("The results of a sweep are drawn from the sweep's variants.");
    case ChartKind::PayloadRatioMap:
    case ChartKind::MassBudget:
        break;
    }
    return {};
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
    // batch's own while the next one is drawn. Not the global pool: Qt's raster engine hands large fills to
    // that one and waits, and the drawing would wait behind a whole PNG.
    m_encoders.setMaxThreadCount(std::max(1, QThread::idealThreadCount() - 1));
    // The images are reused from chart to chart: one for each encoder and the one drawn next, which is
    // never one still being encoded, so the batch keeps no more image memory than that.
    m_ring.resize(std::size_t(m_encoders.maxThreadCount()) + 1);
    m_ringEncoded.resize(m_ring.size());
}

ChartBatch::~ChartBatch()
{
    finish(nullptr);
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
    return m_error.isEmpty();
}

bool ChartBatch::draw(ChartKind kind, const std::shared_ptr<const model::Solution>& solution,
                      const std::vector<OverlayRun>& overlays, const QDir& folder,
                      const ExportOptions& options, const std::vector<const SolutionChart*>& viewSettingsFrom)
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
    chart->setOverlays(overlays);
    chart->setSolution(solution);
    const QString suffix = options.format == u"csv-local" ? QStringLiteral("csv") : options.format;
    const QString path = folder.filePath(chartFileName(kind) + u'.' + suffix);
    if (options.format != u"png")
        return exportChart(*chart, path, options, &m_error);
    // The image drawn next was last drawn ring-size charts ago: free once that one is encoded.
    const std::size_t slot = m_drawn++ % m_ring.size();
    m_ringEncoded[slot].waitForFinished(); // at once for a default-constructed future
    if (!goingOn())
        return false;
    QImage& image = m_ring[slot];
    renderChart(*chart, options.size, image);
    const QImage* source = &image; // untouched here until its encoding is finished
    m_ringEncoded[slot] = QtConcurrent::run(&m_encoders, [source, path] {
        QString e;
        savePng(encodeChartPng(*source), path, &e);
        return e;
    });
    m_writing.push_back(m_ringEncoded[slot]);
    return true;
}

void ChartBatch::writeReports(const ReportInput& input, std::shared_ptr<const model::Solution> solution,
                              const QJsonObject& reportKeys, const QDir& folder)
{
    // Made and written by the pool beside the drawing, from copies of their own: Report, the translators
    // and QLocale are safe to use from another thread.
    m_writing.push_back(
        QtConcurrent::run(&m_encoders, [scenario = input.scenario, solution = std::move(solution),
                                        exampleId = input.exampleId, warnings = input.warnings, reportKeys,
                                        jsonPath = folder.filePath(QStringLiteral("report.json")),
                                        textPath = folder.filePath(QStringLiteral("report.txt"))] {
            const ReportInput own{scenario, *solution, exampleId, warnings};
            QString e;
            QJsonObject report = Report::json(own);
            for (auto it = reportKeys.begin(); it != reportKeys.end(); ++it)
                report.insert(it.key(), it.value());
            if (saveBytes(jsonPath, QJsonDocument(report).toJson(QJsonDocument::Indented), &e))
                saveBytes(textPath, Report::text(own).toUtf8(), &e);
            return e;
        }));
}

bool ChartBatch::add(const ReportInput& input, const QString& dir, const ExportOptions& options,
                     const std::vector<const SolutionChart*>& viewSettingsFrom)
{
    return addAll({{input, dir}}, options, viewSettingsFrom);
}

bool ChartBatch::addAll(const std::vector<BatchScenario>& scenarios, const ExportOptions& options,
                        const std::vector<const SolutionChart*>& viewSettingsFrom)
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
    for (std::size_t i = 0; i < scenarios.size(); ++i)
        writeReports(scenarios[i].input, solutions[i], scenarios[i].reportKeys, folders[i]);
    // Kind by kind, in the order of the window's tabs: one chart of a kind draws each scenario in turn.
    for (ChartKind kind : allChartKinds())
        for (std::size_t i = 0; i < scenarios.size(); ++i)
            if (exported(kind, scenarios[i].input.solution, options))
                if (!goingOn() ||
                    !draw(kind, solutions[i], scenarios[i].overlays, folders[i], options, viewSettingsFrom)) {
                    goingOn();
                    return false;
                }
    return goingOn();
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
               const std::vector<const SolutionChart*>& viewSettingsFrom,
               const std::vector<OverlayRun>& overlays)
{
    ChartBatch batch;
    BatchScenario scenario{input, dir};
    scenario.overlays = overlays;
    const bool added = batch.addAll({scenario}, options, viewSettingsFrom);
    return batch.finish(error) && added;
}

} // namespace ascent::ui
