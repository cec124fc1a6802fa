#pragma once
// Runs a job without a window: list the examples, print a report, export charts. Returns the exit status.
#include "command_line.hpp"

class QWidget;

namespace ascent::app {

int runHeadless(const Job& job);

/// Renders the window at job.size into job.screenshotPath (PNG).
int saveScreenshot(QWidget& window, const Job& job);

} // namespace ascent::app
