#pragma once
// The language of the user interface: Ascent's own messages and Qt's dialogs, and the number format.
#include <QString>
#include <QStringList>

namespace ascent::ui {

class Language {
public:
    /// "cs" or "en"; anything else falls back to English.
    static void apply(const QString& code);
    static QString current();
    static QStringList available();
    /// The system's language if it is one of ours, otherwise English.
    static QString systemDefault();
    /// A headless run's language where none is asked for: the environment's (LC_ALL, else LC_MESSAGES, else
    /// LANG, as POSIX orders them) if it is one of ours, else English. Never the window's saved choice, so
    /// that a script gets the same output on any desktop.
    static QString environmentDefault();
};

} // namespace ascent::ui
