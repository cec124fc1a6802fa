#pragma once
// The built-in quick reference: the chapter's equations by section, with the book's numbers.
#include <QCoreApplication>
#include <QString>

namespace ascent::ui {

class QuickReference {
    Q_DECLARE_TR_FUNCTIONS(QuickReference)
public:
    /// Rich text in the current language.
    static QString html();
};

} // namespace ascent::ui
