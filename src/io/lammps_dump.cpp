// LAMMPS text dump writer (streamed, crash-tolerant, resumable) and reader.
#include "io/lammps_dump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <fstream>
#include <istream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <unordered_map>
#include <utility>

#include "core/error.hpp"
#include "io/column_map.hpp"
#include "io/lammps_data.hpp"
#include "io/number_text.hpp"
#include "io/text_location.hpp"

namespace granpipe {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kAtomsHeader = "ITEM: ATOMS id type radius x y z vx vy vz omegaz angle";

std::vector<std::string_view> split_words(std::string_view text) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r')) ++i;
        const std::size_t start = i;
        while (i < text.size() && text[i] != ' ' && text[i] != '\t' && text[i] != '\r') ++i;
        if (i > start) words.push_back(text.substr(start, i - start));
    }
    return words;
}

/// Reads frames one at a time. In tolerant mode (resuming a crashed dump) input that
/// ends inside a frame, or a last line without its newline, ends the dump quietly;
/// otherwise it is an error.
class DumpParser {
  public:
    DumpParser(std::istream& in, std::string_view source, bool tolerate_cut_tail,
               const RowLimit& limit = {}, bool radius_required = false)
        : in_(in),
          at_{std::string(source), 0},
          tolerant_(tolerate_cut_tail),
          limit_(limit),
          radius_required_(radius_required) {}

    /// The next frame, or nullopt at the end. With `raw`, the frame's lines are
    /// appended to it exactly as read (each with its newline).
    std::optional<LammpsDumpFrame> next(std::string* raw);

  private:
    [[noreturn]] void fail(const std::string& message) const { at_.fail(message); }
    /// The next line; false at the end of the input (or at a cut-off last line in
    /// tolerant mode).
    bool read_line();
    /// A line inside a frame: the end of the input is an error unless tolerant.
    bool frame_line(std::string_view expected);
    void expect_item(std::string_view item);
    double number(std::string_view word, std::string_view what) const {
        return at_.number(word, what);
    }
    std::int64_t integer(std::string_view word, std::string_view what) const {
        return at_.integer(word, what);
    }
    bool read_atoms(LammpsDumpFrame& frame, std::size_t count);

    std::istream& in_;
    TextLocation at_;  // source name and current line
    bool tolerant_;
    RowLimit limit_;
    bool radius_required_;
    std::string line_;
    std::string* raw_ = nullptr;
};

bool DumpParser::read_line() {
    if (!std::getline(in_, line_)) return false;
    ++at_.line;
    // getline sets eof when the last line has no newline: a crash cut it short.
    if (tolerant_ && in_.eof()) return false;
    if (raw_) {
        *raw_ += line_;
        *raw_ += '\n';
    }
    return true;
}

bool DumpParser::frame_line(std::string_view expected) {
    if (read_line()) return true;
    if (!tolerant_) {
        ++at_.line;
        fail(fmt::format("the file ends inside a frame (expected {})", expected));
    }
    return false;
}

void DumpParser::expect_item(std::string_view item) {
    if (trim_blanks(line_) != item) fail(fmt::format("expected '{}', found '{}'", item, line_));
}

std::optional<LammpsDumpFrame> DumpParser::next(std::string* raw) {
    raw_ = raw;
    do {  // blank lines between frames are harmless
        if (!read_line()) return std::nullopt;
    } while (trim_blanks(line_).empty());

    LammpsDumpFrame frame;
    expect_item("ITEM: TIMESTEP");
    if (!frame_line("the timestep")) return std::nullopt;
    frame.step = integer(trim_blanks(line_), "timestep");
    if (!frame_line("'ITEM: NUMBER OF ATOMS'")) return std::nullopt;
    expect_item("ITEM: NUMBER OF ATOMS");
    if (!frame_line("the number of atoms")) return std::nullopt;
    const std::int64_t count = at_.integer_in(trim_blanks(line_), "number of atoms", 0, INT64_MAX);
    if (static_cast<std::uint64_t>(count) > limit_.max_rows)
        fail(fmt::format("{} atoms, more than {}: {}", count, limit_.max_rows, limit_.reason));

    if (!frame_line("'ITEM: BOX BOUNDS'")) return std::nullopt;
    if (!trim_blanks(line_).starts_with("ITEM: BOX BOUNDS"))
        fail(fmt::format("expected 'ITEM: BOX BOUNDS', found '{}'", line_));
    if (line_.find("xy") != std::string::npos) fail("triclinic boxes (xy xz yz) are not supported");
    for (int axis = 0; axis < 3; ++axis) {
        if (!frame_line("a box bounds line 'lo hi'")) return std::nullopt;
        const auto w = split_words(line_);
        if (w.size() != 2) fail(fmt::format("box bounds: expected 'lo hi', found '{}'", line_));
        const double lo = number(w[0], "box lower bound"), hi = number(w[1], "box upper bound");
        if (!(lo < hi)) fail(fmt::format("box bounds: lower {} must be below upper {}", lo, hi));
        if (axis < 2) {
            frame.box[2 * axis] = lo;
            frame.box[2 * axis + 1] = hi;
        }
    }
    if (!read_atoms(frame, static_cast<std::size_t>(count))) return std::nullopt;
    return frame;
}

