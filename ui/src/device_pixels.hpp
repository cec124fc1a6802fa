#pragma once

#include <QPaintDevice>
#include <QPainter>

#include <cmath>

namespace ascent::ui {

/// Whether the painter's whole logical pixels are whole device pixels: a whole device pixel ratio and a
/// translation by whole pixels. Elsewhere (125 %, 150 % screens, a scaled painter) fills and copies of whole
/// pixels would round apart from what is drawn beside them.
inline bool onDevicePixels(const QPainter* painter)
{
    const double dpr = painter->device() ? painter->device()->devicePixelRatioF() : 1.0;
    const QTransform& m = painter->transform();
    const auto whole = [](double v) { return std::abs(v - std::round(v)) < 1e-9; };
    return m.type() <= QTransform::TxTranslate && whole(dpr) && whole(m.dx() * dpr) && whole(m.dy() * dpr);
}

} // namespace ascent::ui
