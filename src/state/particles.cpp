#include "state/particles.hpp"

#include "state/huge_pages.hpp"

namespace granpipe {

void Particles::resize(std::size_t grains, std::size_t walls) {
    n_grains = grains;
    n_walls = walls;
    n_wall_ghosts = 0;
    n_grain_ghosts = 0;
    for_each_particle_array([&](auto& a) { a.resize(n_local()); });
    ghost_owner.resize(n_local());
    for_each_grain_array([&](auto& a) { a.resize(grains); });
}

void Particles::resize_ghosts(std::size_t wall_ghosts, std::size_t grain_ghosts) {
    n_wall_ghosts = wall_ghosts;
    n_grain_ghosts = grain_ghosts;
    for_each_particle_array([&](auto& a) { a.resize(n_total()); });
    ghost_owner.resize(n_total());
}

void Particles::prefer_huge_pages() {
    auto advise = [](const auto& a) { granpipe::prefer_huge_pages(a); };
    for_each_particle_array(advise);
    for_each_grain_array(advise);
    advise(ghost_owner);
}

}  // namespace granpipe
