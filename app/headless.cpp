#include "headless.hpp"

#include <ascent/charts/chart_export.hpp>
#include <ascent/charts/sweep_chart.hpp>
#include <ascent/document/atomic_file.hpp>
#include <ascent/document/flight_data.hpp>
#include <ascent/document/messages.hpp>
#include <ascent/document/report.hpp>
#include <ascent/document/scenario_file.hpp>
#include <ascent/document/sweep.hpp>
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>
#include <ascent/widgets/main_window.hpp>
#include <ascent/widgets/worked_solution_view.hpp>

#include <QBuffer>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryFile>
#include <QTextStream>

#include <cstdio>
#include <memory>

namespace ascent::app {

namespace {

class Headless {
    Q_DECLARE_TR_FUNCTIONS(Headless)
public:
    static int fail(const QString& message)
    {
        QTextStream(stderr) << "ascent: " << message << '\n';
        return 2;
    }
};

/// The legend's name of a scenario of --compare: "Example 4.3" for a book's example, else its file's name
/// without the scenario suffix.
QString runName(const QString& given)
{
    if (model::textbookExample(given.toStdString()))
        return Headless::tr("Example %1").arg(given);
    QString name = QFileInfo(given).fileName();
    for (const QLatin1String suffix : {QLatin1String(".ascent.json"), QLatin1String(".json")})
        if (name.endsWith(suffix, Qt::CaseInsensitive)) {
            name.chop(suffix.size());
            break;
        }
    return name.isEmpty() ? given : name;
}

/// Whether the worked solution can be written where the job asks, checked before anything is written: an
/// export whose page then failed would leave its charts without it. The page's folder exists and takes a
/// file, or is the export's folder, which the export makes.
bool solutionPathUsable(const Job& job, QString& error)
{
    const QFileInfo file(job.workedSolutionPath);
    const QString shown = QDir::toNativeSeparators(job.workedSolutionPath);
    if (file.isDir()) {
        error = Headless::tr("%1: is a folder, not a file").arg(shown);
        return false;
    }
    const QDir folder = file.absoluteDir();
    if (!folder.exists()) {
        if (job.kind == Job::Kind::ExportCharts &&
            QDir::cleanPath(QDir(job.exportDir).absolutePath()) == QDir::cleanPath(folder.absolutePath()))
            return true;
    } else if (QTemporaryFile probe(folder.filePath(QStringLiteral(".ascent-write-test-XXXXXX")));
               probe.open()) {
        return true;
    }
    error = Headless::tr("%1: cannot be saved: its folder does not exist or is not writable").arg(shown);
    return false;
}

struct Loaded {
    model::Scenario scenario;
    std::optional<std::string> exampleId;
    QStringList warnings;
};

/// The scenario of the job, or an error line.
std::optional<Loaded> load(const Job& job, const QString& exampleId, QString& error)
{
    Loaded l;
    if (!exampleId.isEmpty()) {
        const auto e = model::textbookExample(exampleId.toStdString());
        l.scenario = e->scenario;
        l.exampleId = e->id;
        return l;
    }
    ui::ScenarioReadResult r = ui::ScenarioFile::read(job.scenarioPath);
    if (!r.scenario) {
        error = r.error;
        return std::nullopt;
    }
    l.scenario = *r.scenario;
    l.warnings = r.warnings;
    return l;
}

/// A message about a value, after the name of the file it is in (as the file's syntax errors are); an
/// example's as it is.
QString inFile(const Job& job, const QString& exampleId, const QString& message)
{
    if (!exampleId.isEmpty() || job.scenarioPath.isEmpty())
        return message;
    return QStringLiteral("%1: %2").arg(
        job.scenarioPath == u"-" ? ui::ScenarioFile::tr("standard input") : job.scenarioPath, message);
}

/// What reading the file and solving found worth saying, a line each on stderr.
void printWarnings(const Job& job, const QString& exampleId, const Loaded& loaded,
                   const model::Solution& solution)
{
    for (const QString& w : loaded.warnings)
        QTextStream(stderr) << "ascent: " << Headless::tr("warning: %1").arg(w) << '\n';
    for (const model::Issue& w : solution.warnings)
        QTextStream(stderr)
            << "ascent: "
            << Headless::tr("warning: %1").arg(inFile(job, exampleId, ui::Messages::describe(w))) << '\n';
}

int listExamples()
{
    QTextStream out(stdout);
    for (const model::TextbookExample& e : model::textbookExamples())
        out << QString::fromStdString(e.id) << '\t' << ui::Report::exampleTitle(e.id) << '\n';
    return 0;
}

} // namespace

int checkScreenshotInput(const Job& job)
{
    if (job.scenarioPath.isEmpty())
        return 0; // an example, or the scenario the window starts with
    QString error;
    const auto loaded = load(job, {}, error);
    if (!loaded)
        return Headless::fail(error);
    const model::Solution solution = model::solve(loaded->scenario);
    if (!solution.ok())
        return Headless::fail(inFile(job, {}, ui::Messages::describe(solution.errors.front())));
    printWarnings(job, {}, *loaded, solution);
    return 0;
}

int saveScreenshot(ui::MainWindow& window, const Job& job)
{
    const QImage image = window.picture(job.size);
    if (image.isNull())
        return Headless::fail(Headless::tr("%1: cannot be written").arg(job.screenshotPath));
    // Like every export: into a temporary file renamed over the old one once whole (a full disk keeps it).
    QString error;
    if (QFileInfo(job.screenshotPath).suffix().toLower() != u"bmp") {
        // PNG by the charts' encoder: the window is opaque, so RGB. Qt's PNG writer took 560 M instructions
        // for a 1400 × 900 window (callgrind), more than the window's whole start.
        if (!ui::writeChartPng(image.convertToFormat(QImage::Format_RGB32), job.screenshotPath, &error))
            return Headless::fail(error);
        return 0;
    }
    // BMP where the file name asks for it (ascent-bench: no compression at all).
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "BMP"))
        return Headless::fail(Headless::tr("%1: cannot be written").arg(job.screenshotPath));
    if (!ui::AtomicFile::write(job.screenshotPath, bytes, &error))
        return Headless::fail(error);
    return 0;
}

