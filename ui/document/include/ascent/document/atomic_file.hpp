#pragma once
// Writing a file so that a failure part-way never damages what was there before.
#include <QByteArray>
#include <QCoreApplication>
#include <QString>

namespace ascent::ui {

class AtomicFile {
    Q_DECLARE_TR_FUNCTIONS(AtomicFile)
public:
    /// Writes `bytes` to a temporary file beside `path` and renames it over `path` only when every byte
    /// reached the disk. QSaveFile alone is not enough: in Qt 6.4 its commit() succeeds after a short write
    /// (a full disk, a file-size limit) and leaves a truncated file in place of the old one.
    static bool write(const QString& path, const QByteArray& bytes, QString* error = nullptr);
};

} // namespace ascent::ui
