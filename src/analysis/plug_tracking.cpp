// Plug tracking between samples; see plug_tracking.hpp.
#include "analysis/plug_tracking.hpp"

#include <cmath>
#include <limits>

#include "analysis/json_record.hpp"
#include "analysis/stats.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A plug of the previous sample, as seen by the tracker.
struct Live {
    std::size_t track = kNone;
    double velocity = kNaN;  ///< last measured velocity, m/s (NaN if none)
};

}  // namespace

double com_velocity(std::span<const double> time_s, std::span<const double> x_com_m,
                    double pipe_length_m) {
    if (time_s.size() != x_com_m.size() || time_s.size() < 2) return kNaN;
    const auto x = unwrap_periodic(x_com_m, pipe_length_m);
    const double dt = time_s.back() - time_s.front();
    return dt > 0.0 ? (x.back() - x.front()) / dt : kNaN;
}

PlugTracking track_plugs(std::span<const PlugSample> samples, double pipe_length_m,
                         std::span<const double> x_com_m, const TrackingParams& params) {
    if (!(pipe_length_m > 0.0)) throw InputError("track_plugs: pipe length must be > 0");
    const double L = pipe_length_m;
    PlugTracking out;
    if (samples.empty()) return out;
    const bool have_com = x_com_m.size() == samples.size();
    std::vector<double> xcu;
    if (have_com) xcu = unwrap_periodic(x_com_m, L);

    auto new_track = [&](double t, double pos, const char* born) {
        PlugTrack tr;
        tr.id = out.tracks.size();
        tr.time_s.push_back(t);
        tr.position_m.push_back(pos);
        tr.born_by = born;
        out.tracks.push_back(std::move(tr));
        return out.tracks.size() - 1;
    };

    std::vector<Live> live;
    for (const Plug& p : samples.front().plugs)
        live.push_back({new_track(samples.front().time_s, p.centre_m, "start"), kNaN});

    std::vector<double> link_velocity;
    for (std::size_t k = 1; k < samples.size(); ++k) {
        const auto& olds = samples[k - 1].plugs;
        const auto& news = samples[k].plugs;
        const double t = samples[k].time_s;
        const double dt = t - samples[k - 1].time_s;
        if (!(dt > 0.0)) throw InputError("track_plugs: sample times must increase");
        double v_default = params.default_velocity_m_s;
        if (!std::isfinite(v_default)) v_default = have_com ? (xcu[k] - xcu[k - 1]) / dt : 0.0;

        const std::size_t no = olds.size(), nn = news.size();
        std::vector<double> shift(no);  // predicted displacement of old plug i, m
        for (std::size_t i = 0; i < no; ++i)
            shift[i] = (std::isfinite(live[i].velocity) ? live[i].velocity : v_default) * dt;
        auto residual = [&](std::size_t i, std::size_t j) {
            return minimal_image(news[j].centre_m - (olds[i].centre_m + shift[i]), L);
        };
        auto candidate = [&](std::size_t i, std::size_t j) {
            return std::fabs(residual(i, j)) <=
                   0.5 * (olds[i].length_m + news[j].length_m) + params.match_slack_m;
        };
        std::vector<std::size_t> fwd(no, kNone), bwd(nn, kNone);
        for (std::size_t i = 0; i < no; ++i)
            for (std::size_t j = 0; j < nn; ++j)
                if (candidate(i, j)) {
                    if (fwd[i] == kNone ||
                        std::fabs(residual(i, j)) < std::fabs(residual(i, fwd[i])))
                        fwd[i] = j;
                    if (bwd[j] == kNone ||
                        std::fabs(residual(i, j)) < std::fabs(residual(bwd[j], j)))
                        bwd[j] = i;
                }
        // Origin of each new plug: its heaviest forward parent, else its backward pointer.
        std::vector<std::vector<std::size_t>> parents(nn), offspring(no);
        for (std::size_t i = 0; i < no; ++i)
            if (fwd[i] != kNone) parents[fwd[i]].push_back(i);
        std::vector<std::size_t> origin(nn, kNone);
        for (std::size_t j = 0; j < nn; ++j) {
            if (!parents[j].empty()) {
                std::size_t h = parents[j].front();
                for (std::size_t i : parents[j])
                    if (olds[i].line_density_m > olds[h].line_density_m) h = i;
                origin[j] = h;
                if (parents[j].size() >= 2) {
                    out.events.push_back(
                        {"merge", samples[k].step, t, news[j].centre_m, parents[j].size()});
                    out.n_merges += parents[j].size() - 1;
                }
            } else {
                origin[j] = bwd[j];
            }
            if (origin[j] != kNone) offspring[origin[j]].push_back(j);
        }

        std::vector<Live> next(nn);
        for (std::size_t i = 0; i < no; ++i) {
            PlugTrack& tr = out.tracks[live[i].track];
            if (offspring[i].empty()) {
                tr.ended_by = fwd[i] != kNone ? "merge" : "dissolution";
                if (fwd[i] == kNone) ++out.n_dissolutions;
                continue;
            }
            std::size_t cont = offspring[i].front();
            for (std::size_t j : offspring[i])
                if (std::fabs(residual(i, j)) < std::fabs(residual(i, cont))) cont = j;
            const bool one_to_one = offspring[i].size() == 1 && parents[cont].size() <= 1;
            const double disp = shift[i] + residual(i, cont);
            tr.time_s.push_back(t);
            tr.position_m.push_back(tr.position_m.back() + disp);
            next[cont].track = live[i].track;
            if (one_to_one) {
                next[cont].velocity = disp / dt;
                link_velocity.push_back(disp / dt);
            } else {
                next[cont].velocity = live[i].velocity;  // a merged/split centre jumps
            }
            if (offspring[i].size() >= 2) {
                out.events.push_back(
                    {"split", samples[k].step, t, olds[i].centre_m, offspring[i].size()});
                out.n_splits += offspring[i].size() - 1;
                const double prev = tr.position_m[tr.position_m.size() - 2];
                const double v_parent = live[i].velocity;
                for (std::size_t j : offspring[i])  // new_track may reallocate: no `tr` below
                    if (j != cont)
                        next[j] = {new_track(t, prev + shift[i] + residual(i, j), "split"),
                                   v_parent};
            }
        }
        for (std::size_t j = 0; j < nn; ++j)
            if (next[j].track == kNone) {
                next[j] = {new_track(t, news[j].centre_m, "nucleation"), kNaN};
                ++out.n_nucleations;
            }
        live = std::move(next);
    }
    for (const Live& l : live) {
        out.tracks[l.track].ended_by = "end";
    }
    for (PlugTrack& tr : out.tracks) {
        tr.lifetime_s = tr.time_s.back() - tr.time_s.front();
        tr.mean_velocity_m_s = tr.lifetime_s > 0.0
                                   ? (tr.position_m.back() - tr.position_m.front()) / tr.lifetime_s
                                   : kNaN;
        tr.censored = tr.born_by == "start" || tr.ended_by == "end";
    }
    out.n_links = link_velocity.size();
    if (!link_velocity.empty()) {
        out.plug_velocity_m_s = mean(link_velocity);
        out.plug_velocity_error_m_s =
            link_velocity.size() >= 2
                ? stddev(link_velocity) / std::sqrt(static_cast<double>(link_velocity.size()))
                : kNaN;
    }
    if (have_com) {
        std::vector<double> ts;
        for (const auto& s : samples) ts.push_back(s.time_s);
        out.com_velocity_m_s = com_velocity(ts, x_com_m, L);
        out.relative_velocity_m_s = out.plug_velocity_m_s - out.com_velocity_m_s;
    }
    return out;
}

