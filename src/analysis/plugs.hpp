// Plugs (dense, clogged regions) in one periodic density profile, and the distances
// between neighbouring plugs (the quantity Poschel 1994 calls power-law distributed).
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <vector>

namespace granpipe::analysis {

struct PlugParams {
    /// A bin is dense if phi >= threshold. Default 0.65: the dilute-to-dense transition of
    /// a 2D channel flow (Hou et al., PRL 91, 204301 (2003): 0.65 +- 0.03).
    double threshold = 0.65;
    /// If > 0, overrides `threshold` with relative_threshold * (mean phi of the profile).
    double relative_threshold = 0.0;
    /// Runs separated by gaps of at most this many non-dense bins are merged into one plug
    /// (a single loose bin inside a plug does not split it). Default 1.
    std::size_t merge_gap_bins = 1;
    /// Plugs shorter than this many bins (after merging) are discarded. Default 2.
    std::size_t min_bins = 2;
    double pipe_width_m = 0.0;    ///< D, in m; needed for the area and the grain count
    double grain_radius_m = 0.0;  ///< R, in m; needed for the grain count
};

struct Plug {
    std::size_t first_bin = 0;  ///< first bin (may be > last_bin for a plug across the seam)
    std::size_t n_bins = 0;
    double centre_m = 0.0;        ///< phi-weighted centre, wrapped into [0, L)
    double length_m = 0.0;        ///< n_bins w
    double line_density_m = 0.0;  ///< sum phi_b w over the plug's bins (area / D), in m
    double area_m2 = 0.0;         ///< D sum phi_b w (0 if pipe_width_m unset)
    double grains = 0.0;          ///< area / (pi R^2) (0 if D or R unset)
    double mean_phi = 0.0;
};

/// Finds the plugs of one periodic profile (bin width w in m). A run of dense bins that
/// wraps around the seam (bin nb-1 -> bin 0) is one plug. If every bin is dense the whole
/// pipe is one plug. Plugs are returned sorted by centre.
std::vector<Plug> find_plugs(std::span<const double> phi, double bin_width_m,
                             const PlugParams& params = {});

/// Distances between neighbouring plug centres (periodic, centre to centre) in m: for n >= 2
/// plugs sorted by centre, n distances summing to L; empty for fewer than 2 plugs.
std::vector<double> plug_distances(std::span<const Plug> plugs, double pipe_length_m);

void to_json(nlohmann::json& j, const PlugParams& p);
void to_json(nlohmann::json& j, const Plug& p);

}  // namespace granpipe::analysis
