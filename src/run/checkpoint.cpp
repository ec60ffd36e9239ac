#include "run/checkpoint.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string_view>
#include <type_traits>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "run/test_signal.hpp"

namespace granpipe {

namespace {

constexpr char kMagic[12] = {'G', 'R', 'A', 'N', 'P', 'I', 'P', 'E', 'C', 'K', 'P', 'T'};

std::uint64_t fnv1a(const std::string& bytes) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 0x100000001b3ULL;
    }
    return h;
}

class Writer {
  public:
    template <typename T>
    void pod(const T& v) {
        buf_.append(reinterpret_cast<const char*>(&v), sizeof(T));
    }
    template <typename T>
    void array(const std::vector<T>& v, std::size_t n) {
        pod<std::uint64_t>(n);
        if (n > 0) buf_.append(reinterpret_cast<const char*>(v.data()), n * sizeof(T));
    }
    void text(const std::string& s) {
        pod<std::uint64_t>(s.size());
        buf_ += s;
    }
    const std::string& bytes() const { return buf_; }

  private:
    std::string buf_;
};

class Reader {
  public:
    Reader(const std::string& bytes, std::string name) : buf_(bytes), name_(std::move(name)) {}
    template <typename T>
    T pod() {
        need(sizeof(T));
        T v;
        std::memcpy(&v, buf_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }
    template <typename T>
    void array(std::vector<T>& v, std::size_t expected) {
        array(v, pod<std::uint64_t>(), expected);
    }
    template <typename T>
    void array(std::vector<T>& v, std::uint64_t n, std::size_t expected) {
        if (n != expected) {
            throw InputError(fmt::format("{}: corrupt checkpoint (array of {} values, expected {})",
                                         name_, n, expected));
        }
        if (n > remaining() / sizeof(T)) need(remaining() + 1);  // n * sizeof(T) would wrap
        need(n * sizeof(T));
        v.resize(n);
        if (n > 0) std::memcpy(v.data(), buf_.data() + pos_, n * sizeof(T));  // data() may be null
        pos_ += n * sizeof(T);
    }
    /// An array of any length the payload holds.
    template <typename T>
    void counted(std::vector<T>& v) {
        const auto n = pod<std::uint64_t>();
        if (n > remaining() / sizeof(T)) need(remaining() + 1);
        array(v, n, n);
    }
    std::string text() {
        const auto n = pod<std::uint64_t>();
        need(n);
        std::string s = buf_.substr(pos_, n);
        pos_ += n;
        return s;
    }
    bool done() const { return pos_ == buf_.size(); }
    std::size_t remaining() const { return buf_.size() - pos_; }
    /// Counts of particles that the rest of the payload can hold (a double each at least),
    /// checked before anything the size of the counts is allocated.
    void check_counts(std::uint64_t grains, std::uint64_t walls) const {
        const std::size_t most = remaining() / sizeof(double);
        if (grains > most || walls > most - grains) {
            throw InputError(
                fmt::format("{}: corrupt checkpoint ({} grains and {} wall grains in {} bytes)",
                            name_, grains, walls, remaining()));
        }
    }

  private:
    void need(std::size_t n) const {
        if (n > buf_.size() - pos_) {
            throw InputError(fmt::format("{}: corrupt checkpoint (payload ends early)", name_));
        }
    }
    const std::string& buf_;
    std::string name_;
    std::size_t pos_ = 0;
};

// One list of the saved arrays, used by both directions so they cannot disagree.
template <typename Visit>
void visit_arrays(Particles& p, Visit&& visit) {
    const std::size_t local = p.n_local(), grains = p.n_grains;
    for (auto* a : {&p.x, &p.y, &p.vx, &p.vy, &p.omega, &p.radius, &p.mass}) visit(*a, local);
    for (auto* a : {&p.ax, &p.ay, &p.x3, &p.y3, &p.x4, &p.y4, &p.x5, &p.y5, &p.angle, &p.alpha,
                    &p.angle3, &p.inv_mass, &p.inv_inertia}) {
        visit(*a, grains);
    }
    visit(p.id, grains);
    visit(p.image, grains);
}

/// Copies every saved array (the local and per-grain ranges) from one store into another
/// of the same sizes.
void copy_saved_arrays(const Particles& from, Particles& to) {
    std::vector<void*> sources;
    visit_arrays(const_cast<Particles&>(from),
                 [&](auto& a, std::size_t) { sources.push_back(&a); });
    std::size_t k = 0;
    visit_arrays(to, [&](auto& a, std::size_t n) {
        const auto* src = static_cast<const std::remove_reference_t<decltype(a)>*>(sources[k++]);
        std::copy(src->begin(), src->begin() + static_cast<std::ptrdiff_t>(n), a.begin());
    });
}

[[noreturn]] void refuse(const std::string& name, const std::string& what) {
    throw InputError(fmt::format("{}: corrupt checkpoint: {}", name, what));
}

/// The state read is checked like any input: a checksum only says the bytes are those
/// written, not that a run wrote them.
void check_contents(Checkpoint& c, const std::string& name) {
    if (c.step < 0 || c.rebuilds < 0)
        refuse(name, fmt::format("step {}, rebuilds {} (must be >= 0)", c.step, c.rebuilds));
    if (c.run_id.empty()) refuse(name, "no run id");
    if (!std::isfinite(c.reference.energy_J) || c.reference.energy_J < 0 ||
        !std::isfinite(c.reference.mass_moment_kg_m))
        refuse(name, "the energy reference is not finite");
    Particles& p = c.particles;
    if (p.n_grains == 0) refuse(name, "no mobile grains");
    if (p.n_grains > std::numeric_limits<std::uint32_t>::max())
        refuse(name, fmt::format("{} grains", p.n_grains));
    const char* names[] = {"x",  "y",     "vx",    "vy",     "omega",    "radius",     "mass",
                           "ax", "ay",    "x3",    "y3",     "x4",       "y4",         "x5",
                           "y5", "angle", "alpha", "angle3", "inv_mass", "inv_inertia"};
    std::size_t array = 0;
    visit_arrays(p, [&](auto& a, std::size_t n) {
        using T = typename std::remove_reference_t<decltype(a)>::value_type;
        if constexpr (std::is_same_v<T, double>) {
            const std::string_view field = names[array++];
            const bool positive = field == "radius" || field == "mass" || field == "inv_mass" ||
                                  field == "inv_inertia";
            for (std::size_t k = 0; k < n; ++k) {
                if (!std::isfinite(a[k]) || (positive && !(a[k] > 0.0)))
                    refuse(name, fmt::format("{} of particle {} is {} (must be finite{})", field, k,
                                             a[k], positive ? " and > 0" : ""));
            }
        }
    });
    for (const std::vector<double>* ref : {&c.x_ref, &c.y_ref}) {
        for (const double v : *ref) {
            if (!std::isfinite(v))
                refuse(name, "a neighbour-list reference position is not finite");
        }
    }
    // The ids are the grains' identities, 0 .. n - 1 each once (the outputs list the
    // grains by them).
    std::vector<bool> seen(p.n_grains, false);
    for (std::size_t k = 0; k < p.n_grains; ++k) {
        const std::uint32_t id = p.id[k];
        if (id >= p.n_grains || seen[id])
            refuse(name, fmt::format("grain ids are not 0 .. {} each once (id {} at {})",
                                     p.n_grains - 1, id, k));
        seen[id] = true;
    }
}

/// The saved contacts in a fixed order, used by both directions.
template <typename Visit>
void visit_contacts(SavedContacts& c, Visit&& visit) {
    visit(c.grain_pairs);
    visit(c.wall_pairs);
    visit(c.flat_walls);
}

/// Every saved contact names a pair of grains (or a grain and a wall grain) of the
/// checkpoint, and the flat walls' entries are two per grain (or none).
void check_contacts(const Checkpoint& c, const std::string& name) {
    const std::size_t grains = c.particles.n_grains, walls = c.particles.n_walls;
    for (const ContactRecord& r : c.contacts.grain_pairs) {
        if (r.first >= r.second || r.second >= grains)
            refuse(name, "a grain contact names no pair of its grains");
    }
    for (const ContactRecord& r : c.contacts.wall_pairs) {
        if (r.first >= grains || r.second >= walls)
            refuse(name, "a wall contact names no grain and wall grain");
    }
    const std::size_t flat = c.contacts.flat_walls.size();
    if (flat != 0 && flat != 2 * grains) refuse(name, "flat-wall contacts are not two per grain");
}

}  // namespace

