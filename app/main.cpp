// ascent: the window, or a headless job (report, chart export) chosen on the command line.
#include "command_line.hpp"
#include "headless.hpp"

#include <ascent/ui/app_style.hpp>
#include <ascent/ui/font_warmup.hpp>
#include <ascent/ui/language.hpp>
#include <ascent/ui/main_window.hpp>
#include <ascent/ui/process_memory.hpp>

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QIcon>
#include <QSettings>
#include <QTextStream>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#if defined(Q_OS_LINUX)
#include <unistd.h>
#endif
#include <memory>
#include <string_view>

namespace {
/// Headless runs keep stderr for their own one-line messages: Qt's diagnostics (a missing runtime folder,
/// font set-up) are dropped unless ASCENT_DEBUG is set.
void quietMessages(QtMsgType type, const QMessageLogContext& context, const QString& message)
{
    if (type == QtFatalMsg || qEnvironmentVariableIsSet("ASCENT_DEBUG"))
        QTextStream(stderr) << qFormatLogMessage(type, context, message) << '\n';
}

/// The folder that holds only Qt's offscreen platform plugin (a link to the system's, made by the build
/// beside the program and installed with it), or empty. Qt reads the metadata of every platform plugin in
/// its folders before it loads one (eight files on Debian 12): 1.5 ms of an export of all examples (82.8 ->
/// 81.3 ms, medians of 40 interleaved runs).
QString offscreenPluginFolder()
{
#if defined(Q_OS_LINUX) && defined(ASCENT_QT_PLUGINS_FROM_BIN)
    char exe[4096];
    const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe);
    if (n <= 0 || n == ssize_t(sizeof exe))
        return {};
    const QString bin = QFileInfo(QString::fromLocal8Bit(exe, n)).absolutePath();
    for (const QString& folder : {bin + QStringLiteral("/qt-plugins"),
                                  QDir::cleanPath(bin + QStringLiteral("/" ASCENT_QT_PLUGINS_FROM_BIN))})
        if (QFileInfo::exists(folder + QStringLiteral("/platforms/libqoffscreen.so"))) // leads to the plugin
            return folder;
#endif
    return {};
}

/// Whether the run can do with Qt's offscreen platform plugin alone: it draws headless but not the window
/// (whose screenshot takes its icons from the image plugins), on the offscreen platform, and neither the
/// environment nor Qt's options on the command line ask for a plugin of another kind or from elsewhere.
bool onlyOffscreenPlugin(int argc, char** argv)
{
    if (ascent::app::CommandLine::drawsWindow(argc, argv) || qgetenv("QT_QPA_PLATFORM") != "offscreen")
        return false;
    for (const char* variable : {"QT_PLUGIN_PATH", "QT_QPA_PLATFORM_PLUGIN_PATH", "QT_QPA_PLATFORMTHEME",
                                 "QT_STYLE_OVERRIDE", "QT_QPA_GENERIC_PLUGINS"})
        if (qEnvironmentVariableIsSet(variable))
            return false;
    // Qt's own options, with one dash or two, a value after them or after '='.
    for (int i = 1; i < argc && std::strcmp(argv[i], "--") != 0; ++i) {
        const char* a = argv[i];
        if (a[0] != '-')
            continue;
        a += a[1] == '-' ? 2 : 1;
        const std::string_view name(a, std::strcspn(a, "="));
        for (std::string_view option : {"platform", "platformpluginpath", "platformtheme", "plugin", "style"})
            if (name == option)
                return false;
    }
    return true;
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
    // A headless run that draws (charts, a worked solution) needs no plugin but the offscreen platform.
    if (gui && onlyOffscreenPlugin(argc, argv))
        if (const QString folder = offscreenPluginFolder(); !folder.isEmpty())
            QCoreApplication::setLibraryPaths({folder});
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
