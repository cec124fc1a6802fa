#pragma once
// The command line of `ascent`: what to do, parsed and checked before anything runs.
#include <QCoreApplication>
#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>

namespace ascent::app {

struct Job {
    enum class Kind {
        Window,
        ListExamples,
        Report,
        ExportCharts,
        WorkedSolution,
        ExportData,
        Screenshot,
        Help,
        Version
    };
    Kind kind = Kind::Window;
    QString exampleId;                      ///< "4.1", "4.2", "4.3" or "all"
    QString scenarioPath;                   ///< --scenario FILE, or the positional file
    QString reportFormat;                   ///< "json" | "text" | "csv" (empty: no report)
    QString exportDir;                      ///< --export-charts DIR
    QString screenshotPath;                 ///< --screenshot FILE (PNG of the whole window, offscreen)
    QString workedSolutionPath;             ///< --worked-solution FILE (.html, .htm or .pdf); also with
                                            ///< --report and --export-charts
    QSize size{1200, 800};                  ///< --size WxH
    QString format = QStringLiteral("png"); ///< --format png|svg|csv|csv-local
    QString exportDataPath;                 ///< --export-data FILE (.csv or .json); also with the others
    QString sweep;                          ///< --sweep PATH=FROM:TO:N, its range checked
    QStringList compare;                    ///< --compare ID|FILE …: the scenarios beside the input
    QStringList charts;                     ///< --charts NAME,… (chart file names); empty: every chart
    QString language;                       ///< --language cs|en (empty: the system's)
};

struct ParseOutcome {
    std::optional<Job> job;
    QString error;  ///< one translated line; exit status 2
    QString output; ///< --help / --version text
};

class CommandLine {
    Q_DECLARE_TR_FUNCTIONS(CommandLine)
public:
    static ParseOutcome parse(const QStringList& arguments);
    /// Peeks at raw arguments before any QCoreApplication exists: does this run need widgets?
    static bool needsWidgets(int argc, char** argv);
    static QString languageArgument(int argc, char** argv);
    /// Peeks at raw arguments: does this run open the window (no headless option given)?
    static bool wantsWindow(int argc, char** argv);
    /// Why the window cannot open without a display, and what works without one.
    static QString noDisplayMessage();
};

} // namespace ascent::app
