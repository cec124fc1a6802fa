#include <ascent/widgets/app_style.hpp>

#include <ascent/document/colours.hpp>
#include <ascent/document/unshaped_font.hpp>

#include <QApplication>
#include <QGroupBox>
#include <QPainter>
#include <QStyleFactory>
#include <QStyleOption>

namespace ascent::ui {

namespace {

/// Fusion's group box frame: an outline of #757575 at 20 % over an inside darkened by 1 %, opaque.
void drawGroupBoxFrame(const QStyle* style, const QStyleOption* option, QPainter* painter,
                       const QWidget* widget)
{
    int topMargin = 3; // Fusion's space above the frame (qfusionstyle.cpp)
    const auto* box = qobject_cast<const QGroupBox*>(widget);
    if (!box || box->isCheckable() || !box->title().isEmpty())
        topMargin += std::max(style->pixelMetric(QStyle::PM_ExclusiveIndicatorHeight, option, widget),
                              option->fontMetrics.height());
    const QRect frame = option->rect.adjusted(1, topMargin + 1, -2, -2);
    if (frame.width() <= 0 || frame.height() <= 0)
        return;
    // Square and not antialiased: an antialiased path costs by the area it spans, and a group box spans
    // most of the editor.
    const QColor window = option->palette.color(QPalette::Window);
    painter->save();
    painter->setRenderHint(QPainter::Antialiasing, false);
    painter->fillRect(frame, opaqueBlend(Qt::black, window, 3.0 / 255.0));
    painter->setPen(opaqueBlend(QColor(0x75, 0x75, 0x75), window, 50.0 / 255.0));
    painter->setBrush(Qt::NoBrush);
    painter->drawRect(frame);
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
    painter->setPen(outline.lighter(115)); // the edge toward the content, as Fusion draws it
    if (horizontal)
        painter->drawLine(bar->rect.topLeft(), bar->rect.topRight());
    else
        painter->drawLine(bar->rect.topLeft(), bar->rect.bottomLeft());

    const QRect slider = base->subControlRect(QStyle::CC_ScrollBar, bar, QStyle::SC_ScrollBarSlider, widget);
    if ((bar->subControls & QStyle::SC_ScrollBarSlider) && slider.isValid() && bar->maximum > bar->minimum) {
        const bool active = bar->activeSubControls & QStyle::SC_ScrollBarSlider;
        QColor fill = pal.color(QPalette::Button);
        if (active && (bar->state & QStyle::State_Sunken))
            fill = fill.darker(110);
        else if (active && (bar->state & QStyle::State_MouseOver))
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
    if (element == PE_FrameGroupBox && replacesFusion())
        drawGroupBoxFrame(this, option, painter, widget);
    else
        QProxyStyle::drawPrimitive(element, option, painter, widget);
}

void AppStyle::drawControl(ControlElement element, const QStyleOption* option, QPainter* painter,
                           const QWidget* widget) const
{
    if (element != CE_ToolBar || !replacesFusion()) {
        QProxyStyle::drawControl(element, option, painter, widget);
        return;
    }
    // Fusion's gradient from 4 % lighter than the window to the window as its middle, opaque, with its
    // dark line below.
    const QColor window = option->palette.color(QPalette::Window);
    painter->fillRect(option->rect, window.lighter(102));
    painter->setPen(window.darker(110));
    painter->drawLine(option->rect.bottomLeft(), option->rect.bottomRight());
}

void AppStyle::drawComplexControl(ComplexControl control, const QStyleOptionComplex* option,
                                  QPainter* painter, const QWidget* widget) const
{
    const auto* bar = qstyleoption_cast<const QStyleOptionSlider*>(option);
    if (control == CC_ScrollBar && bar && replacesFusion())
        drawScrollBar(baseStyle(), bar, painter, widget);
    else
        QProxyStyle::drawComplexControl(control, option, painter, widget);
}

void AppStyle::install()
{
    // QProxyStyle without a base takes the application's style, chosen by the platform theme or -style.
    QApplication::setStyle(new AppStyle(QStyleFactory::create(QApplication::style()->name())));
    // The widgets' texts laid out without OpenType shaping, as the charts' are (see unshaped()).
    QApplication::setFont(unshaped(QApplication::font()));
}

int AppStyle::pixelMetric(PixelMetric metric, const QStyleOption* option, const QWidget* widget) const
{
    const int base = QProxyStyle::pixelMetric(metric, option, widget);
    return metric == PM_TabBarTabHSpace ? base * 2 / 3 : base;
}

} // namespace ascent::ui
