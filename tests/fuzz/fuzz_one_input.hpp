#pragma once
// One fuzz input through the whole non-visual path: parse the bytes as a scenario file, validate, solve,
// write the report. Whatever the bytes, this must not crash, hang or produce a non-finite number.
#include <ascent/document/messages.hpp>
#include <ascent/document/report.hpp>
#include <ascent/document/scenario_file.hpp>
#include <ascent/model/solution.hpp>

#include <QJsonDocument>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace ascent::fuzz {

inline bool finite(const std::optional<double>& x)
{
    return !x || std::isfinite(*x);
}

inline void checkSolution(const model::Solution& s)
{
    bool ok = std::isfinite(s.idealVelocity) && finite(s.burnoutVelocity) && finite(s.burnoutAltitude) &&
              finite(s.apogeeAltitude) && finite(s.apogeeTime);
    for (double x : s.curves.altitude)
        ok = ok && std::isfinite(x);
    for (double x : s.curves.velocity)
        ok = ok && std::isfinite(x);
    if (s.numerical) {
        const model::NumericalCurves& c = s.numerical->curves;
        for (const auto* v : {&c.velocity, &c.flightPathAngleDeg, &c.lift, &c.drag, &c.steeringLoss})
            ok = ok && std::all_of(v->begin(), v->end(), [](double x) { return std::isfinite(x); });
        ok = ok && std::isfinite(s.numerical->maxLift.value) && finite(s.numerical->burnoutLiftToDrag);
    }
    if (!ok)
        std::abort(); // a finding: a valid scenario gave a non-finite number
}

inline void runOneInput(const char* data, std::size_t size)
{
    const ui::ScenarioReadResult read = ui::ScenarioFile::parse(QByteArray(data, qsizetype(size)));
    if (!read.scenario)
        return;
    model::Scenario scenario = *read.scenario;
    scenario.samples = std::min(scenario.samples, 200); // keep each run short; sampling is not what is fuzzed
    const model::Solution solution = model::solve(scenario);
    if (!solution.ok()) {
        (void)ui::Messages::describe(solution.errors.front());
        return;
    }
    checkSolution(solution);
    const QByteArray json =
        QJsonDocument(ui::Report::json({scenario, solution, std::nullopt, read.warnings})).toJson();
    (void)ui::Report::text({scenario, solution, std::nullopt, read.warnings});
    // The file written back reads back as the same scenario.
    const ui::ScenarioReadResult again = ui::ScenarioFile::parse(ui::ScenarioFile::serialize(scenario));
    if (!again.scenario || !(*again.scenario == scenario))
        std::abort();
    (void)json;
}

} // namespace ascent::fuzz
