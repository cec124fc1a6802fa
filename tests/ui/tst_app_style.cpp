// The application style: Fusion's group box frames and scroll bars drawn opaque in the same places, its
// line edits' panels copied from a cache as Fusion draws them, item texts copied from a cache as the base
// style draws them (in any style), and every other style's drawings otherwise left alone.
#include <ascent/ui/app_style.hpp>
#include <ascent/ui/language.hpp>
#include <ascent/ui/main_window.hpp>

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QFontMetricsF>
#include <QGroupBox>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPainter>
#include <QScrollBar>
#include <QSet>
#include <QStyleFactory>
#include <QStyleOptionSlider>
#include <QTabBar>
#include <QTableWidget>
#include <QTest>

#include <memory>

using namespace ascent;

class TestAppStyle : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void groupBoxFrameWhereFusionDrawsIt();
    void scrollBarHandleWhereFusionPutsIt();
    void lineEditPanelAsFusionDrawsIt();
    void itemTextsAsTheBaseStyleDrawsThem();
    void tabShapesAsFusionDrawsThem();
    void otherStylesUntouched_data();
    void otherStylesUntouched();
    void windowTextsUnshaped(); // last: it installs the style on the application
};

namespace {

QImage paint(QWidget& widget)
{
    widget.setAttribute(Qt::WA_DontShowOnScreen);
    widget.show();
    QImage image(widget.size(), QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::magenta);
    QPainter painter(&image);
    widget.render(&painter, QPoint(), QRegion(), QWidget::DrawWindowBackground);
    return image;
}

/// The largest difference of a colour channel between two images of one size.
int levelsApart(const QImage& a, const QImage& b)
{
    int worst = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            worst = std::max({worst, std::abs(qRed(p) - qRed(q)), std::abs(qGreen(p) - qGreen(q)),
                              std::abs(qBlue(p) - qBlue(q))});
        }
    return worst;
}

/// Rows and columns whose pixels differ from the window colour somewhere: the drawn frame's extent.
QRect drawnExtent(const QImage& image, QRgb background)
{
    QRect extent;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (image.pixel(x, y) != background)
                extent |= QRect(x, y, 1, 1);
    return extent;
}

} // namespace

void TestAppStyle::groupBoxFrameWhereFusionDrawsIt()
{
    const std::unique_ptr<QStyle> fusion(QStyleFactory::create("fusion"));
    QVERIFY(fusion);
    ui::AppStyle app(QStyleFactory::create("fusion"));
    QVERIFY(app.baseStyle()->name().compare("fusion", Qt::CaseInsensitive) == 0);
    for (const QString& title : {QString(), QStringLiteral("Vehicle")}) {
        QGroupBox plain(title), ours(title);
        plain.setStyle(fusion.get());
        ours.setStyle(&app);
        for (QGroupBox* box : {&plain, &ours})
            box->resize(300, 200);
        const QImage a = paint(plain), b = paint(ours);
        const QRgb window = plain.palette().color(QPalette::Window).rgba();
        // The title is drawn by the base style in both; compare below it.
        const int from = title.isEmpty() ? 0 : plain.fontMetrics().height() + 4;
        const QRect ea = drawnExtent(a.copy(0, from, a.width(), a.height() - from), window);
        const QRect eb = drawnExtent(b.copy(0, from, b.width(), b.height() - from), window);
        QVERIFY2(std::abs(ea.left() - eb.left()) <= 1 && std::abs(ea.right() - eb.right()) <= 1 &&
                     std::abs(ea.top() - eb.top()) <= 1 && std::abs(ea.bottom() - eb.bottom()) <= 1,
                 qPrintable(QStringLiteral("%1 %2 %3 %4 against %5 %6 %7 %8")
                                .arg(ea.left())
                                .arg(ea.top())
                                .arg(ea.right())
                                .arg(ea.bottom())
                                .arg(eb.left())
                                .arg(eb.top())
                                .arg(eb.right())
                                .arg(eb.bottom())));
        // Opaque everywhere: nothing of the magenta underneath shows through.
        for (int y = 0; y < b.height(); ++y)
            for (int x = 0; x < b.width(); ++x)
                QVERIFY(b.pixel(x, y) != QColor(Qt::magenta).rgba());
    }
}

