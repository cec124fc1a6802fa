#include "ascent/ui/chart_export.hpp"

#include "ascent/ui/atomic_file.hpp"

#include <QBuffer>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QJsonDocument>
#include <QPainter>
#include <QSvgGenerator>
#include <QTemporaryFile>
#include <QTextStream>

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
            svg.setTitle(chart.chart()->title());
            svg.setDescription(QStringLiteral("Ascent"));
            QPainter painter(&svg);
            chart.render(&painter);
        }
        return saveBytes(path, bytes, error);
    }
    QImage image(options.size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        chart.render(&painter);
    }
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    // Less compression than Qt's default: charts are flat colour, the files grow by a fifth and write faster.
    if (!image.save(&buffer, "PNG", 80)) {
        if (error)
            *error = ChartExport::tr("%1: the image cannot be encoded").arg(path);
        return false;
    }
    return saveBytes(path, bytes, error);
}

bool exportAll(const ReportInput& input, const QString& dir, const ExportOptions& options, QString* error,
               const std::vector<const SolutionChart*>& viewSettingsFrom)
{
    if (!prepareOutputFolder(dir, error))
        return false;
    const QDir folder(dir);
    for (ChartKind kind : allChartKinds()) {
        if (!options.charts.isEmpty() && !options.charts.contains(chartFileName(kind)))
            continue;
        const auto chart = makeChart(kind);
        for (const SolutionChart* from : viewSettingsFrom)
            if (from && from->kind() == kind)
                chart->copyViewSettings(*from);
        chart->setSolution(input.solution);
        if (!exportChart(*chart, folder.filePath(chartFileName(kind) + u'.' + options.format), options,
                         error))
            return false;
    }
    return saveBytes(folder.filePath(QStringLiteral("report.json")),
                     QJsonDocument(Report::json(input)).toJson(QJsonDocument::Indented), error) &&
           saveBytes(folder.filePath(QStringLiteral("report.txt")), Report::text(input).toUtf8(), error);
}

} // namespace ascent::ui
