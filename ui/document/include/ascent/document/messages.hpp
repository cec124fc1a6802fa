#pragma once
// Words for the model's codes: every broken rule becomes one translated sentence naming the field.
#include <ascent/model/validation.hpp>

#include <QCoreApplication>
#include <QString>

namespace ascent::ui {

class Messages {
    Q_DECLARE_TR_FUNCTIONS(Messages)
public:
    /// "stages[0].structural_ratio: the structural ratio ε must lie strictly between 0 and 1 (got 1.2)".
    static QString describe(const model::Issue& issue);
    /// The quantity a field path names, in words ("structural ratio ε of stage 1").
    static QString fieldName(const QString& field);
    /// The rule alone, without the field.
    static QString rule(const model::Issue& issue);
};

} // namespace ascent::ui
