// The `ascent` executable end to end: reports, exit codes, the one stderr line, headless export.
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "file_size_limit.hpp"

#include <sys/stat.h> // mkfifo: a test of reading a pipe

#include <string>

namespace {
struct Run {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

enum class Platform { Offscreen, NoDisplay };

using Environment = QList<std::pair<QString, QString>>;

QProcessEnvironment environment(Platform platform, const Environment& extra)
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    // What a test sets itself, not from the shell it was started in.
    for (const char* name : {"ASCENT_DEBUG"})
        env.remove(QString::fromLatin1(name));
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    if (platform == Platform::NoDisplay)
        for (const char* name : {"QT_QPA_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY"})
            env.remove(QString::fromLatin1(name));
    for (const char* name : {"LC_ALL", "LC_MESSAGES", "LANGUAGE"}) // the locale is LANG's unless a test says
        env.remove(QString::fromLatin1(name));
    env.insert(QStringLiteral("LANG"), QStringLiteral("C.UTF-8"));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), QDir::tempPath() + QStringLiteral("/ascent-test-config"));
    for (const auto& [name, value] : extra)
        env.insert(name, value);
    return env;
}

Run runAscent(const QStringList& arguments, const QString& standardInput = {},
              Platform platform = Platform::Offscreen, const Environment& extra = {})
{
    QProcess p;
    if (!standardInput.isEmpty())
        p.setStandardInputFile(standardInput);
    p.setProcessEnvironment(environment(platform, extra));
    p.start(QStringLiteral(ASCENT_EXECUTABLE), arguments);
    if (!p.waitForFinished(60000))
        return {};
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

/// Whether the examples' folders of an export into `out` that failed hold only whole files: no temporary file
/// left, and every PNG of the export's size (a warning names any other).
bool onlyWholeFiles(const QString& out, QSize size)
{
    for (const char* id : {"4.1", "4.2", "4.3"})
        for (const QFileInfo& file :
             QDir(QDir(out).filePath(QString::fromLatin1(id))).entryInfoList(QDir::Files | QDir::Hidden)) {
            const bool report = file.suffix() == u"json" || file.suffix() == u"txt";
            if (!report && (file.suffix() != u"png" || QImage(file.filePath()).size() != size)) {
                qWarning("not a whole file of the export: %s", qPrintable(file.filePath()));
                return false;
            }
        }
    return true;
}

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& bytes)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write(bytes);
    return path;
}
} // namespace

class TestCommandLine : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void listExamples();
    void jsonReport_data();
    void jsonReport();
    void textbookRowsInReport();
    void timeQuantitiesOmittedWithoutMassFlow();
    void textReport();
    void scenarioFileEqualsExample();
    void invalidInput_data();
    void invalidInput();
    void helpAndVersion();
    void headlessLanguageIgnoresTheWindowsChoice_data();
    void headlessLanguageIgnoresTheWindowsChoice();
    void withoutADisplay();
    void exportCharts();
    void exportAllExamples();
    void exportChosenCharts();
    void exportOnAnotherPlatform();
    void exportOfABatchFails();
    void exportOfAReportFails();
    void exportIsTheSameEveryRun();
    void exportWithAFileInTheWayFails_data();
    void exportWithAFileInTheWayFails();
    void workedSolution();
    void screenshot();
    void screenshotOfBadInput_data();
    void screenshotOfBadInput();
    void screenshotIntoAFullDiskKeepsTheOldFile();
    void scenarioFromStandardInput();
    void sweepReport();
    void sweepCharts();
    void sweepCsv();
    void reportCsvWithoutSweep();
    void badSweep_data();
    void badSweep();
    void exportData();
    void badExportData_data();
    void badExportData();
    void csvIsTheSameInEveryLanguage();
    void compareReport();
    void compareCharts();
    void badCompare_data();
    void badCompare();

private:
    QTemporaryDir m_dir;
};

void TestCommandLine::listExamples()
{
    const Run r = runAscent({"--list-examples"});
    QCOMPARE(r.exitCode, 0);
    const QList<QByteArray> lines = r.out.trimmed().split('\n');
    QCOMPARE(lines.size(), 3);
    QVERIFY(lines[0].startsWith("4.1\t"));
    QVERIFY(lines[2].startsWith("4.3\t"));
}

void TestCommandLine::jsonReport_data()
{
    QTest::addColumn<QString>("example");
    QTest::addColumn<QString>("key");
    QTest::addColumn<double>("expected");
    QTest::addRow("4.1 burnout velocity") << "4.1"
                                          << "burnout_velocity" << 1052.0345792;
    QTest::addRow("4.1 burnout altitude") << "4.1"
                                          << "burnout_altitude" << 23795.19856;
    QTest::addRow("4.1 apogee") << "4.1"
                                << "apogee_altitude" << 80225.10866;
    QTest::addRow("4.1 apogee time") << "4.1"
                                     << "apogee_time" << 185.2776717;
    QTest::addRow("4.2 burnout velocity") << "4.2"
                                          << "burnout_velocity" << 5373.3433825;
    QTest::addRow("4.2 burnout altitude (erratum corrected)") << "4.2"
                                                              << "burnout_altitude" << 130786.84823;
    QTest::addRow("4.3 ideal velocity") << "4.3"
                                        << "ideal_velocity" << 6412.6651;
}

