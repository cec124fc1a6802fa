#pragma once
// Every sampled curve of a flight in one tidy table, a row per sample: what --export-data writes, the
// window's Export Flight Data and the Python module's curves.
#include <ascent/document/data_table.hpp>
#include <ascent/document/report.hpp>
#include <ascent/model/solution.hpp>

#include <QByteArray>
#include <QCoreApplication>

namespace ascent::ui {

/// The layout version of the export-data file ("export_data_version"): raised when a column changes meaning.
inline constexpr int flightDataVersion = 1;

class FlightData {
    Q_DECLARE_TR_FUNCTIONS(FlightData)
public:
    /// The rows of the numerical flight, then those of the closed form (vertical, no air, constant g),
    /// told apart by the `model` column; the columns are those of columnKeys(). A value the model does not
    /// have is NaN (an empty cell, null in JSON): the Mach number without air, the closed form's downrange
    /// where it has none.
    static DataTable table(const model::Solution& solution);
    /// The keys of the columns, in order: model, stage, time_s, mass_kg, velocity_m_s, …
    static QStringList columnKeys();
    /// The machine CSV of table() (CsvDialect::Machine).
    static QByteArray csv(const model::Solution& solution);
    /// {"export_data_version", "title", "columns", "samples": [{key: value, …}, …]}, null where a value
    /// does not exist.
    static QByteArray json(const ReportInput& input);
};

} // namespace ascent::ui
