#pragma once
// What the JSON and the text report share. Private to report*.cpp.
#include <ascent/document/report.hpp>

namespace ascent::ui::detail {

/// The scenario file's warnings and the solution's, in words, in that order.
QStringList allWarnings(const ReportInput& in);

} // namespace ascent::ui::detail
