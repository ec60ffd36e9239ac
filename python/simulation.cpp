// granpipe.Simulation: the system of a run, built as `granpipe run` builds it
// (setup/system_builder.hpp: the same seed gives the same bits), stepped by the engine with
// the GIL released, its state read as numpy copies in identity order.
//
// Ctrl-C: advance() asks Python for pending signals (PyErr_CheckSignals, with the GIL)
// every kSignalCheckGrainSteps grain-steps from the stop callback of Simulation::advance;
// a KeyboardInterrupt ends the call after the step it is in, so the store holds a whole
// step's state. For the paper's system that is every 333 steps (a few milliseconds).
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "core/error.hpp"
#include "observe/density_field.hpp"
#include "observe/energies.hpp"
#include "python/bindings.hpp"
#include "run/checkpoint.hpp"
#include "run/health_check.hpp"
#include "run/run_identity.hpp"
#include "run/samplers.hpp"
#include "scenario/config_loader.hpp"
#include "scenario/config_validate.hpp"
#include "scenario/config_writer.hpp"
#include "setup/system_builder.hpp"
#include "state/grain_order.hpp"

namespace py = pybind11;

namespace granpipe::python {

namespace {

/// Grain-steps between two looks for a pending signal.
constexpr std::int64_t kSignalCheckGrainSteps = 200'000;

class PySimulation {
  public:
    PySimulation(const Scenario& scenario, std::optional<std::uint64_t> seed)
        : config_(scenario.config) {
        if (seed) {
            config_.scenario.seed = *seed;
            config_.sources.keys["scenario.seed"] = fmt::format("seed={}", *seed);
        }
        std::vector<std::string> warnings = collect_warnings(config_);
        {
            py::gil_scoped_release release;
            BuiltSystem built = build_run_system(config_);
            warnings.insert(warnings.end(), built.warnings.begin(), built.warnings.end());
            config_ = built.config;
            sim_.emplace(make_simulation(std::move(built)));
        }
        reference_ = HealthCheck(config_, {}).reference_of(*sim_);
        run_id_ = new_run_identity(config_).run_id;
        watch();
        for (const std::string& w : warnings) warn(w);
    }

    static PySimulation restore(const std::filesystem::path& path) {
        return PySimulation(read_checkpoint(path), path.string());
    }

    void advance(std::int64_t steps) {
        if (steps < 0)
            throw InputError(fmt::format("advance({}): the number of steps must be >= 0", steps));
        if (steps == 0) return;
        Busy busy(*this);
        const std::int64_t every = std::max<std::int64_t>(
            1, kSignalCheckGrainSteps /
                   std::max<std::int64_t>(1, static_cast<std::int64_t>(particles().n_grains)));
        std::int64_t countdown = every;
        bool interrupted = false;
        auto stop = [&] {
            if (--countdown > 0) return false;
            countdown = every;
            py::gil_scoped_acquire acquire;
            interrupted = PyErr_CheckSignals() != 0;
            return interrupted;
        };
        const std::int64_t target = sim_->step_count() + steps;
        {
            py::gil_scoped_release release;
            // Simulation::advance ends early only for a stop or a runaway grain.
            while (sim_->step_count() < target && !interrupted && !sim_->ran_away())
                sim_->advance(target - sim_->step_count(), stop);
        }
        if (interrupted) throw py::error_already_set();
        if (sim_->ran_away()) {
            HealthCheck(config_, reference_).check(*sim_);
            throw BlowUpError(
                fmt::format("step {}: a grain ran away (moved more than {} m "
                            "between two neighbour-list rebuilds)",
                            sim_->step_count(), health().runaway_displacement_m()));
        }
    }

    void check() const { health().check(*sim_); }

    void write_checkpoint_file(const std::filesystem::path& path) const {
        write_checkpoint(path, capture_checkpoint(*sim_, to_toml(config_), run_id_, reference_));
    }

    const Particles& particles() const { return sim_->particles(); }
    const Simulation& simulation() const { return *sim_; }
    const Config& config() const { return config_; }

    /// Store indices in the order of the arrays: grains by id, then the wall grains.
    std::vector<std::size_t> table_order() const {
        std::vector<std::size_t> order = grain_index_by_id(particles());
        for (std::size_t k = particles().n_grains; k < particles().n_local(); ++k)
            order.push_back(k);
        return order;
    }

    py::array_t<double> column(const std::vector<double>& values) const {
        const std::vector<std::size_t> order = table_order();
        py::array_t<double> out(static_cast<py::ssize_t>(order.size()));
        auto a = out.mutable_unchecked<1>();
        for (std::size_t r = 0; r < order.size(); ++r)
            a(static_cast<py::ssize_t>(r)) = values[order[r]];
        return out;
    }

