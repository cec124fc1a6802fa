#pragma once
// What the chart kinds share, one header for all of it: labels, axes, series and their line simplification.
#include "chart_axes.hpp"
#include "chart_labels.hpp"
#include "chart_series.hpp"
#include "line_simplification.hpp"
