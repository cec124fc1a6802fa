// The Python module's native part, `ascent._ascent`: the scenario reader, solve(), the report, the flight's
// samples and the sweep, exchanged as JSON text and NumPy arrays. The package (ascent/__init__.py) turns
// them into dicts; its docstrings are the module's documentation.
#include <ascent/document/flight_data.hpp>
#include <ascent/document/messages.hpp>
#include <ascent/document/report.hpp>
#include <ascent/document/scenario_file.hpp>
#include <ascent/document/sweep.hpp>
#include <ascent/model/solution.hpp>
#include <ascent/model/textbook.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <QJsonDocument>
#include <QLocale>

#include <optional>
#include <string>

namespace py = pybind11;
using namespace ascent;

namespace {

struct Loaded {
    model::Scenario scenario;
    std::optional<std::string> exampleId;
    QStringList warnings;
    QString path; ///< the file's, for messages; empty for a text
};

/// The scenario in `source`: a file's path, or a scenario file's JSON text. Raises ValueError with the
/// line the command line prints (without its "ascent: ").
Loaded load(const std::string& source, bool isPath)
{
    const QString text = QString::fromStdString(source);
    ui::ScenarioReadResult r =
        isPath ? ui::ScenarioFile::read(text) : ui::ScenarioFile::parse(QByteArray::fromStdString(source));
    if (!r.scenario)
        throw py::value_error(r.error.toStdString());
    return {std::move(*r.scenario), std::nullopt, r.warnings, isPath ? text : QString()};
}

model::Solution solved(const Loaded& loaded)
{
    model::Solution s = model::solve(loaded.scenario);
    if (!s.ok()) {
        const QString message = ui::Messages::describe(s.errors.front());
        throw py::value_error(
            (loaded.path.isEmpty() ? message : QStringLiteral("%1: %2").arg(loaded.path, message))
                .toStdString());
    }
    return s;
}

/// The flight's samples by model ("numerical", "closed_form"): each column of FlightData a float array,
/// NaN where a value does not exist.
py::dict curves(const model::Solution& s)
{
    const ui::DataTable t = ui::FlightData::table(s);
    py::dict out;
    const ui::DataColumn& which = t.columns.front(); // "model"
    for (const char* model : {"numerical", "closed_form"}) {
        std::vector<qsizetype> rows;
        for (qsizetype r = 0; r < which.texts.size(); ++r)
            if (which.texts[r] == QLatin1String(model))
                rows.push_back(r);
        if (rows.empty())
            continue;
        py::dict columns;
        for (std::size_t k = 1; k < t.columns.size(); ++k) {
            py::array_t<double> a(py::ssize_t(rows.size()));
            auto view = a.mutable_unchecked<1>();
            for (std::size_t i = 0; i < rows.size(); ++i)
                view(py::ssize_t(i)) = t.columns[k].numbers[std::size_t(rows[i])];
            columns[py::str(t.columns[k].key.toStdString())] = a;
        }
        out[model] = columns;
    }
    return out;
}

/// (the JSON report, the curves)
py::tuple solve(const std::string& source, bool isPath)
{
    const Loaded loaded = load(source, isPath);
    const model::Solution s = solved(loaded);
    const QJsonObject report = ui::Report::json({loaded.scenario, s, loaded.exampleId, loaded.warnings});
    return py::make_tuple(QJsonDocument(report).toJson(QJsonDocument::Compact).toStdString(), curves(s));
}

std::vector<std::pair<std::string, std::string>> examples()
{
    std::vector<std::pair<std::string, std::string>> out;
    for (const model::TextbookExample& e : model::textbookExamples())
        out.emplace_back(e.id, ui::Report::exampleTitle(e.id).toStdString());
    return out;
}

std::string example(const std::string& id)
{
    const auto e = model::textbookExample(id);
    if (!e)
        throw py::value_error("unknown example '" + id + "'; the examples are 4.1, 4.2 and 4.3");
    return ui::ScenarioFile::serialize(e->scenario).toStdString();
}

std::string sweep(const std::string& source, bool isPath, const std::string& path,
                  const std::vector<double>& values)
{
    const Loaded loaded = load(source, isPath);
    QString error;
    if (!ui::Sweep::checkPath(loaded.scenario, QString::fromStdString(path), &error))
        throw py::value_error(error.toStdString());
    if (values.empty())
        throw py::value_error("a sweep needs at least one value");
    py::gil_scoped_release unlocked; // the variants are solved on Qt's threads
    const ui::SweepResult r = ui::Sweep::run(loaded.scenario, QString::fromStdString(path), values);
    return QJsonDocument(ui::Sweep::json(r)).toJson(QJsonDocument::Compact).toStdString();
}

} // namespace

PYBIND11_MODULE(_ascent, m)
{
    // The numbers of messages as the command line writes them in English ("thrust 1,200 N").
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedKingdom));
    m.doc() = "Ascent's model: the native part of the ascent package";
    m.def("solve", &solve, py::arg("source"), py::arg("is_path"));
    m.def("examples", &examples);
    m.def("example", &example, py::arg("id"));
    m.def("sweep", &sweep, py::arg("source"), py::arg("is_path"), py::arg("path"), py::arg("values"));
    m.attr("report_version") = ui::reportVersion;
    m.attr("__version__") = ASCENT_VERSION;
}
