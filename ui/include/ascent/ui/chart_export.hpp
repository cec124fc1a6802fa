#pragma once
// Writing charts and reports to files: the window's Export and the headless --export-charts share this.
#include "ascent/ui/charts/solution_chart.hpp"
#include "ascent/ui/report.hpp"

#include <QSize>
#include <QString>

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

/// The chart's CSV text in the current language (Czech: ';' between fields and decimal commas).
QString chartCsv(const SolutionChart& chart);

/// Every chart plus report.json and report.txt into `dir`. Each chart takes the view settings of the chart
/// of its kind in `viewSettingsFrom` (the window's, see SolutionChart::copyViewSettings); the headless
/// export has none.
bool exportAll(const ReportInput& input, const QString& dir, const ExportOptions& options, QString* error,
               const std::vector<const SolutionChart*>& viewSettingsFrom = {});

} // namespace ascent::ui
