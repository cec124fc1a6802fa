#pragma once
// What the window tests share: a fresh main window as a person finds it, and typing as a person types.
#include <ascent/charts/velocity_altitude_chart.hpp>
#include <ascent/document/language.hpp>
#include <ascent/widgets/main_window.hpp>

#include <QAction>
#include <QLineEdit>
#include <QMenuBar>
#include <QSettings>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTest>

#include <memory>

namespace ascent::test {

/// Settings of a test of its own, never the user's.
inline void isolateSettings(const char* testName)
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("AscentTest"));
    QCoreApplication::setApplicationName(QString::fromLatin1(testName));
}

/// A shown 1400×900 window in English with Example 4.1 open, from cleared settings.
inline std::unique_ptr<ui::MainWindow> openWindowOnExample41()
{
    QSettings().clear();
    ui::Language::apply(QStringLiteral("en"));
    auto window = std::make_unique<ui::MainWindow>();
    window->resize(1400, 900);
    window->show();
    if (QTest::qWaitForWindowExposed(window.get()))
        window->action("example41")->trigger();
    return window;
}

/// Replaces the field's text key by key, as typing does.
inline void typeInto(QLineEdit* edit, const QString& text)
{
    edit->setFocus();
    edit->selectAll();
    QTest::keyClick(edit, Qt::Key_Backspace);
    QTest::keyClicks(edit, text);
}

inline ui::VelocityAltitudeChart* velocityChart(ui::MainWindow& w)
{
    return qobject_cast<ui::VelocityAltitudeChart*>(w.charts().at(0));
}

/// The window's chart of that kind, its tab brought into view; none where the window has none.
inline ui::SolutionChart* showChart(ui::MainWindow& w, ui::ChartKind kind)
{
    for (ui::SolutionChart* c : w.charts())
        if (c->kind() == kind) {
            w.tabs()->setCurrentWidget(c);
            return c;
        }
    return nullptr;
}

/// The menu bar's titles, joined by '|'.
inline QString menuTitles(ui::MainWindow& w)
{
    QStringList titles;
    for (QAction* a : w.menuBar()->actions())
        titles << a->text();
    return titles.join(u'|');
}

} // namespace ascent::test
