#include "compact_combo_box.hpp"

#include <QAbstractItemView>
#include <QStyleOptionComboBox>
#include <QStylePainter>

#include <algorithm>

namespace ascent::ui {

namespace {
constexpr int shortTextRole = Qt::UserRole + 41;
}

void CompactComboBox::setItemTexts(int index, const QString& words, const QString& shortText)
{
    setItemText(index, words);
    setItemData(index, shortText, shortTextRole);
    setItemData(index, words + QStringLiteral(" (") + shortText + u')', Qt::ToolTipRole);
    updateGeometry();
    update();
}

QString CompactComboBox::shownText() const
{
    const QString shortText = itemData(currentIndex(), shortTextRole).toString();
    return shortText.isEmpty() ? currentText() : shortText;
}

QSize CompactComboBox::sizeFor() const
{
    // As QComboBox measures its widest text, over the short forms.
    QStyleOptionComboBox option;
    initStyleOption(&option);
    const QFontMetrics metrics = fontMetrics();
    int width = 0;
    for (int k = 0; k < count(); ++k) {
        const QString shortText = itemData(k, shortTextRole).toString();
        width = std::max(width, metrics.horizontalAdvance(shortText.isEmpty() ? itemText(k) : shortText));
    }
    const QSize contents(width, std::max(metrics.height(), 14));
    return style()->sizeFromContents(QStyle::CT_ComboBox, &option, contents, this);
}

QSize CompactComboBox::sizeHint() const
{
    return sizeFor();
}

QSize CompactComboBox::minimumSizeHint() const
{
    return sizeFor(); // the short forms whole: the cell is fitted to them
}

void CompactComboBox::showPopup()
{
    // The list as wide as its words, whatever the cell's width.
    int width = 0;
    for (int k = 0; k < count(); ++k)
        width = std::max(width, view()->fontMetrics().horizontalAdvance(itemText(k)));
    view()->setMinimumWidth(width + 4 * view()->fontMetrics().averageCharWidth());
    QComboBox::showPopup();
}

void CompactComboBox::paintEvent(QPaintEvent*)
{
    QStylePainter painter(this);
    QStyleOptionComboBox option;
    initStyleOption(&option);
    option.currentText = shownText();
    painter.drawComplexControl(QStyle::CC_ComboBox, option);
    painter.drawControl(QStyle::CE_ComboBoxLabel, option);
}

} // namespace ascent::ui
