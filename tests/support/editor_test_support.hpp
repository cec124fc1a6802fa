#pragma once
// What the scenario-editor tests share: reading the table of derived numbers as a person reads it.
#include <ascent/widgets/scenario_editor.hpp>

#include <QString>
#include <QTableWidget>

namespace ascent::test {

/// The derived table's cell in the row whose header (read across its lines) contains `header`.
inline QString derived(const ui::ScenarioEditor& editor, const QString& header, int column)
{
    const QTableWidget* t = editor.derivedTable();
    for (int row = 0; row < t->rowCount(); ++row)
        if (t->verticalHeaderItem(row) && t->verticalHeaderItem(row)->text().simplified().contains(header))
            return t->item(row, column) ? t->item(row, column)->text() : QString();
    return QStringLiteral("<no row %1>").arg(header);
}

} // namespace ascent::test
