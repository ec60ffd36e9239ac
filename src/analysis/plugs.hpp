// Plugs (dense, clogged regions) in one periodic density profile, and the distances
// between neighbouring plugs (the quantity Poschel 1994 calls power-law distributed).
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <vector>

namespace granpipe::analysis {

struct PlugParams {
    /// A bin is dense if phi >= threshold. Runs derive it from the channel's dense packing
    /// (dense_packing_fraction times a fraction near 1, docs/analysis.md); a fixed value
    /// near the mean area fraction would make an above-average region a "plug".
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

/// The densest area fraction a channel of free width W allows grains of mean radius <r>
/// and mean square radius <r^2> in straight lanes touching along the axis: with
/// n = floor(W / 2<r>) lanes, phi_max = n pi <r^2> / (2 <r> W). In the default pipe
/// (W = 5R - 2R/3, two lanes) phi_max = 3 pi / 13 = 0.725, while its mean area fraction is
/// 0.653 = 0.9 phi_max. Throws granpipe::InputError unless W >= 2<r> > 0.
double dense_packing_fraction(double free_width_m, double mean_radius_m,
                              double mean_square_radius_m2);

/// The plug criterion from the physics of the channel: a bin is dense if its area fraction
/// is at least dense_fraction times dense_packing_fraction(...) (default 0.95: within 5 %
/// of two touching lanes), and a plug is at least min_diameters grain diameters long
/// (default 3), in bins of width bin_width_m. Sets pipe_width_m and grain_radius_m too.
PlugParams dense_plug_params(double free_width_m, double mean_radius_m,
                             double mean_square_radius_m2, double bin_width_m,
                             double dense_fraction = 0.95, double min_diameters = 3.0);

/// Finds the plugs of one periodic profile (bin width w in m). A run of dense bins that
/// wraps around the seam (bin nb-1 -> bin 0) is one plug. If every bin is dense the whole
/// pipe is one plug. Plugs are returned sorted by centre.
std::vector<Plug> find_plugs(std::span<const double> phi, double bin_width_m,
                             const PlugParams& params = {});

/// Distances between neighbouring plug centres (periodic, centre to centre) in m: for n >= 2
/// plugs sorted by centre, n distances summing to L; empty for fewer than 2 plugs.
std::vector<double> plug_distances(std::span<const Plug> plugs, double pipe_length_m);

void to_json(nlohmann::json& j, const PlugParams& p);
void from_json(const nlohmann::json& j, PlugParams& p);
void to_json(nlohmann::json& j, const Plug& p);
void from_json(const nlohmann::json& j, Plug& p);

}  // namespace granpipe::analysis