enum DumpColumn { kId, kType, kX, kY, kRadius, kVx, kVy, kOmega, kAngle, kZ, kVz, kDumpColumns };

/// The columns of an `ITEM: ATOMS` line the reader knows (z and vz, always 0 in 2D, are
/// known so that granpipe's own dumps warn of nothing).
std::array<KnownColumn, kDumpColumns> dump_columns(bool radius_required) {
    return {{{"id", true},
             {"type", true},
             {"x", true},
             {"y", true},
             {"radius", radius_required},
             {"vx", false},
             {"vy", false},
             {"omegaz", false},
             {"angle", false},
             {"z", false},
             {"vz", false}}};
}

bool DumpParser::read_atoms(LammpsDumpFrame& frame, std::size_t count) {
    if (!frame_line("'ITEM: ATOMS ...'")) return false;
    const auto header = split_words(line_);
    if (header.size() < 2 || header[0] != "ITEM:" || header[1] != "ATOMS")
        fail(fmt::format("expected 'ITEM: ATOMS <columns>', found '{}'", line_));
    // Column positions are resolved now: the header's words live in line_, which the
    // atom lines overwrite.
    const auto known = dump_columns(radius_required_);
    const std::vector<std::string_view> names(header.begin() + 2, header.end());
    const ColumnMap columns(names, known, fmt::format("{}:{}: ITEM: ATOMS", at_.source, at_.line));
    if (const auto w = columns.warning(fmt::format("{}:{}", at_.source, at_.line)))
        frame.warnings.push_back(*w);

    // Reserve no more than a modest frame: the count is the file's word until the
    // atom lines are there.
    const std::size_t reserve = std::min<std::size_t>(count, std::size_t{1} << 16);
    frame.id.reserve(reserve);
    frame.type.reserve(reserve);
    frame.particles.reserve(reserve);
    frame.line.reserve(reserve);
    for (std::size_t i = 0; i < count; ++i) {
        if (!frame_line(fmt::format("atom {} of {}", i + 1, count))) return false;
        const auto w = split_words(line_);
        if (w.size() != columns.width())
            fail(
                fmt::format("atom line: expected {} columns, found {}", columns.width(), w.size()));
        const auto value = [&](std::size_t c) {
            const auto f = columns.field(c);
            return f ? number(w[*f], known[c].name) : 0.0;
        };
        const int type = static_cast<int>(
            at_.integer_in(w[columns.required_field(kType)], "atom type", 1, INT32_MAX));
        ParticleRecord p;
        p.x = value(kX);
        p.y = value(kY);
        p.radius = value(kRadius);
        if (radius_required_ && !(p.radius > 0))
            fail(fmt::format("radius must be > 0 (got {})", p.radius));
        p.vx = value(kVx);
        p.vy = value(kVy);
        p.omega = value(kOmega);
        p.angle = value(kAngle);
        p.fixed = type == kDumpWallType;
        frame.id.push_back(at_.integer_in(w[columns.required_field(kId)], "atom id", 1, INT64_MAX));
        frame.type.push_back(type);
        frame.particles.push_back(p);
        frame.line.push_back(at_.line);
    }
    return true;
}

[[noreturn]] void throw_write_error(const fs::path& path) {
    throw std::system_error(errno ? errno : EIO, std::generic_category(),
                            "cannot write '" + path.string() + "'");
}

/// Half the thickness of the box in z: OVITO draws the cell, so keep it grain-sized.
double half_thickness(const ParticleTable& particles, double box_ylo, double box_yhi) {
    double r = 0.0;
    for (const auto& p : particles) r = std::max(r, p.radius);
    if (r > 0.0) return r;
    if (box_yhi > box_ylo) return 0.5 * (box_yhi - box_ylo);
    return 0.5;
}

}  // namespace

LammpsDumpWriter::LammpsDumpWriter(std::filesystem::path file) : out_(std::move(file)) {}

