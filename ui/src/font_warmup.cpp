#include "ascent/ui/font_warmup.hpp"

#include <fontconfig/fontconfig.h>

#include <thread>

namespace ascent::ui {

void startReadingFontConfiguration()
{
    // Detached: nothing waits for it; an export that ends first leaves with _Exit (see main).
    std::thread([] { FcInit(); }).detach();
}

} // namespace ascent::ui
