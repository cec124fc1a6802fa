#pragma once
// Every key of a stage in the scenario file, once: its member of model::StageInput, its unit, and the words
// a person reads for it (its name in messages, its header, tooltip and accessible name in the editor). The
// file's reader and writer, the messages and the editor all go through this table.
#include <ascent/model/scenario.hpp>

#include <QAnyStringView>
#include <QCoreApplication>
#include <QString>

#include <optional>
#include <span>

namespace ascent::ui {

struct StageField {
    Q_DECLARE_TR_FUNCTIONS(StageField)
public:
    enum class Group { Mass, Propulsion, Air, Lift };
    const char* key; ///< as in the file: "structural_ratio"
    std::optional<double> model::StageInput::*member;
    Group group;
    const char* unit; ///< SI, as shown: "kg", "m/s", "" for a pure number
    // Untranslated (QT_TRANSLATE_NOOP); the functions below give them in the current language.
    const char* nameText;           ///< "structural ratio ε", in messages
    const char* headerText;         ///< "ε", a column's header
    const char* toolTipText;        ///< the quantity, its unit, its rule and its equation
    const char* accessibleNameText; ///< "structural ratio ε", read out with the stage's number

    QString name() const { return tr(nameText); }
    QString header() const { return tr(headerText); }
    QString toolTip() const { return tr(toolTipText); }
    /// "Stage 2: structural ratio ε".
    QString accessibleName(int stageNumber) const;
};

/// All stage fields, in the file's order. drag_coefficient's member is the single number; the file may give
/// a Mach table instead (StageInput::dragTable), which the reader and writer handle beside the table.
std::span<const StageField> stageFields();

/// The field of that key, or null.
const StageField* stageField(QAnyStringView key);

} // namespace ascent::ui
