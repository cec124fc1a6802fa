// libFuzzer target: arbitrary command lines through the parser, one argument a line of the input. Whatever
// the words, parsing must end with a job or a one-line error, never a crash.
#include "../../app/command_line.hpp"

#include <QStringList>

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    QStringList arguments{QStringLiteral("ascent")};
    arguments += QString::fromUtf8(reinterpret_cast<const char*>(data), qsizetype(size)).split(u'\n');
    const ascent::app::ParseOutcome outcome = ascent::app::CommandLine::parse(arguments);
    if (!outcome.job && (outcome.error.isEmpty() || outcome.error.contains(u'\n')))
        std::abort(); // a refusal must say why, in one line
    return 0;
}
