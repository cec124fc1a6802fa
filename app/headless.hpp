#pragma once
// Runs a job without a window: list the examples, print a report, export charts. Returns the exit status.
#include "command_line.hpp"

namespace ascent::ui {
class MainWindow;
}

namespace ascent::app {

int runHeadless(const Job& job);

/// For --screenshot: 0 when the scenario file of the job reads and solves (its warnings on stderr), else
/// the exit status after the one error line. The window would show the error in a message box and wait.
int checkScreenshotInput(const Job& job);

/// Renders the window at job.size into job.screenshotPath (PNG, or BMP for a .bmp name), through a
/// temporary file, once it has settled (MainWindow::picture).
int saveScreenshot(ui::MainWindow& window, const Job& job);

} // namespace ascent::app