void TestAppStyle::scrollBarHandleWhereFusionPutsIt()
{
    ui::AppStyle app(QStyleFactory::create("fusion"));
    for (const Qt::Orientation orientation : {Qt::Vertical, Qt::Horizontal}) {
        QScrollBar bar(orientation);
        bar.setStyle(&app);
        bar.setRange(0, 1000);
        bar.setPageStep(250);
        bar.setValue(400);
        bar.resize(orientation == Qt::Vertical ? QSize(14, 600) : QSize(600, 14));
        const QImage image = paint(bar);
        QStyleOptionSlider option;
        option.initFrom(&bar);
        option.orientation = orientation;
        option.minimum = bar.minimum();
        option.maximum = bar.maximum();
        option.sliderPosition = option.sliderValue = bar.value();
        option.pageStep = bar.pageStep();
        option.singleStep = bar.singleStep();
        option.subControls = QStyle::SC_All;
        const QRect slider =
            app.subControlRect(QStyle::CC_ScrollBar, &option, QStyle::SC_ScrollBarSlider, &bar);
        QVERIFY(slider.isValid());
        const QColor outline = bar.palette().color(QPalette::Window).darker(140);
        // The handle's outline crosses the middle line of the bar at the slider's two ends.
        const auto along = [&](int k) {
            return orientation == Qt::Vertical ? QColor(image.pixel(image.width() / 2, k))
                                               : QColor(image.pixel(k, image.height() / 2));
        };
        const int start = orientation == Qt::Vertical ? slider.top() : slider.left();
        const int end = orientation == Qt::Vertical ? slider.bottom() : slider.right();
        const auto near = [&](int k) {
            for (int d = 0; d <= 2; ++d)
                if (std::abs(along(k + d).lightness() - outline.lightness()) <= 12)
                    return true;
            return false;
        };
        QVERIFY2(near(start), qPrintable(QString::number(start)));
        QVERIFY2(near(end - 2), qPrintable(QString::number(end)));
        // Opaque, with arrows drawn: more than the groove's and handle's few colours.
        QSet<QRgb> colours;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                QVERIFY(image.pixel(x, y) != QColor(Qt::magenta).rgba());
                colours.insert(image.pixel(x, y));
            }
        QVERIFY(colours.size() > 4);
    }
}

void TestAppStyle::lineEditPanelAsFusionDrawsIt()
{
    const std::unique_ptr<QStyle> fusion(QStyleFactory::create("fusion"));
    ui::AppStyle app(QStyleFactory::create("fusion"));
    QLineEdit edit;
    QPalette red = edit.palette();
    red.setColor(QPalette::Base, QColor(255, 220, 220));
    red.setColor(QPalette::Highlight, QColor(200, 0, 0));
    red.setColor(QPalette::Inactive, QPalette::Base, QColor(220, 255, 220)); // another colour group
    struct Case {
        QStyle::State state;
        QPalette::ColorGroup group;
        QSize size;
        double dpr;
        int lineWidth;
    };
    const auto draw = [&](const QStyle& style, const Case& c, const QPalette& palette) {
        QImage image((QSizeF(c.size + QSize(6, 6)) * c.dpr).toSize(), QImage::Format_ARGB32_Premultiplied);
        image.setDevicePixelRatio(c.dpr);
        image.fill(QColor(90, 140, 200)); // the panel's rounded corners show what is under them
        QPainter painter(&image);
        QStyleOptionFrame option;
        option.initFrom(&edit);
        option.rect = QRect(QPoint(3, 3), c.size);
        option.state = c.state;
        option.palette = palette;
        option.palette.setCurrentColorGroup(c.group);
        option.lineWidth = c.lineWidth;
        style.drawPrimitive(QStyle::PE_PanelLineEdit, &option, &painter, &edit);
        return image;
    };
    const QStyle::State on = QStyle::State_Enabled | QStyle::State_Active;
    std::vector<Case> cases;
    for (const QSize size : {QSize(260, 24), QSize(80, 30)})
        for (const double dpr : {1.0, 2.0, 1.5}) { // 1.5: drawn by Fusion itself, not from the cache
            cases.push_back({on, QPalette::Active, size, dpr, 1});
            cases.push_back({on | QStyle::State_HasFocus, QPalette::Active, size, dpr, 1});
            cases.push_back({QStyle::State_Active, QPalette::Disabled, size, dpr, 1});
            cases.push_back({on | QStyle::State_ReadOnly, QPalette::Active, size, dpr, 1});
            cases.push_back({QStyle::State_Enabled, QPalette::Inactive, size, dpr, 1});
            cases.push_back({on, QPalette::Active, size, dpr, 0}); // no frame: not cached
        }
    for (const QPalette& palette : {edit.palette(), red})
        for (const Case& c : cases) {
            const QImage fusionDrawn = draw(*fusion, c, palette);
            const QImage first = draw(app, c, palette); // drawn into the cache
            const QImage again = draw(app, c, palette); // copied from it
            QCOMPARE(again, first);
            // A pixmap laid over the background rounds once more than a drawing on it: a level at most.
            QVERIFY2(levelsApart(first, fusionDrawn) <= 1,
                     qPrintable(QStringLiteral("state %1, group %2, %3 × %4 at %5: %6 levels apart")
                                    .arg(uint(c.state))
                                    .arg(int(c.group))
                                    .arg(c.size.width())
                                    .arg(c.size.height())
                                    .arg(c.dpr)
                                    .arg(levelsApart(first, fusionDrawn))));
        }
    // Another palette, colour group or state is another drawing, not the cached one.
    const Case plain{on, QPalette::Active, QSize(260, 24), 1.0, 1};
    Case inactive = plain, focused = plain;
    inactive.group = QPalette::Inactive;
    focused.state |= QStyle::State_HasFocus;
    QVERIFY(draw(app, plain, red) != draw(app, plain, edit.palette()));
    QVERIFY(draw(app, inactive, red) != draw(app, plain, red));
    QVERIFY(draw(app, focused, edit.palette()) != draw(app, plain, edit.palette()));
}

