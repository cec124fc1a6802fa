#include <ascent/document/data_table.hpp>

#include <algorithm>
#include <cmath>

namespace ascent::ui {

qsizetype DataTable::rows() const
{
    qsizetype n = 0;
    for (const DataColumn& c : columns)
        n = std::max(n, c.size());
    return n;
}

QString machineNumber(double value)
{
    if (!std::isfinite(value))
        return {};
    return QString::number(value, 'g', QLocale::FloatingPointShortest);
}

namespace {

QString quoted(QString field, QChar separator)
{
    if (!field.contains(separator) && !field.contains(u'"') && !field.contains(u'\n') &&
        !field.contains(u'\r'))
        return field;
    return u'"' + field.replace(u'"', QStringLiteral("\"\"")) + u'"';
}

QString localNumber(double value, const QLocale& locale)
{
    return std::isfinite(value) ? locale.toString(value, 'g', 15) : QString();
}

/// Every row of the table, header first, fields joined by `separator` after `cell` made each field's text.
template <class Cell> QString joined(const DataTable& t, QChar separator, bool keys, Cell cell)
{
    QString out;
    for (std::size_t k = 0; k < t.columns.size(); ++k) {
        if (k)
            out += separator;
        out += cell(keys ? t.columns[k].key : t.columns[k].header);
    }
    out += u'\n';
    const qsizetype rows = t.rows();
    for (qsizetype r = 0; r < rows; ++r) {
        for (std::size_t k = 0; k < t.columns.size(); ++k) {
            const DataColumn& c = t.columns[k];
            if (k)
                out += separator;
            if (r >= c.size())
                continue;
            out += cell(c.texts.isEmpty() ? QString() : c.texts[r], c.texts.isEmpty() ? c.numbers[r] : NAN);
        }
        out += u'\n';
    }
    return out;
}

} // namespace

QString toCsv(const DataTable& table, CsvDialect dialect, const QLocale& locale)
{
    QLocale plain = locale;
    plain.setNumberOptions(QLocale::OmitGroupSeparator);
    const bool machine = dialect == CsvDialect::Machine;
    const QChar separator = !machine && plain.decimalPoint() == QStringLiteral(",") ? u';' : u',';
    return joined(table, separator, machine, [&](const QString& text, double number = NAN) {
        if (!text.isEmpty() || std::isnan(number))
            return quoted(text, separator);
        return machine ? machineNumber(number) : localNumber(number, plain);
    });
}

QString toTsv(const DataTable& table, const QLocale& locale)
{
    QLocale plain = locale;
    plain.setNumberOptions(QLocale::OmitGroupSeparator);
    return joined(table, u'\t', false, [&](QString text, double number = NAN) {
        if (!text.isEmpty() || std::isnan(number))
            return text.replace(u'\t', u' ').replace(u'\n', u' ');
        return localNumber(number, plain);
    });
}

} // namespace ascent::ui
