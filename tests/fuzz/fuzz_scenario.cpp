// libFuzzer target: arbitrary bytes through parsing, validation, solving and the report.
#include "fuzz_one_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    ascent::fuzz::runOneInput(reinterpret_cast<const char*>(data), size);
    return 0;
}