void TestAppStyle::tabShapesAsFusionDrawsThem()
{
    const std::unique_ptr<QStyle> fusion(QStyleFactory::create("fusion"));
    ui::AppStyle app(QStyleFactory::create("fusion"));
    QTabBar bar;
    for (const char* name : {"V(t), h(t)", "Fig. 4-11", "Staging"})
        bar.addTab(name);
    const auto draw = [&](const QStyle& style, const QStyleOptionTab& tab, double dpr) {
        QImage image((QSizeF(tab.rect.size() + QSize(20, 20)) * dpr).toSize(),
                     QImage::Format_ARGB32_Premultiplied);
        image.setDevicePixelRatio(dpr);
        image.fill(QColor(230, 230, 235)); // what shows past the rounded corners
        QPainter painter(&image);
        painter.translate(10, 10);
        style.drawControl(QStyle::CE_TabBarTabShape, &tab, &painter, &bar);
        return image;
    };
    int cases = 0;
    for (const QTabBar::Shape shape : {QTabBar::RoundedNorth, QTabBar::RoundedSouth})
        for (const auto position : {QStyleOptionTab::Beginning, QStyleOptionTab::Middle, QStyleOptionTab::End,
                                    QStyleOptionTab::OnlyOneTab})
            for (const bool selected : {false, true})
                for (const QStyle::State extra :
                     {QStyle::State_None, QStyle::State_MouseOver, QStyle::State_HasFocus})
                    for (const Qt::LayoutDirection direction : {Qt::LeftToRight, Qt::RightToLeft})
                        for (const double dpr : {1.0, 2.0, 1.5}) {
                            QStyleOptionTab tab;
                            tab.initFrom(&bar);
                            tab.rect = QRect(0, 0, 92, 26);
                            tab.shape = shape;
                            tab.position = position;
                            tab.selectedPosition =
                                selected ? QStyleOptionTab::NotAdjacent : QStyleOptionTab::PreviousIsSelected;
                            tab.state = QStyle::State_Enabled | QStyle::State_Active | extra;
                            if (selected)
                                tab.state |= QStyle::State_Selected;
                            tab.direction = direction;
                            const qsizetype held = app.cachedPanels();
                            const QImage fusionDrawn = draw(*fusion, tab, dpr);
                            const QImage first = draw(app, tab, dpr);
                            const QImage again = draw(app, tab, dpr);
                            QCOMPARE(again, first);
                            // Selected, south or at 1.5: drawn by Fusion itself, nothing kept; else kept
                            // once, a level off at most.
                            const bool direct = selected || shape != QTabBar::RoundedNorth || dpr == 1.5;
                            QCOMPARE(app.cachedPanels(), held + (direct ? 0 : 1));
                            const int apart = levelsApart(first, fusionDrawn);
                            QVERIFY2(
                                direct ? first == fusionDrawn : apart <= 1,
                                qPrintable(QStringLiteral("shape %1, position %2, selected %3, state %4, "
                                                          "direction %5, dpr %6: %7 levels apart")
                                               .arg(int(shape))
                                               .arg(int(position))
                                               .arg(selected)
                                               .arg(uint(extra))
                                               .arg(int(direction))
                                               .arg(dpr)
                                               .arg(apart)));
                            ++cases;
                        }
    QCOMPARE(cases, 2 * 4 * 2 * 3 * 2 * 3);
}

