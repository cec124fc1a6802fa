// Compiled by the test model_rejects_qt_include with the model's include path only; it must not compile.
#include <ascent/model/units.hpp>
#include <QString>
int main() { return 0; }
