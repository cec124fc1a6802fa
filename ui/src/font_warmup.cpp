#include "ascent/ui/font_warmup.hpp"

#include <fontconfig/fontconfig.h>

#include <thread>

namespace ascent::ui {

namespace {
/// Joined at the latest when the process ends normally (a thread still joinable at destruction would end
/// it with std::terminate); an export's _Exit leaves without it.
struct Reader {
    std::thread thread;
    ~Reader()
    {
        if (thread.joinable())
            thread.join();
    }
};

std::thread& reader()
{
    static Reader r;
    return r.thread;
}
} // namespace

void startReadingFontConfiguration()
{
    if (!reader().joinable())
        reader() = std::thread([] { FcInit(); });
}

void finishReadingFontConfiguration()
{
    if (reader().joinable())
        reader().join();
}

} // namespace ascent::ui
