#pragma once
// A combo box that names its choices in words in the list it opens and shows a short form of the one chosen
// (its symbols) where it is closed: a cell of the stage table has room for "m_E, m_P", not for
// "empty + propellant mass".
#include <QComboBox>

namespace ascent::ui {

class CompactComboBox : public QComboBox {
    Q_OBJECT
public:
    using QComboBox::QComboBox;
    /// The item's words (in the list) and its short form (in the closed box).
    void setItemTexts(int index, const QString& words, const QString& shortText);
    /// What the closed box shows.
    QString shownText() const;
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;
    void showPopup() override;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QSize sizeFor() const;
};

} // namespace ascent::ui