void TestCommandLine::jsonReport()
{
    QFETCH(QString, example);
    QFETCH(QString, key);
    QFETCH(double, expected);
    const Run r = runAscent({"--example", example, "--report", "json"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.err.isEmpty());
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    QVERIFY2(o.contains(key), qPrintable(key));
    QVERIFY(std::abs(o.value(key).toDouble() - expected) <= 1e-7 * expected);
    QCOMPARE(o.value("report_version").toInt(-1), 1);
    for (const char* k : {"ideal_velocity", "stages", "optimal_staging", "textbook"})
        if (std::string(k) != "optimal_staging" || example != "4.1")
            QVERIFY2(o.contains(k), k);
    const QJsonObject stage = o.value("stages").toArray().first().toObject();
    for (const char* k : {"launch_mass", "burnout_mass", "empty_mass", "propellant_mass", "isp", "mass_ratio",
                          "payload_ratio", "structural_ratio", "ideal_velocity"})
        QVERIFY2(stage.contains(k), k);
}

void TestCommandLine::textbookRowsInReport()
{
    const Run r = runAscent({"--example", "4.1", "--report", "json"});
    const QJsonArray rows = QJsonDocument::fromJson(r.out).object().value("textbook").toArray();
    QCOMPARE(rows.size(), 8);
    int disagreeing = 0;
    for (const QJsonValue& v : rows) {
        const QJsonObject row = v.toObject();
        for (const char* k : {"quantity", "equation", "printed", "computed", "agrees", "erratum"})
            QVERIFY2(row.contains(k), k);
        if (!row.value("agrees").toBool()) {
            ++disagreeing;
            QCOMPARE(row.value("printed").toDouble(), 80255.0);
            QCOMPARE(row.value("erratum").toString(), QStringLiteral("wrong_digit"));
        }
    }
    QCOMPARE(disagreeing, 1);
    // Step g) cites (4.95) for V(t), which is (4.96) (the chapter numbers (4.95) twice, neither V(t)).
    const QJsonArray miscited =
        QJsonDocument::fromJson(r.out).object().value("textbook_miscited_equations").toArray();
    QCOMPARE(miscited.size(), 1);
    const QJsonObject g = miscited.first().toObject();
    QCOMPARE(g.value("step").toString(), QStringLiteral("g"));
    QCOMPARE(g.value("cited").toString(), QStringLiteral("4.95"));
    QCOMPARE(g.value("equation").toString(), QStringLiteral("4.96"));
    const Run other = runAscent({"--example", "4.2", "--report", "json"});
    QVERIFY(!QJsonDocument::fromJson(other.out).object().contains("textbook_miscited_equations"));
}

void TestCommandLine::timeQuantitiesOmittedWithoutMassFlow()
{
    const Run r = runAscent({"--example", "4.3", "--report", "json"});
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    QVERIFY(!o.contains("burnout_altitude"));
    QVERIFY(!o.contains("apogee_time"));
    QVERIFY(o.contains("burnout_velocity")); // no gravity: V_f = ideal velocity without time
    const QJsonObject stage = o.value("stages").toArray().first().toObject();
    QVERIFY(!stage.contains("burn_time"));
    QVERIFY(!stage.contains("thrust"));
    QVERIFY(std::abs(o.value("single_stage_equivalent").toObject().value("ideal_velocity").toDouble() -
                     4597.4306) < 1e-3);
    const QJsonArray masses = o.value("optimal_staging").toObject().value("stage_masses").toArray();
    QVERIFY(std::abs(masses[1].toDouble() - 1214.2136) < 1e-3);
}

void TestCommandLine::textReport()
{
    const Run r = runAscent({"--example", "4.2", "--report", "text", "--language", "en"});
    QCOMPARE(r.exitCode, 0);
    const QString text = QString::fromUtf8(r.out);
    QVERIFY(text.contains("Erratum"));
    QVERIFY(text.contains("m/s"));
    QVERIFY(text.contains("130,786.848") || text.contains("130786.848"));
    // Example 4.3's split as the book chooses it, with no empty brackets where the book cites no equation.
    const QString split = QString::fromUtf8(runAscent({"--example", "4.3", "--report", "text"}).out);
    QVERIFY2(split.contains("2 a) m_2 stage mass: 3,300 / 3,300.000 kg  agrees"), qPrintable(split));
    QVERIFY(split.contains("μ_2 (4.90) mass ratio of the stage"));
    QVERIFY(!split.contains("()"));
}

void TestCommandLine::scenarioFileEqualsExample()
{
    const QString path = QStringLiteral(ASCENT_SOURCE_DIR) + "/examples/example-4.1.ascent.json";
    const Run file = runAscent({"--scenario", path, "--report", "json"});
    const Run example = runAscent({"--example", "4.1", "--report", "json"});
    QCOMPARE(file.exitCode, 0);
    const QJsonObject a = QJsonDocument::fromJson(file.out).object();
    const QJsonObject b = QJsonDocument::fromJson(example.out).object();
    for (const char* k : {"burnout_velocity", "burnout_altitude", "apogee_altitude", "ideal_velocity"})
        QCOMPARE(a.value(k).toDouble(), b.value(k).toDouble());
}

void TestCommandLine::invalidInput_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QByteArray>("file");
    QTest::addColumn<QString>("mustSay");
    auto row = [](const char* name, QStringList args, QByteArray file, const char* say) {
        QTest::addRow("%s", name) << args << file << QString::fromUtf8(say);
    };
    const QByteArray good = R"({"payload_mass": 100, "launch_mass": 4000,
        "stages": [{"structural_ratio": 0.2, "isp": 1200, "mass_flow": 40}]})";
    row("ε out of range", {}, QByteArray(good).replace("0.2", "1.2"), "stages[0].structural_ratio");
    row("does not lift off", {}, QByteArray(good).replace("\"mass_flow\": 40", "\"mass_flow\": 30"),
        "does not lift off: thrust 36");
    row("syntax error with line and column", {}, "{\n  \"payload_mass\": 100,\n  \"stages\": [ }",
        "line 3, column");
    row("wrong type", {}, QByteArray(good).replace("1200", "\"fast\""), "stages[0].isp");
    row("missing stages", {}, R"({"payload_mass": 1})", "stages");
    row("not UTF-8", {}, "{\"title\": \"\xff\xfe\"}", "UTF-8");
    row("truncated", {}, QByteArray(good).left(40), "line 1, column 41");
    row("unknown example", {"--example", "9.9", "--report", "json"}, {}, "unknown example '9.9'");
    row("unknown report format", {"--example", "4.1", "--report", "xml"}, {}, "--report");
    row("missing file", {"--scenario", "/nonexistent/scenario.json", "--report", "json"}, {}, "no such file");
    row("size 0x0", {"--example", "4.1", "--export-charts", "out", "--size", "0x0"}, {}, "--size");
    // WIDTHxHEIGHT, one to five ASCII digits each side, nothing else.
    for (const char* size : {"800x", "x600", "800x600x2", "800 x600", "+800x600", "123456x600", "800X600",
                             "\u0668\u0660\u0660x600", "15x600", "800x10001"})
        row(qPrintable(QStringLiteral("size ") + QString::fromUtf8(size)),
            {"--example", "4.1", "--export-charts", "out", "--size", QString::fromUtf8(size)}, {}, "--size");
    row("format gif", {"--example", "4.1", "--export-charts", "out", "--format", "gif"}, {}, "--format");
    row("unknown chart", {"--example", "4.1", "--export-charts", "out", "--charts", "pie"}, {},
        "unknown chart 'pie'");
    // Options that exclude each other, or given twice, are refused rather than one silently dropped.
    row("example twice", {"--example", "4.1", "--example", "4.2", "--report", "json"}, {},
        "--example: given more than once");
    row("list with example", {"--list-examples", "--example", "4.1"}, {}, "--list-examples goes only");
    row("list with a file", {"--list-examples", "some.json"}, {}, "--list-examples goes only");
    row("screenshot with report", {"--example", "4.1", "--report", "json", "--screenshot", "x.png"}, {},
        "--screenshot and --report exclude each other");
    row("screenshot with export", {"--example", "4.1", "--export-charts", "out", "--screenshot", "x.png"}, {},
        "--screenshot and --export-charts exclude each other");
    row("screenshot with format", {"--example", "4.1", "--screenshot", "x.png", "--format", "svg"}, {},
        "--format goes only with --export-charts");
    row("worked solution as text", {"--example", "4.1", "--worked-solution", "x.txt"}, {},
        "end in .html, .htm or .pdf");
    row("worked solution of all",
        {"--example", "all", "--export-charts", "out", "--worked-solution", "x.html"}, {}, "not of all");
    row("worked solution without input", {"--worked-solution", "x.html"}, {},
        "needs --example or --scenario");
    row("worked solution with screenshot",
        {"--example", "4.1", "--worked-solution", "x.html", "--screenshot", "x.png"}, {},
        "--screenshot and --worked-solution exclude each other");
}

