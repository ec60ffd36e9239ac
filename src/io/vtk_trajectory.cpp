// VTK XML PolyData frames (.vtp, zlib-compressed appended data), the static walls once,
// and their ParaView collection (.pvd).
#include "io/vtk_trajectory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/markup_text.hpp"
#include "io/number_text.hpp"
#include "io/vtk_appended.hpp"

namespace granpipe {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kFrameSuffix = ".vtp";

std::string xml_unescape(std::string_view text) {
    static const std::pair<std::string_view, char> kEntities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        bool replaced = false;
        for (const auto& [entity, c] : kEntities) {
            if (text.substr(i, entity.size()) == entity) {
                out += c;
                i += entity.size();
                replaced = true;
                break;
            }
        }
        if (!replaced) out += text[i++];
    }
    return out;
}

/// The step of `<basename>_<digits>.vtp`, or nullopt for any other name.
std::optional<std::int64_t> frame_step(std::string_view name, std::string_view basename) {
    if (name.size() <= basename.size() + 1 + kFrameSuffix.size()) return std::nullopt;
    if (name.substr(0, basename.size()) != basename || name[basename.size()] != '_')
        return std::nullopt;
    if (!name.ends_with(kFrameSuffix)) return std::nullopt;
    const auto digits =
        name.substr(basename.size() + 1, name.size() - basename.size() - 1 - kFrameSuffix.size());
    if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return std::nullopt;
    return parse_int64(digits);
}

/// The value of `attribute="..."` inside one tag's text, unescaped.
std::optional<std::string> attribute(std::string_view tag, std::string_view name) {
    const std::string key = fmt::format(" {}=\"", name);
    const auto start = tag.find(key);
    if (start == std::string_view::npos) return std::nullopt;
    const auto value_start = start + key.size();
    const auto end = tag.find('"', value_start);
    if (end == std::string_view::npos) return std::nullopt;
    return xml_unescape(tag.substr(value_start, end - value_start));
}

std::string read_whole_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return {};
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string read_head(const fs::path& path, std::size_t max_chars) {
    std::ifstream in(path, std::ios::binary);
    std::string text(max_chars, '\0');
    in.read(text.data(), static_cast<std::streamsize>(max_chars));
    text.resize(static_cast<std::size_t>(in.gcount()));
    return text;
}

/// file name -> time (s) for every DataSet of an existing collection; empty if there is
/// none. Only our own .pvd files are read, so a plain scan of the tags is enough.
std::map<std::string, double> collection_times(const fs::path& pvd) {
    std::map<std::string, double> times;
    const std::string text = read_whole_text(pvd);
    for (std::size_t pos = text.find("<DataSet"); pos != std::string::npos;
         pos = text.find("<DataSet", pos + 1)) {
        const auto end = text.find('>', pos);
        if (end == std::string::npos) break;
        const std::string_view tag(text.data() + pos, end - pos);
        const auto file = attribute(tag, "file");
        const auto time = attribute(tag, "timestep");
        if (!file || !time) continue;
        if (const auto t = parse_double(*time)) times[*file] = *t;
    }
    return times;
}

/// The FieldData TimeValue (s) near the top of a .vtp we wrote.
std::optional<double> frame_time(const fs::path& vtp) {
    const std::string head = read_head(vtp, 4096);
    const auto name = head.find("Name=\"TimeValue\"");
    if (name == std::string::npos) return std::nullopt;
    const auto open_end = head.find('>', name);
    if (open_end == std::string::npos) return std::nullopt;
    const auto close = head.find('<', open_end);
    if (close == std::string::npos) return std::nullopt;
    return parse_double(std::string_view(head).substr(open_end + 1, close - open_end - 1));
}

void remove_file(const fs::path& path) {
    std::error_code ec;
    fs::remove(path, ec);
    if (ec) throw std::system_error(ec, "cannot remove '" + path.string() + "'");
}

// --- one set of particles as VTK XML PolyData, appended binary data -----------------

