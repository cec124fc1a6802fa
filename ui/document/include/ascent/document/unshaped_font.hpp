#pragma once

#include <QFont>

namespace ascent::ui {

/// The font laid out without OpenType shaping: what every text of a chart and of the rich-text pages (the
/// worked solution, the equations) is laid out with. Their texts are Latin, Czech and Greek letters and
/// symbols, for which shaping changes nothing but its cost: HarfBuzz was a tenth of a batch export's
/// instructions (Qt Charts lays texts out anew for every range and layout). Kerning stays (the font's
/// kerning table). A combining mark needs it off: with shaping, Qt 6.4 draws the hat of m̂_E (4.75) in rich
/// text a whole line above its letter, unless that letter is on its block's first line; without, on it.
inline QFont unshaped(QFont font)
{
    font.setStyleStrategy(QFont::StyleStrategy(font.styleStrategy() | QFont::PreferNoShaping));
    return font;
}

} // namespace ascent::ui