void TestCommandLine::invalidInput()
{
    QFETCH(QStringList, arguments);
    QFETCH(QByteArray, file);
    QFETCH(QString, mustSay);
    const QString path = m_dir.filePath("bad.json");
    if (!file.isEmpty())
        arguments = {"--scenario", writeFile(m_dir, "bad.json", file), "--report", "json"};
    const Run r = runAscent(arguments);
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.isEmpty());
    const QString err = QString::fromUtf8(r.err);
    QCOMPARE(err.count(u'\n'), 1);
    QVERIFY2(err.contains(mustSay), qPrintable(err));
    // An error in a file names the file first, a syntax error as a value out of range.
    if (!file.isEmpty())
        QVERIFY2(err.startsWith(QStringLiteral("ascent: ") + path + QStringLiteral(": ")), qPrintable(err));
    // Nor does an export of it leave a folder behind.
    if (!file.isEmpty()) {
        const QString out = m_dir.filePath(QStringLiteral("not-made"));
        QCOMPARE(runAscent({"--scenario", path, "--export-charts", out}).exitCode, 2);
        QVERIFY(!QFileInfo::exists(out));
    }
}

void TestCommandLine::helpAndVersion()
{
    const Run help = runAscent({"--help"});
    QCOMPARE(help.exitCode, 0);
    for (const char* option : {"--list-examples", "--example", "--scenario", "--report", "--export-charts",
                               "--worked-solution", "--size", "--format", "--language"})
        QVERIFY2(help.out.contains(option), option);
    // --help-all, which --help lists, prints the same help, with a display or without.
    for (const Platform platform : {Platform::Offscreen, Platform::NoDisplay}) {
        const Run all = runAscent({"--help-all"}, {}, platform);
        QCOMPARE(all.exitCode, 0);
        QCOMPARE(all.out, help.out);
    }
    const Run version = runAscent({"--version"});
    QCOMPARE(version.exitCode, 0);
    QVERIFY(version.out.startsWith("ascent "));
    // In Czech every option is described in Czech, Qt's own (-h, --help-all, -v) too.
    const Run czech = runAscent({"--language", "cs", "--help"});
    QCOMPARE(czech.exitCode, 0);
    QVERIFY(czech.out.contains("Volby:"));
    for (const QByteArray& line : czech.out.split('\n'))
        QVERIFY2(!line.contains("Displays"), line.constData());
}

void TestCommandLine::headlessLanguageIgnoresTheWindowsChoice_data()
{
    QTest::addColumn<Environment>("environment");
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<QString>("startsWith");
    const QString english = QStringLiteral("Example 4.1"), czech = QStringLiteral("Příklad 4.1");
    QTest::newRow("no locale") << Environment{{"LANG", "C.UTF-8"}} << QStringList{} << english;
    QTest::newRow("LANG Czech") << Environment{{"LANG", "cs_CZ.UTF-8"}} << QStringList{} << czech;
    QTest::newRow("LC_ALL before LANG")
        << Environment{{"LANG", "cs_CZ.UTF-8"}, {"LC_ALL", "en_GB.UTF-8"}} << QStringList{} << english;
    QTest::newRow("LC_MESSAGES before LANG")
        << Environment{{"LANG", "en_US.UTF-8"}, {"LC_MESSAGES", "cs_CZ.UTF-8"}} << QStringList{} << czech;
    QTest::newRow("--language first")
        << Environment{{"LANG", "cs_CZ.UTF-8"}} << QStringList{"--language", "en"} << english;
}

// The window's saved language (Czech here) never reaches a headless run: its words follow --language, else
// the environment's locale, else English, so a script gets the same output on any desktop.
void TestCommandLine::headlessLanguageIgnoresTheWindowsChoice()
{
    QFETCH(Environment, environment);
    QFETCH(QStringList, options);
    QFETCH(QString, startsWith);
    const QString config = m_dir.filePath(QStringLiteral("desktop-config"));
    QVERIFY(QDir().mkpath(config + QStringLiteral("/Ascent")));
    QFile settings(config + QStringLiteral("/Ascent/ascent.conf"));
    QVERIFY(settings.open(QIODevice::WriteOnly));
    settings.write("[General]\nlanguage=cs\n");
    settings.close();
    environment.append({QStringLiteral("XDG_CONFIG_HOME"), config});
    const Run r = runAscent(QStringList{"--example", "4.1", "--report", "text"} + options, {},
                            Platform::Offscreen, environment);
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(QString::fromUtf8(r.out).startsWith(startsWith), r.out.left(60).constData());
}