PlugTracking track_plugs(const DensitySeries& field, const PlugParams& plug_params,
                         const TrackingParams& params) {
    std::vector<PlugSample> samples(field.n_samples());
    for (std::size_t k = 0; k < samples.size(); ++k) {
        samples[k].step = k < field.step.size() ? field.step[k] : static_cast<std::int64_t>(k);
        samples[k].time_s = field.time_s.at(k);
        samples[k].plugs = find_plugs(field.phi[k], field.bin_width_m, plug_params);
    }
    return track_plugs(samples, field.pipe_length_m(), field.x_com_m, params);
}

PlugTrackSummary summarise(const PlugTrack& t) {
    return {t.id,         t.time_s.front(),    t.time_s.back(), t.time_s.size(),
            t.lifetime_s, t.mean_velocity_m_s, t.censored,      t.born_by,
            t.ended_by};
}

PlugTrackingSummary summarise(const PlugTracking& t) {
    PlugTrackingSummary s;
    static_cast<PlugTrackingTotals&>(s) = t;
    s.n_tracks = t.tracks.size();
    for (const PlugTrack& track : t.tracks) s.tracks.push_back(summarise(track));
    s.events = t.events;
    return s;
}

GRANPIPE_JSON_FIELDS(PlugEvent, type, step, time_s, position_m, multiplicity)
GRANPIPE_JSON_FIELDS(PlugTrackingTotals, n_merges, n_splits, n_nucleations, n_dissolutions,
                     plug_velocity_m_s, plug_velocity_error_m_s, n_links, com_velocity_m_s,
                     relative_velocity_m_s)
GRANPIPE_JSON_FIELDS(PlugTrackSummary, id, first_time_s, last_time_s, n_samples, lifetime_s,
                     mean_velocity_m_s, censored, born_by, ended_by)
GRANPIPE_JSON_FIELDS_EXTENDING(PlugTrackingSummary, PlugTrackingTotals, n_tracks, tracks, events)

}  // namespace granpipe::analysis
