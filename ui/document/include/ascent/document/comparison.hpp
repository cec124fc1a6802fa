#pragma once
// The key results of several runs side by side, with each run's difference to the first: the window's
// Compare tab, its CSV and its copy.
#include <ascent/document/data_table.hpp>
#include <ascent/model/solution.hpp>

#include <QCoreApplication>
#include <QString>

#include <optional>
#include <vector>

namespace ascent::ui {

/// One run compared: its name and its solution (an invalid one shows its first problem).
struct ComparedRun {
    QString name;
    const model::Solution* solution = nullptr;
};

/// One row of the comparison: a key result, the same for every run.
struct ComparisonQuantity {
    const char* key;  ///< fixed, English, with its unit: the CSV's first column ("burnout_velocity_m_s")
    QString label;    ///< translated, with the book's symbol and equation
    QString unit;     ///< "m/s"
    int decimals = 1; ///< as the table shows it
    std::optional<double> (*value)(const model::Solution&);
};

class Comparison {
    Q_DECLARE_TR_FUNCTIONS(Comparison)
public:
    /// The quantities compared, in the current language: the ideal velocity, the burnout velocity,
    /// altitude and time, the apogee and its time, the losses, q_max, the optimum split.
    static std::vector<ComparisonQuantity> quantities();
    /// Which model a run's headline numbers come from, in words ("closed form", "numerical flight").
    static QString model(const model::Solution& solution);
    /// A row per run, the first being the one the others are compared with: its name, its model, then each
    /// quantity's value and its difference to the first run's, and the error of a run that has one (its
    /// numbers empty).
    static DataTable table(const std::vector<ComparedRun>& runs);
};

} // namespace ascent::ui