// Without a display the window cannot open, but the command line is read first: a mistyped option is
// named as one (it was taken for a window and answered with "no display found").
void TestCommandLine::withoutADisplay()
{
    const Run typo = runAscent({"--exampel", "4.1"}, {}, Platform::NoDisplay);
    QCOMPARE(typo.exitCode, 2);
    QCOMPARE(typo.err.count('\n'), 1);
    QVERIFY2(typo.err.contains("exampel") && !typo.err.contains("display"), typo.err.constData());
    const Run window = runAscent({"--example", "4.1"}, {}, Platform::NoDisplay);
    QCOMPARE(window.exitCode, 2);
    QCOMPARE(window.err.count('\n'), 1);
    QVERIFY2(window.err.contains("no display found"), window.err.constData());
    const Run czech = runAscent({"--language", "cs"}, {}, Platform::NoDisplay);
    QCOMPARE(czech.exitCode, 2);
    QVERIFY2(czech.err.contains("displej"), czech.err.constData());
    // An option's value that looks like an option is its value, as the parser reads it: "--scenario
    // --report" opens the window on a file named "--report" (Qt aborted: widgets without a QApplication).
    const Run value = runAscent({"--scenario", "--report"}, {}, Platform::NoDisplay);
    QCOMPARE(value.exitCode, 2);
    QVERIFY2(value.err.contains("no display found"), value.err.constData());
    const Run shot = runAscent({"--scenario", "-h", "--screenshot", m_dir.filePath("value.png")});
    QCOMPARE(shot.exitCode, 2);
    QCOMPARE(shot.err.count('\n'), 1);
    QVERIFY2(shot.err.contains("-h: no such file"), shot.err.constData());
    // Qt's -platform names a display.
    QCOMPARE(runAscent({"-platform", "offscreen", "--example", "4.1", "--screenshot",
                        m_dir.filePath("platform.png")},
                       {}, Platform::NoDisplay)
                 .exitCode,
             0);
    // What works without a display still does.
    QCOMPARE(runAscent({"--example", "4.1", "--report", "json"}, {}, Platform::NoDisplay).exitCode, 0);
}

void TestCommandLine::exportCharts()
{
    const QString out = m_dir.filePath("charts");
    const Run r = runAscent({"--example", "4.2", "--export-charts", out, "--size", "800x600"});
    QCOMPARE(r.exitCode, 0);
    for (const char* name : {"velocity-altitude", "payload-ratio-map", "staging", "mass-budget"}) {
        const QImage image(QDir(out).filePath(QString::fromLatin1(name) + ".png"));
        QCOMPARE(image.size(), QSize(800, 600));
    }
    QVERIFY(QFile::exists(QDir(out).filePath("report.json")));
    // An output path that is a file, not a folder.
    const Run bad = runAscent({"--example", "4.2", "--export-charts", QDir(out).filePath("report.json")});
    QCOMPARE(bad.exitCode, 2);
}

