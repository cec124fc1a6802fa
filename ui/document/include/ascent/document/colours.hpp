#pragma once
// Colours the views share.
#include <QColor>

namespace ascent::ui {

/// `top` laid over `under` with the given opacity, as one opaque colour: what a translucent fill would
/// show, at the cost of an opaque one (the charts' grid, the style's group box frame).
inline QColor opaqueBlend(const QColor& top, const QColor& under, double opacity)
{
    const auto mix = [opacity](double a, double b) { return float(opacity * a + (1.0 - opacity) * b); };
    return QColor::fromRgbF(mix(top.redF(), under.redF()), mix(top.greenF(), under.greenF()),
                            mix(top.blueF(), under.blueF()));
}

} // namespace ascent::ui
