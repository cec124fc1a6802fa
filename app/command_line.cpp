#include "command_line.hpp"

#include <ascent/charts/solution_chart.hpp>
#include <ascent/document/sweep.hpp>
#include <ascent/model/textbook.hpp>

#include <QCommandLineParser>
#include <QFileInfo>

#include <cstring>
#include <initializer_list>
#include <string_view>

namespace ascent::app {

namespace {
/// The options that take a value as the next argument (as the parser reads them): "--scenario --report"
/// opens a file named "--report".
bool takesValue(const char* a)
{
    for (const char* o :
         {"--example",         "--scenario",    "--report",   "--export-charts", "--screenshot",
          "--worked-solution", "--export-data", "--sweep",    "--compare",       "--size",
          "--format",          "--charts",      "--language", "-platform",       "--platform",
          "-display",          "--display",     "-style",     "--style",         "-qwindowgeometry",
          "--qwindowgeometry"})
        if (!std::strcmp(a, o))
            return true;
    return false;
}
/// The number that one to five ASCII digits spell, else 0 (read by hand: a regular expression took 0.2 ms
/// of every export's start to compile).
int pixels(QStringView digits)
{
    if (digits.isEmpty() || digits.size() > 5)
        return 0;
    int n = 0;
    for (QChar c : digits) {
        if (c < u'0' || c > u'9')
            return 0;
        n = n * 10 + (c.unicode() - u'0');
    }
    return n;
}

/// Whether an option among the raw arguments begins with one of `prefixes` (so "--screenshot=x.png" too);
/// the values of options are skipped, and everything after "--".
bool anyOption(int argc, char** argv, std::initializer_list<std::string_view> prefixes)
{
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--"))
            break;
        for (std::string_view prefix : prefixes)
            if (std::string_view(argv[i]).starts_with(prefix))
                return true;
        if (takesValue(argv[i]))
            ++i; // its value, not an option
    }
    return false;
}
} // namespace

bool CommandLine::needsWidgets(int argc, char** argv)
{
    // Charts are widgets, even offscreen; a worked solution's text is laid out in fonts, which need a
    // QGuiApplication.
    return anyOption(argc, argv, {"--export-charts", "--screenshot", "--worked-solution"}) ||
           wantsWindow(argc, argv);
}

bool CommandLine::wantsWindow(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i) {
        const char* a = argv[i];
        if (!std::strcmp(a, "--"))
            break; // the rest are file names
        if (takesValue(a)) {
            // Its value is not an option; the option itself may be one that runs without the window.
            const bool headless = !std::strcmp(a, "--export-charts") || !std::strcmp(a, "--report") ||
                                  !std::strcmp(a, "--screenshot") || !std::strcmp(a, "--worked-solution") ||
                                  !std::strcmp(a, "--export-data") || !std::strcmp(a, "--sweep") ||
                                  !std::strcmp(a, "--compare");
            if (headless)
                return false;
            ++i;
            continue;
        }
        if (!std::strncmp(a, "--export-charts", 15) || !std::strncmp(a, "--report", 8) ||
            !std::strncmp(a, "--screenshot", 12) || !std::strncmp(a, "--worked-solution", 17) ||
            !std::strncmp(a, "--export-data", 13) || !std::strncmp(a, "--sweep", 7) ||
            !std::strncmp(a, "--compare", 9) || !std::strncmp(a, "--list-examples", 15) ||
            !std::strcmp(a, "--help") || !std::strcmp(a, "-h") || !std::strcmp(a, "--version") ||
            !std::strcmp(a, "-v") || !std::strcmp(a, "--help-all"))
            return false;
    }
    return true;
}

QString CommandLine::noDisplayMessage()
{
    return tr("no display found; --report, --export-charts, --export-data and --worked-solution work "
              "without one");
}

// Qt's own help options: Debian's Czech translation of Qt has these two in older words, so they are
// translated here (the version option's is there).
[[maybe_unused]] constexpr const char* qtHelpOptionTexts[] = {
    QT_TRANSLATE_NOOP("QCommandLineParser", "Displays help on commandline options."),
    QT_TRANSLATE_NOOP("QCommandLineParser", "Displays help including Qt specific options."),
};

QString CommandLine::languageArgument(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--language") && i + 1 < argc)
            return QString::fromLocal8Bit(argv[i + 1]);
        if (!std::strncmp(argv[i], "--language=", 11))
            return QString::fromLocal8Bit(argv[i] + 11);
    }
    return {};
}

