#include "run/sweep_collect.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "analysis/ensemble.hpp"
#include "analysis/plug_tracking.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "run/analysis_inputs.hpp"
#include "run/result_file.hpp"
#include "run/run_files.hpp"
#include "run/summary_json.hpp"

namespace granpipe {

namespace fs = std::filesystem;
namespace ga = granpipe::analysis;

namespace {

std::optional<double> finite(double v) {
    return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

/// The area fraction's mean and its relative fluctuation along the pipe (std over the
/// bins / mean, averaged over the samples), and the centre of mass's velocity.
void density_measures(const DensitySeries& f, SweepMeasures& m) {
    if (f.n_samples() == 0 || f.n_bins() == 0) return;
    double phi_sum = 0.0, cv_sum = 0.0;
    std::size_t cv_samples = 0;
    for (const std::vector<double>& row : f.phi) {
        double s = 0.0, s2 = 0.0;
        for (const double phi : row) s += phi;
        const double mean = s / static_cast<double>(row.size());
        for (const double phi : row) s2 += (phi - mean) * (phi - mean);
        phi_sum += mean;
        if (mean > 0) {
            cv_sum += std::sqrt(s2 / static_cast<double>(row.size())) / mean;
            ++cv_samples;
        }
    }
    m.mean_area_fraction = phi_sum / static_cast<double>(f.n_samples());
    if (cv_samples > 0) m.density_fluctuation = cv_sum / static_cast<double>(cv_samples);
    if (f.n_samples() >= 2)
        m.mean_speed_m_s = finite(ga::com_velocity(f.time_s, f.x_com_m, f.pipe_length_m()));
}

/// The numbers of the analysis the table reports, and the classifier's inputs.
void analysis_measures(const AnalysisReport& a, SweepMeasures& m, ga::RegimeInputs& in) {
    if (const TransitionSection* t = a.transition.get()) {
        if (t->departed) m.departure_step = static_cast<double>(t->departure_step);
        if (t->first_contact_step >= 0)
            m.first_contact_step = static_cast<double>(t->first_contact_step);
        if (t->has_plateau) m.plateau_e_kin_J = finite(t->plateau_e_kin.mean);
    }
    in.plugs_per_sample = 0.0;
    in.plug_turnover = 0.0;
    if (const PlugsSection* p = a.plugs.get()) {
        m.plugs_per_sample = p->count_per_sample.mean;
        m.plug_length_m = p->length_m.mean;
        m.plug_velocity_m_s = finite(p->velocity.plug_m_s);
        m.plug_turnover = static_cast<double>(p->events.nucleations + p->events.dissolutions);
        in.plugs_per_sample = m.plugs_per_sample.value_or(0.0);
        in.plug_turnover = *m.plug_turnover;
    }
    if (const TimeSpectrumSection* t = a.time_spectrum.get())
        if (const ga::SpectralSlope* s = t->slope.get()) m.time_spectrum_alpha = finite(s->alpha);
    in.final_resting_fraction = 0.0;
    in.jammed_from_step = -1;
    if (const FlowSection* f = a.flow.get()) {
        if (!f->resting_fraction.empty()) in.final_resting_fraction = f->resting_fraction.back();
        in.jammed_from_step = f->jammed ? f->jammed_from_step : -1;
        m.final_resting_fraction = in.final_resting_fraction;
    }
}

std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + '"';
}

std::string csv_number(const std::optional<double>& v) {
    return v ? fmt::format("{}", *v) : std::string();
}

}  // namespace

const std::vector<std::pair<const char*, std::optional<double> SweepMeasures::*>>&
sweep_measure_columns() {
    using M = SweepMeasures;
    static const std::vector<std::pair<const char*, std::optional<double> M::*>> columns{
        {"departure_step", &M::departure_step},
        {"first_contact_step", &M::first_contact_step},
        {"mean_area_fraction", &M::mean_area_fraction},
        {"density_fluctuation", &M::density_fluctuation},
        {"mean_speed_m_s", &M::mean_speed_m_s},
        {"mass_flux_kg_s", &M::mass_flux_kg_s},
        {"plugs_per_sample", &M::plugs_per_sample},
        {"plug_length_m", &M::plug_length_m},
        {"plug_velocity_m_s", &M::plug_velocity_m_s},
        {"plug_turnover", &M::plug_turnover},
        {"time_spectrum_alpha", &M::time_spectrum_alpha},
        {"plateau_e_kin_J", &M::plateau_e_kin_J},
        {"final_resting_fraction", &M::final_resting_fraction},
        {"free_fall_shortfall", &M::free_fall_shortfall},
    };
    return columns;
}

SweepRow collect_member(const SweepPlan& plan, std::size_t member,
                        const ga::RegimeThresholds& thresholds) {
    const SweepMember& sm = plan.members.at(member);
    const fs::path dir = plan.directory / sm.name;
    SweepRow row;
    row.member = sm.name;
    row.point = sm.point;
    row.seed = sm.seed;
    row.values = plan.point_values.at(sm.point);
    const RunSummary summary = read_run_summary(dir);
    row.status = summary.status;
    row.steps = summary.steps;
    if (summary.status == "blew_up") {
        row.regime = "blew_up";
        return row;
    }
    const AnalysisReport a = read_analysis_report(dir / run_files::kAnalysis);
    const RunData run = open_run(dir);
    ga::RegimeInputs in;
    in.run_steps = summary.steps;
    analysis_measures(a, row.measures, in);

    const EnergySeries e = read_energies(run);
    if (!e.step.empty() && e.time_s.back() > 0) {
        const double g = run.config.integration.gravity_m_s2;
        const double t = e.time_s.back();
        const double free_fall = 0.5 * run.total_grain_mass_kg * (g * t) * (g * t);
        in.free_fall_shortfall = 1.0 - e.e_kin.back() / free_fall;
        row.measures.free_fall_shortfall = in.free_fall_shortfall;
    }
    const DensitySeries d = read_density(run);
    density_measures(density_series_between(d, a.regime.start_step, a.regime.end_step),
                     row.measures);
    if (row.measures.mean_speed_m_s && d.pipe_length_m() > 0)
        row.measures.mass_flux_kg_s =
            run.total_grain_mass_kg * *row.measures.mean_speed_m_s / d.pipe_length_m();

    const ga::RegimeVerdict v = ga::classify_regime(in, thresholds);
    row.regime = ga::regime_name(v.regime);
    row.margin = v.margin;
    row.deciding = v.deciding;
    return row;
}

std::string sweep_csv(const SweepPlan& plan, const std::vector<SweepRow>& rows) {
    std::string text = "member,point,seed";
    for (const std::string& k : plan.keys) text += ',' + csv_field(k);
    text += ",status,regime,margin,deciding,steps";
    for (const auto& [name, field] : sweep_measure_columns()) text += fmt::format(",{}", name);
    text += '\n';
    for (const SweepRow& r : rows) {
        text += fmt::format("{},{},{}", csv_field(r.member), r.point, r.seed);
        for (const std::string& v : r.values) text += ',' + csv_field(v);
        text += fmt::format(",{},{},{},{},{}", r.status, r.regime, csv_number(r.margin), r.deciding,
                            r.steps);
        for (const auto& [name, field] : sweep_measure_columns())
            text += ',' + csv_number(r.measures.*field);
        text += '\n';
    }
    return text;
}

nlohmann::json sweep_json(const SweepPlan& plan, const std::vector<SweepRow>& rows) {
    nlohmann::json points = nlohmann::json::array();
    for (std::size_t p = 0; p < plan.point_values.size(); ++p) {
        nlohmann::json point;
        point["point"] = p;
        nlohmann::json values = nlohmann::json::object();
        for (std::size_t k = 0; k < plan.keys.size(); ++k)
            values[plan.keys[k]] = plan.point_values[p][k];
        point["values"] = values;
        std::vector<const SweepRow*> mine;
        for (const SweepRow& r : rows)
            if (r.point == p) mine.push_back(&r);
        point["members"] = mine.size();
        nlohmann::json regimes = nlohmann::json::object();
        std::optional<double> smallest_margin;
        for (const SweepRow* r : mine) {
            regimes[r->regime] = regimes.value(r->regime, 0) + 1;
            if (r->margin && (!smallest_margin || *r->margin < *smallest_margin))
                smallest_margin = r->margin;
        }
        point["regimes"] = regimes;
        point["smallest_margin"] = smallest_margin ? nlohmann::json(*smallest_margin) : nullptr;
        nlohmann::json measures = nlohmann::json::object();
        for (const auto& [name, field] : sweep_measure_columns()) {
            std::vector<double> x;
            for (const SweepRow* r : mine)
                if (const auto& v = r->measures.*field) x.push_back(*v);
            nlohmann::json s;
            s["n"] = x.size();
            s["mean"] = nullptr;
            s["standard_error"] = nullptr;
            if (x.size() == 1) s["mean"] = x[0];
            if (x.size() >= 2) {
                const ga::EnsembleSummary e = ga::ensemble_summary(x);
                s["mean"] = e.mean;
                s["standard_error"] = e.standard_error;
            }
            measures[name] = s;
        }
        point["measures"] = measures;
        points.push_back(point);
    }
    nlohmann::json j;
    j["granpipe_version"] = GRANPIPE_VERSION;
    j["keys"] = plan.keys;
    j["members"] = plan.members.size();
    j["points"] = points;
    j["standard_error"] = "std / sqrt(n) over the seeds of a point (independent runs)";
    return j;
}

std::vector<SweepRow> collect_sweep(const SweepPlan& plan) {
    std::vector<SweepRow> rows;
    for (std::size_t i = 0; i < plan.members.size(); ++i) {
        const fs::path dir = plan.directory / plan.members[i].name;
        if (!sweep_member_complete(dir))
            throw InputError(fmt::format("sweep member {} is not complete", dir.string()));
        rows.push_back(collect_member(plan, i));
    }
    write_file_atomically(plan.directory / kSweepCsvFile, sweep_csv(plan, rows));
    write_result_file(plan.directory / kSweepJsonFile, sweep_json(plan, rows), 2);
    return rows;
}

}  // namespace granpipe
