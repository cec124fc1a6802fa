#include <ascent/document/atomic_file.hpp>

#include <QDir>
#include <QSaveFile>

#include <cerrno>

namespace ascent::ui {

bool AtomicFile::write(const QString& path, const QByteArray& bytes, QString* error)
{
    QSaveFile file(path);
    // After a short write Qt 6.4 often says only "Unknown error"; the system's errno names the cause.
    auto reason = [&file](int systemError) {
        switch (systemError) {
        case ENOSPC:
            return tr("the disk is full");
        case EDQUOT:
            return tr("the disk quota is used up");
        case EFBIG:
            return tr("the file would exceed the size limit of the process or file system");
        default:
            return file.errorString();
        }
    };
    auto fail = [&](int systemError) {
        const QString why = reason(systemError);
        file.cancelWriting();
        if (error)
            *error = tr("%1: cannot be saved: %2").arg(QDir::toNativeSeparators(path), why);
        return false;
    };
    errno = 0;
    if (!file.open(QIODevice::WriteOnly))
        return fail(errno);
    errno = 0;
    if (file.write(bytes) != bytes.size() || !file.flush() || file.size() != bytes.size())
        return fail(errno);
    errno = 0;
    if (!file.commit())
        return fail(errno);
    return true;
}

} // namespace ascent::ui
