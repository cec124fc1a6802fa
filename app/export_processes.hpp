#pragma once
// A batch export shared among processes. Qt's widgets, and so its charts, draw in one thread only; a batch
// of sixteen charts keeps one core busy while the other waits. Forked copies of the process, one per core,
// each draw their share of the batch.
#include <QString>

#include <cstddef>
#include <functional>

namespace ascent::app {

/// Which charts of a batch one process draws: those whose index i has i % count == index; the first
/// process (index 0) also those of shares that could not be started (i % count >= started).
struct Share {
    std::size_t index = 0;
    std::size_t count = 1;
    std::size_t started = 1;
    bool mine(std::size_t i) const
    {
        const std::size_t r = i % count;
        return r == index || (index == 0 && r >= started);
    }
    bool first() const { return index == 0; }
};

/// Runs `work` once in this process and once in each of up to `wanted` − 1 forked copies, each with its
/// share, and returns the first error any of them returned (empty when all went well). This process alone
/// does all the work where a fork is not safe or not wanted: on another system than Linux, on another
/// platform than offscreen (a display connection cannot be shared), while a second thread runs, when
/// ASCENT_EXPORT_PROCESSES says 1, or when fork() fails.
QString runShared(std::size_t wanted, const std::function<QString(const Share&)>& work);

/// How many processes a batch of `charts` charts is worth: one per core, none beyond one for every few
/// charts (a process costs its font set-up), at most ASCENT_EXPORT_PROCESSES when that is set.
std::size_t exportProcesses(std::size_t charts);

} // namespace ascent::app
