#pragma once
// The application's widget style: the platform's own, with two of Fusion's drawings replaced by opaque ones
// of the same shape where Fusion is the style (the default without a desktop theme), and a third, the line
// edits' panels, drawn by Fusion once and copied from a pixmap cache.
//
// Why: Qt 6.4's raster engine hands every translucent or gradient fill taller than 96 scan lines to the
// thread pool and waits for it. Fusion draws each group box through a translucent nine-patch pixmap and each
// scroll bar with gradients, so on a two-core machine a group box cost 0.8 ms and a scroll bar 0.6 ms to
// paint (measured alone at the editor's size), a third of a live-edit frame. The replacements keep Fusion's
// geometry (the base style still lays everything out and draws the arrows) and its colours, mixed opaque.
#include <QHash>
#include <QPixmap>
#include <QProxyStyle>

namespace ascent::ui {

/// `top` laid over `under` with the given opacity, as one opaque colour: what a translucent fill would show,
/// at the cost of an opaque one (the charts' grid uses it too).
QColor opaqueBlend(const QColor& top, const QColor& under, double opacity);

class AppStyle : public QProxyStyle {
    Q_OBJECT
public:
    /// Wraps the given style (the application's current one when null); takes ownership like QProxyStyle.
    explicit AppStyle(QStyle* base = nullptr);

    void drawPrimitive(PrimitiveElement element, const QStyleOption* option, QPainter* painter,
                       const QWidget* widget = nullptr) const override;
    void drawComplexControl(ComplexControl control, const QStyleOptionComplex* option, QPainter* painter,
                            const QWidget* widget = nullptr) const override;

    /// Sets the style on the application, and its font unshaped (see unshaped_font.hpp); call once after
    /// QApplication exists.
    static void install();

private:
    bool replacesFusion() const;
    /// A line edit's framed panel as the base style draws it, drawn once into a pixmap kept by size, state,
    /// palette and frame, and copied from there: Fusion strokes the frame with antialiased paths, which the
    /// rasteriser costs by the area they span (190 k instructions a field, 32 fields in the editor, a sixth
    /// of a live edit's whole-window paint; callgrind). False where it does not draw (no frame, a tall
    /// panel, a scaled painter, a fractional device pixel ratio): the base style then draws as usual.
    bool drawCachedPanel(PrimitiveElement element, const QStyleOption* option, QPainter* painter,
                         const QWidget* widget) const;
    struct PanelKey {
        int element;
        QSize size;
        uint state;
        qint64 palette;
        int colourGroup;
        int lineWidth;
        uint features;
        int direction;
        double dpr;
        bool operator==(const PanelKey&) const = default;
    };
    friend size_t qHash(const PanelKey& k, size_t seed)
    {
        return qHashMulti(seed, k.element, k.size.width(), k.size.height(), k.state, k.palette, k.colourGroup,
                          k.lineWidth, k.features, k.direction, k.dpr);
    }
    mutable QHash<PanelKey, QPixmap> m_panels; // GUI thread only, as every drawing of a widget
    mutable qint64 m_panelBytes = 0;
};

} // namespace ascent::ui