void TestAppStyle::itemTextsAsTheBaseStyleDrawsThem()
{
    const std::unique_ptr<QStyle> fusion(QStyleFactory::create("fusion"));
    ui::AppStyle app(QStyleFactory::create("fusion"));
    QPalette dark;
    dark.setColor(QPalette::Window, QColor(45, 45, 48));
    dark.setColor(QPalette::WindowText, QColor(230, 230, 230));
    dark.setColor(QPalette::ButtonText, QColor(200, 220, 255));
    dark.setColor(QPalette::Disabled, QPalette::WindowText, QColor(120, 120, 120));
    struct Case {
        QString text;
        QRect rect;
        int flags;
    };
    const int left = Qt::AlignLeft | Qt::AlignVCenter;
    const std::vector<Case> cases{
        {"Payload mass m_PL (kg)", QRect(7, 5, 180, 22), left},
        {"Hmotnost užitečného zatížení ČŘŽ (kg)", QRect(7, 5, 260, 22), Qt::AlignCenter},
        {"ε = 0.050, ṁ_P (kg/s), λ", QRect(7, 5, 200, 30), Qt::AlignRight | Qt::AlignBottom},
        {"&Title", QRect(7, 5, 60, 22), left | Qt::TextShowMnemonic},
        {"E&xamples", QRect(30, 5, 20, 16), // a menu bar's: past a rectangle narrower than the text
         Qt::AlignCenter | Qt::TextShowMnemonic | Qt::TextDontClip | Qt::TextSingleLine},
        {"cut short by its rectangle", QRect(7, 5, 70, 22), left},
        {"two lines of a label that wraps its words", QRect(7, 3, 150, 40), left | Qt::TextWordWrap},
        {"first line\nsecond line", QRect(7, 3, 150, 40), Qt::AlignLeft | Qt::AlignTop},
    };
    enum class Painter { Plain, Clipped, Scaled, Faded };
    const auto draw = [](const QStyle& style, const Case& c, const QPalette& palette, bool enabled,
                         QPalette::ColorRole role, QImage::Format format, Painter how) {
        QImage image(300, 50, format);
        image.fill(palette.color(QPalette::Window));
        QPainter painter(&image);
        painter.setPen(QColor(200, 30, 30)); // the text's colour where it has no role
        if (how == Painter::Clipped)
            painter.setClipRect(QRect(40, 0, 60, 18)); // through the middle of the glyphs
        if (how == Painter::Scaled)
            painter.scale(1.5, 1.5);
        if (how == Painter::Faded)
            painter.setOpacity(0.5);
        style.drawItemText(&painter, c.rect, c.flags, palette, enabled, c.text, role);
        return image;
    };
    int compared = 0;
    for (const Painter how : {Painter::Plain, Painter::Clipped, Painter::Scaled, Painter::Faded})
        for (const QImage::Format format : {QImage::Format_ARGB32_Premultiplied, QImage::Format_RGB32})
            for (const QPalette& palette : {QPalette(), dark})
                for (const bool enabled : {true, false})
                    for (const QPalette::ColorRole role :
                         {QPalette::NoRole, QPalette::WindowText, QPalette::ButtonText})
                        for (const Case& c : cases) {
                            const qsizetype held = app.cachedTexts();
                            const QImage fusionDrawn = draw(*fusion, c, palette, enabled, role, format, how);
                            const QImage first = draw(app, c, palette, enabled, role, format, how);
                            const QImage again = draw(app, c, palette, enabled, role, format, how);
                            const QString what =
                                QStringLiteral("'%1', painter %2, format %3, %4 palette, %5, "
                                               "role %6")
                                    .arg(c.text)
                                    .arg(int(how))
                                    .arg(int(format))
                                    .arg(palette == dark ? "dark" : "light")
                                    .arg(enabled ? "enabled" : "disabled")
                                    .arg(int(role));
                            QVERIFY2(again == first, qPrintable(what));
                            QVERIFY2(fusionDrawn != QImage(300, 50, format), qPrintable(what));
                            if (how == Painter::Scaled || how == Painter::Faded) {
                                // Drawn by Fusion itself: the very same pixels, and nothing kept.
                                QVERIFY2(first == fusionDrawn, qPrintable(what));
                                QCOMPARE(app.cachedTexts(), held);
                                continue;
                            }
                            // Copied: a glyph's edge over the background rounds once more, a level at most.
                            QVERIFY2(levelsApart(first, fusionDrawn) <= 1, qPrintable(what));
                            QVERIFY2(app.cachedTexts() == held + 1 || app.cachedTexts() == held,
                                     qPrintable(what));
                            ++compared;
                        }
    QCOMPARE(compared, 2 * 2 * 2 * 2 * 3 * int(cases.size()));
    QCOMPARE(app.cachedTexts(), 2 * 2 * 3 * qsizetype(cases.size())); // each kept once, by what it draws

    // What else a drawing depends on: the device's resolution (the font is resolved for it: a text kept
    // from a 96 dpi drawing is not the one at 192 dpi), a disabled text's etching in another style (its
    // palette's Light), an unclipped text in a painter of the other direction.
    const std::unique_ptr<QStyle> windows(QStyleFactory::create("windows"));
    ui::AppStyle etching(QStyleFactory::create("windows"));
    const auto drawAt = [](const QStyle& style, int dpi, const QPalette& palette, bool enabled, int flags,
                           Qt::LayoutDirection direction) {
        QImage image(400, 60, QImage::Format_ARGB32_Premultiplied);
        image.setDotsPerMeterX(qRound(dpi / 0.0254));
        image.setDotsPerMeterY(qRound(dpi / 0.0254));
        image.fill(QColor(239, 239, 239));
        QPainter painter(&image);
        painter.setLayoutDirection(direction);
        style.drawItemText(&painter, QRect(100, 8, 120, 40), flags, palette, enabled,
                           QStringLiteral("Payload mass m_PL (kg)"), QPalette::WindowText);
        return image;
    };
    QPalette light = QPalette(), red = light;
    red.setColor(QPalette::Light, Qt::red);
    for (const int dpi : {96, 192, 96}) {
        const QImage drawn = drawAt(*fusion, dpi, light, true, left, Qt::LeftToRight);
        QVERIFY2(levelsApart(drawAt(app, dpi, light, true, left, Qt::LeftToRight), drawn) <= 1,
                 qPrintable(QString::number(dpi)));
    }
    for (const QPalette& palette : {light, red, light}) {
        const QImage drawn = drawAt(*windows, 96, palette, false, left, Qt::LeftToRight);
        QVERIFY(levelsApart(drawAt(etching, 96, palette, false, left, Qt::LeftToRight), drawn) <= 1);
    }
    for (const Qt::LayoutDirection direction : {Qt::LeftToRight, Qt::RightToLeft}) {
        const int unclipped = Qt::AlignLeft | Qt::AlignVCenter | Qt::TextDontClip | Qt::TextSingleLine;
        const QImage drawn = drawAt(*fusion, 96, light, true, unclipped, direction);
        QVERIFY(levelsApart(drawAt(app, 96, light, true, unclipped, direction), drawn) <= 1);
    }
}

