#pragma once
// The application's widget style: the platform's own, with Fusion's group box frame, scroll bar and tool
// bar drawn opaque in Fusion's shapes and colours where Fusion is the style (the default without a desktop
// theme).
//
// Why: Qt 6.4's raster engine hands every translucent or gradient fill taller than 96 scan lines to its
// thread pool and waits for it, and Fusion draws group boxes through a translucent nine-patch pixmap and
// scroll bars with gradients: on two cores the editor's group boxes and scroll bar were a third of a live
// edit's frame (docs/performance.md). Fusion's tool bar is a gradient across the window's width, which the
// raster engine fills pixel by pixel: as long to paint as the V(t) chart. Its tabs are narrower than the base
// style's (pixelMetric).
#include <QProxyStyle>

namespace ascent::ui {

class AppStyle : public QProxyStyle {
    Q_OBJECT
public:
    /// Wraps the given style (the application's current one when null); takes ownership like QProxyStyle.
    explicit AppStyle(QStyle* base = nullptr);

    void drawPrimitive(PrimitiveElement element, const QStyleOption* option, QPainter* painter,
                       const QWidget* widget = nullptr) const override;
    void drawControl(ControlElement element, const QStyleOption* option, QPainter* painter,
                     const QWidget* widget = nullptr) const override;
    void drawComplexControl(ComplexControl control, const QStyleOptionComplex* option, QPainter* painter,
                            const QWidget* widget = nullptr) const override;

    /// The space beside a tab's text two thirds of the base style's: the window's thirteen tabs then stay
    /// in sight side by side in both languages (the base style's padding was a quarter of the bar).
    int pixelMetric(PixelMetric metric, const QStyleOption* option = nullptr,
                    const QWidget* widget = nullptr) const override;

    /// Sets the style on the application; call once after QApplication exists.
    static void install();

private:
    bool replacesFusion() const;
};

} // namespace ascent::ui