ParseOutcome CommandLine::parse(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(tr("Ascent: a calculator and plotter for the dynamics of rocket flight "
                                   "(chapter 4 of the textbook). Without options it opens the window."));
    const QCommandLineOption help = p.addHelpOption();
    const QCommandLineOption version = p.addVersionOption();
    const QCommandLineOption list(QStringList{QStringLiteral("list-examples")},
                                  tr("List the built-in textbook examples."));
    const QCommandLineOption example(
        QStringList{QStringLiteral("example")},
        tr("Use the textbook example ID (4.1, 4.2, 4.3; 'all' with --export-charts)."), tr("ID"));
    const QCommandLineOption scenario(QStringList{QStringLiteral("scenario")},
                                      tr("Use the scenario file FILE (JSON)."), tr("FILE"));
    const QCommandLineOption report(
        QStringList{QStringLiteral("report")},
        tr("Print the report as json, text or csv (a row of the key results), then exit."), tr("FORMAT"));
    const QCommandLineOption exportCharts(
        QStringList{QStringLiteral("export-charts")},
        tr("Write the charts that apply (or those of --charts) into DIR without a window, then exit."),
        tr("DIR"));
    const QCommandLineOption size(QStringList{QStringLiteral("size")},
                                  tr("Size of exported charts in pixels (default 1200x800)."), tr("WxH"));
    const QCommandLineOption format(
        QStringList{QStringLiteral("format")},
        tr("Format of exported charts: png, svg, csv (the same in every language: '.' decimals, ',' "
           "between fields) or csv-local (a spreadsheet's in the language of --language); default png."),
        tr("FORMAT"));
    const QCommandLineOption exportData(
        QStringList{QStringLiteral("export-data")},
        tr("Write every sampled curve of the flight into FILE, a row per sample, as CSV or JSON by its "
           "name's end (.csv, .json), then exit; also with --report and --export-charts."),
        tr("FILE"));
    const QCommandLineOption sweep(
        QStringList{QStringLiteral("sweep")},
        tr("Solve the scenario for N values of one field from FROM to TO (PATH as in the scenario file, "
           "e.g. stages[0].structural_ratio) and add the results to the report (json or csv)."),
        tr("PATH=FROM:TO:N"));
    const QCommandLineOption compare(
        QStringList{QStringLiteral("compare")},
        tr("Compare the input with these scenarios (example ids or files; the files may also follow as "
           "further arguments): the report (json or csv) gets one entry per scenario, in order, and "
           "--export-charts draws them over the input's charts."),
        tr("ID|FILE"));
    const QCommandLineOption language(QStringList{QStringLiteral("language")},
                                      tr("Language of the window, reports and charts: cs or en."),
                                      tr("LANG"));
    const QCommandLineOption screenshot(
        QStringList{QStringLiteral("screenshot")},
        tr("Render the whole window offscreen into the PNG file FILE, then exit."), tr("FILE"));
    const QCommandLineOption workedSolution(
        QStringList{QStringLiteral("worked-solution")},
        tr("Write the worked solution into FILE, as HTML or PDF by its name's end (.html, .htm, .pdf), "
           "then exit; also with --report and --export-charts."),
        tr("FILE"));
    const QCommandLineOption charts(QStringList{QStringLiteral("charts")},
                                    tr("Export only these charts, by file name, separated by commas "
                                       "(e.g. velocity-altitude,staging)."),
                                    tr("NAMES"));
    p.addOptions({list, example, scenario, report, exportCharts, workedSolution, exportData, sweep, compare,
                  screenshot, size, format, charts, language});
    p.addPositionalArgument(QStringLiteral("file"), tr("A scenario file to open."), tr("[file]"));

    ParseOutcome out;
    if (!p.parse(arguments)) {
        out.error = p.errorText();
        return out;
    }
    if (p.isSet(help) || p.isSet(QStringLiteral("help-all"))) {
        out.output = p.helpText();
        out.job.emplace().kind = Job::Kind::Help;
        return out;
    }
    if (p.isSet(version)) {
        out.output =
            QCoreApplication::applicationName() + u' ' + QCoreApplication::applicationVersion() + u'\n';
        out.job.emplace().kind = Job::Kind::Version;
        return out;
    }
    // An option given twice, or one that another excludes, is refused rather than silently dropped.
    for (const QCommandLineOption* o : {&list, &example, &scenario, &report, &exportCharts, &workedSolution,
                                        &exportData, &sweep, &screenshot, &size, &format, &charts, &language})
        if (p.values(*o).size() > 1) {
            out.error = tr("--%1: given more than once").arg(o->names().constFirst());
            return out;
        }
    if (p.isSet(list) && !p.positionalArguments().isEmpty()) {
        out.error = tr("--list-examples goes only with --language, not with a scenario file");
        return out;
    }
    if (p.isSet(list))
        for (const QCommandLineOption* o :
             {&example, &scenario, &report, &exportCharts, &workedSolution, &exportData, &sweep, &compare,
              &screenshot, &size, &format, &charts})
            if (p.isSet(*o)) {
                out.error = tr("--list-examples goes only with --language, not with --%1")
                                .arg(o->names().constFirst());
                return out;
            }
    if (p.isSet(screenshot)) {
        for (const QCommandLineOption* o :
             {&report, &exportCharts, &workedSolution, &exportData, &sweep, &compare, &charts})
            if (p.isSet(*o)) {
                out.error = tr("--screenshot and --%1 exclude each other").arg(o->names().constFirst());
                return out;
            }
        if (p.isSet(format)) {
            out.error = tr("--format goes only with --export-charts; a screenshot is PNG, or BMP for a "
                           "file name ending in .bmp");
            return out;
        }
    }
    Job job;
    if (p.isSet(language)) {
        job.language = p.value(language);
        if (job.language != u"cs" && job.language != u"en") {
            out.error = tr("--language: must be cs or en, not '%1'").arg(job.language);
            return out;
        }
    }
    if (p.isSet(list)) {
        job.kind = Job::Kind::ListExamples;
        out.job = job;
        return out;
    }
    QStringList positional = p.positionalArguments();
    if (p.isSet(compare)) {
        // `--compare B.json C.json`: the files after the option are compared too; the input is then
        // --example or --scenario.
        job.compare = p.values(compare) + positional;
        positional.clear();
        if (!p.isSet(example) && !p.isSet(scenario)) {
            out.error = tr("--compare needs the scenario to compare with as --example or --scenario");
            return out;
        }
        if (p.isSet(report) ? p.value(report) != u"json" && p.value(report) != u"csv"
                            : !p.isSet(exportCharts)) {
            out.error = tr("--compare goes with --report json or --report csv, or with --export-charts");
            return out;
        }
        if (p.isSet(sweep) || p.isSet(exportData) || p.isSet(workedSolution)) {
            out.error = tr("--compare goes only with --report json or csv and --export-charts");
            return out;
        }
        if (p.value(example) == u"all") {
            out.error = tr("--compare compares one scenario with others, not --example all");
            return out;
        }
    }
    if (positional.size() > 1) {
        out.error = tr("only one scenario file can be given, not %1").arg(positional.size());
        return out;
    }
    if (p.isSet(example) && (p.isSet(scenario) || !positional.isEmpty())) {
        out.error = tr("--example and a scenario file exclude each other");
        return out;
    }
    if (p.isSet(scenario) && !positional.isEmpty()) {
        out.error = tr("--scenario and a positional file exclude each other");
        return out;
    }
    job.scenarioPath = p.isSet(scenario) ? p.value(scenario) : positional.value(0);
    if (p.isSet(example)) {
        job.exampleId = p.value(example);
        const bool all = job.exampleId == u"all";
        if (!all && !model::textbookExample(job.exampleId.toStdString())) {
            out.error =
                tr("--example: unknown example '%1'; the examples are 4.1, 4.2 and 4.3").arg(job.exampleId);
            return out;
        }
        if (all && !p.isSet(exportCharts)) {
            out.error = tr("--example all goes only with --export-charts");
            return out;
        }
        if (all && p.isSet(workedSolution)) {
            out.error = tr("--worked-solution writes the page of one example or scenario, not of all");
            return out;
        }
        if (all && p.isSet(exportData)) {
            out.error = tr("--export-data writes the flight of one example or scenario, not of all");
            return out;
        }
        if (all && p.isSet(sweep)) {
            out.error = tr("--sweep varies one example or scenario, not all");
            return out;
        }
    }
    if (p.isSet(size)) {
        const QString value = p.value(size);
        const qsizetype x = value.indexOf(u'x');
        const int w = x < 0 ? 0 : pixels(QStringView(value).left(x));
        const int h = x < 0 ? 0 : pixels(QStringView(value).mid(x + 1));
        if (w < 16 || h < 16 || w > 10000 || h > 10000) {
            out.error = tr("--size: must be WIDTHxHEIGHT in pixels, each from 16 to 10000, not '%1'")
                            .arg(p.value(size));
            return out;
        }
        job.size = QSize(w, h);
    }
    if (p.isSet(format)) {
        job.format = p.value(format);
        if (job.format != u"png" && job.format != u"svg" && job.format != u"csv" &&
            job.format != u"csv-local") {
            out.error = tr("--format: must be png, svg, csv or csv-local, not '%1'").arg(job.format);
            return out;
        }
    }
    if (p.isSet(charts)) {
        QStringList known;
        for (ui::ChartKind kind : ui::allChartKinds())
            known << ui::chartFileName(kind);
        job.charts = p.value(charts).split(u',', Qt::SkipEmptyParts);
        for (const QString& name : std::as_const(job.charts))
            if (!known.contains(name)) {
                out.error =
                    tr("--charts: unknown chart '%1'; the charts are %2").arg(name, known.join(u", "));
                return out;
            }
        if (job.charts.isEmpty() || !p.isSet(exportCharts)) {
            out.error = tr("--charts goes only with --export-charts and names at least one chart");
            return out;
        }
    }
    if (p.isSet(report)) {
        job.reportFormat = p.value(report);
        if (job.reportFormat != u"json" && job.reportFormat != u"text" && job.reportFormat != u"csv") {
            out.error = tr("--report: must be json, text or csv, not '%1'").arg(job.reportFormat);
            return out;
        }
    }
    if (p.isSet(exportData)) {
        job.exportDataPath = p.value(exportData);
        const QString suffix = QFileInfo(job.exportDataPath).suffix().toLower();
        if (suffix != u"csv" && suffix != u"json") {
            out.error = tr("--export-data: the file's name must end in .csv or .json, not '%1'")
                            .arg(job.exportDataPath);
            return out;
        }
    }
    if (p.isSet(sweep)) {
        QString error;
        if (!ui::Sweep::parseRange(p.value(sweep), &error)) {
            out.error = error;
            return out;
        }
        job.sweep = p.value(sweep);
        if (p.isSet(report) ? job.reportFormat != u"json" && job.reportFormat != u"csv"
                            : !p.isSet(exportCharts)) {
            out.error = tr("--sweep goes with --report json or --report csv, or with --export-charts");
            return out;
        }
    }
    if (p.isSet(workedSolution)) {
        job.workedSolutionPath = p.value(workedSolution);
        const QString suffix = QFileInfo(job.workedSolutionPath).suffix().toLower();
        if (suffix != u"html" && suffix != u"htm" && suffix != u"pdf") {
            out.error = tr("--worked-solution: the file's name must end in .html, .htm or .pdf, not '%1'")
                            .arg(job.workedSolutionPath);
            return out;
        }
    }
    const bool hasInput = !job.exampleId.isEmpty() || !job.scenarioPath.isEmpty();
    if (p.isSet(screenshot)) {
        job.screenshotPath = p.value(screenshot);
        job.kind = Job::Kind::Screenshot;
        if (!p.isSet(size))
            job.size = QSize(1400, 900);
        out.job = job;
        return out;
    }
    if (p.isSet(exportCharts)) {
        job.exportDir = p.value(exportCharts);
        if (!hasInput) {
            out.error = tr("--export-charts needs --example or --scenario");
            return out;
        }
        job.kind = Job::Kind::ExportCharts;
    } else if (p.isSet(report)) {
        if (!hasInput) {
            out.error = tr("--report needs --example or --scenario");
            return out;
        }
        job.kind = Job::Kind::Report;
    } else if (p.isSet(workedSolution)) {
        if (!hasInput) {
            out.error = tr("--worked-solution needs --example or --scenario");
            return out;
        }
        job.kind = Job::Kind::WorkedSolution;
    } else if (p.isSet(exportData)) {
        if (!hasInput) {
            out.error = tr("--export-data needs --example or --scenario");
            return out;
        }
        job.kind = Job::Kind::ExportData;
    } else if ((p.isSet(size) || p.isSet(format))) {
        out.error = tr("--size and --format go only with --export-charts or --screenshot");
        return out;
    }
    out.job = job;
    return out;
}

} // namespace ascent::app