// A headless export looks for Qt's offscreen platform plugin alone (see main.cpp), unless Qt is asked for
// another: here on the command line, over the environment's offscreen. Also the least --size, written with
// leading zeros.
void TestCommandLine::exportOnAnotherPlatform()
{
    const QString out = m_dir.filePath("minimal");
    const Run r = runAscent({"-platform", "minimal", "--example", "4.1", "--export-charts", out, "--charts",
                             "mass-budget", "--size", "016x0016"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(QImage(QDir(out).filePath("mass-budget.png")).size(), QSize(16, 16));
}

void TestCommandLine::exportChosenCharts()
{
    const QString out = m_dir.filePath("chosen");
    const Run r = runAscent(
        {"--example", "4.1", "--export-charts", out, "--charts", "staging,mass-budget", "--format", "svg"});
    QCOMPARE(r.exitCode, 0);
    QStringList files = QDir(out).entryList(QDir::Files);
    files.sort();
    QCOMPARE(files, (QStringList{"mass-budget.svg", "report.json", "report.txt", "staging.svg"}));
}

void TestCommandLine::exportAllExamples()
{
    const QString out = m_dir.filePath("all");
    const Run r = runAscent({"--example", "all", "--export-charts", out, "--format", "csv"});
    QCOMPARE(r.exitCode, 0);
    for (const char* id : {"4.1", "4.2", "4.3"}) {
        QVERIFY(QFile::exists(QDir(out).filePath(QString::fromLatin1(id) + "/payload-ratio-map.csv")));
        QVERIFY(QFile::exists(QDir(out).filePath(QString::fromLatin1(id) + "/report.json")));
    }
    // Only the charts that have something to show: 4.3 has no mass flows, so no V(t), h(t).
    QVERIFY(QFile::exists(QDir(out).filePath("4.2/velocity-altitude.csv")));
    QVERIFY(!QFile::exists(QDir(out).filePath("4.3/velocity-altitude.csv")));
    QVERIFY(!QFile::exists(QDir(out).filePath("4.1/flow-regime.csv")));
}

// One example of the batch that cannot be written (its folder is a file) fails the export with one line
// that names it, and nothing on stdout.
void TestCommandLine::exportOfABatchFails()
{
    const QString out = m_dir.filePath(QStringLiteral("failing"));
    QVERIFY(QDir().mkpath(out));
    writeFile(m_dir, QStringLiteral("failing/4.3"), "not a folder");
    const Run r = runAscent({"--example", "all", "--export-charts", out, "--report", "json"});
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY2(r.err.contains("4.3") && r.err.contains("not a folder"), r.err.constData());
    QVERIFY(r.out.isEmpty());
}

// A report that cannot be written (the reports are written beside the drawing of the charts, from the
// start) fails the export the same way, naming the file; every file written is whole, and no temporary
// file is left. How many charts were drawn by then depends on the timing: none may be.
void TestCommandLine::exportOfAReportFails()
{
    const QString out = m_dir.filePath(QStringLiteral("failing-report"));
    QVERIFY(QDir().mkpath(QDir(out).filePath(QStringLiteral("4.2/report.txt"))));
    const Run r = runAscent({"--example", "all", "--export-charts", out, "--report", "json"});
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY2(r.err.contains("report.txt"), r.err.constData());
    QVERIFY(r.out.isEmpty());
    QVERIFY(QFileInfo(QDir(out).filePath(QStringLiteral("4.2/report.json"))).size() > 100);
    QDirIterator files(out, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
    while (files.hasNext()) {
        const QString path = files.next();
        QVERIFY2(path.endsWith(".png") || path.endsWith(".json") || path.endsWith(".txt"), qPrintable(path));
        if (path.endsWith(".png"))
            QVERIFY2(QImage(path).size() == QSize(1200, 800), qPrintable(path));
    }
}

// The same input gives the same files in every run, byte for byte.
void TestCommandLine::exportIsTheSameEveryRun()
{
    const QString first = m_dir.filePath(QStringLiteral("first-run"));
    const QString second = m_dir.filePath(QStringLiteral("second-run"));
    for (const QString& out : {first, second})
        QCOMPARE(runAscent({"--example", "all", "--export-charts", out}).exitCode, 0);
    int compared = 0;
    for (const char* id : {"4.1", "4.2", "4.3"}) {
        const QDir a(QDir(first).filePath(QString::fromLatin1(id))),
            b(QDir(second).filePath(QString::fromLatin1(id)));
        QCOMPARE(b.entryList(QDir::Files), a.entryList(QDir::Files));
        for (const QString& name : a.entryList(QDir::Files)) {
            QFile fa(a.filePath(name)), fb(b.filePath(name));
            QVERIFY(fa.open(QIODevice::ReadOnly) && fb.open(QIODevice::ReadOnly));
            QVERIFY2(fa.readAll() == fb.readAll(), qPrintable(QStringLiteral("%1/%2").arg(id, name)));
            ++compared;
        }
    }
    QCOMPARE(compared, 16 + 6); // the charts that apply to the three examples and their reports
}

void TestCommandLine::exportWithAFileInTheWayFails_data()
{
    QTest::addColumn<QStringList>("blocked");
    // A folder in the way in every example's folder.
    QTest::newRow("payload-ratio map")
        << QStringList{"4.1/payload-ratio-map.png", "4.2/payload-ratio-map.png", "4.3/payload-ratio-map.png"};
    // The first kind, one example's.
    QTest::newRow("V(t), h(t) of 4.2") << QStringList{"4.2/velocity-altitude.png"};
    // The last kind taken.
    QTest::newRow("losses of 4.1") << QStringList{"4.1/losses.png"};
}

// A chart that cannot be written fails the export with one line naming it; every file that was written is
// whole, and none is left half-written.
void TestCommandLine::exportWithAFileInTheWayFails()
{
    QFETCH(QStringList, blocked);
    const QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("out"));
    for (const QString& path : blocked)
        QVERIFY(QDir().mkpath(QDir(out).filePath(path)));
    const Run r = runAscent({"--example", "all", "--export-charts", out, "--report", "json"});
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(r.err.count('\n'), 1);
    const QString name = QFileInfo(blocked.front()).fileName();
    QVERIFY2(r.err.contains(name.toUtf8()) && r.err.contains("cannot be saved"), r.err.constData());
    QVERIFY(r.out.isEmpty());
    QVERIFY(onlyWholeFiles(out, QSize(1200, 800)));
}

void TestCommandLine::workedSolution()
{
    const auto writeFolder = [this](const char* name) {
        const QString path = m_dir.filePath(QString::fromLatin1(name));
        QDir().mkpath(path);
        return path;
    };
    // The page of the Solution tab, for a handout: HTML or PDF by the file's name, in the language asked for,
    // without a display; beside a report on stdout or a chart export.
    const QString html = m_dir.filePath("solution.html");
    const Run page = runAscent({"--example", "4.3", "--worked-solution", html}, {}, Platform::NoDisplay);
    QCOMPARE(page.exitCode, 0);
    QVERIFY(page.out.isEmpty() && page.err.isEmpty());
    QFile file(html);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(file.readAll());
    for (const char* seen : {"1. The same rocket as a single stage", "Textbook check", "6,412.665"})
        QVERIFY2(text.contains(QString::fromUtf8(seen)), seen);

    const QString pdf = m_dir.filePath("reseni.pdf");
    const Run czech =
        runAscent({"--language", "cs", "--example", "4.1", "--report", "json", "--worked-solution", pdf});
    QCOMPARE(czech.exitCode, 0);
    QVERIFY(QJsonDocument::fromJson(czech.out).isObject());
    QFile written(pdf);
    QVERIFY(written.open(QIODevice::ReadOnly));
    const QByteArray bytes = written.readAll();
    QVERIFY(bytes.startsWith("%PDF-"));
    QVERIFY(bytes.size() > 10000);

    // Beside a chart export, into the folder the export makes.
    const QString charts = m_dir.filePath("with-solution");
    const Run both = runAscent({"--example", "4.2", "--export-charts", charts, "--worked-solution",
                                QDir(charts).filePath("solution.html")});
    QCOMPARE(both.exitCode, 0);
    QVERIFY(QFileInfo::exists(QDir(charts).filePath("solution.html")));
    QVERIFY(QFileInfo::exists(QDir(charts).filePath("staging.png")));
    // A page that cannot be written is found out before any chart is: no folder is left behind.
    const QString none = m_dir.filePath("not-exported");
    const Run early = runAscent({"--example", "4.1", "--export-charts", none, "--worked-solution",
                                 m_dir.filePath("missing/solution.pdf")});
    QCOMPARE(early.exitCode, 2);
    QVERIFY2(early.err.contains("solution.pdf: cannot be saved"), early.err.constData());
    QVERIFY(!QFileInfo::exists(none));
    const Run folder = runAscent({"--example", "4.1", "--worked-solution", writeFolder("a-folder.html")});
    QCOMPARE(folder.exitCode, 2);
    QVERIFY2(folder.err.contains("is a folder"), folder.err.constData());

    // A file that cannot be written is named, and nothing else is left half done.
    const Run bad =
        runAscent({"--example", "4.1", "--worked-solution", m_dir.filePath("no/such/dir/x.html")});
    QCOMPARE(bad.exitCode, 2);
    QCOMPARE(bad.err.count('\n'), 1);
    QVERIFY2(bad.err.contains("x.html: cannot be saved"), bad.err.constData());
}

void TestCommandLine::screenshot()
{
    const QString png = m_dir.filePath(QStringLiteral("window.png"));
    const Run r = runAscent({"--example", "4.2", "--screenshot", png, "--size", "900x640"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.isEmpty());
    QCOMPARE(QImage(png).size(), QSize(900, 640));
    // Only the PNG: no temporary file is left beside it.
    QCOMPARE(QDir(m_dir.path()).entryList({QStringLiteral("window.png*")}, QDir::Files),
             QStringList{QStringLiteral("window.png")});
    // The PNG (the charts' encoder) holds the picture Qt's BMP writer writes, pixel for pixel.
    const QString bmp = m_dir.filePath(QStringLiteral("window.bmp"));
    QCOMPARE(runAscent({"--example", "4.2", "--screenshot", bmp, "--size", "900x640"}).exitCode, 0);
    QCOMPARE(QImage(png).convertToFormat(QImage::Format_RGB32),
             QImage(bmp).convertToFormat(QImage::Format_RGB32));
}

void TestCommandLine::screenshotOfBadInput_data()
{
    QTest::addColumn<QByteArray>("file");
    QTest::addColumn<QString>("mustSay");
    QTest::addRow("syntax error") << QByteArray("{\n  \"payload_mass\": 100,") << "line 2, column";
    QTest::addRow("wrong type") << QByteArray(R"({"payload_mass": "heavy", "stages": []})") << "payload_mass";
    QTest::addRow("does not lift off") << QByteArray(R"({"payload_mass": 100, "launch_mass": 4000,
            "stages": [{"structural_ratio": 0.2, "isp": 1200, "mass_flow": 30}]})")
                                       << "does not lift off";
    QTest::addRow("missing file") << QByteArray() << "no such file";
    QTest::addRow("folder") << QByteArray("folder") << "is a folder";
    QTest::addRow("pipe") << QByteArray("pipe") << "is not a regular file";
}

// A scenario file that cannot be read or solved: one line on stderr and status 2 at once, as for a report;
// the window would have shown the error in a message box and waited for it to be closed. The old
// screenshot stays as it was.
void TestCommandLine::screenshotOfBadInput()
{
    QFETCH(QByteArray, file);
    QFETCH(QString, mustSay);
    QString scenario = m_dir.filePath(QStringLiteral("missing.json"));
    if (file == "folder") {
        scenario = m_dir.filePath(QStringLiteral("a-folder.json"));
        QVERIFY(QDir().mkpath(scenario));
    } else if (file == "pipe") {
        scenario = m_dir.filePath(QStringLiteral("a-pipe.json"));
        QFile::remove(scenario);
        QCOMPARE(::mkfifo(QFile::encodeName(scenario).constData(), 0600), 0);
    } else if (!file.isEmpty()) {
        scenario = writeFile(m_dir, QStringLiteral("bad-for-screenshot.json"), file);
    }
    const QString png = writeFile(m_dir, QStringLiteral("old.png"), "old picture");
    const Run r = runAscent({"--scenario", scenario, "--screenshot", png});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.isEmpty());
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY2(QString::fromUtf8(r.err).contains(mustSay), r.err.constData());
    QFile old(png);
    QVERIFY(old.open(QIODevice::ReadOnly));
    QCOMPARE(old.readAll(), QByteArray("old picture"));
}

// No room for the PNG: the old file is kept whole, and the message says why (Qt says "Unknown error").
void TestCommandLine::screenshotIntoAFullDiskKeepsTheOldFile()
{
    const QString png = writeFile(m_dir, QStringLiteral("kept.png"), "old picture");
    const Run r = ascent::test::withFileSizeLimit(16 * 1024, [&] {
        return runAscent({"--example", "4.1", "--screenshot", png});
    });
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY2(r.err.contains("kept.png") && r.err.contains("size limit"), r.err.constData());
    QFile old(png);
    QVERIFY(old.open(QIODevice::ReadOnly));
    QCOMPARE(old.readAll(), QByteArray("old picture"));
    QCOMPARE(QDir(m_dir.path()).entryList({QStringLiteral("kept.png*")}, QDir::Files),
             QStringList{QStringLiteral("kept.png")});
}

// "-" reads the scenario from standard input, for pipes in scripts; the report is the file's.
void TestCommandLine::scenarioFromStandardInput()
{
    const QString file = QStringLiteral(ASCENT_SOURCE_DIR "/examples/example-4.2.ascent.json");
    const Run piped = runAscent({"--scenario", "-", "--report", "json"}, file);
    const Run named = runAscent({"--scenario", file, "--report", "json"});
    QCOMPARE(piped.exitCode, 0);
    QVERIFY(!piped.out.isEmpty());
    QCOMPARE(piped.out, named.out);
    // A screenshot reads it once to check it and the window opens what was read (a second read found
    // nothing, and the window's message box waited for ever).
    const QString png = m_dir.filePath(QStringLiteral("piped.png"));
    const Run shot = runAscent({"--scenario", "-", "--screenshot", png, "--size", "900x640"}, file);
    QCOMPARE(shot.exitCode, 0);
    QCOMPARE(QImage(png).size(), QSize(900, 640));
    const Run bad =
        runAscent({"--scenario", "-", "--report", "json"}, writeFile(m_dir, "not-json.txt", "not json"));
    QCOMPARE(bad.exitCode, 2);
    QVERIFY2(bad.err.startsWith("ascent: standard input: "), bad.err.constData());
}

namespace {
/// The data row's `arguments` exit with status 2, nothing on stdout and one line on stderr holding `message`.
void refusedWithOneLine()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, message);
    const Run r = runAscent(arguments);
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.isEmpty());
    const QString err = QString::fromUtf8(r.err);
    QCOMPARE(err.count(u'\n'), 1);
    QVERIFY2(err.contains(message), qPrintable(err));
}

