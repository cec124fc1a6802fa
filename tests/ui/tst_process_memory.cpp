// The heap in huge pages (process_memory.hpp): where the kernel offers them on advice, memory the process
// allocates after reserveHugePageHeap() lies in 2 MiB pages; allocating and freeing goes on as before.
#include <ascent/ui/process_memory.hpp>

#include <QFile>
#include <QtTest>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <thread>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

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

    // Another thread allocates from the same heap (no arena of its own in fresh 4 KiB pages). Each test
    // calls reserveHugePageHeap(), which does its work once.
    void threadsAllocateFromTheHeap()
    {
        if (!ascent::ui::reserveHugePageHeap())
            QSKIP("no glibc heap to advise here");
        // The heap: from the start of the mapping named so to the program break (the part advised as huge
        // pages is a mapping of its own, with no name).
        const auto inHeap = [](const void* p) {
            QFile maps(QStringLiteral("/proc/self/maps"));
            if (!maps.open(QIODevice::ReadOnly))
                return false;
            const auto at = reinterpret_cast<quintptr>(p);
            const auto end = reinterpret_cast<quintptr>(sbrk(0));
            for (QByteArray line = maps.readLine(); !line.isEmpty(); line = maps.readLine())
                if (line.trimmed().endsWith("[heap]"))
                    return line.left(line.indexOf('-')).toULongLong(nullptr, 16) <= at && at < end;
            return false;
        };
        void* fromThread = nullptr;
        std::thread([&fromThread] { fromThread = std::malloc(64 * 1024); }).join();
        QVERIFY(fromThread);
        QVERIFY(inHeap(fromThread));
        std::free(fromThread);
    }

    // After fork(), unshareHeap() copies what the two processes share of the heap at once: the copy's
    // blocks allocated before the fork keep their bytes, its writes to them take no copy-on-write fault
    // each (without it, one a page), its heap still grows, and the other process's blocks keep their
    // contents.
    void unsharedHeapTakesNoFaults()
    {
        if (!ascent::ui::reserveHugePageHeap())
            QSKIP("no glibc heap to advise here");
        constexpr int count = 64;
        constexpr std::size_t size = 16 * 1024; // four pages each
        std::vector<char*> blocks;
        for (int i = 0; i < count; ++i) {
            blocks.push_back(static_cast<char*>(std::malloc(size)));
            std::memset(blocks.back(), 1, size);
        }
        // The faults one process's writes to every block take, with or without unshareHeap() first, and the
        // huge pages of its own around the first block after it.
        struct Copy {
            long faults = -1;
            long hugeKibibytes = -1;
        };
        const auto faultsInCopy = [&blocks](bool unshare) {
            Copy result;
            int ends[2];
            if (pipe(ends) != 0)
                return result;
            const pid_t pid = fork();
            if (pid == 0) {
                Copy said;
                if (unshare && !ascent::ui::unshareHeap()) {
                    said.faults = -3; // the kernel can do neither
                    [[maybe_unused]] const auto written = write(ends[1], &said, sizeof said);
                    _exit(0);
                }
                said.hugeKibibytes = hugeKibibytesAround(blocks.front());
                bool kept = true; // the bytes from before the fork, in this process's own pages
                for (char* b : blocks)
                    for (std::size_t k = 0; k < size; k += 1024)
                        kept = kept && b[k] == 1;
                rusage before{}, after{};
                getrusage(RUSAGE_SELF, &before);
                for (char* b : blocks)
                    std::memset(b, 2, size);
                getrusage(RUSAGE_SELF, &after);
                said.faults = kept ? after.ru_minflt - before.ru_minflt : -4;
                for (char* b : blocks)
                    for (std::size_t k = 0; k < size; k += 1024)
                        if (b[k] != 2)
                            said.faults = -2;
                // The heap still grows from the program break past what was copied (a block below glibc's
                // largest threshold) and gives it back.
                constexpr std::size_t large = std::size_t(30) << 20;
                const auto breakBefore = reinterpret_cast<std::uintptr_t>(sbrk(0));
                auto* more = static_cast<char*>(std::malloc(large));
                const auto breakAfter = reinterpret_cast<std::uintptr_t>(sbrk(0));
                const auto at = reinterpret_cast<std::uintptr_t>(more);
                if (!more || breakAfter <= breakBefore || at + large > breakAfter)
                    said.faults = -5;
                if (more) {
                    std::memset(more, 3, large);
                    if (more[large - 1] != 3)
                        said.faults = -5;
                    std::free(more);
                }
                [[maybe_unused]] const auto written = write(ends[1], &said, sizeof said);
                _exit(0);
            }
            close(ends[1]);
            if (read(ends[0], &result, sizeof result) != sizeof result)
                result = Copy{};
            close(ends[0]);
            waitpid(pid, nullptr, 0);
            return result;
        };
        // Where the kernel gave the heap huge pages, the copy has huge pages of its own (not the shared
        // ones split into 4 KiB copies).
        const bool hugeHeap = hugeKibibytesAround(blocks.front()) > 0;
        const Copy shared = faultsInCopy(false);
        const Copy unshared = faultsInCopy(true);
        for (char* b : blocks) {
            for (std::size_t k = 0; k < size; k += 1024)
                QCOMPARE(b[k], char(1));
            std::free(b);
        }
        if (unshared.faults == -3)
            QSKIP("this kernel cannot copy a range at once (mremap, MADV_POPULATE_WRITE of Linux 5.14)");
        QVERIFY2(shared.faults >= count, qPrintable(QString::number(shared.faults)));
        QVERIFY2(unshared.faults >= 0 && unshared.faults < count / 8,
                 qPrintable(QString::number(unshared.faults)));
        if (hugeHeap)
            QVERIFY2(unshared.hugeKibibytes >= 2048, qPrintable(QString::number(unshared.hugeKibibytes)));
    }
};

QTEST_GUILESS_MAIN(TestProcessMemory)
#include "tst_process_memory.moc"
