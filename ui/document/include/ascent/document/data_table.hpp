#pragma once
// A table of numbers as files carry it: CSV for scripts (the same bytes on every desktop), CSV for a
// spreadsheet in the user's language, and tab-separated text for the clipboard.
#include <QLocale>
#include <QString>
#include <QStringList>

#include <utility>
#include <vector>

namespace ascent::ui {

/// One column: a fixed English key with its unit (`time_s`), the header a person reads in the current
/// language, and either numbers (NaN where the value does not exist) or texts.
struct DataColumn {
    DataColumn() = default;
    DataColumn(QString key_, QString header_, std::vector<double> numbers_ = {})
        : key(std::move(key_))
        , header(std::move(header_))
        , numbers(std::move(numbers_))
    {
    }
    QString key;
    QString header;
    std::vector<double> numbers;
    QStringList texts; ///< a column of words (e.g. which model a row comes from) where not empty
    qsizetype size() const { return texts.isEmpty() ? qsizetype(numbers.size()) : texts.size(); }
};

struct DataTable {
    std::vector<DataColumn> columns;
    /// The longest column's length; shorter columns end in empty cells.
    qsizetype rows() const;
};

enum class CsvDialect {
    /// '.' decimals, ',' between fields, the keys as the header, shortest round-trip numbers: the same
    /// bytes in every language and on every desktop.
    Machine,
    /// The language's decimal separator (';' between fields where it is ','), the translated headers.
    Local,
};

/// RFC 4180 text: a field with the separator, a quote or a line break is quoted, its quotes doubled; one
/// line per row ending in "\n"; an empty cell where a value does not exist (NaN) or a column has ended.
QString toCsv(const DataTable& table, CsvDialect dialect, const QLocale& locale = QLocale());
/// Tab-separated text with the translated headers and the language's numbers without grouping.
QString toTsv(const DataTable& table, const QLocale& locale = QLocale());
/// A number as the machine formats write it: '.' decimals, the shortest text that reads back as the same
/// double; empty for NaN or an infinity.
QString machineNumber(double value);

} // namespace ascent::ui