void TestAppStyle::otherStylesUntouched_data()
{
    QTest::addColumn<QString>("style");
    for (const QString& key : QStyleFactory::keys())
        if (key.compare("fusion", Qt::CaseInsensitive) != 0)
            QTest::addRow("%s", qPrintable(key)) << key;
}

void TestAppStyle::otherStylesUntouched()
{
    QFETCH(QString, style);
    const std::unique_ptr<QStyle> plainStyle(QStyleFactory::create(style));
    ui::AppStyle app(QStyleFactory::create(style));
    QGroupBox plainBox("Stages"), ourBox("Stages");
    QScrollBar plainBar(Qt::Vertical), ourBar(Qt::Vertical);
    plainBox.setStyle(plainStyle.get());
    plainBar.setStyle(plainStyle.get());
    ourBox.setStyle(&app);
    ourBar.setStyle(&app);
    for (QWidget* w : std::initializer_list<QWidget*>{&plainBox, &ourBox})
        w->resize(200, 120);
    for (QScrollBar* b : {&plainBar, &ourBar}) {
        b->setRange(0, 100);
        b->resize(14, 200);
    }
    QCOMPARE(paint(ourBox), paint(plainBox));
    QCOMPARE(paint(ourBar), paint(plainBar));
}

// AppStyle::install() lays the widgets' texts out without OpenType shaping, as the charts' are
// (unshaped_font.hpp). That holds only for texts without combining marks, whose width shaping does not
// change: every text the window shows, in both languages, is checked for both.
void TestAppStyle::windowTextsUnshaped()
{
    ui::AppStyle::install();
    QVERIFY(QApplication::font().styleStrategy() & QFont::PreferNoShaping);
    for (const char* language : {"en", "cs"}) {
        ui::Language::apply(QString::fromLatin1(language));
        ui::MainWindow window;
        QVERIFY(window.openExample(QStringLiteral("4.2")));
        window.setAttribute(Qt::WA_DontShowOnScreen);
        window.resize(1400, 900);
        window.show();
        int texts = 0;
        const auto check = [&texts](const QWidget* widget, QString text) {
            text.remove(u'&'); // a mnemonic's marker is not drawn
            if (text.trimmed().isEmpty() || Qt::mightBeRichText(text))
                return;
            ++texts;
            const QFont font = widget->font();
            QVERIFY2(font.styleStrategy() & QFont::PreferNoShaping, qPrintable(text));
            for (const QChar c : text)
                QVERIFY2(!c.isMark(),
                         qPrintable(QStringLiteral("%1: U+%2").arg(text).arg(c.unicode(), 4, 16)));
            QFont shaped = font;
            shaped.setStyleStrategy(QFont::StyleStrategy(font.styleStrategy() & ~QFont::PreferNoShaping));
            for (const QString& line : text.split(u'\n')) {
                const double plain = QFontMetricsF(font).horizontalAdvance(line);
                const double full = QFontMetricsF(shaped).horizontalAdvance(line);
                QVERIFY2(std::abs(plain - full) <= 0.02 * full + 1.0,
                         qPrintable(QStringLiteral("%1: %2 against %3 px").arg(line).arg(plain).arg(full)));
            }
        };
        for (const QWidget* w : window.findChildren<QWidget*>()) {
            if (const auto* label = qobject_cast<const QLabel*>(w))
                check(w, label->text());
            else if (const auto* button = qobject_cast<const QAbstractButton*>(w))
                check(w, button->text());
            else if (const auto* box = qobject_cast<const QGroupBox*>(w))
                check(w, box->title());
            else if (const auto* edit = qobject_cast<const QLineEdit*>(w)) {
                check(w, edit->text());
                check(w, edit->placeholderText());
            } else if (const auto* tabs = qobject_cast<const QTabBar*>(w)) {
                for (int i = 0; i < tabs->count(); ++i)
                    check(w, tabs->tabText(i));
            } else if (const auto* combo = qobject_cast<const QComboBox*>(w)) {
                for (int i = 0; i < combo->count(); ++i)
                    check(w, combo->itemText(i));
            } else if (const auto* table = qobject_cast<const QTableWidget*>(w)) {
                for (int r = 0; r < table->rowCount(); ++r)
                    for (int c = 0; c < table->columnCount(); ++c)
                        if (const QTableWidgetItem* item = table->item(r, c))
                            check(w, item->text());
                for (int c = 0; c < table->columnCount(); ++c)
                    if (const QTableWidgetItem* item = table->horizontalHeaderItem(c))
                        check(table->horizontalHeader(), item->text());
            } else if (const auto* menu = qobject_cast<const QMenu*>(w)) {
                for (const QAction* action : menu->actions())
                    check(w, action->text());
            } else if (const auto* bar = qobject_cast<const QMenuBar*>(w)) {
                for (const QAction* action : bar->actions())
                    check(w, action->text());
            }
            if (QTest::currentTestFailed())
                return;
        }
        QVERIFY2(texts > 100, qPrintable(QString::number(texts)));
    }
}

QTEST_MAIN(TestAppStyle)
#include "tst_app_style.moc"