std::string data_array_tag(std::string_view type, std::string_view name, int components,
                           std::uint64_t offset) {
    const std::string width =
        components > 1 ? fmt::format(" NumberOfComponents=\"{}\"", components) : std::string();
    return fmt::format(
        "        <DataArray type=\"{}\" Name=\"{}\"{} format=\"appended\" offset=\"{}\"/>\n", type,
        name, width, offset);
}

/// The arrays of one Piece, compressed into one appended block as they are added.
class PieceArrays {
  public:
    explicit PieceArrays(std::size_t n) : n_(n) {}

    /// Adds the array whose row i `append_row(raw, i)` writes; returns its tag.
    template <typename AppendRow>
    std::string add(std::string_view type, std::string_view name, int components,
                    AppendRow append_row) {
        raw_.clear();
        for (std::size_t i = 0; i < n_; ++i) append_row(raw_, i);
        return data_array_tag(type, name, components, data_.append(raw_));
    }

    const std::string& appended() const { return data_.bytes(); }

  private:
    std::size_t n_;
    std::string raw_;
    VtkAppendedData data_;
};

/// The time and step of a frame, ASCII in FieldData so that resume() reads them back
/// without decompressing anything.
struct FrameStamp {
    std::int64_t step = 0;
    double time_s = 0.0;
};

std::string field_data(const FrameStamp& stamp) {
    return fmt::format(
        "    <FieldData>\n"
        "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
        "format=\"ascii\">{}</DataArray>\n"
        "      <DataArray type=\"Int64\" Name=\"step\" NumberOfTuples=\"1\" "
        "format=\"ascii\">{}</DataArray>\n"
        "    </FieldData>\n",
        format_double(stamp.time_s), stamp.step);
}

std::string polydata_text(const ParticleTable& particles, std::span<const std::uint32_t> ids,
                          const std::optional<FrameStamp>& stamp) {
    const std::size_t n = particles.size();
    const auto& p = particles;
    PieceArrays arrays(n);
    std::string point_data;
    point_data += arrays.add("Int64", "id", 1, [&](std::string& raw, std::size_t i) {
        append_int64(raw, ids.empty() ? static_cast<std::int64_t>(i) : ids[i]);
    });
    point_data += arrays.add("Int32", "kind", 1, [&](std::string& raw, std::size_t i) {
        append_int32(raw, p[i].fixed ? 1 : 0);
    });
    point_data += arrays.add("Float64", "radius", 1, [&](std::string& raw, std::size_t i) {
        append_float64(raw, p[i].radius);
    });
    point_data += arrays.add("Float64", "velocity", 3, [&](std::string& raw, std::size_t i) {
        append_float64(raw, p[i].vx);
        append_float64(raw, p[i].vy);
        append_float64(raw, 0.0);
    });
    point_data += arrays.add("Float64", "omega", 1, [&](std::string& raw, std::size_t i) {
        append_float64(raw, p[i].omega);
    });
    point_data +=
        arrays.add("Float64", "angular_velocity", 3, [&](std::string& raw, std::size_t i) {
            append_float64(raw, 0.0);
            append_float64(raw, 0.0);
            append_float64(raw, p[i].omega);
        });
    point_data += arrays.add("Float64", "angle", 1, [&](std::string& raw, std::size_t i) {
        append_float64(raw, p[i].angle);
    });
    const std::string points =
        arrays.add("Float64", "Points", 3, [&](std::string& raw, std::size_t i) {
            append_float64(raw, p[i].x);
            append_float64(raw, p[i].y);
            append_float64(raw, 0.0);
        });
    // One vertex cell per grain, so ParaView renders the points without a filter.
    std::string verts;
    verts += arrays.add("Int64", "connectivity", 1, [](std::string& raw, std::size_t i) {
        append_int64(raw, static_cast<std::int64_t>(i));
    });
    verts += arrays.add("Int64", "offsets", 1, [](std::string& raw, std::size_t i) {
        append_int64(raw, static_cast<std::int64_t>(i + 1));
    });

    std::string out;
    out.reserve(4096 + arrays.appended().size());
    out += "<?xml version=\"1.0\"?>\n";
    out +=
        "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">\n";
    out += "  <PolyData>\n";
    if (stamp) out += field_data(*stamp);
    out += fmt::format(
        "    <Piece NumberOfPoints=\"{0}\" NumberOfVerts=\"{0}\" NumberOfLines=\"0\" "
        "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
        n);
    out += "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
    out += point_data;
    out += "      </PointData>\n";
    out += "      <Points>\n" + points + "      </Points>\n";
    out += "      <Verts>\n" + verts + "      </Verts>\n";
    out += "    </Piece>\n";
    out += "  </PolyData>\n";
    out += "  <AppendedData encoding=\"raw\">\n   _";
    out += arrays.appended();
    out += "\n  </AppendedData>\n";
    out += "</VTKFile>\n";
    return out;
}