Checkpoint capture_checkpoint(const Simulation& sim, std::string config_toml, std::string run_id,
                              const EnergyReference& reference) {
    Checkpoint c;
    c.step = sim.step_count();
    c.rebuilds = sim.neighbors().rebuilds();
    c.run_id = std::move(run_id);
    c.reference = reference;
    c.config_toml = std::move(config_toml);
    c.particles.resize(sim.particles().n_grains, sim.particles().n_walls);
    copy_saved_arrays(sim.particles(), c.particles);
    c.x_ref = sim.neighbors().x_ref();
    c.y_ref = sim.neighbors().y_ref();
    c.contacts = sim.neighbors().saved_contacts(sim.particles());
    return c;
}

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& ckpt) {
    Writer w;
    w.pod(ckpt.step);
    w.pod(ckpt.rebuilds);
    w.text(ckpt.run_id);
    w.pod(ckpt.reference.energy_J);
    w.pod(ckpt.reference.mass_moment_kg_m);
    w.text(ckpt.config_toml);
    w.pod<std::uint64_t>(ckpt.particles.n_grains);
    w.pod<std::uint64_t>(ckpt.particles.n_walls);
    Particles& p = const_cast<Particles&>(ckpt.particles);  // read only
    visit_arrays(p, [&](auto& a, std::size_t n) { w.array(a, n); });
    w.array(ckpt.x_ref, ckpt.x_ref.size());
    w.array(ckpt.y_ref, ckpt.y_ref.size());
    visit_contacts(const_cast<SavedContacts&>(ckpt.contacts),  // read only
                   [&](const auto& a) { w.array(a, a.size()); });

    AtomicFile file(path);
    std::ostream& out = file.stream();
    out.write(kMagic, sizeof kMagic);
    const std::uint32_t version = kCheckpointVersion;
    const std::uint64_t size = w.bytes().size(), sum = fnv1a(w.bytes());
    out.write(reinterpret_cast<const char*>(&version), sizeof version);
    out.write(reinterpret_cast<const char*>(&size), sizeof size);
    // In two halves, so that a test can kill the run with half a checkpoint on disk.
    const std::size_t half = size / 2;
    out.write(w.bytes().data(), static_cast<std::streamsize>(half));
    out.flush();
    test_signal::at(test_signal::Point::CheckpointWrite, ckpt.step);
    out.write(w.bytes().data() + half, static_cast<std::streamsize>(size - half));
    out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
    file.commit();
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
    const std::string name = path.string();
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw EnvironmentError(fmt::format("{}: is a directory, not a checkpoint file", name));
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(
            fmt::format("{}: cannot open checkpoint ({})", name, std::strerror(errno)));
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    constexpr std::size_t head = sizeof kMagic + sizeof(std::uint32_t) + sizeof(std::uint64_t);
    if (bytes.size() < head || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
        throw InputError(fmt::format("{}: not a granpipe checkpoint (bad magic)", name));
    }
    std::uint32_t version;
    std::uint64_t size;
    std::memcpy(&version, bytes.data() + sizeof kMagic, sizeof version);
    std::memcpy(&size, bytes.data() + sizeof kMagic + sizeof version, sizeof size);
    if (version != kCheckpointVersion) {
        throw InputError(fmt::format(
            "{}: checkpoint version {}, this granpipe reads version {}{}", name, version,
            kCheckpointVersion,
            version < kCheckpointVersion
                ? " (written by an older granpipe, before runs had ids or the contacts' "
                  "history was saved: it cannot be continued; run the scenario again from the "
                  "directory's config.toml)"
                : " (written by a newer granpipe)"));
    }
    if (bytes.size() != head + size + sizeof(std::uint64_t)) {
        throw InputError(fmt::format("{}: truncated or padded checkpoint ({} bytes, expected {})",
                                     name, bytes.size(), head + size + sizeof(std::uint64_t)));
    }
    const std::string payload = bytes.substr(head, size);
    std::uint64_t stored;
    std::memcpy(&stored, bytes.data() + head + size, sizeof stored);
    if (stored != fnv1a(payload)) {
        throw InputError(
            fmt::format("{}: checkpoint checksum mismatch (the file is corrupt)", name));
    }

    Reader r(payload, name);
    Checkpoint c;
    c.step = r.pod<std::int64_t>();
    c.rebuilds = r.pod<std::int64_t>();
    c.run_id = r.text();
    c.reference.energy_J = r.pod<double>();
    c.reference.mass_moment_kg_m = r.pod<double>();
    c.config_toml = r.text();
    const auto grains = r.pod<std::uint64_t>();
    const auto walls = r.pod<std::uint64_t>();
    r.check_counts(grains, walls);
    c.particles.resize(grains, walls);
    visit_arrays(c.particles, [&](auto& a, std::size_t n) { r.array(a, n); });
    r.array(c.x_ref, grains);
    r.array(c.y_ref, grains);
    visit_contacts(c.contacts, [&](auto& a) { r.counted(a); });
    if (!r.done()) throw InputError(fmt::format("{}: corrupt checkpoint (trailing bytes)", name));
    check_contents(c, name);
    check_contacts(c, name);
    return c;
}

Simulation restore_simulation(const Checkpoint& ckpt, const SimulationParams& params) {
    Simulation sim(ckpt.particles, params);
    // The constructor primed lists and motion history for a fresh start; put the saved
    // state back over them.
    sim.restore([&](Particles& p) { copy_saved_arrays(ckpt.particles, p); }, ckpt.step, ckpt.x_ref,
                ckpt.y_ref, ckpt.rebuilds);
    sim.neighbors().load_contacts(sim.particles(), ckpt.contacts);  // onto the restored lists
    return sim;
}

}  // namespace granpipe