QJsonObject reportOf(const QStringList& arguments)
{
    const Run r = runAscent(arguments + QStringList{"--report", "json"});
    if (r.exitCode != 0)
        qWarning("%s", r.err.constData());
    return QJsonDocument::fromJson(r.out).object();
}
} // namespace

// The sweep's values, each against a run of its own on a file with that value.
void TestCommandLine::sweepReport()
{
    const QJsonObject report =
        reportOf({"--example", "4.2", "--sweep", "stages[0].propellant_mass=4000:9000:6"});
    QCOMPARE(report.value("example").toString(), QStringLiteral("4.2")); // the scenario's own report too
    const QJsonObject sweep = report.value("sweep").toObject();
    QCOMPARE(sweep.value("parameter").toString(), QStringLiteral("stages[0].propellant_mass"));
    const QJsonArray values = sweep.value("values").toArray();
    QCOMPARE(values.size(), 6);
    QCOMPARE(values.at(0).toDouble(), 4000.0);
    QCOMPARE(values.at(5).toDouble(), 9000.0);
    QFile example(QStringLiteral(ASCENT_SOURCE_DIR "/examples/example-4.2.ascent.json"));
    QVERIFY(example.open(QIODevice::ReadOnly));
    QJsonObject file = QJsonDocument::fromJson(example.readAll()).object();
    for (int k : {0, 3, 5}) {
        QJsonArray stages = file.value("stages").toArray();
        QJsonObject first = stages.at(0).toObject();
        first.insert("propellant_mass", values.at(k));
        stages[0] = first;
        file.insert("stages", stages);
        const QString path =
            writeFile(m_dir, QStringLiteral("variant-%1.json").arg(k), QJsonDocument(file).toJson());
        const QJsonObject single = reportOf({"--scenario", path});
        const QJsonObject result = sweep.value("results").toArray().at(k).toObject();
        for (const char* key : {"ideal_velocity", "burnout_velocity", "burnout_altitude", "burnout_time",
                                "apogee_altitude", "apogee_time", "losses"})
            QVERIFY2(result.value(key) == single.value(key), key);
    }
}