/// The particles of `table` (with their ids) that are fixed, or that move.
struct Split {
    ParticleTable moving, fixed;
    std::vector<std::uint32_t> moving_ids, fixed_ids;
};

Split split_fixed(const ParticleTable& table, std::span<const std::uint32_t> ids) {
    Split s;
    for (std::size_t i = 0; i < table.size(); ++i) {
        const std::uint32_t id = ids.empty() ? static_cast<std::uint32_t>(i) : ids[i];
        (table[i].fixed ? s.fixed : s.moving).push_back(table[i]);
        (table[i].fixed ? s.fixed_ids : s.moving_ids).push_back(id);
    }
    return s;
}

bool same_place(const ParticleTable& a, const ParticleTable& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](const ParticleRecord& p, const ParticleRecord& q) {
                          return p.x == q.x && p.y == q.y && p.radius == q.radius;
                      });
}

}  // namespace

std::string VtkTrajectoryWriter::frame_file_name(std::string_view basename, std::int64_t step) {
    return fmt::format("{}_{:010d}{}", basename, step, kFrameSuffix);
}

VtkTrajectoryWriter::VtkTrajectoryWriter(std::filesystem::path directory, std::string basename)
    : VtkTrajectoryWriter(std::move(directory), std::move(basename),
                          std::numeric_limits<std::int64_t>::min()) {}

VtkTrajectoryWriter::VtkTrajectoryWriter(std::filesystem::path directory, std::string basename,
                                         std::int64_t keep_up_to_step)
    : directory_(std::move(directory)), basename_(std::move(basename)) {
    if (basename_.empty() || basename_.find('/') != std::string::npos)
        throw std::invalid_argument(
            "VtkTrajectoryWriter: basename must be a plain file name, got '" + basename_ + "'");
    fs::create_directories(directory_);
    adopt_existing_frames(keep_up_to_step);
    adopt_static_part(keep_up_to_step != std::numeric_limits<std::int64_t>::min());
    write_collection();
}

VtkTrajectoryWriter VtkTrajectoryWriter::resume(std::filesystem::path directory,
                                                std::string basename, std::int64_t up_to_step) {
    return VtkTrajectoryWriter(std::move(directory), std::move(basename), up_to_step);
}

std::filesystem::path VtkTrajectoryWriter::collection_path() const {
    return directory_ / (basename_ + ".pvd");
}

std::string VtkTrajectoryWriter::static_file_name(std::string_view basename) {
    return fmt::format("{}_walls{}", basename, kFrameSuffix);
}

void VtkTrajectoryWriter::adopt_static_part(bool resuming) {
    const fs::path file = directory_ / static_file_name(basename_);
    remove_file(AtomicFile::temp_path_for(file));
    if (!resuming) remove_file(file);
    has_static_part_ = fs::exists(file);
}

void VtkTrajectoryWriter::write_static_part(const ParticleTable& fixed,
                                            std::span<const std::uint32_t> ids) {
    if (static_particles_) {
        if (!same_place(fixed, *static_particles_))
            throw std::logic_error(fmt::format(
                "VtkTrajectoryWriter: the fixed particles changed ({} written once, {} now)",
                static_particles_->size(), fixed.size()));
        return;
    }
    // Written again by the first frame after a resume: the same walls, the same bytes.
    const fs::path file = directory_ / static_file_name(basename_);
    if (fixed.empty())
        remove_file(file);
    else
        write_file_atomically(file, polydata_text(fixed, ids, std::nullopt));
    has_static_part_ = !fixed.empty();
    static_particles_ = fixed;
}

