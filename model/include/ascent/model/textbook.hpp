#pragma once
// The book's worked examples 4.1–4.3 as data: the scenario, every value the book prints, and where it
// comes from. Tests and the app share this one table.
#include "ascent/model/scenario.hpp"
#include "ascent/model/solution.hpp"

#include <optional>
#include <string>
#include <vector>

namespace ascent::model {

/// Why a printed value is wrong, where it is.
enum class Erratum {
    None,
    WrongDigit,                 ///< Example 4.1 k): 80255 printed for 80225, one digit wrong
    MissingInitialVelocityTerm, ///< Example 4.2 l), m): h_2(t) lacks V_f1 (t − t_f1)
};

/// A value the book prints, with the computed one.
struct PrintedValue {
    std::string quantity; ///< key, e.g. "burnout_velocity"; ui/ words it
    std::string symbol;   ///< the book's symbol, e.g. "V_f"
    std::string equation; ///< the book's equation number, e.g. "4.100"
    std::string step;     ///< the step of the worked example, e.g. "c"
    std::string unit;     ///< SI unit symbol, "" for a pure number
    std::string printed;  ///< as printed, with '.' as decimal separator
    double computed = 0.0;
    bool agrees = false; ///< within one unit of the last printed digit
    Erratum erratum = Erratum::None;
};

/// A value the extracted chapter does not print (Example 4.3 breaks off at step 2 d), finished here.
struct CompletedValue {
    std::string quantity;
    std::string symbol;
    std::string equation;
    std::string unit;
    double computed = 0.0;
};

/// An equation a step of the book's example cites by the wrong number (the chapter gives two numbers twice:
/// (4.95) is μ_i of a stage and the derivation's dh, (4.96) V(t) and the derivation's h(t)).
struct MiscitedEquation {
    std::string step;     ///< "g"
    std::string quantity; ///< what the step computes, a key as PrintedValue's: "velocity_during_burn"
    std::string symbol;   ///< "V(t)"
    std::string cited;    ///< the number the book gives: "4.95"
    std::string equation; ///< the equation it means: "4.96"
};

struct TextbookCheck {
    std::vector<PrintedValue> printed;
    std::vector<CompletedValue> completed;
    std::vector<MiscitedEquation> miscited;
};

struct TextbookExample {
    std::string id; ///< "4.1", "4.2", "4.3"
    Scenario scenario;
};

/// The three examples, in the book's order.
const std::vector<TextbookExample>& textbookExamples();
std::optional<TextbookExample> textbookExample(const std::string& id);

/// Every printed value of the example against the solution of its scenario.
TextbookCheck checkTextbook(const std::string& id, const Solution& solution);

/// Whether `computed` matches the printed decimal string within one unit of its last digit.
bool agreesWithPrinted(const std::string& printed, double computed);

} // namespace ascent::model
