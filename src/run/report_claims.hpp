// The measured claims of a run (analysis.json) or an ensemble (ensemble.json) as rows of
// a table: what the paper says, what granpipe measured with its uncertainty, and the
// verdict of the test the analysis made, each number and verdict with the JSON pointer
// of where it stands in the file (docs/report.md). The rows only restate the file: no
// number or verdict here is computed anew.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "run/analysis_json.hpp"
#include "run/ensemble_json.hpp"

namespace granpipe {

/// How a verdict reads against the paper's claim: the colour of its cell.
enum class VerdictTone {
    Supported,     ///< the analysis's test agrees with the paper
    NotSupported,  ///< it disagrees
    Inconclusive,  ///< the test could not decide (too short a range, not tested)
    Measured,      ///< a measured number without a test
    Unavailable,   ///< the section has no data (a short run), with the reason
};

/// A number as the report shows it: `value` and `uncertainty` rounded alike, both scaled
/// by 10^exponent (0: none). E.g. 1.7391e-3 ± 6.8e-6: "1.7391", "0.0068", -3.
struct NumberText {
    std::string value;
    std::optional<std::string> uncertainty;
    int exponent = 0;
};

/// `value` with `uncertainty` (a standard error): the uncertainty to two significant
/// digits when it begins with 1 or 2, else one, and the value to the same decimal place;
/// without one (or a zero or non-finite one), four significant digits, and an integral
/// value in full. Values from 0.01 to 1e5 keep exponent 0.
NumberText format_number(double value, std::optional<double> uncertainty = std::nullopt,
                         bool integral = false);

struct ClaimRow {
    std::string claim;      ///< the paper's claim ("1a", docs/reproduction.md), or "-"
    std::string statement;  ///< what the paper says, or what the row measures
    std::string quantity;   ///< the measured quantity, with its unit
    std::optional<double> value;
    std::optional<double> uncertainty;
    bool integral = false;  ///< a step or a count
    std::string value_key;  ///< JSON pointer of the value in the file
    std::string uncertainty_key;
    std::string verdict;      ///< in words
    std::string verdict_key;  ///< JSON pointer of what the verdict restates; empty: none
    VerdictTone tone = VerdictTone::Measured;
    std::string note;  ///< more of the file: a p-value, a range, the reason it is missing
};

/// The rows of analysis.json, in the order of the paper's claims.
std::vector<ClaimRow> run_claims(const AnalysisReport& report);

/// The rows of ensemble.json: each observable's mean over the seeds with its standard
/// error, the seeds with a dominant wavelength, and the pooled fits with their verdicts.
std::vector<ClaimRow> ensemble_claims(const EnsembleResult& ensemble);

/// "unavailable", "supported", ...: the CSS class of a tone.
const char* tone_class(VerdictTone tone);

}  // namespace granpipe
