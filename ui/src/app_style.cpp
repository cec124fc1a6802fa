#include "ascent/ui/app_style.hpp"

#include "device_pixels.hpp"
#include "unshaped_font.hpp"

#include <QApplication>
#include <QFontMetrics>
#include <QGroupBox>
#include <QGuiApplication>
#include <QPaintEngine>
#include <QPainter>
#include <QPixmap>
#include <QStyleFactory>
#include <QStyleOption>
#include <QTabBar>

#include <algorithm>
#include <cmath>

namespace ascent::ui {

namespace {

// Fusion's layout constant for the space above a group box frame (qfusionstyle.cpp).
constexpr int groupBoxTopMargin = 3;

/// The largest difference of a colour channel between two images of one size and format.
int levelsApart(const QImage& a, const QImage& b)
{
    int worst = 0;
    const int width = a.width(), height = a.height();
    for (int y = 0; y < height; ++y) {
        const auto* p = reinterpret_cast<const QRgb*>(a.constScanLine(y));
        const auto* q = reinterpret_cast<const QRgb*>(b.constScanLine(y));
        for (int x = 0; x < width; ++x)
            if (p[x] != q[x])
                worst =
                    std::max({worst, std::abs(qRed(p[x]) - qRed(q[x])), std::abs(qGreen(p[x]) - qGreen(q[x])),
                              std::abs(qBlue(p[x]) - qBlue(q[x])), std::abs(qAlpha(p[x]) - qAlpha(q[x]))});
    }
    return worst;
}

/// Fusion's group box frame: a 1 px rounded outline of #757575 at 20 % and an inside darkened by 1 %
/// (the colours of its nine-patch pixmap), drawn opaque.
void drawGroupBoxFrame(const QStyle* style, const QStyleOption* option, QPainter* painter,
                       const QWidget* widget)
{
    int topMargin = groupBoxTopMargin;
    const auto* box = qobject_cast<const QGroupBox*>(widget);
    if (!box || box->isCheckable() || !box->title().isEmpty())
        topMargin += std::max(style->pixelMetric(QStyle::PM_ExclusiveIndicatorHeight, option, widget),
                              option->fontMetrics.height());
    const QRectF frame = QRectF(option->rect.adjusted(0, topMargin, 0, 0)).adjusted(1.5, 1.5, -1.5, -1.5);
    if (frame.width() <= 0 || frame.height() <= 0)
        return;
    const QColor window = option->palette.color(QPalette::Window);
    const QColor outline = opaqueBlend(QColor(0x75, 0x75, 0x75), window, 50.0 / 255.0);
    // Whole pixels as solid fills (memory fills), and only the four corners as antialiased paths, each the
    // corner of a small rounded rectangle clipped to its 3 × 3 pixels. The antialiased rasteriser costs by
    // the area a path spans, not by the pixels it covers: a group box's rounded rectangle, filled or only
    // outlined, cost 1.5-2 M instructions (callgrind; a live edit's window paints four).
    const QRect outer = frame.adjusted(-0.5, -0.5, 0.5, 0.5).toRect(); // the pixels the outline runs through
    const int l = outer.left(), t = outer.top(), r = outer.right(), b = outer.bottom();
    painter->save();
    if (!onDevicePixels(painter)) { // one path, as before
        painter->setRenderHint(QPainter::Antialiasing, true);
        painter->setPen(QPen(outline, 1.0));
        painter->setBrush(opaqueBlend(Qt::black, window, 3.0 / 255.0));
        painter->drawRoundedRect(frame, 2.0, 2.0);
        painter->restore();
        return;
    }
    painter->fillRect(outer.adjusted(1, 1, -1, -1), opaqueBlend(Qt::black, window, 3.0 / 255.0));
    if (r - l >= 6 && b - t >= 6) {
        painter->fillRect(QRect(QPoint(l + 3, t), QPoint(r - 3, t)), outline);
        painter->fillRect(QRect(QPoint(l + 3, b), QPoint(r - 3, b)), outline);
        painter->fillRect(QRect(QPoint(l, t + 3), QPoint(l, b - 3)), outline);
        painter->fillRect(QRect(QPoint(r, t + 3), QPoint(r, b - 3)), outline);
    }
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setPen(QPen(outline, 1.0));
    painter->setBrush(Qt::NoBrush);
    const QRectF corner(0.0, 0.0, 8.0, 8.0); // a rounded rectangle big enough for one corner
    const struct {
        QPoint pixels;  // the corner's 3 × 3 pixels, top left
        QPointF origin; // where the small rectangle goes
    } corners[] = {
        {{l, t}, frame.topLeft()},
        {{r - 2, t}, frame.topRight() - QPointF(corner.width(), 0.0)},
        {{l, b - 2}, frame.bottomLeft() - QPointF(0.0, corner.height())},
        {{r - 2, b - 2}, frame.bottomRight() - QPointF(corner.width(), corner.height())},
    };
    if (r - l >= 6 && b - t >= 6) {
        for (const auto& c : corners) {
            painter->save();
            painter->setClipRect(QRect(c.pixels, QSize(3, 3)), Qt::IntersectClip);
            painter->drawRoundedRect(corner.translated(c.origin), 2.0, 2.0);
            painter->restore();
        }
    } else {
        painter->drawRoundedRect(frame, 2.0, 2.0); // too small for corners of their own
    }
    painter->restore();
}

/// A flat scroll bar in Fusion's colours: groove, rounded handle with Fusion's outline, and the base style's
/// arrows on plain buttons.
void drawScrollBar(const QStyle* base, const QStyleOptionSlider* bar, QPainter* painter,
                   const QWidget* widget)
{
    const QPalette& pal = bar->palette;
    const QColor window = pal.color(QPalette::Window);
    const QColor groove = window.darker(104);
    const QColor outline = window.darker(140);
    const bool horizontal = bar->orientation == Qt::Horizontal;
    painter->save();
    painter->fillRect(bar->rect, groove);
    // The edge toward the content, as Fusion draws it.
    painter->setPen(outline.lighter(115));
    if (horizontal)
        painter->drawLine(bar->rect.topLeft(), bar->rect.topRight());
    else
        painter->drawLine(bar->rect.topLeft(), bar->rect.bottomLeft());

    const QRect slider = base->subControlRect(QStyle::CC_ScrollBar, bar, QStyle::SC_ScrollBarSlider, widget);
    if ((bar->subControls & QStyle::SC_ScrollBarSlider) && slider.isValid() && bar->maximum > bar->minimum) {
        const bool pressed =
            (bar->activeSubControls & QStyle::SC_ScrollBarSlider) && (bar->state & QStyle::State_Sunken);
        const bool hovered =
            (bar->activeSubControls & QStyle::SC_ScrollBarSlider) && (bar->state & QStyle::State_MouseOver);
        QColor fill = pal.color(QPalette::Button);
        if (pressed)
            fill = fill.darker(110);
        else if (hovered)
            fill = fill.lighter(104);
        painter->setRenderHint(QPainter::Antialiasing, true);
        painter->setPen(QPen(outline, 1.0));
        painter->setBrush(fill);
        painter->drawRoundedRect(QRectF(slider).adjusted(1.5, 1.5, -1.5, -1.5), 2.0, 2.0);
        painter->setRenderHint(QPainter::Antialiasing, false);
    }

    const struct {
        QStyle::SubControl control;
        QStyle::PrimitiveElement arrow;
    } buttons[] = {
        {QStyle::SC_ScrollBarSubLine,
         horizontal ? QStyle::PE_IndicatorArrowLeft : QStyle::PE_IndicatorArrowUp},
        {QStyle::SC_ScrollBarAddLine,
         horizontal ? QStyle::PE_IndicatorArrowRight : QStyle::PE_IndicatorArrowDown},
    };
    for (const auto& b : buttons) {
        if (!(bar->subControls & b.control))
            continue;
        const QRect r = base->subControlRect(QStyle::CC_ScrollBar, bar, b.control, widget);
        if (!r.isValid())
            continue;
        if ((bar->activeSubControls & b.control) && (bar->state & QStyle::State_Sunken))
            painter->fillRect(r.adjusted(1, 1, -1, -1), groove.darker(110));
        QStyleOption arrow = *bar;
        arrow.rect = r.adjusted(3, 3, -3, -3);
        if (bar->minimum == bar->maximum)
            arrow.state &= ~QStyle::State_Enabled;
        base->drawPrimitive(b.arrow, &arrow, painter, widget);
    }
    painter->restore();
}

} // namespace

QColor opaqueBlend(const QColor& top, const QColor& under, double opacity)
{
    const auto mix = [opacity](double a, double b) { return float(opacity * a + (1.0 - opacity) * b); };
    return QColor::fromRgbF(mix(top.redF(), under.redF()), mix(top.greenF(), under.greenF()),
                            mix(top.blueF(), under.blueF()));
}

AppStyle::AppStyle(QStyle* base)
    : QProxyStyle(base)
{
}

bool AppStyle::replacesFusion() const
{
    return baseStyle()->name().compare(QLatin1String("fusion"), Qt::CaseInsensitive) == 0;
}

void AppStyle::drawPrimitive(PrimitiveElement element, const QStyleOption* option, QPainter* painter,
                             const QWidget* widget) const
{
    if (element == PE_FrameGroupBox && replacesFusion()) {
        drawGroupBoxFrame(this, option, painter, widget);
        return;
    }
    if (element == PE_PanelLineEdit && replacesFusion() && drawCachedPanel(element, option, painter, widget))
        return;
    QProxyStyle::drawPrimitive(element, option, painter, widget);
}

bool AppStyle::drawCachedPanel(PrimitiveElement element, const QStyleOption* option, QPainter* painter,
                               const QWidget* widget) const
{
    const auto* frame = qstyleoption_cast<const QStyleOptionFrame*>(option);
    const QSize size = option->rect.size();
    // With a frame only (without, the panel is one opaque fill, cheaper than a copy), short (a translucent
    // pixmap taller than 96 lines would go to the thread pool, see the header), and only where the pixmap
    // lands on whole device pixels unscaled: a whole device pixel ratio, a translation by whole pixels.
    if (!frame || frame->lineWidth <= 0 || size.isEmpty() || size.height() > 96 || size.width() > 4096 ||
        !painter->device() || !onDevicePixels(painter))
        return false;
    const double dpr = painter->device()->devicePixelRatioF();
    // What the drawing depends on: the size, the focus and enabled state, the palette and the colour group
    // it draws with (kept apart from its cache key), the frame's width and features, the direction.
    constexpr auto relevant = State_Enabled | State_HasFocus | State_Active | State_ReadOnly;
    const PanelKey key{int(element),
                       size,
                       uint(option->state & relevant),
                       option->palette.cacheKey(),
                       int(option->palette.currentColorGroup()),
                       frame->lineWidth,
                       uint(frame->features),
                       int(option->direction),
                       dpr};
    const QPixmap& pixmap = cachedPixmap(key, size, dpr, [&](QPainter& p) {
        QStyleOptionFrame at = *frame;
        at.rect = QRect(QPoint(0, 0), size);
        QProxyStyle::drawPrimitive(element, &at, &p, widget);
    });
    painter->drawPixmap(option->rect.topLeft(), pixmap);
    return true;
}

const QPixmap& AppStyle::cachedPixmap(const PanelKey& key, QSize size, double dpr,
                                      const std::function<void(QPainter&)>& draw) const
{
    auto cached = m_panels.constFind(key);
    if (cached == m_panels.constEnd()) {
        QPixmap pixmap((QSizeF(size) * dpr).toSize());
        pixmap.setDevicePixelRatio(dpr);
        pixmap.fill(Qt::transparent);
        QPainter p(&pixmap);
        draw(p);
        p.end();
        // Sizes come and go as a window is resized: a bound of a few megabytes, not a history.
        const qint64 bytes = qint64(pixmap.width()) * pixmap.height() * 4;
        if (m_panelBytes + bytes > 8 * 1024 * 1024) {
            m_panels.clear();
            m_panelBytes = 0;
        }
        m_panelBytes += bytes;
        cached = m_panels.insert(key, pixmap);
    }
    return cached.value();
}

void AppStyle::drawControl(ControlElement element, const QStyleOption* option, QPainter* painter,
                           const QWidget* widget) const
{
    if (element == CE_TabBarTabShape && replacesFusion() && drawCachedTabShape(option, painter, widget))
        return;
    QProxyStyle::drawControl(element, option, painter, widget);
}

bool AppStyle::drawCachedTabShape(const QStyleOption* option, QPainter* painter, const QWidget* widget) const
{
    const auto* tab = qstyleoption_cast<const QStyleOptionTab*>(option);
    constexpr int pad = 4; // room for what Fusion draws past the tab's rectangle
    const QSize size = option->rect.size() + QSize(2 * pad, 2 * pad);
    // Only unselected tabs of a bar above its pages (the window's): Fusion draws the selected tab over
    // what is under it otherwise than a pixmap laid over it would (9 levels apart over a colour other than
    // the window's), and a tab of another shape past the pixmap's margin (47 levels apart).
    if (!tab || tab->shape != QTabBar::RoundedNorth || (option->state & State_Selected) ||
        option->rect.isEmpty() || size.height() > 96 || size.width() > 4096 || !painter->device() ||
        !onDevicePixels(painter))
        return false;
    const double dpr = painter->device()->devicePixelRatioF();
    const quint64 detail = quint64(tab->shape) | quint64(tab->position) << 8 |
                           quint64(tab->selectedPosition) << 16 | quint64(tab->documentMode) << 24 |
                           quint64(uint(tab->cornerWidgets)) << 32 | quint64(uint(tab->row) & 0xff) << 40;
    const PanelKey key{int(CE_TabBarTabShape) + 0x10000, // apart from the primitive elements
                       option->rect.size(),
                       uint(option->state),
                       option->palette.cacheKey(),
                       int(option->palette.currentColorGroup()),
                       0,
                       uint(tab->features),
                       int(option->direction),
                       dpr,
                       detail};
    const QPixmap& pixmap = cachedPixmap(key, size, dpr, [&](QPainter& p) {
        QStyleOptionTab at = *tab;
        at.rect = QRect(QPoint(pad, pad), option->rect.size());
        QProxyStyle::drawControl(CE_TabBarTabShape, &at, &p, widget);
    });
    painter->drawPixmap(option->rect.topLeft() - QPoint(pad, pad), pixmap);
    return true;
}

void AppStyle::drawComplexControl(ComplexControl control, const QStyleOptionComplex* option,
                                  QPainter* painter, const QWidget* widget) const
{
    if (control == CC_ScrollBar && replacesFusion()) {
        if (const auto* bar = qstyleoption_cast<const QStyleOptionSlider*>(option)) {
            drawScrollBar(baseStyle(), bar, painter, widget);
            return;
        }
    }
    QProxyStyle::drawComplexControl(control, option, painter, widget);
}

void AppStyle::drawItemText(QPainter* painter, const QRect& rect, int flags, const QPalette& palette,
                            bool enabled, const QString& text, QPalette::ColorRole textRole) const
{
    if (!drawCachedText(painter, rect, flags, palette, enabled, text, textRole))
        QProxyStyle::drawItemText(painter, rect, flags, palette, enabled, text, textRole);
}

bool AppStyle::drawCachedText(QPainter* painter, const QRect& rect, int flags, const QPalette& palette,
                              bool enabled, const QString& text, QPalette::ColorRole textRole) const
{
    if (text.isEmpty() || rect.isEmpty() || !painter->isActive())
        return false;
    const QPaintEngine* engine = painter->paintEngine();
    if (!engine || engine->type() != QPaintEngine::Raster || !painter->device() || !onDevicePixels(painter) ||
        painter->opacity() < 1.0 || painter->compositionMode() != QPainter::CompositionMode_SourceOver ||
        painter->backgroundMode() != Qt::TransparentMode)
        return false;
    const QPen pen = painter->pen();
    const QBrush colour = palette.brush(textRole == QPalette::NoRole ? QPalette::WindowText : textRole);
    const QBrush disabled =
        palette.brush(QPalette::Disabled, textRole == QPalette::NoRole ? QPalette::WindowText : textRole);
    if (pen.brush().style() != Qt::SolidPattern || colour.style() != Qt::SolidPattern ||
        disabled.style() != Qt::SolidPattern)
        return false;
    // A disabled text dithered over the painter's background (a style hint some styles give): not copied.
    if (!enabled && proxy()->styleHint(SH_DitherDisabledText))
        return false;
    // An unclipped text is measured for the image in the application's direction: only where the painter's
    // is the same (or left to the text, as a new painter's).
    if ((flags & Qt::TextDontClip) && painter->layoutDirection() != Qt::LayoutDirectionAuto &&
        painter->layoutDirection() != QGuiApplication::layoutDirection())
        return false;
    const QFont font = painter->font();
    const QPaintDevice* device = painter->device();
    const double dpr = device->devicePixelRatioF();
    const TextKey key{text,
                      font,
                      flags,
                      rect.size(),
                      quint64(pen.color().rgba64()),
                      quint64(colour.color().rgba64()),
                      quint64(disabled.color().rgba64()),
                      quint64(palette.color(QPalette::Light).rgba64()), // a disabled text's etching
                      int(textRole),
                      enabled,
                      int(painter->renderHints()),
                      int(painter->layoutDirection()),
                      dpr,
                      device->logicalDpiX(),
                      device->logicalDpiY()};
    const CachedText* cached = m_texts.object(key);
    if (!cached) {
        const TextKind kind{font,      key.pen, key.colour, key.disabledColour,
                            key.hints, dpr,     key.dpiX,   key.dpiY};
        const auto known = m_textsCopyExactly.constFind(kind);
        if (known != m_textsCopyExactly.constEnd() && !known.value())
            return false;
        // Room for ink past the rectangle (accents above capitals, italic overhangs); short, as a translucent
        // image taller than 96 lines would go to the thread pool (see the header).
        const QFontMetrics metrics(font);
        const int margin = metrics.height() / 2 + 2;
        QRect area(QPoint(0, 0), rect.size()); // what the image covers, relative to the rectangle
        if (flags & Qt::TextDontClip) // the text as far as it reaches past the rectangle (a menu bar's)
            area |= metrics.boundingRect(area, flags, text);
        area.adjust(-margin, -margin, margin, margin);
        const QSize size = area.size();
        const QSize pixels = (QSizeF(size) * dpr).toSize();
        if (pixels.height() > 96 || pixels.width() > 4096 ||
            qint64(pixels.width()) * pixels.height() * 4 > m_texts.maxCost())
            return false;
        const auto drawOn = [&](QImage& image) {
            QPainter p(&image);
            p.setFont(font);
            p.setPen(pen);
            p.setRenderHints(painter->renderHints());
            p.setLayoutDirection(painter->layoutDirection());
            QProxyStyle::drawItemText(&p, QRect(-area.topLeft(), rect.size()), flags, palette, enabled, text,
                                      textRole);
        };
        // The images at the target's logical resolution: the painter's font is resolved for it, and the text
        // must be laid out in the image at the same size.
        const auto blank = [&](QImage::Format format, const QColor& fill) {
            QImage image(pixels, format);
            image.setDevicePixelRatio(dpr);
            image.setDotsPerMeterX(qRound(key.dpiX / 0.0254));
            image.setDotsPerMeterY(qRound(key.dpiY / 0.0254));
            image.fill(fill);
            return image;
        };
        QImage image = blank(QImage::Format_ARGB32_Premultiplied, Qt::transparent);
        if (image.logicalDpiX() != key.dpiX || image.logicalDpiY() != key.dpiY)
            return false;
        drawOn(image);
        if (known == m_textsCopyExactly.constEnd()) {
            // Once for each font and colour: the copy against the drawing, over white, black and grey, opaque
            // and not. A glyph's edge laid over a background through the image rounds once more than one
            // drawn on it: a level at most, at a few pixels (2 in a whole window). Where the platform
            // antialiases by subpixels or blends the glyphs with gamma correction (both only over an opaque
            // background), they differ by far more, and the text stays drawn.
            bool exact = true;
            for (const QImage::Format format : {QImage::Format_RGB32, QImage::Format_ARGB32_Premultiplied})
                for (const QColor under : {QColor(Qt::white), QColor(Qt::black), QColor(127, 127, 127)}) {
                    QImage drawn = blank(format, under);
                    drawOn(drawn);
                    QImage copied = blank(format, under);
                    QPainter(&copied).drawImage(QPoint(0, 0), image);
                    exact = exact && levelsApart(drawn, copied) <= 1;
                }
            m_textsCopyExactly.insert(kind, exact);
            if (!exact)
                return false;
        }
        const auto bytes = qsizetype(image.sizeInBytes());
        auto* entry = new CachedText{std::move(image), area.topLeft()};
        cached = entry;
        if (!m_texts.insert(key, entry, bytes)) // larger than the whole cache: deleted, drawn as usual
            return false;
    }
    painter->drawImage(rect.topLeft() + cached->offset, cached->image);
    return true;
}

void AppStyle::install()
{
    // QProxyStyle without a base takes the application's style, chosen by the platform theme or -style.
    QApplication::setStyle(new AppStyle(QStyleFactory::create(QApplication::style()->name())));
    // The widgets' texts laid out without OpenType shaping, as the charts' are (see unshaped()): labels,
    // fields, tabs and tables are Latin, Czech and Greek without combining marks, for which HarfBuzz
    // changes nothing but its cost. A whole-window paint laid some 67 texts out anew each frame: a live
    // edit 11 % fewer instructions (callgrind).
    QApplication::setFont(unshaped(QApplication::font()));
}

} // namespace ascent::ui