void LammpsDumpWriter::write_frame(std::int64_t step, const ParticleTable& particles,
                                   std::span<const std::uint32_t> ids, double box_xlo,
                                   double box_xhi, double box_ylo, double box_yhi) {
    if (finished_) throw std::logic_error("LammpsDumpWriter::write_frame after finish()");
    if (!ids.empty() && ids.size() != particles.size())
        throw std::invalid_argument(
            fmt::format("LammpsDumpWriter: {} ids for {} particles", ids.size(), particles.size()));
    if (last_step_ && step <= *last_step_)
        throw std::invalid_argument(
            fmt::format("LammpsDumpWriter: step {} does not follow step {}", step, *last_step_));

    const double h = half_thickness(particles, box_ylo, box_yhi);
    // LAMMPS' read_dump drops atoms outside the fixed y bounds: grow them to enclose
    // every particle with its radius.
    const LammpsBox box =
        enclose_particles(LammpsBox{box_xlo, box_xhi, box_ylo, box_yhi, -h, h}, particles);
    std::string text = fmt::format(
        "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS pp ff pp\n{} {}\n{} "
        "{}\n{} {}\n{}\n",
        step, particles.size(), format_double(box.xlo), format_double(box.xhi),
        format_double(box.ylo), format_double(box.yhi), format_double(box.zlo),
        format_double(box.zhi), kAtomsHeader);
    text.reserve(text.size() + particles.size() * 160);
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const auto& p = particles[i];
        const std::int64_t id = (ids.empty() ? static_cast<std::int64_t>(i) : ids[i]) + 1;
        text += fmt::format("{} {} {} {} {} 0 {} {} 0 {} {}\n", id,
                            p.fixed ? kDumpWallType : kDumpGrainType, format_double(p.radius),
                            format_double(p.x), format_double(p.y), format_double(p.vx),
                            format_double(p.vy), format_double(p.omega), format_double(p.angle));
    }
    // Whole frames, flushed: after a crash the .part ends at a frame boundary or inside
    // the last frame, which resume() drops.
    out_.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
    out_.stream().flush();
    if (!out_.stream()) throw_write_error(out_.temp_path());
    last_step_ = step;
}

void LammpsDumpWriter::finish() {
    if (finished_) return;
    out_.commit();
    finished_ = true;
}

LammpsDumpWriter LammpsDumpWriter::resume(const std::filesystem::path& file,
                                          std::int64_t up_to_step) {
    // A crashed run's `.part` is newer than a finished `<file>`. It is moved aside
    // (to `.resume`) before the new `.part` is opened; a crash during resume leaves the
    // `.resume`, which is then the newest copy.
    fs::path resume_copy = file;
    resume_copy += ".resume";
    const fs::path part = AtomicFile::temp_path_for(file);
    fs::path source;
    if (fs::exists(resume_copy)) {
        source = resume_copy;
    } else if (fs::exists(part)) {
        fs::rename(part, resume_copy);
        source = resume_copy;
    } else if (fs::exists(file)) {
        source = file;
    }

    LammpsDumpWriter writer(file);
    if (source.empty()) return writer;
    {
        std::ifstream in(source, std::ios::binary);
        if (!in)
            throw InputError(fmt::format("{}: cannot read the dump to resume", source.string()));
        DumpParser parser(in, source.string(), /*tolerate_cut_tail=*/true);
        std::string raw;
        while (true) {
            raw.clear();
            const auto frame = parser.next(&raw);
            if (!frame || frame->step > up_to_step) break;
            writer.out_.stream().write(raw.data(), static_cast<std::streamsize>(raw.size()));
            writer.last_step_ = frame->step;
        }
    }
    writer.out_.stream().flush();
    if (!writer.out_.stream()) throw_write_error(writer.out_.temp_path());
    if (source == resume_copy) {
        sync_path(writer.out_.temp_path());  // the kept frames are durable before the copy goes
        fs::remove(resume_copy);
    }
    return writer;
}

std::vector<LammpsDumpFrame> parse_lammps_dump(std::istream& in, std::string_view source_name) {
    DumpParser parser(in, source_name, /*tolerate_cut_tail=*/false);
    std::vector<LammpsDumpFrame> frames;
    while (auto frame = parser.next(nullptr)) frames.push_back(std::move(*frame));
    return frames;
}

ParticleFile parse_lammps_dump_state(std::istream& in, std::string_view source_name,
                                     const RowLimit& limit) {
    DumpParser parser(in, source_name, /*tolerate_cut_tail=*/false, limit,
                      /*radius_required=*/true);
    std::optional<LammpsDumpFrame> last;
    while (auto frame = parser.next(nullptr)) last = std::move(frame);
    if (!last) throw InputError(fmt::format("{}: no frame (an empty dump)", source_name));
    if (last->particles.empty())
        throw InputError(
            fmt::format("{}: the last frame (step {}) has no atoms", source_name, last->step));
    ParticleFile file;
    file.source = std::string(source_name);
    file.particles = std::move(last->particles);
    file.ids = std::move(last->id);
    file.lines = std::move(last->line);
    file.warnings = std::move(last->warnings);
    file.box = std::array<double, 4>{last->box[0], last->box[1], last->box[2], last->box[3]};
    std::unordered_map<std::int64_t, std::size_t> line_of_id;
    for (std::size_t k = 0; k < file.ids.size(); ++k) {
        const auto [at, fresh] = line_of_id.emplace(file.ids[k], file.lines[k]);
        if (!fresh)
            throw InputError(fmt::format("{}: atom id {} appears twice (first at line {})",
                                         file.where(k), file.ids[k], at->second));
    }
    return file;
}

ParticleFile read_lammps_dump_state(const std::filesystem::path& path, const RowLimit& limit) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open the dump file", path.string()));
    return parse_lammps_dump_state(in, path.string(), limit);
}

std::vector<LammpsDumpFrame> read_lammps_dump(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open the dump file", path.string()));
    return parse_lammps_dump(in, path.string());
}

}  // namespace granpipe
