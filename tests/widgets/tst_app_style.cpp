// The application style: Fusion's group box frames and scroll bars drawn opaque in the same places, and
// every other style's drawings left alone.
#include <ascent/document/language.hpp>
#include <ascent/widgets/app_style.hpp>
#include <ascent/widgets/main_window.hpp>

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
    void otherStylesUntouched_data();
    void otherStylesUntouched();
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

QTEST_MAIN(TestAppStyle)
#include "tst_app_style.moc"
