// ascent: the window, or a headless job (report, chart export) chosen on the command line.
#include "command_line.hpp"
#include "headless.hpp"

#include <ascent/document/language.hpp>
#include <ascent/widgets/app_style.hpp>
#include <ascent/widgets/main_window.hpp>

#include <QApplication>
#include <QIcon>
#include <QSettings>
#include <QTemporaryDir>
#include <QTextStream>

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
    std::unique_ptr<QCoreApplication> application =
        gui ? std::make_unique<QApplication>(argc, argv) : std::make_unique<QCoreApplication>(argc, argv);
    if (gui)
        ui::AppStyle::install();
    QCoreApplication::setOrganizationName(QStringLiteral("Ascent"));
    QCoreApplication::setApplicationName(QStringLiteral("ascent"));
    QCoreApplication::setApplicationVersion(QStringLiteral(ASCENT_VERSION));

    // The language first, so that even --help and errors speak it.
    QString language = app::CommandLine::languageArgument(argc, argv);
    if (language.isEmpty())
        language =
            opensWindow
                ? QSettings().value(QStringLiteral("language"), ui::Language::systemDefault()).toString()
                : ui::Language::environmentDefault();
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
    if (job.kind != app::Job::Kind::Window && job.kind != app::Job::Kind::Screenshot)
        return app::runHeadless(job);

    if (job.kind == app::Job::Kind::Screenshot)
        if (const int status = app::checkScreenshotInput(job))
            return status;
    QApplication::setApplicationDisplayName(QStringLiteral("Ascent"));
    // The launcher and the icon are installed under the AppStream id (cmake/Install.cmake).
    QGuiApplication::setDesktopFileName(QStringLiteral(ASCENT_APP_ID));
    QApplication::setWindowIcon(
        QIcon::fromTheme(QStringLiteral(ASCENT_APP_ID), QIcon(QStringLiteral(":/icons/ascent.svg"))));
    // A screenshot is the window as it opens from its defaults, the same on every machine: not the tab,
    // splitter or Fig. 4-11 curves that the person's window last had (settings of a folder of its own,
    // empty). The language was chosen above.
    QTemporaryDir noSettings;
    if (job.kind == app::Job::Kind::Screenshot && noSettings.isValid()) {
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, noSettings.path());
    }
    ui::MainWindow window;
    if (!job.scenarioPath.isEmpty())
        window.openFile(job.scenarioPath);
    else if (!job.exampleId.isEmpty())
        window.openExample(job.exampleId);
    if (job.kind == app::Job::Kind::Screenshot)
        return app::saveScreenshot(window, job);
    window.show();
    return QApplication::exec();
}
