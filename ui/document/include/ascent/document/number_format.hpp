#pragma once
// Numbers as a person reads them: the current language's decimal separator and digit grouping.
#include <QLocale>
#include <QString>

namespace ascent::ui {

/// A value with `decimals` digits after the separator, grouped as the locale groups them.
QString formatNumber(double value, int decimals, const QLocale& locale = QLocale());
/// A value with `significant` significant digits, never in exponent form for everyday magnitudes.
QString formatSignificant(double value, int significant, const QLocale& locale = QLocale());
/// Parses a number typed in the locale's form, accepting '.' too where the locale uses ','.
bool parseNumber(const QString& text, double& value, const QLocale& locale = QLocale());

} // namespace ascent::ui
