#pragma once
// Writing into a full disk, for tests: RLIMIT_FSIZE holds for root too, and with SIGXFSZ ignored a write past
// the limit fails (EFBIG) instead of ending the process.
#include <csignal>
#include <sys/resource.h>

namespace ascent::test {

/// What `write()` returns when the process may write at most `bytes` a file; the old limit again after.
template <class Write> auto withFileSizeLimit(rlim_t bytes, Write&& write)
{
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit old{};
    getrlimit(RLIMIT_FSIZE, &old);
    rlimit tight = old;
    tight.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &tight);
    const auto result = write();
    setrlimit(RLIMIT_FSIZE, &old);
    return result;
}

} // namespace ascent::test