// --sweep with --export-charts: the input's charts with every variant over them along the sweep's colours
// (its first one dark violet), the results against the value as sweep.png, and report.json with the sweep
// as --report json prints it.
void TestCommandLine::sweepCharts()
{
    const QString dir = m_dir.filePath(QStringLiteral("swept"));
    const QStringList arguments{"--example",       "4.2", "--sweep", "payload_mass=100:400:4",
                                "--export-charts", dir};
    QCOMPARE(runAscent(arguments).exitCode, 0);
    QVERIFY(QImage(QDir(dir).filePath(QStringLiteral("sweep.png"))).size() == QSize(1200, 800));
    QFile file(QDir(dir).filePath(QStringLiteral("report.json")));
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(QJsonDocument::fromJson(file.readAll()).object().value("sweep"),
             reportOf({"--example", "4.2", "--sweep", "payload_mass=100:400:4"}).value("sweep"));
    const QImage staging(QDir(dir).filePath(QStringLiteral("staging.png")));
    const QRgb first = qRgb(0x44, 0x01, 0x54), last = qRgb(0xa8, 0xbf, 0x1e); // the scale's ends
    int firstPixels = 0, lastPixels = 0;
    for (int y = 0; y < staging.height(); ++y)
        for (int x = 0; x < staging.width(); ++x) {
            firstPixels += staging.pixel(x, y) == first;
            lastPixels += staging.pixel(x, y) == last;
        }
    QVERIFY(firstPixels > 20 && lastPixels > 20);
    QCOMPARE(runAscent({"--example", "4.2", "--sweep", "payload_mass=100:400:4", "--export-charts", dir,
                        "--report", "csv"})
                 .out.count('\n'),
             5); // a row per value below the header
}

