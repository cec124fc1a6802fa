#include "ascent/model/textbook.hpp"

#include "ascent/model/mass_budget.hpp"

#include <cmath>
#include <cstdlib>

namespace ascent::model {

namespace {

Scenario example41()
{
    Scenario s;
    // As examples/example-4.1.ascent.json has them: the same scenario whichever way it is opened.
    s.title = "Example 4.1: single-stage sounding rocket";
    s.titles = {{"cs", "Příklad 4.1: jednostupňová sondážní raketa"}};
    s.gravity = GravityModel::Constant;
    s.payloadMass = 100.0;
    s.launchMass = 4000.0;
    StageInput st;
    st.structuralRatio = 0.2;
    st.isp = 1200.0;
    st.massFlow = 40.0;
    s.stages = {st};
    return s;
}

Scenario example42()
{
    Scenario s;
    // As examples/example-4.2.ascent.json has them: the same scenario whichever way it is opened.
    s.title = "Example 4.2: two-stage sounding rocket";
    s.titles = {{"cs", "Příklad 4.2: dvoustupňová sondážní raketa"}};
    s.gravity = GravityModel::Constant;
    s.payloadMass = 200.0;
    StageInput first;
    first.emptyMass = 7840.0 - 6272.0;
    first.propellantMass = 6272.0;
    first.thrust = 600'000.0;
    first.massFlow = 200.0;
    StageInput second;
    second.emptyMass = 1960.0 - 1568.0;
    second.propellantMass = 1568.0;
    second.thrust = 138'000.0;
    second.massFlow = 60.0;
    s.stages = {first, second};
    return s;
}

Scenario example43()
{
    // The book's two-stage split (step 2 a): m2 = 3300 kg of the 9800 kg, ε = 0.2 and Isp = 3000 m/s in both.
    Scenario s;
    // As examples/example-4.3.ascent.json has them: the same scenario whichever way it is opened.
    s.title = "Example 4.3: one stage versus two stages";
    s.titles = {{"cs", "Příklad 4.3: jeden stupeň proti dvěma stupňům"}};
    s.gravity = GravityModel::None;
    s.payloadMass = 200.0;
    StageInput first;
    first.stageMass = 6500.0;
    first.structuralRatio = 0.2;
    first.isp = 3000.0;
    StageInput second = first;
    second.stageMass = 3300.0;
    s.stages = {first, second};
    return s;
}

PrintedValue printed(std::string quantity, std::string symbol, std::string equation, std::string step,
                     std::string unit, std::string text, double computed, Erratum erratum = Erratum::None)
{
    PrintedValue p{std::move(quantity),
                   std::move(symbol),
                   std::move(equation),
                   std::move(step),
                   std::move(unit),
                   std::move(text),
                   computed,
                   false,
                   erratum};
    p.agrees = agreesWithPrinted(p.printed, p.computed);
    return p;
}

} // namespace

const std::vector<TextbookExample>& textbookExamples()
{
    static const std::vector<TextbookExample> examples{
        {"4.1", example41()}, {"4.2", example42()}, {"4.3", example43()}};
    return examples;
}

std::optional<TextbookExample> textbookExample(const std::string& id)
{
    for (const TextbookExample& e : textbookExamples())
        if (e.id == id)
            return e;
    return std::nullopt;
}

bool agreesWithPrinted(const std::string& text, double computed)
{
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || !std::isfinite(computed))
        return false;
    const auto dot = text.find('.');
    const int decimals = dot == std::string::npos ? 0 : int(text.size() - dot - 1);
    const double unit = std::pow(10.0, -decimals);
    return std::abs(computed - value) <= unit * (1.0 + 1e-9);
}

