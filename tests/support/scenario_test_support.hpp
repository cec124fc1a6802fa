#pragma once
// The scenarios the chart tests draw: the book's examples by number, the example files by name.
#include <ascent/document/scenario_file.hpp>
#include <ascent/model/textbook.hpp>

#include <QString>
#include <QtGlobal>

namespace ascent::test {

/// A book's example ("4.1") or an example file ("sounding-rocket-drag"); a test of a missing one stops.
inline model::Scenario scenarioNamed(const QString& name)
{
    if (const auto example = model::textbookExample(name.toStdString()))
        return example->scenario;
    const ui::ScenarioReadResult read =
        ui::ScenarioFile::read(QStringLiteral(ASCENT_SOURCE_DIR "/examples/%1.ascent.json").arg(name));
    if (!read.scenario)
        qFatal("%s: %s", qPrintable(name), qPrintable(read.error));
    return *read.scenario;
}

} // namespace ascent::test
