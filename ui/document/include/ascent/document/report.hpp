#pragma once
// The report of a solved scenario: JSON for scripts (SI units, '.' decimals, keys in docs/scenario-format.md)
// and text for a person (translated, the language's number format, units).
#include <ascent/model/scenario.hpp>
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>

#include <QCoreApplication>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>

namespace ascent::ui {

/// The JSON report's layout version ("report_version"): raised when a key changes meaning or goes.
inline constexpr int reportVersion = 1;

struct ReportInput {
    const model::Scenario& scenario;
    const model::Solution& solution;
    std::optional<std::string> exampleId; ///< "4.1" … when the scenario is one of the book's
    QStringList warnings;                 ///< from reading the file
};

class Report {
    Q_DECLARE_TR_FUNCTIONS(Report)
public:
    static QJsonObject json(const ReportInput& input);
    static QString text(const ReportInput& input);

    /// Words for a textbook quantity key ("burnout_velocity" → "burnout velocity").
    static QString quantityName(const std::string& key);
    /// One sentence on why the book's printed value is wrong.
    static QString erratumText(model::Erratum erratum);
    /// One sentence on an equation the book cites by the wrong number.
    static QString miscitedText(const model::MiscitedEquation& m);
    /// The example's title in the current language.
    static QString exampleTitle(const std::string& id);
    /// A scenario's own title as shown: an old file's short title of a textbook example ("Example 4.2") in
    /// the current language, any other as it is.
    static QString scenarioTitle(const std::string& title);
    /// The scenario's title as shown: its title in the current language where the file gives one
    /// (Scenario::titles), else scenarioTitle(title).
    static QString scenarioTitle(const model::Scenario& scenario);
    /// What makes the numerical trajectory the primary model ("drag", "gravity turn", ...), in the current
    /// language; the angle of attack with its value where that is given.
    static QStringList numericalReasons(const model::ModelFeatures& features,
                                        std::optional<double> angleOfAttackDeg = std::nullopt);
};

} // namespace ascent::ui
