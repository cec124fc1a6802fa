#include <ascent/document/number_format.hpp>

#include <algorithm>
#include <cmath>

namespace ascent::ui {

QString formatNumber(double value, int decimals, const QLocale& locale)
{
    if (!std::isfinite(value))
        return QStringLiteral("—");
    // No "-0" nor "-0.000": a value that rounds to zero is written as zero.
    if (std::abs(value) < 0.5 * std::pow(10.0, -std::clamp(decimals, 0, 300)))
        value = 0.0;
    return locale.toString(value, 'f', decimals);
}

QString formatSignificant(double value, int significant, const QLocale& locale)
{
    if (!std::isfinite(value))
        return QStringLiteral("—");
    if (value == 0.0)
        return locale.toString(0);
    const double magnitude = std::floor(std::log10(std::abs(value)));
    if (magnitude >= 15 || magnitude <= -6)
        return locale.toString(value, 'g', significant);
    const int decimals = std::max(0, significant - 1 - int(magnitude));
    return formatNumber(value, decimals, locale);
}

bool parseNumber(const QString& text, double& value, const QLocale& locale)
{
    QString t = text.trimmed();
    t.remove(QChar(0x00A0)).remove(QChar(0x202F)); // grouping spaces
    bool ok = false;
    double v = locale.toDouble(t, &ok);
    if (!ok) {
        v = QLocale::c().toDouble(t, &ok);
        if (!ok && locale.decimalPoint() == QStringLiteral(",")) {
            QString swapped = t;
            swapped.replace(QLatin1Char(','), QLatin1Char('.'));
            v = QLocale::c().toDouble(swapped, &ok);
        }
    }
    if (!ok || !std::isfinite(v))
        return false;
    value = v;
    return true;
}

} // namespace ascent::ui
