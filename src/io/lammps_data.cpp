// LAMMPS data file (atom_style sphere) reader and writer.
#include "io/lammps_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/number_text.hpp"
#include "io/text_location.hpp"

namespace granpipe {
namespace {

// One line split into its data words and its comment (text after '#').
struct Line {
    std::vector<std::string_view> words;
    std::string_view comment;
};

Line split_line(std::string_view text) {
    Line line;
    if (const auto hash = text.find('#'); hash != std::string_view::npos) {
        line.comment = trim_blanks(text.substr(hash + 1));
        text = text.substr(0, hash);
    }
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r')) ++i;
        const std::size_t start = i;
        while (i < text.size() && text[i] != ' ' && text[i] != '\t' && text[i] != '\r') ++i;
        if (i > start) line.words.push_back(text.substr(start, i - start));
    }
    return line;
}

bool starts_with_letter(const Line& line) {
    if (line.words.empty()) return false;
    const char c = line.words.front().front();
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

/// A header line by its keywords ("... xlo xhi", "... atoms"), whatever its numbers look
/// like: "nan 0.05 ylo yhi" starts with a letter but is no section.
bool is_header_keyword_line(const Line& line) {
    const auto& w = line.words;
    const auto ends_with = [&](std::initializer_list<std::string_view> tail) {
        if (w.size() <= tail.size()) return false;
        std::size_t k = w.size() - tail.size();
        for (const std::string_view t : tail)
            if (w[k++] != t) return false;
        return true;
    };
    return ends_with({"atoms"}) || ends_with({"xlo", "xhi"}) || ends_with({"ylo", "yhi"}) ||
           ends_with({"zlo", "zhi"}) || ends_with({"xy", "xz", "yz"}) ||
           ends_with({"atom", "types"});
}

std::string joined(const std::vector<std::string_view>& words) {
    std::string s;
    for (const auto& w : words) {
        if (!s.empty()) s += ' ';
        s += w;
    }
    return s;
}

class Parser {
  public:
    Parser(std::string_view source, const std::set<int>& wall_types, const RowLimit& limit)
        : at_{std::string(source), 0}, wall_types_(wall_types), limit_(limit) {}

    /// The data; `lines` (if given) gets the line of each atom's Atoms row, by id.
    LammpsData parse(std::istream& in, std::vector<std::size_t>* lines);

  private:
    [[noreturn]] void fail(const std::string& message) const { at_.fail(message); }
    double number(std::string_view word, std::string_view what) const {
        return at_.number(word, what);
    }
    std::int64_t integer(std::string_view word, std::string_view what) const {
        return at_.integer(word, what);
    }
    std::int64_t integer_in(std::string_view word, std::string_view what, std::int64_t lo,
                            std::int64_t hi) const {
        return at_.integer_in(word, what, lo, hi);
    }
    void header_line(const Line& line);
    void atom_line(const Line& line);
    void velocity_line(const Line& line);
    void section_line(const Line& line);

    void check_limit(std::int64_t atoms) const;

    TextLocation at_;  // source name and current line
    const std::set<int>& wall_types_;
    const RowLimit& limit_;
    std::string section_;  // "" while in the header
    std::optional<std::int64_t> atom_count_;
    bool have_x_ = false, have_y_ = false, have_atoms_ = false;
    LammpsBox box_;
    struct Atom {
        int type = 0;
        ParticleRecord record;
        int image_x = 0, image_y = 0;
        std::size_t line = 0;
    };
    std::map<std::int64_t, Atom> atoms_;
};

void Parser::header_line(const Line& line) {
    const auto& w = line.words;
    const auto keyword = [&](std::size_t first) {
        return joined(std::vector<std::string_view>(w.begin() + first, w.end()));
    };
    const auto bounds = [&](std::string_view lo, std::string_view hi, double& l, double& h) {
        l = number(w[0], lo);
        h = number(w[1], hi);
        if (!(l < h)) fail(fmt::format("{} = {} must be below {} = {}", lo, l, hi, h));
    };
    if (w.size() == 2 && w[1] == "atoms") {
        atom_count_ = integer_in(w[0], "atom count", 0, INT64_MAX);
        check_limit(*atom_count_);
    } else if (w.size() == 4 && keyword(2) == "xlo xhi") {
        bounds("xlo", "xhi", box_.xlo, box_.xhi);
        have_x_ = true;
    } else if (w.size() == 4 && keyword(2) == "ylo yhi") {
        bounds("ylo", "yhi", box_.ylo, box_.yhi);
        have_y_ = true;
    } else if (w.size() == 4 && keyword(2) == "zlo zhi") {
        bounds("zlo", "zhi", box_.zlo, box_.zhi);
    } else if (w.size() == 6 && keyword(3) == "xy xz yz") {
        for (std::size_t i = 0; i < 3; ++i)
            if (number(w[i], "tilt factor") != 0.0)
                fail("triclinic boxes (non-zero xy xz yz) are not supported");
    }
    // Other header lines ("2 atom types", "0 bonds", ...) do not concern spheres.
}

void Parser::section_line(const Line& line) {
    section_ = joined(line.words);
    if (section_ == "Atoms") {
        if (have_atoms_) fail("second Atoms section");
        if (!line.comment.empty() && line.comment != "sphere")
            fail(
                fmt::format("Atoms section of atom_style '{}': only atom_style sphere "
                            "(id type diameter density x y z) is supported",
                            line.comment));
        if (!have_x_ || !have_y_)
            fail("the box lines 'xlo xhi' and 'ylo yhi' must come before Atoms");
        have_atoms_ = true;
    } else if (section_ == "Velocities") {
        if (!have_atoms_) fail("Velocities before Atoms");
    }
}

void Parser::atom_line(const Line& line) {
    const auto& w = line.words;
    if (w.size() != 7 && w.size() != 10)
        fail(
            fmt::format("Atoms (sphere): expected 7 or 10 columns 'id type diameter density x "
                        "y z [ix iy iz]', found {}",
                        w.size()));
    const std::int64_t id = integer_in(w[0], "atom id", 1, INT64_MAX);
    check_limit(static_cast<std::int64_t>(atoms_.size()) + 1);
    Atom atom;
    atom.line = at_.line;
    atom.type = static_cast<int>(integer_in(w[1], "atom type", 1, INT32_MAX));
    const double diameter = number(w[2], "diameter");
    atom.record.density = number(w[3], "density");
    if (!(diameter > 0)) fail(fmt::format("atom {}: diameter must be > 0 (got {})", id, diameter));
    if (!(atom.record.density > 0))
        fail(fmt::format("atom {}: density must be > 0 (got {})", id, atom.record.density));
    atom.record.radius = diameter / 2.0;
    atom.record.x = number(w[4], "x");
    atom.record.y = number(w[5], "y");
    const double z = number(w[6], "z");
    if (z != 0.0) fail(fmt::format("atom {}: z must be 0 in a 2d state (got {})", id, z));
    if (w.size() == 10) {
        atom.image_x = static_cast<int>(integer_in(w[7], "image flag ix", INT32_MIN, INT32_MAX));
        atom.image_y = static_cast<int>(integer_in(w[8], "image flag iy", INT32_MIN, INT32_MAX));
    }
    atom.record.fixed = wall_types_.contains(atom.type);
    if (!atoms_.emplace(id, atom).second) fail(fmt::format("atom id {} appears twice", id));
}

void Parser::velocity_line(const Line& line) {
    const auto& w = line.words;
    if (w.size() != 7)
        fail(
            fmt::format("Velocities (sphere): expected 7 columns 'id vx vy vz wx wy wz', "
                        "found {}",
                        w.size()));
    const std::int64_t id = integer(w[0], "atom id");
    const auto it = atoms_.find(id);
    if (it == atoms_.end()) fail(fmt::format("Velocities: no atom with id {}", id));
    it->second.record.vx = number(w[1], "vx");
    it->second.record.vy = number(w[2], "vy");
    it->second.record.omega = number(w[6], "wz");  // rotation in the x-y plane
}

void Parser::check_limit(std::int64_t atoms) const {
    if (atoms > 0 && static_cast<std::uint64_t>(atoms) > limit_.max_rows)
        fail(fmt::format("{} atoms, more than {}: {}", atoms, limit_.max_rows, limit_.reason));
}

LammpsData Parser::parse(std::istream& in, std::vector<std::size_t>* lines) {
    std::string text;
    bool title = true;
    while (std::getline(in, text)) {
        ++at_.line;
        if (title) {  // the first line is always a free-form title
            title = false;
            continue;
        }
        const Line line = split_line(text);
        if (line.words.empty()) continue;
        if (section_.empty() && is_header_keyword_line(line)) {
            header_line(line);
        } else if (starts_with_letter(line)) {
            section_line(line);
        } else if (section_.empty()) {
            header_line(line);
        } else if (section_ == "Atoms") {
            atom_line(line);
        } else if (section_ == "Velocities") {
            velocity_line(line);
        }
        // Masses, Pair Coeffs and other sections are skipped.
    }
    if (!have_atoms_) {
        throw InputError(
            fmt::format("{}: no 'Atoms # sphere' section (is this a LAMMPS data "
                        "file?)",
                        at_.source));
    }
    if (atom_count_ && *atom_count_ != static_cast<std::int64_t>(atoms_.size()))
        throw InputError(fmt::format("{}: header says {} atoms, the Atoms section has {}",
                                     at_.source, *atom_count_, atoms_.size()));
    if (atoms_.empty()) throw InputError(fmt::format("{}: no atoms", at_.source));

    LammpsData data;
    data.box = box_;
    const double lx = box_.xhi - box_.xlo;
    const double ly = box_.yhi - box_.ylo;
    for (auto& [id, atom] : atoms_) {  // std::map: ascending id
        if (atom.image_x != 0) atom.record.x += atom.image_x * lx;
        if (atom.image_y != 0) atom.record.y += atom.image_y * ly;
        data.ids.push_back(id);
        data.types.push_back(atom.type);
        data.particles.push_back(atom.record);
        if (lines) lines->push_back(atom.line);
    }
    return data;
}

}  // namespace

LammpsData parse_lammps_data(std::istream& in, std::string_view source_name,
                             const std::set<int>& wall_types) {
    return Parser(source_name, wall_types, RowLimit{}).parse(in, nullptr);
}

ParticleFile parse_lammps_state(std::istream& in, std::string_view source_name,
                                const RowLimit& limit, const std::set<int>& wall_types) {
    ParticleFile file;
    file.source = std::string(source_name);
    LammpsData data = Parser(source_name, wall_types, limit).parse(in, &file.lines);
    file.particles = std::move(data.particles);
    file.ids = std::move(data.ids);
    file.box = std::array<double, 4>{data.box.xlo, data.box.xhi, data.box.ylo, data.box.yhi};
    return file;
}

ParticleFile read_lammps_state(const std::filesystem::path& path, const RowLimit& limit,
                               const std::set<int>& wall_types) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(fmt::format("{}: cannot read LAMMPS data file ({})", path.string(),
                                     std::strerror(errno)));
    return parse_lammps_state(in, path.string(), limit, wall_types);
}