    /// Two columns (N, 2) from one record per particle of particles_to_table (positions
    /// wrapped into [0, L) there, as final.csv has them).
    template <typename Get>
    py::array_t<double> pairs(Get get) const {
        const ParticleTable table = particles_to_table(particles(), sim_->params().length_m);
        py::array_t<double> out({static_cast<py::ssize_t>(table.size()), py::ssize_t{2}});
        auto a = out.mutable_unchecked<2>();
        for (std::size_t r = 0; r < table.size(); ++r) {
            const auto [first, second] = get(table[r]);
            a(static_cast<py::ssize_t>(r), 0) = first;
            a(static_cast<py::ssize_t>(r), 1) = second;
        }
        return out;
    }

    py::array_t<double> density_field(std::optional<int> bins) const {
        const double length = config_.pipe.length_m;
        const DensityBins b =
            bins ? DensityBins{length, *bins, free_width_m(config_)}
                 : make_density_bins(length, config_.output.density_bin_m, free_width_m(config_));
        if (b.bins < 1)
            throw InputError(fmt::format("density_field({}): bins must be >= 1", b.bins));
        std::vector<double> phi;
        area_fraction(particles(), b, phi);
        return py::array_t<double>(static_cast<py::ssize_t>(phi.size()), phi.data());
    }

    void require_idle() const {
        if (busy_)
            throw py::value_error(
                "the Simulation is advancing in another thread; wait for advance() to return");
    }

  private:
    PySimulation(const Checkpoint& ckpt, const std::string& path)
        : config_(load_config_string(ckpt.config_toml, path)),
          run_id_(ckpt.run_id),
          reference_(ckpt.reference) {
        // Its initial-state file was read when the run began: it need not exist now.
        validate(config_, FileChecks::Skip);
        sim_.emplace(restore_simulation(ckpt, simulation_params(config_)));
        watch();
    }

    HealthCheck health() const { return HealthCheck(config_, reference_); }
    void watch() { sim_->watch_runaway(health().runaway_displacement_m()); }

    /// Marks the simulation as stepping while the GIL is released.
    struct Busy {
        explicit Busy(PySimulation& s) : sim(s) {
            sim.require_idle();
            sim.busy_ = true;
        }
        ~Busy() { sim.busy_ = false; }
        Busy(const Busy&) = delete;
        Busy& operator=(const Busy&) = delete;
        PySimulation& sim;
    };

