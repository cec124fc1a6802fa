#include "export_processes.hpp"

#include <QCoreApplication>
#include <QFile>
#include <QGuiApplication>
#include <QThread>

#include <algorithm>
#include <cstdio>
#include <vector>

#ifdef __linux__
#include <sys/wait.h>
#include <unistd.h>
#endif

namespace ascent::app {

namespace {

class ExportProcesses {
    Q_DECLARE_TR_FUNCTIONS(ExportProcesses)
};

#ifdef __linux__
/// fork() copies the calling thread only: safe while it is the only one (no lock held elsewhere).
bool singleThreaded()
{
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly))
        return false;
    for (QByteArray line = status.readLine(); !line.isEmpty(); line = status.readLine())
        if (line.startsWith("Threads:"))
            return line.mid(8).trimmed() == "1";
    return false;
}

struct Child {
    pid_t pid;
    int pipe; ///< read end: the child's error message, if any
};

QString readAll(int fd)
{
    QByteArray bytes;
    char buffer[512];
    for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) != 0;) {
        if (n < 0) {
            if (errno == EINTR)
                continue;
            break;
        }
        bytes.append(buffer, n);
    }
    close(fd);
    return QString::fromUtf8(bytes);
}

/// The child's error, or empty when it ended well.
QString collect(const Child& child)
{
    const QString message = readAll(child.pipe);
    int status = 0;
    while (waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
        return {};
    if (!message.isEmpty())
        return message;
    return WIFSIGNALED(status)
               ? ExportProcesses::tr("a process of the export ended by signal %1").arg(WTERMSIG(status))
               : ExportProcesses::tr("a process of the export failed");
}
#endif

} // namespace

std::size_t exportProcesses(std::size_t charts)
{
    std::size_t n = std::size_t(std::max(1, QThread::idealThreadCount()));
    n = std::min(n, std::max<std::size_t>(1, charts / 4));
    bool ok = false;
    const int limit = qEnvironmentVariableIntValue("ASCENT_EXPORT_PROCESSES", &ok);
    if (ok && limit >= 1)
        n = std::min(n, std::size_t(limit));
    return n;
}

QString runShared(std::size_t wanted, const std::function<QString(const Share&)>& work)
{
    Share share;
#ifdef __linux__
    std::vector<Child> children;
    if (wanted > 1 && QGuiApplication::platformName() == u"offscreen" && singleThreaded()) {
        share.count = wanted;
        std::fflush(stdout);
        std::fflush(stderr);
        for (std::size_t k = 1; k < wanted; ++k) {
            int fds[2];
            if (pipe(fds) != 0)
                break;
            const pid_t pid = fork();
            if (pid < 0) {
                close(fds[0]);
                close(fds[1]);
                break;
            }
            if (pid == 0) {
                // The child: its share, its error into the pipe, and out without the parent's clean-up (its
                // objects, buffers and files are the parent's to close).
                close(fds[0]);
                for (const Child& c : children)
                    close(c.pipe);
                Share mine{k, wanted, wanted};
                const QByteArray error = work(mine).toUtf8();
                for (qsizetype at = 0; at < error.size();) {
                    const ssize_t n = write(fds[1], error.constData() + at, std::size_t(error.size() - at));
                    if (n <= 0 && errno != EINTR)
                        break;
                    at += std::max<ssize_t>(n, 0);
                }
                _exit(error.isEmpty() ? 0 : 2);
            }
            close(fds[1]);
            children.push_back({pid, fds[0]});
        }
        share.started = 1 + children.size();
        qDebug("export shared among %zu processes", share.started);
    }
    QString error = work(share);
    for (const Child& c : children) {
        const QString e = collect(c);
        if (error.isEmpty())
            error = e;
    }
    return error;
#else
    Q_UNUSED(wanted);
    return work(share);
#endif
}

} // namespace ascent::app