LammpsData read_lammps_data(const std::filesystem::path& path, const std::set<int>& wall_types) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(fmt::format("{}: cannot read LAMMPS data file ({})", path.string(),
                                     std::strerror(errno)));
    return parse_lammps_data(in, path.string(), wall_types);
}

void write_lammps_data(std::ostream& out, const LammpsData& data) {
    if (data.ids.size() != data.particles.size() || data.types.size() != data.particles.size())
        throw std::invalid_argument("write_lammps_data: ids, types and particles differ in size");
    for (const auto& p : data.particles)
        if (!(p.density > 0))
            throw std::invalid_argument("write_lammps_data: a particle has density <= 0");
    const auto& b = data.box;
    const int type_count =
        data.types.empty() ? 1
                           : std::max(1, *std::max_element(data.types.begin(), data.types.end()));
    out << "LAMMPS data file written by granpipe (atom_style sphere, 2d: z = 0, SI units)\n\n"
        << data.particles.size() << " atoms\n"
        << type_count << " atom types\n\n"
        << format_double(b.xlo) << ' ' << format_double(b.xhi) << " xlo xhi\n"
        << format_double(b.ylo) << ' ' << format_double(b.yhi) << " ylo yhi\n"
        << format_double(b.zlo) << ' ' << format_double(b.zhi) << " zlo zhi\n\n"
        << "Atoms # sphere\n\n";
    for (std::size_t i = 0; i < data.particles.size(); ++i) {
        const auto& p = data.particles[i];
        out << data.ids[i] << ' ' << data.types[i] << ' ' << format_double(2.0 * p.radius) << ' '
            << format_double(p.density) << ' ' << format_double(p.x) << ' ' << format_double(p.y)
            << " 0 0 0 0\n";
    }
    out << "\nVelocities\n\n";
    for (std::size_t i = 0; i < data.particles.size(); ++i) {
        const auto& p = data.particles[i];
        out << data.ids[i] << ' ' << format_double(p.vx) << ' ' << format_double(p.vy) << " 0 0 0 "
            << format_double(p.omega) << '\n';
    }
}

