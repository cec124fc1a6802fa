// Read (not compiled) by layers_refuse_chart_editor as if it were in ui/charts: must be refused.
#include <ascent/widgets/scenario_editor.hpp>