TextbookCheck checkTextbook(const std::string& id, const Solution& s)
{
    TextbookCheck c;
    if (!s.ok() || s.stages.empty())
        return c;
    const auto& st = s.stages;
    auto& out = c.printed;
    if (id == "4.1" && st.size() == 1 && s.timed) {
        const StageResult& r = st[0];
        out.push_back(
            printed("propellant_mass", "m_P", "4.73, 4.82", "a", "kg", "3120", r.budget.propellantMass));
        out.push_back(printed("burn_time", "t_f", "4.99", "b", "s", "78", *r.burnTime));
        out.push_back(
            printed("burnout_velocity", "V_f", "4.100", "c", "m/s", "1052.035", *s.burnoutVelocity));
        out.push_back(printed("burnout_mass", "m_f", "4.73", "d", "kg", "880", r.ratios.burnoutMass));
        out.push_back(printed("mass_ratio", "μ", "4.76", "e", "", "4.54546", r.ratios.massRatio));
        out.push_back(printed("burnout_altitude", "h_f", "4.104", "f", "m", "23795.2", *s.burnoutAltitude));
        out.push_back(printed("apogee_altitude", "h_max", "4.109", "k", "m", "80225",
                              s.apogeeAltitudeClosedForm.value_or(0.0)));
        out.push_back(printed("apogee_altitude_energy", "h_max", "4.110", "k", "m", "80255",
                              s.apogeeAltitude.value_or(0.0), Erratum::WrongDigit));
        c.completed.push_back({"apogee_time", "t_max", "4.108", "s", s.apogeeTime.value_or(0.0)});
        // Step g) computes V(t) "by (4.95)", which is μ_i of a stage; V(t) is (4.96).
        c.miscited.push_back({"g", "velocity_during_burn", "V(t)", "4.95", "4.96"});
    } else if (id == "4.2" && st.size() == 2 && s.timed) {
        out.push_back(printed("stage_isp", "I_sp1", "4.65", "a", "m/s", "3000", st[0].isp));
        out.push_back(printed("stage_isp", "I_sp2", "4.65", "a", "m/s", "2300", st[1].isp));
        out.push_back(printed("stage_burn_time", "t_f1", "4.99", "b", "s", "31.3600", *st[0].burnTime));
        out.push_back(printed("stage_burn_time", "t_f2", "4.99", "b", "s", "26.1333", *st[1].burnTime));
        out.push_back(printed("burn_time", "t_f", "4.99", "b", "s", "57.4933", *s.burnoutTime));
        out.push_back(
            printed("stage_payload_mass", "m_PL1", "4.88", "c", "kg", "2160", st[0].budget.payloadMass));
        out.push_back(
            printed("stage_payload_mass", "m_PL2", "4.88", "c", "kg", "200", st[1].budget.payloadMass));
        out.push_back(
            printed("stage_launch_mass", "m_01", "4.88", "d", "kg", "10000", st[0].ratios.launchMass));
        out.push_back(
            printed("stage_launch_mass", "m_02", "4.88", "d", "kg", "2160", st[1].ratios.launchMass));
        out.push_back(
            printed("stage_burnout_velocity", "V_f1", "4.96", "f", "m/s", "2653", *st[0].burnoutVelocity));
        out.push_back(
            printed("stage_burnout_velocity", "V_f2", "4.96", "h", "m/s", "5374", *st[1].burnoutVelocity));
        out.push_back(
            printed("stage_burnout_altitude", "h_f1", "4.103", "k", "m", "34081", *st[0].burnoutAltitude));
        out.push_back(printed("stage_burnout_altitude", "h_f2", "4.103", "m", "m", "61465",
                              *st[1].burnoutAltitude, Erratum::MissingInitialVelocityTerm));
        c.completed.push_back({"apogee_altitude", "h_max", "4.110", "m", s.apogeeAltitude.value_or(0.0)});
        c.completed.push_back({"apogee_time", "t_max", "4.105", "s", s.apogeeTime.value_or(0.0)});
    } else if (id == "4.3" && st.size() == 2 && s.singleStageIdealVelocity) {
        const double emptyMass = st[0].budget.emptyMass + st[1].budget.emptyMass;
        const double propellantMass = st[0].budget.propellantMass + st[1].budget.propellantMass;
        const MassRatios one = ratiosOf({emptyMass, propellantMass, s.vehicle.payloadMass});
        out.push_back(printed("single_stage_ideal_velocity", "V_f,1", "4.87", "1 c", "m/s", "4597",
                              *s.singleStageIdealVelocity));
        out.push_back(printed("launch_mass", "m_0", "4.75", "1 d", "kg", "10000", one.launchMass));
        out.push_back(printed("empty_mass", "m_E", "4.82", "1 e", "kg", "1960", emptyMass));
        out.push_back(printed("empty_fraction", "m̂_E", "4.75", "1 e", "", "0.196", one.emptyFraction));
        out.push_back(printed("propellant_mass", "m_P", "4.73", "1 f", "kg", "7840", propellantMass));
        out.push_back(
            printed("propellant_fraction", "m̂_P", "4.75", "1 f", "", "0.784", one.propellantFraction));
        out.push_back(printed("existence_sum", "m̂_E + m̂_P + m̂_PL", "4.74", "1 g", "", "1",
                              one.emptyFraction + one.propellantFraction + one.payloadFraction));
        // Part 2 up to where the extracted chapter breaks off (step 2 d): the split the book chooses.
        out.push_back(printed("stages_mass", "m_1 + m_2", "4.73", "2 a", "kg", "9800",
                              st[0].ratios.stageMass + st[1].ratios.stageMass));
        out.push_back(printed("stage_mass", "m_2", "", "2 a", "kg", "3300", st[1].ratios.stageMass));
        out.push_back(printed("stage_mass", "m_1", "", "2 a", "kg", "6500", st[0].ratios.stageMass));
        out.push_back(
            printed("stage_launch_mass", "m_01", "4.88", "2 b", "kg", "10000", st[0].ratios.launchMass));
        out.push_back(
            printed("stage_launch_mass", "m_02", "4.88", "2 b", "kg", "3500", st[1].ratios.launchMass));
        out.push_back(
            printed("stage_payload_mass", "m_PL1", "4.88", "2 c", "kg", "3500", st[0].budget.payloadMass));
        out.push_back(
            printed("stage_payload_mass", "m_PL2", "4.88", "2 c", "kg", "200", st[1].budget.payloadMass));
        auto& done = c.completed;
        done.push_back({"payload_ratio", "λ", "4.81", "", one.payloadRatio});
        for (std::size_t i = 0; i < 2; ++i) {
            // The book numbers the lower stages' μ_i, λ_i and the top stage's μ_n, λ_n apart.
            const bool top = i == 1;
            const std::string k = std::to_string(i + 1);
            done.push_back(
                {"stage_empty_mass", "m_E" + k, top ? "4.94" : "4.93", "kg", st[i].budget.emptyMass});
            done.push_back({"stage_propellant_mass", "m_P" + k, "4.73", "kg", st[i].budget.propellantMass});
            done.push_back({"stage_mass_ratio", "μ_" + k, top ? "4.90" : "4.89", "", st[i].ratios.massRatio});
            done.push_back(
                {"stage_payload_ratio", "λ_" + k, top ? "4.92" : "4.91", "", st[i].ratios.payloadRatio});
        }
        done.push_back({"ideal_velocity", "V_f", "4.13", "m/s", s.idealVelocity});
        done.push_back(
            {"staging_gain", "V_f / V_f,1", "", "", s.idealVelocity / *s.singleStageIdealVelocity});
        if (s.optimalStaging) {
            done.push_back({"optimal_stage_mass", "m_2,opt", "", "kg", s.optimalStaging->stageMasses[1]});
            done.push_back(
                {"optimal_ideal_velocity", "V_f,opt", "4.13", "m/s", s.optimalStaging->idealVelocity});
        }
    }
    return c;
}

} // namespace ascent::model