void TestCommandLine::sweepCsv()
{
    const Run r = runAscent(
        {"--example", "4.1", "--sweep", "stages[0].mass_flow=1:40:4", "--report", "csv", "--language", "cs"});
    QCOMPARE(r.exitCode, 0);
    const QStringList lines = QString::fromUtf8(r.out).split(u'\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 5);
    QVERIFY2(lines[0].startsWith("parameter,value,ideal_velocity_m_s,burnout_velocity_m_s,"),
             qPrintable(lines[0]));
    QVERIFY(lines[0].endsWith(",error"));
    // 1 kg/s does not lift off: its row has the error, quoted (it holds commas), and no numbers.
    QVERIFY2(lines[1].startsWith("stages[0].mass_flow,1,,,"), qPrintable(lines[1]));
    QVERIFY2(lines[1].endsWith(u'"'), qPrintable(lines[1]));
    // 40 kg/s is the book's: V_f = 1052.03… m/s, '.' decimals even in Czech.
    QVERIFY2(lines[4].startsWith("stages[0].mass_flow,40,1816.95"), qPrintable(lines[4]));
    QVERIFY(lines[4].contains(",1052.03"));
    QVERIFY(lines[4].endsWith(u','));
}

void TestCommandLine::reportCsvWithoutSweep()
{
    const Run r = runAscent({"--example", "4.1", "--report", "csv"});
    QCOMPARE(r.exitCode, 0);
    const QStringList lines = QString::fromUtf8(r.out).split(u'\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 2);
    QVERIFY(lines[0].startsWith("ideal_velocity_m_s,burnout_velocity_m_s,"));
    QVERIFY(lines[1].startsWith("1816.95"));
}

void TestCommandLine::badSweep_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("message");
    const QStringList e42{"--example", "4.2", "--report", "json", "--sweep"};
    QTest::addRow("no such path") << (e42 + QStringList{"stages[3].isp=1:2:3"})
                                  << "stages[3].isp is not a field";
    QTest::addRow("not a number") << (e42 + QStringList{"gravity=1:2:3"}) << "gravity is not a number";
    QTest::addRow("N = 1") << (e42 + QStringList{"payload_mass=1:2:1"})
                           << "N must be a whole number from 2 to 101";
    QTest::addRow("N = 102") << (e42 + QStringList{"payload_mass=1:2:102"}) << "from 2 to 101";
    QTest::addRow("FROM = TO") << (e42 + QStringList{"payload_mass=3:3:5"}) << "FROM and TO must differ";
    QTest::addRow("not a range") << (e42 + QStringList{"payload_mass"}) << "PATH=FROM:TO:N";
    QTest::addRow("text report") << QStringList{"--example", "4.2",     "--report",
                                                "text",      "--sweep", "g0=9:10:3"}
                                 << "--report json or --report csv";
    QTest::addRow("no report") << QStringList{"--example", "4.2", "--sweep", "g0=9:10:3"}
                               << "--report json or --report csv, or with --export-charts";
    QTest::addRow("all examples") << QStringList{"--example",         "all",     "--export-charts",
                                                 m_dir.filePath("x"), "--sweep", "g0=9:10:3"}
                                  << "not all";
}

void TestCommandLine::badSweep()
{
    refusedWithOneLine();
}

void TestCommandLine::exportData()
{
    const QString csv = m_dir.filePath("flight.csv"), json = m_dir.filePath("flight.json");
    QCOMPARE(runAscent({"--example", "4.2", "--export-data", csv, "--language", "cs"}).exitCode, 0);
    const Run withReport = runAscent({"--example", "4.2", "--export-data", json, "--report", "json"});
    QCOMPARE(withReport.exitCode, 0);
    QVERIFY(!withReport.out.isEmpty());
    QFile c(csv), j(json);
    QVERIFY(c.open(QIODevice::ReadOnly) && j.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(c.readAll()).split(u'\n', Qt::SkipEmptyParts);
    QCOMPARE(lines[0], QStringLiteral("model,stage,time_s,mass_kg,velocity_m_s,altitude_m,downrange_m,"
                                      "flight_path_angle_deg,acceleration_m_s2,dynamic_pressure_pa,mach,"
                                      "gravity_loss_m_s,drag_loss_m_s,steering_loss_m_s"));
    QVERIFY2(lines[1].startsWith("numerical,1,0,10000,0,0,0,90,"), qPrintable(lines[1]));
    const QJsonArray samples = QJsonDocument::fromJson(j.readAll()).object().value("samples").toArray();
    QCOMPARE(samples.size(), lines.size() - 1);
    QCOMPARE(samples.last().toObject().value("model").toString(), QStringLiteral("closed_form"));
    QVERIFY(lines.last().startsWith("closed_form,0,"));
}

void TestCommandLine::badExportData_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("message");
    QTest::addRow("other suffix") << QStringList{"--example", "4.1", "--export-data", m_dir.filePath("d.txt")}
                                  << "must end in .csv or .json";
    QTest::addRow("no input") << QStringList{"--export-data", m_dir.filePath("d.csv")} << "needs --example";
    QTest::addRow("all examples") << QStringList{"--example",       "all",
                                                 "--export-charts", m_dir.filePath("y"),
                                                 "--export-data",   m_dir.filePath("d.csv")}
                                  << "not of all";
    QTest::addRow("a folder") << QStringList{"--example", "4.1", "--export-data",
                                             m_dir.filePath("folder.csv")}
                              << "folder.csv";
}

void TestCommandLine::badExportData()
{
    QDir(m_dir.path()).mkpath("folder.csv");
    refusedWithOneLine();
}

// --format csv is for scripts: the same bytes in Czech and English; csv-local is the language's.
void TestCommandLine::csvIsTheSameInEveryLanguage()
{
    QByteArray csv[2], local[2];
    const char* languages[] = {"en", "cs"};
    for (int k = 0; k < 2; ++k) {
        const QString out = m_dir.filePath(QStringLiteral("csv-%1").arg(QLatin1String(languages[k])));
        for (const char* format : {"csv", "csv-local"}) {
            const QString folder = out + u'-' + QLatin1String(format);
            QCOMPARE(runAscent({"--example", "4.2", "--export-charts", folder, "--format", format, "--charts",
                                "velocity-altitude", "--language", languages[k]})
                         .exitCode,
                     0);
            QFile f(folder + "/velocity-altitude.csv");
            QVERIFY(f.open(QIODevice::ReadOnly));
            (QByteArrayView(format) == "csv" ? csv : local)[k] = f.readAll();
        }
    }
    QCOMPARE(csv[0], csv[1]);
    QVERIFY(csv[0].startsWith("time_s,velocity_m_s,altitude_m,stage\n"));
    QVERIFY(local[0].startsWith("t [s],V [m/s],h [m],"));
    QVERIFY(local[1].startsWith("t [s];V [m/s];h [m];"));
    QVERIFY(local[1].contains(',')); // decimal commas
    QVERIFY(!csv[1].contains(';'));
}

// --compare: the report of the input with every scenario's under "comparison", each the same as its own
// single report; the CSV a row per scenario; the mistakes one line each.
void TestCommandLine::compareReport()
{
    const QString gravityTurn = QStringLiteral(ASCENT_SOURCE_DIR "/examples/gravity-turn.ascent.json");
    const QJsonObject report = reportOf({"--example", "4.1", "--compare", "4.2", gravityTurn});
    QCOMPARE(report.value("example").toString(), QStringLiteral("4.1"));
    const QJsonArray comparison = report.value("comparison").toArray();
    QCOMPARE(comparison.size(), 3);
    QCOMPARE(comparison.at(0).toObject(), reportOf({"--example", "4.1"}));
    QCOMPARE(comparison.at(1).toObject(), reportOf({"--example", "4.2"}));
    QCOMPARE(comparison.at(2).toObject(), reportOf({"--scenario", gravityTurn}));

    const Run csv =
        runAscent({"--example", "4.3", "--compare", "4.2", "--compare", "4.1", "--report", "csv"});
    QCOMPARE(csv.exitCode, 0);
    const QStringList lines = QString::fromUtf8(csv.out).split(u'\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 4);
    QVERIFY(lines[0].startsWith("scenario,ideal_velocity_m_s,burnout_velocity_m_s,"));
    QVERIFY(lines[1].startsWith("4.3,6412.66"));
    QVERIFY(lines[2].startsWith("4.2,5937.16"));
    QVERIFY(lines[3].startsWith("4.1,1816.95"));
}

// --compare with --export-charts: the input's charts with the other scenarios drawn over them, in their
// own colours (the first one's is Okabe and Ito's green), and report.json with the comparison.
void TestCommandLine::compareCharts()
{
    const QString dir = m_dir.filePath(QStringLiteral("compared")),
                  plain = m_dir.filePath(QStringLiteral("plain"));
    const Run run =
        runAscent({"--example", "4.2", "--compare", "4.1", "--export-charts", dir, "--report", "json"});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(runAscent({"--example", "4.2", "--export-charts", plain}).exitCode == 0);
    QFile file(QDir(dir).filePath(QStringLiteral("report.json")));
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject written = QJsonDocument::fromJson(file.readAll()).object();
    const QJsonArray comparison = written.value("comparison").toArray();
    QCOMPARE(comparison.size(), 2);
    QCOMPARE(comparison.at(0).toObject(), reportOf({"--example", "4.2"}));
    QCOMPARE(comparison.at(1).toObject(), reportOf({"--example", "4.1"}));
    QCOMPARE(QJsonDocument::fromJson(run.out).object().value("comparison").toArray(), comparison);
    // The run's green.
    const auto greenPixels = [](const QString& path) {
        const QImage image(path);
        const auto near = [](QRgb p, int r, int g, int b) {
            return std::abs(qRed(p) - r) + std::abs(qGreen(p) - g) + std::abs(qBlue(p) - b) <= 6;
        };
        int n = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                n += near(image.pixel(x, y), 0x00, 0x9e, 0x73);
        return n;
    };
    for (const char* chart :
         {"velocity-altitude.png", "trajectory.png", "flight-history.png", "payload-ratio-map.png"}) {
        QVERIFY2(greenPixels(QDir(dir).filePath(QLatin1String(chart))) > 20, chart); // a marker or a line
        QCOMPARE(greenPixels(QDir(plain).filePath(QLatin1String(chart))), 0);
    }
}

void TestCommandLine::badCompare_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("message");
    QTest::addRow("no report") << QStringList{"--example", "4.1", "--compare", "4.2"} << "--report json";
    QTest::addRow("text report") << QStringList{"--example", "4.1", "--compare", "4.2", "--report", "text"}
                                 << "--report json";
    QTest::addRow("no input") << QStringList{"--compare", "4.2", "--report", "json"}
                              << "--example or --scenario";
    QTest::addRow("sweep") << QStringList{"--example", "4.1",  "--compare", "4.2",
                                          "--report",  "json", "--sweep",   "payload_mass=10:20:3"}
                           << "--compare goes only with";
    QTest::addRow("every example") << QStringList{"--example", "all", "--compare", "4.2", "--report", "json"}
                                   << "not --example all";
    QTest::addRow("a missing file") << QStringList{"--example", "4.1",
                                                   "--compare", m_dir.filePath("none.json"),
                                                   "--report",  "json"}
                                    << "none.json: no such file";
}

void TestCommandLine::badCompare()
{
    refusedWithOneLine();
}

QTEST_GUILESS_MAIN(TestCommandLine)
#include "tst_command_line.moc"
