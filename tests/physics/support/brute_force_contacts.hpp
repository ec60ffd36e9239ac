// The O(N^2) oracle for the neighbour search: every touching pair of a periodic pipe by
// the minimum-image convention, written without cells, ghosts or skins. Pairs are keyed
// by stable grain ids and wall offsets (wall k is local index n_grains + k), so they can
// be compared with the engine's lists whatever order its arrays are in.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "state/particles.hpp"
#include "support/particle_factory.hpp"

namespace granpipe::test {

/// A touching pair: grain-grain (a < b are ids) or grain-wall (a grain id, b wall offset).
struct ContactKey {
    bool wall;
    std::uint32_t a, b;
    auto operator<=>(const ContactKey&) const = default;
};

/// Axial separation folded into [-L/2, L/2].
inline double minimum_image(double dx, double length_m) {
    return dx - length_m * std::nearbyint(dx / length_m);
}

/// Every touching pair (overlap > 0) among the owned grains and wall grains of p.
inline std::vector<ContactKey> brute_force_contacts(const Particles& p, double length_m) {
    std::vector<ContactKey> out;
    auto touching = [&](std::size_t i, std::size_t j) {
        const double dx = minimum_image(p.x[i] - p.x[j], length_m);
        const double dy = p.y[i] - p.y[j];
        const double rsum = p.radius[i] + p.radius[j];
        return dx * dx + dy * dy < rsum * rsum;
    };
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        for (std::size_t j = i + 1; j < p.n_grains; ++j) {
            if (!touching(i, j)) continue;
            const std::uint32_t a = p.id[i], b = p.id[j];
            out.push_back({false, std::min(a, b), std::max(a, b)});
        }
        for (std::size_t w = p.n_grains; w < p.n_local(); ++w) {
            if (touching(i, w))
                out.push_back({true, p.id[i], static_cast<std::uint32_t>(w - p.n_grains)});
        }
    }
    return out;
}

/// The touching pairs the engine's lists hold, in the engine's own coordinates (ghosts
/// are images), mapped to owners, with their multiplicity.
template <typename Lists>
std::map<ContactKey, int> listed_contacts(const Particles& p, const Lists& lists) {
    std::map<ContactKey, int> out;
    auto touching = [&](std::size_t i, std::size_t j) {
        const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
        const double rsum = p.radius[i] + p.radius[j];
        return dx * dx + dy * dy < rsum * rsum;
    };
    const auto& gp = lists.grain_pairs();
    for (std::size_t k = 0; k < gp.size(); ++k) {
        if (!touching(gp.i[k], gp.j[k])) continue;
        const std::uint32_t a = p.id[owner_of(p, gp.i[k])], b = p.id[owner_of(p, gp.j[k])];
        ++out[{false, std::min(a, b), std::max(a, b)}];
    }
    const auto& wp = lists.wall_pairs();
    for (std::size_t k = 0; k < wp.size(); ++k) {
        if (!touching(wp.i[k], wp.j[k])) continue;
        const std::size_t g = owner_of(p, wp.i[k]), w = owner_of(p, wp.j[k]);
        ++out[{true, p.id[g], static_cast<std::uint32_t>(w - p.n_grains)}];
    }
    return out;
}

}  // namespace granpipe::test
