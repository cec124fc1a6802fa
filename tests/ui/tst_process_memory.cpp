// The heap in huge pages (process_memory.hpp): where the kernel offers them on advice, memory the process
// allocates after reserveHugePageHeap() lies in 2 MiB pages; allocating and freeing goes on as before.
#include <ascent/ui/process_memory.hpp>

#include <QFile>
#include <QtTest>

#include <cstdlib>
#include <cstring>
#include <memory>

namespace {

/// Kibibytes of anonymous huge pages in the mapping that holds `address` (/proc/self/smaps), or -1.
long hugeKibibytesAround(const void* address)
{
    QFile smaps(QStringLiteral("/proc/self/smaps"));
    if (!smaps.open(QIODevice::ReadOnly))
        return -1;
    const auto at = reinterpret_cast<quintptr>(address);
    bool inside = false;
    for (QByteArray line = smaps.readLine(); !line.isEmpty(); line = smaps.readLine()) {
        const int dash = line.indexOf('-'), space = line.indexOf(' ');
        if (dash > 0 && space > dash) { // "start-end perms offset device inode path"
            bool ok1 = false, ok2 = false;
            const quintptr from = line.left(dash).toULongLong(&ok1, 16);
            const quintptr to = line.mid(dash + 1, space - dash - 1).toULongLong(&ok2, 16);
            inside = ok1 && ok2 && from <= at && at < to;
        } else if (inside && line.startsWith("AnonHugePages:")) {
            return line.mid(14).trimmed().split(' ').front().toLong();
        }
    }
    return -1;
}

} // namespace

class TestProcessMemory : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void heapInHugePages()
    {
        const bool advised = ascent::ui::reserveHugePageHeap();
        // An allocation of the size of a chart's data, touched as the charts touch theirs.
        constexpr std::size_t size = std::size_t(8) << 20;
        std::unique_ptr<char, decltype(&std::free)> block(static_cast<char*>(std::malloc(size)), &std::free);
        QVERIFY(block);
        std::memset(block.get(), 1, size);
        if (!advised)
            QSKIP("no glibc heap to advise here (another system, or the address sanitizer's allocator)");
        QFile mode(QStringLiteral("/sys/kernel/mm/transparent_hugepage/enabled"));
        if (!mode.open(QIODevice::ReadOnly) || mode.readAll().contains("[never]"))
            QSKIP("this kernel gives no transparent huge pages");
        QVERIFY2(hugeKibibytesAround(block.get() + size / 2) >= 2048, "the heap block is not in huge pages");
    }
};

QTEST_GUILESS_MAIN(TestProcessMemory)
#include "tst_process_memory.moc"