void write_lammps_data(const std::filesystem::path& path, const LammpsData& data) {
    AtomicFile file(path);
    write_lammps_data(file.stream(), data);
    file.commit();
}

namespace {

/// The lowest edge of a disc at `centre` with `radius`, below the centre even when the
/// radius is lost in rounding.
double edge_below(double centre, double radius) {
    const double edge = centre - radius;
    return edge < centre ? edge : std::nextafter(centre, -std::numeric_limits<double>::infinity());
}

double edge_above(double centre, double radius) {
    const double edge = centre + radius;
    return edge > centre ? edge : std::nextafter(centre, std::numeric_limits<double>::infinity());
}

}  // namespace

LammpsBox enclose_particles(LammpsBox box, const ParticleTable& particles) {
    for (const ParticleRecord& p : particles) {
        box.ylo = std::min(box.ylo, edge_below(p.y, p.radius));
        box.yhi = std::max(box.yhi, edge_above(p.y, p.radius));
        box.zlo = std::min(box.zlo, edge_below(0.0, p.radius));
        box.zhi = std::max(box.zhi, edge_above(0.0, p.radius));
    }
    return box;
}

LammpsData make_lammps_data(const ParticleTable& particles, const LammpsBox& box,
                            double default_density_kg_m3, int grain_type, int wall_type) {
    LammpsData data;
    data.box = enclose_particles(box, particles);
    data.particles = particles;
    data.ids.resize(particles.size());
    std::iota(data.ids.begin(), data.ids.end(), std::int64_t{1});
    for (auto& p : data.particles) {
        data.types.push_back(p.fixed ? wall_type : grain_type);
        if (p.density == 0.0) p.density = default_density_kg_m3;
    }
    return data;
}

}  // namespace granpipe