int runHeadless(const Job& job)
{
    if (job.kind == Job::Kind::ListExamples)
        return listExamples();

    QStringList ids;
    if (job.exampleId == u"all")
        for (const model::TextbookExample& e : model::textbookExamples())
            ids << QString::fromStdString(e.id);
    else
        ids << job.exampleId; // empty for a scenario file

    // Solve everything first: an invalid input prints nothing on stdout and writes no file.
    struct Solved {
        Loaded loaded;
        std::shared_ptr<const model::Solution> solution; // shared as it is by the charts of an export
    };
    std::vector<Solved> solved;
    for (const QString& id : ids) {
        QString error;
        auto loaded = load(job, id, error);
        if (!loaded)
            return Headless::fail(error);
        auto solution = std::make_shared<const model::Solution>(model::solve(loaded->scenario));
        if (!solution->ok())
            return Headless::fail(inFile(job, id, ui::Messages::describe(solution->errors.front())));
        printWarnings(job, id, *loaded, *solution);
        solved.push_back({std::move(*loaded), std::move(solution)});
    }

    std::vector<ui::ReportInput> inputs;
    for (const Solved& s : solved)
        inputs.push_back({s.loaded.scenario, *s.solution, s.loaded.exampleId, s.loaded.warnings});

    // The scenarios of --compare, each an example id or a file, solved like the input; the first that is
    // invalid ends the run with its message.
    for (const QString& other : job.compare) {
        Job single = job;
        single.exampleId = model::textbookExample(other.toStdString()) ? other : QString();
        single.scenarioPath = single.exampleId.isEmpty() ? other : QString();
        QString error;
        auto loaded = load(single, single.exampleId, error);
        if (!loaded)
            return Headless::fail(error);
        auto solution = std::make_shared<const model::Solution>(model::solve(loaded->scenario));
        if (!solution->ok())
            return Headless::fail(
                inFile(single, single.exampleId, ui::Messages::describe(solution->errors.front())));
        printWarnings(single, single.exampleId, *loaded, *solution);
        solved.push_back({std::move(*loaded), std::move(solution)});
    }
    if (!job.compare.isEmpty()) {
        inputs.clear();
        for (const Solved& s : solved)
            inputs.push_back({s.loaded.scenario, *s.solution, s.loaded.exampleId, s.loaded.warnings});
    }
    // The sweep is solved before anything is written, as the scenario is.
    std::optional<ui::SweepResult> sweep;
    if (!job.sweep.isEmpty()) {
        const auto range = ui::Sweep::parseRange(job.sweep, nullptr); // checked by the parser
        QString error;
        if (!ui::Sweep::checkPath(inputs.front().scenario, range->path, &error))
            return Headless::fail(QStringLiteral("--sweep: ") + error);
        sweep = ui::Sweep::run(inputs.front().scenario, range->path, range->values());
    }
    if (!job.workedSolutionPath.isEmpty())
        if (QString error; !solutionPathUsable(job, error))
            return Headless::fail(error);
    if (job.kind == Job::Kind::ExportCharts) {
        // Only now: an invalid input leaves no folder behind.
        QString error;
        if (!ui::prepareOutputFolder(job.exportDir, &error))
            return Headless::fail(error);
        const ui::ExportOptions options{job.size, job.format, job.charts};
        const auto folder = [&job](const ui::ReportInput& input) {
            return job.exampleId == u"all"
                       ? QDir(job.exportDir).filePath(QString::fromStdString(*input.exampleId))
                       : job.exportDir;
        };
        // One batch: each PNG file is written while the next chart is drawn.
        std::vector<ui::BatchScenario> scenarios;
        if (job.compare.isEmpty()) {
            for (std::size_t i = 0; i < inputs.size(); ++i)
                scenarios.push_back({inputs[i], folder(inputs[i]), solved[i].solution});
        } else {
            // The input's charts with every other scenario drawn over them, named as the command line
            // names it; report.json with the comparison.
            ui::BatchScenario compared{inputs.front(), job.exportDir, solved.front().solution};
            for (std::size_t i = 1; i < inputs.size(); ++i)
                compared.overlays.push_back(
                    {runName(job.compare[qsizetype(i - 1)]), solved[i].solution, int(i - 1)});
            QJsonArray comparison;
            for (const ui::ReportInput& input : inputs)
                comparison.append(ui::Report::json(input));
            compared.reportKeys.insert(QLatin1String("comparison"), comparison);
            scenarios.push_back(std::move(compared));
        }
        if (sweep) {
            // The input's charts with every variant drawn over them along the sweep's colours, the results
            // against the value as the chart "sweep", and the sweep in report.json.
            scenarios.front().overlays =
                ui::sweepOverlays(*sweep, ui::Sweep::valueAt(inputs.front().scenario, sweep->path));
            scenarios.front().reportKeys.insert(QLatin1String("sweep"), ui::Sweep::json(*sweep));
            ui::SweepChart chart;
            chart.setSweep(*sweep, ui::Sweep::valueAt(inputs.front().scenario, sweep->path));
            const QString suffix = options.format == u"csv-local" ? QStringLiteral("csv") : options.format;
            if (!ui::exportChart(chart, QDir(job.exportDir).filePath(QStringLiteral("sweep.") + suffix),
                                 options, &error))
                return Headless::fail(error);
        }
        ui::ChartBatch batch;
        batch.addAll(scenarios, options);
        if (!batch.finish(&error))
            return Headless::fail(error);
    }
    if (!job.workedSolutionPath.isEmpty()) {
        // One input: the parser refuses --worked-solution with --example all.
        const ui::ReportInput& input = inputs.front();
        const QString html = ui::WorkedSolution::html(
            {input.solution, nullptr, input.exampleId, ui::Report::scenarioTitle(input.scenario)});
        QString error;
        const bool pdf = QFileInfo(job.workedSolutionPath).suffix().toLower() == u"pdf";
        if (!(pdf ? ui::WorkedSolution::writePdf(html, job.workedSolutionPath, &error)
                  : ui::WorkedSolution::writeHtml(html, job.workedSolutionPath, &error)))
            return Headless::fail(error);
    }
    if (!job.exportDataPath.isEmpty()) {
        // One input: the parser refuses --export-data with --example all.
        const ui::ReportInput& input = inputs.front();
        const bool json = QFileInfo(job.exportDataPath).suffix().toLower() == u"json";
        QString error;
        if (!ui::AtomicFile::write(job.exportDataPath,
                                   json ? ui::FlightData::json(input) : ui::FlightData::csv(input.solution),
                                   &error))
            return Headless::fail(error);
    }
    if (!job.compare.isEmpty()) {
        // One report: the input's, with every scenario's (the input first) under "comparison"; or one CSV
        // table with a row per scenario.
        if (job.reportFormat == u"json") {
            QJsonObject report = ui::Report::json(inputs.front());
            QJsonArray comparison;
            for (const ui::ReportInput& input : inputs)
                comparison.append(ui::Report::json(input));
            report.insert(QLatin1String("comparison"), comparison);
            QTextStream(stdout) << QJsonDocument(report).toJson(QJsonDocument::Indented);
        } else if (job.reportFormat == u"csv") {
            ui::DataTable table;
            table.columns.push_back({QStringLiteral("scenario"), Headless::tr("scenario")});
            for (std::size_t i = 0; i < inputs.size(); ++i) {
                const ui::DataTable row = ui::Sweep::table(inputs[i].solution);
                if (table.columns.size() == 1)
                    for (const ui::DataColumn& c : row.columns)
                        table.columns.push_back({c.key, c.header});
                table.columns[0].texts
                    << (i == 0 ? (job.exampleId.isEmpty() ? job.scenarioPath : job.exampleId)
                               : job.compare[qsizetype(i - 1)]);
                for (std::size_t k = 0; k < row.columns.size(); ++k) {
                    ui::DataColumn& c = table.columns[k + 1];
                    if (!row.columns[k].texts.isEmpty())
                        c.texts << row.columns[k].texts;
                    else
                        c.numbers.insert(c.numbers.end(), row.columns[k].numbers.begin(),
                                         row.columns[k].numbers.end());
                }
            }
            QTextStream(stdout) << ui::toCsv(table, ui::CsvDialect::Machine);
        }
        return 0;
    }
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const ui::ReportInput& input = inputs[i];
        if (job.reportFormat == u"json") {
            QJsonObject report = ui::Report::json(input);
            if (sweep)
                report.insert(QLatin1String("sweep"), ui::Sweep::json(*sweep));
            QTextStream(stdout) << QJsonDocument(report).toJson(QJsonDocument::Indented);
        } else if (job.reportFormat == u"text") {
            QTextStream(stdout) << ui::Report::text(input);
        } else if (job.reportFormat == u"csv") {
            // One table: the header once, then a row per scenario (or per value of the sweep).
            QString csv = ui::toCsv(sweep ? ui::Sweep::table(*sweep) : ui::Sweep::table(input.solution),
                                    ui::CsvDialect::Machine);
            if (i > 0)
                csv = csv.mid(csv.indexOf(u'\n') + 1);
            QTextStream(stdout) << csv;
        }
    }
    return 0;
}

} // namespace ascent::app