void VtkTrajectoryWriter::adopt_existing_frames(std::int64_t keep_up_to_step) {
    const auto old_times = collection_times(collection_path());
    const std::string pvd_temp = AtomicFile::temp_path_for(collection_path()).filename().string();
    for (const auto& entry : fs::directory_iterator(directory_)) {
        const std::string name = entry.path().filename().string();
        if (name == pvd_temp) {
            remove_file(entry.path());
            continue;
        }
        // A crash while writing a frame leaves `<frame>.vtp.part`.
        const bool leftover = name.ends_with(".part");
        const auto step = frame_step(
            leftover ? std::string_view(name).substr(0, name.size() - 5) : name, basename_);
        if (!step) continue;
        if (leftover || *step > keep_up_to_step) {
            remove_file(entry.path());
            continue;
        }
        std::optional<double> time;
        if (const auto it = old_times.find(name); it != old_times.end()) time = it->second;
        if (!time) time = frame_time(entry.path());
        if (!time)
            throw InputError(fmt::format("{}: no time (TimeValue) to resume the trajectory from",
                                         entry.path().string()));
        frames_.push_back({*step, *time, name});
    }
    std::sort(frames_.begin(), frames_.end(),
              [](const Frame& a, const Frame& b) { return a.step < b.step; });
}

void VtkTrajectoryWriter::write_collection() const {
    std::string text = "<?xml version=\"1.0\"?>\n";
    text += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
    text += "  <Collection>\n";
    // ParaView's reader takes the data sets whose timestep matches the time shown, so the
    // walls are listed at every time; it reads their file once and keeps it.
    const std::string walls = escape_markup(static_file_name(basename_));
    for (const auto& frame : frames_) {
        const std::string time = format_double(frame.time_s);
        text += fmt::format(
            "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" name=\"grains\" "
            "file=\"{}\"/>\n",
            time, escape_markup(frame.file));
        if (has_static_part_)
            text += fmt::format(
                "    <DataSet timestep=\"{}\" group=\"\" part=\"1\" name=\"walls\" "
                "file=\"{}\"/>\n",
                time, walls);
    }
    text += "  </Collection>\n";
    text += "</VTKFile>\n";
    write_file_atomically(collection_path(), text);
}

void VtkTrajectoryWriter::write_frame(std::int64_t step, double time_s,
                                      const ParticleTable& particles,
                                      std::span<const std::uint32_t> ids) {
    if (finished_) throw std::logic_error("VtkTrajectoryWriter::write_frame after finish()");
    if (!ids.empty() && ids.size() != particles.size())
        throw std::invalid_argument(fmt::format("VtkTrajectoryWriter: {} ids for {} particles",
                                                ids.size(), particles.size()));
    if (step < 0)
        throw std::invalid_argument(fmt::format("VtkTrajectoryWriter: step {} < 0", step));
    if (!frames_.empty() && step <= frames_.back().step)
        throw std::invalid_argument(fmt::format(
            "VtkTrajectoryWriter: step {} does not follow step {}", step, frames_.back().step));
    if (!std::isfinite(time_s))
        throw std::invalid_argument("VtkTrajectoryWriter: time is not finite");

    const Split split = split_fixed(particles, ids);
    write_static_part(split.fixed, split.fixed_ids);
    Frame frame{step, time_s, frame_file_name(basename_, step)};
    write_file_atomically(directory_ / frame.file,
                          polydata_text(split.moving, split.moving_ids, FrameStamp{step, time_s}));
    frames_.push_back(std::move(frame));
    write_collection();
}

void VtkTrajectoryWriter::finish() {
    finished_ = true;
}

}  // namespace granpipe
