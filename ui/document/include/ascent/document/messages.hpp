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
    /// For the window: the field by its name and symbol with stages counted from 1, the rule in plain words
    /// and what was entered, no file keys: "structural ratio ε of stage 1 must lie between 0 and 1; you
    /// entered 1.2". The command line keeps describe(), which names the file's path.
    static QString explain(const model::Issue& issue);
    /// For the window: a field that holds no number. Empty, it is required; else what was typed is named.
    static QString notANumber(const QString& field, const QString& typed);

private:
    static QString explainedRule(const model::Issue& issue);
};

} // namespace ascent::ui
