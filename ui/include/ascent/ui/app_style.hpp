#pragma once
// The application's widget style: the platform's own, with two of Fusion's drawings replaced by opaque ones
// of the same shape where Fusion is the style (the default without a desktop theme), and a third, the line
// edits' panels, drawn by Fusion once and copied from a pixmap cache. Item texts (labels, tabs, group box
// titles, header sections, buttons) are drawn once into an image and copied from there too, in any style,
// where the copy is the drawing to a level of a colour channel (see drawCachedText).
//
// Why: Qt 6.4's raster engine hands every translucent or gradient fill taller than 96 scan lines to the
// thread pool and waits for it. Fusion draws each group box through a translucent nine-patch pixmap and each
// scroll bar with gradients, so on a two-core machine a group box cost 0.8 ms and a scroll bar 0.6 ms to
// paint (measured alone at the editor's size), a third of a live-edit frame. The replacements keep Fusion's
// geometry (the base style still lays everything out and draws the arrows) and its colours, mixed opaque.
#include <QCache>
#include <QFont>
#include <QHash>
#include <QImage>
#include <QPixmap>
#include <QProxyStyle>

#include <functional>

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
    void drawControl(ControlElement element, const QStyleOption* option, QPainter* painter,
                     const QWidget* widget = nullptr) const override;
    void drawItemText(QPainter* painter, const QRect& rect, int flags, const QPalette& palette, bool enabled,
                      const QString& text, QPalette::ColorRole textRole = QPalette::NoRole) const override;

    /// How many panels and tab shapes the cache holds (for the tests).
    qsizetype cachedPanels() const { return m_panels.size(); }

    /// How many item texts the cache holds (for the tests and the benchmark).
    qsizetype cachedTexts() const { return m_texts.size(); }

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
    /// A tab's shape (CE_TabBarTabShape) likewise, drawn by the base style into a pixmap a few pixels
    /// larger than the tab (Fusion draws past its rectangle where tabs overlap): its outline and fill are
    /// two antialiased rounded rectangles, 43 k instructions each (callgrind), eleven tabs in the window.
    bool drawCachedTabShape(const QStyleOption* option, QPainter* painter, const QWidget* widget) const;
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
        quint64 detail = 0; ///< a tab's shape, position, neighbours' positions, row, document mode
        bool operator==(const PanelKey&) const = default;
    };
    friend size_t qHash(const PanelKey& k, size_t seed)
    {
        return qHashMulti(seed, k.element, k.size.width(), k.size.height(), k.state, k.palette, k.colourGroup,
                          k.lineWidth, k.features, k.direction, k.dpr, k.detail);
    }
    /// A pixmap for the key from the cache, drawn by `draw` into a transparent one of `size` (device
    /// independent pixels) the first time; the cache is emptied past a few megabytes.
    const QPixmap& cachedPixmap(const PanelKey& key, QSize size, double dpr,
                                const std::function<void(QPainter&)>& draw) const;
    mutable QHash<PanelKey, QPixmap> m_panels; // GUI thread only, as every drawing of a widget
    mutable qint64 m_panelBytes = 0;

    /// An item text as the base style draws it, drawn once into a transparent image (with a margin for ink
    /// past the rectangle) and laid over the target from there: a text drawn glyph by glyph cost 20 µs here,
    /// its copy 2 µs, and a live edit's window paints some 70 each frame. Raster painters only, on whole
    /// device pixels, opaque and source-over, with a solid pen; false elsewhere, and for a font whose copy
    /// differs from the drawing by more than a level (checked once for each font and colour: subpixel
    /// antialiasing or a gamma-corrected blend differ on a transparent image), where the base style then
    /// draws as usual.
    bool drawCachedText(QPainter* painter, const QRect& rect, int flags, const QPalette& palette,
                        bool enabled, const QString& text, QPalette::ColorRole textRole) const;
    struct TextKey {
        QString text;
        QFont font; // compared and hashed by what it asks for: cheap, unlike QFont::key()
        int flags;
        QSize size;
        quint64 pen;
        quint64 colour;
        quint64 disabledColour;
        quint64 light;
        int role;
        bool enabled;
        int hints;
        int direction;
        double dpr;
        int dpiX; // the device's logical resolution, which the font is resolved for
        int dpiY;
        bool operator==(const TextKey&) const = default;
    };
    friend size_t qHash(const TextKey& k, size_t seed)
    {
        return qHashMulti(seed, k.text, k.font, k.flags, k.size.width(), k.size.height(), k.pen, k.colour,
                          k.disabledColour, k.light, k.role, k.enabled, k.hints, k.direction, k.dpr, k.dpiX,
                          k.dpiY);
    }
    struct CachedText {
        QImage image;
        QPoint offset; // of the image's corner from the rectangle's
    };
    mutable QCache<TextKey, CachedText> m_texts{4 * 1024 * 1024}; // cost: bytes; the least recent go first
    struct TextKind {
        QFont font;
        quint64 pen;
        quint64 colour;
        quint64 disabledColour;
        int hints;
        double dpr;
        int dpiX;
        int dpiY;
        bool operator==(const TextKind&) const = default;
    };
    friend size_t qHash(const TextKind& k, size_t seed)
    {
        return qHashMulti(seed, k.font, k.pen, k.colour, k.disabledColour, k.hints, k.dpr, k.dpiX, k.dpiY);
    }
    mutable QHash<TextKind, bool> m_textsCopyExactly; // whether the copy is the drawing: checked once
};

} // namespace ascent::ui