    Config config_;
    std::optional<Simulation> sim_;
    std::string run_id_;
    EnergyReference reference_;
    bool busy_ = false;
};

/// A method that reads the state: refused while another thread advances.
template <typename F>
auto reading(F f) {
    return [f](const PySimulation& s) {
        s.require_idle();
        return f(s);
    };
}

}  // namespace

void bind_simulation(py::module_& m) {
    py::class_<PySimulation>(
        m, "Simulation",
        "A system ready to step, built from a Scenario exactly as `granpipe run` builds its "
        "run (walls, grains, velocities from scenario.seed): the same scenario and seed give "
        "the same bits as the CLI.\n\n"
        "The particle arrays (positions, velocities, omega, radius, mass, fixed, id, angle) "
        "are numpy copies taken when read, in one fixed order: the mobile grains by id "
        "(0 .. n_grains - 1), then the wall grains. The engine reorders its grains as they "
        "move; the copies do not (a view would). Read them again after advance().")
        .def(py::init<const Scenario&, std::optional<std::uint64_t>>(), py::arg("scenario"),
             py::arg("seed") = py::none(),
             "Builds the scenario's system; `seed` replaces scenario.seed. Physics warnings "
             "come as GranpipeWarning.")
        .def_static("restore", &PySimulation::restore, py::arg("path"),
                    "The simulation saved by checkpoint(path), or the checkpoint.bin of a run "
                    "directory: continued, it gives the bits of the run never stopped.")
        .def("advance", &PySimulation::advance, py::arg("steps"),
             "Runs `steps` time steps with the GIL released. Ctrl-C (SIGINT) ends it at a "
             "step boundary with KeyboardInterrupt: the state is that of a whole step and "
             "can be advanced further. A grain that runs away raises BlowUpError. The full "
             "health checks of `granpipe run` are check().")
        .def("check", reading([](const PySimulation& s) { s.check(); }),
             "The health checks of `granpipe run` (finite values, grains inside the pipe, "
             "overlaps, the energy budget): BlowUpError naming the step, grain and quantity.")
        .def(
            "checkpoint",
            [](const PySimulation& s, const std::filesystem::path& path) {
                s.require_idle();
                s.write_checkpoint_file(path);
            },
            py::arg("path"),
            "Writes the complete state (run/checkpoint.hpp: binary, versioned, checksummed, "
            "atomically) for Simulation.restore(path).")
        .def_property_readonly(
            "step", reading([](const PySimulation& s) { return s.simulation().step_count(); }),
            "Steps done.")
        .def_property_readonly(
            "time", reading([](const PySimulation& s) { return s.simulation().time_s(); }),
            "Simulated time (s): step * dt.")
        .def_property_readonly(
            "dt", [](const PySimulation& s) { return s.simulation().params().dt_s; },
            "Time step (s).")
        .def_property_readonly(
            "scenario", [](const PySimulation& s) { return Scenario{s.config()}; },
            "A copy of the scenario that runs (its seed; a state file's grain count).")
        .def_property_readonly(
            "n_grains", [](const PySimulation& s) { return s.particles().n_grains; },
            "Mobile grains.")
        .def_property_readonly(
            "n_walls", [](const PySimulation& s) { return s.particles().n_walls; },
            "Fixed wall grains.")
        .def_property_readonly("neighbor_rebuilds", reading([](const PySimulation& s) {
                                   return s.simulation().neighbors().rebuilds();
                               }),
                               "Neighbour-list rebuilds so far.")
        .def_property_readonly(
            "positions", reading([](const PySimulation& s) {
                return s.pairs([](const ParticleRecord& r) { return std::pair{r.x, r.y}; });
            }),
            "(N, 2) copy: x wrapped into [0, L) as in final.csv, y (m).")
        .def_property_readonly(
            "velocities", reading([](const PySimulation& s) {
                return s.pairs([](const ParticleRecord& r) { return std::pair{r.vx, r.vy}; });
            }),
            "(N, 2) copy: v_x, v_y (m/s).")
        .def_property_readonly(
            "omega", reading([](const PySimulation& s) { return s.column(s.particles().omega); }),
            "(N,) copy: angular velocity (rad/s, counter-clockwise).")
        .def_property_readonly(
            "radius", reading([](const PySimulation& s) { return s.column(s.particles().radius); }),
            "(N,) copy: radius (m).")
        .def_property_readonly(
            "mass", reading([](const PySimulation& s) { return s.column(s.particles().mass); }),
            "(N,) copy: mass (kg).")
        .def_property_readonly("angle", reading([](const PySimulation& s) {
                                   const ParticleTable t = particles_to_table(
                                       s.particles(), s.simulation().params().length_m);
                                   py::array_t<double> out(static_cast<py::ssize_t>(t.size()));
                                   auto a = out.mutable_unchecked<1>();
                                   for (std::size_t r = 0; r < t.size(); ++r)
                                       a(static_cast<py::ssize_t>(r)) = t[r].angle;
                                   return out;
                               }),
                               "(N,) copy: rotation angle since the start (rad; 0 for walls).")
        .def_property_readonly("fixed", reading([](const PySimulation& s) {
                                   const Particles& p = s.particles();
                                   py::array_t<bool> out(static_cast<py::ssize_t>(p.n_local()));
                                   auto a = out.mutable_unchecked<1>();
                                   for (std::size_t r = 0; r < p.n_local(); ++r)
                                       a(static_cast<py::ssize_t>(r)) = r >= p.n_grains;
                                   return out;
                               }),
                               "(N,) copy: True for wall grains (the last n_walls rows).")
        .def_property_readonly(
            "id", reading([](const PySimulation& s) {
                const Particles& p = s.particles();
                py::array_t<std::int64_t> out(static_cast<py::ssize_t>(p.n_local()));
                auto a = out.mutable_unchecked<1>();
                for (std::size_t r = 0; r < p.n_local(); ++r)
                    a(static_cast<py::ssize_t>(r)) = static_cast<std::int64_t>(r);
                return out;
            }),
            "(N,) copy: the identity of each row: grain ids 0 .. n_grains - 1 (the order of "
            "every array), then the wall grains numbered on from n_grains.")
        .def("_store_ids", reading([](const PySimulation& s) {
                 const auto& id = s.particles().id;
                 return py::array_t<std::uint32_t>(static_cast<py::ssize_t>(s.particles().n_grains),
                                                   id.data());
             }),
             "The grain ids in the engine's own (changing) order: for tests of the copies.")
        .def("energies", reading([](const PySimulation& s) {
                 const Energies e = compute_energies(s.particles());
                 py::dict d;
                 d["step"] = s.simulation().step_count();
                 d["time"] = s.simulation().time_s();
                 d["e_kin"] = e.kinetic;
                 d["e_rot"] = e.rotational;
                 d["e_kin_axial"] = e.axial;
                 d["e_kin_transverse"] = e.transverse;
                 return d;
             }),
             "The row of energies.csv for this state: {step, time, e_kin, e_rot, e_kin_axial, "
             "e_kin_transverse} (J).")
        .def(
            "density_field",
            [](const PySimulation& s, std::optional<int> bins) {
                s.require_idle();
                return s.density_field(bins);
            },
            py::arg("bins") = py::none(),
            "Area fraction of the grains in `bins` equal bins along the pipe (bin k covers "
            "[k L/bins, (k+1) L/bins)); None: the bins of density.csv (output.density_bin_m).")
        .def("centre_of_mass_x", reading([](const PySimulation& s) {
                 return centre_of_mass_x(s.particles(), s.config().pipe.length_m);
             }),
             "Mean axial position of the grains (m), unwrapped: x_com of density.csv.")
        .def("__repr__", [](const PySimulation& s) {
            return fmt::format("<granpipe.Simulation '{}': {} grains, {} wall grains, step {}>",
                               s.config().scenario.name, s.particles().n_grains,
                               s.particles().n_walls, s.simulation().step_count());
        });
}

}  // namespace granpipe::python
