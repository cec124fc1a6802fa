// ascent: the window, or a headless job (report, chart export) chosen on the command line.
#include "command_line.hpp"
#include "headless.hpp"

#include <ascent/ui/app_style.hpp>
#include <ascent/ui/font_warmup.hpp>
#include <ascent/ui/language.hpp>
#include <ascent/ui/main_window.hpp>
#include <ascent/ui/process_memory.hpp>

#include <QApplication>
#include <QIcon>
#include <QSettings>
#include <QTextStream>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace {
/// Headless runs keep stderr for their own one-line messages: Qt's diagnostics (a missing runtime folder,
/// font set-up) are dropped unless ASCENT_DEBUG is set.
void quietMessages(QtMsgType type, const QMessageLogContext& context, const QString& message)
{
    if (type == QtFatalMsg || qEnvironmentVariableIsSet("ASCENT_DEBUG"))
        QTextStream(stderr) << qFormatLogMessage(type, context, message) << '\n';
}

/// A display in the environment, or a platform or display named on the command line (Qt's -platform,
/// -display).
bool hasDisplay(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i)
        for (const char* option : {"-platform", "--platform", "-display", "--display"})
            if (!std::strcmp(argv[i], option))
                return true;
    return qEnvironmentVariableIsSet("DISPLAY") || qEnvironmentVariableIsSet("WAYLAND_DISPLAY") ||
           qEnvironmentVariableIsSet("QT_QPA_PLATFORM");
}
} // namespace

int main(int argc, char** argv)
{
    ascent::ui::reserveHugePageHeap(); // before Qt allocates
    using namespace ascent;
    const bool widgets = app::CommandLine::needsWidgets(argc, argv);
    const bool opensWindow = app::CommandLine::wantsWindow(argc, argv);
    // A window without a display to open it on: the command line is still read first, so that a mistyped
    // option is named as such rather than taken for a window.
    const bool noDisplay = opensWindow && !hasDisplay(argc, argv);
    if (!opensWindow) {
        qInstallMessageHandler(quietMessages);
        if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen"); // exports draw without a display
    }
    const bool gui = widgets && !noDisplay;
    if (gui)
        ui::startReadingFontConfiguration(); // while Qt starts; after the last change to the environment
    std::unique_ptr<QCoreApplication> application =
        gui ? std::make_unique<QApplication>(argc, argv) : std::make_unique<QCoreApplication>(argc, argv);
    // On every way out of main the font thread ends before the application does: Qt's font database, torn
    // down with it, frees fontconfig's configuration (see font_warmup.hpp).
    struct FontThreadJoin {
        ~FontThreadJoin() { ui::finishReadingFontConfiguration(); }
    } fontThreadJoin;
    if (gui)
        ui::AppStyle::install();
    QCoreApplication::setOrganizationName(QStringLiteral("Ascent"));
    QCoreApplication::setApplicationName(QStringLiteral("ascent"));
    QCoreApplication::setApplicationVersion(QStringLiteral(ASCENT_VERSION));

    // The language first, so that even --help and errors speak it.
    QString language = app::CommandLine::languageArgument(argc, argv);
    if (language.isEmpty())
        language = QSettings().value(QStringLiteral("language"), ui::Language::systemDefault()).toString();
    ui::Language::apply(language);

    const app::ParseOutcome parsed = app::CommandLine::parse(QCoreApplication::arguments());
    if (!parsed.job) {
        QTextStream(stderr) << "ascent: " << parsed.error << '\n';
        return 2;
    }
    const app::Job& job = *parsed.job;
    if (!parsed.output.isEmpty()) {
        QTextStream(stdout) << parsed.output;
        return 0;
    }
    // A window job without a QApplication: no display (noDisplay), or, should the raw peek above ever read
    // the command line otherwise than the parser (CommandLine::wantsWindow skips the values of options), an
    // error rather than widgets without a QApplication.
    if ((job.kind == app::Job::Kind::Window || job.kind == app::Job::Kind::Screenshot) &&
        !qobject_cast<QApplication*>(application.get())) {
        QTextStream(stderr) << "ascent: " << app::CommandLine::noDisplayMessage() << '\n';
        return 2;
    }
    if (job.kind != app::Job::Kind::Window && job.kind != app::Job::Kind::Screenshot) {
        const int status = app::runHeadless(job);
        // Every file is written and committed and nothing else is kept: out without tearing down Qt, the
        // fonts and the charts' memory piece by piece (10-15 ms, a tenth of an export).
        std::fflush(nullptr);
        std::_Exit(status);
    }

    if (job.kind == app::Job::Kind::Screenshot)
        if (const int status = app::checkScreenshotInput(job))
            return status;
    // The window's first text would read the font configuration again beside the thread (font_warmup.hpp).
    ui::finishReadingFontConfiguration();

    QApplication::setApplicationDisplayName(QStringLiteral("Ascent"));
    QGuiApplication::setDesktopFileName(QStringLiteral("ascent"));
    QApplication::setWindowIcon(
        QIcon::fromTheme(QStringLiteral("ascent"), QIcon(QStringLiteral(":/icons/ascent.svg"))));
    ui::MainWindow window;
    if (!job.scenarioPath.isEmpty())
        window.openFile(job.scenarioPath);
    else if (!job.exampleId.isEmpty())
        window.openExample(job.exampleId);
    if (job.kind == app::Job::Kind::Screenshot) {
        // Out as an export leaves, once the file is committed: the window never closed, so there are no
        // settings to save, and tearing the window and Qt down piece by piece took a tenth of the run.
        const int status = app::saveScreenshot(window, job);
        std::fflush(nullptr);
        std::_Exit(status);
    }
    window.show();
    return QApplication::exec();
}
