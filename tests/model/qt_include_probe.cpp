// Compiled by the test model_rejects_qt_include with the model's include path only; it must not compile.
#include <QString>
#include <ascent/model/units.hpp>
int main()
{
    return 0;
}
