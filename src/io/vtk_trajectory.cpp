// VTK XML PolyData frames (.vtp) and their ParaView collection (.pvd).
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
#include "io/number_text.hpp"

namespace granpipe {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kFrameSuffix = ".vtp";

std::string xml_escape(std::string_view text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&apos;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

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

// --- one frame as VTK XML PolyData ------------------------------------------------

void open_array(std::string& out, std::string_view type, std::string_view name, int components) {
    out += fmt::format("        <DataArray type=\"{}\" Name=\"{}\"", type, name);
    if (components > 1) out += fmt::format(" NumberOfComponents=\"{}\"", components);
    out += " format=\"ascii\">\n";
}

void close_array(std::string& out) {
    out += "        </DataArray>\n";
}

template <typename ValueOf>
void scalar_array(std::string& out, std::string_view type, std::string_view name, std::size_t n,
                  ValueOf value_of) {
    open_array(out, type, name, 1);
    for (std::size_t i = 0; i < n; ++i) {
        out += "          ";
        out += value_of(i);
        out += '\n';
    }
    close_array(out);
}

/// A 3-component array; `row_of(p)` gives one particle's "a b c".
template <typename RowOf>
void vector_array(std::string& out, std::string_view name, const ParticleTable& particles,
                  RowOf row_of) {
    open_array(out, "Float64", name, 3);
    for (const auto& p : particles) {
        out += "          ";
        out += row_of(p);
        out += '\n';
    }
    close_array(out);
}

std::string frame_text(std::int64_t step, double time_s, const ParticleTable& particles,
                       std::span<const std::uint32_t> ids) {
    const std::size_t n = particles.size();
    const auto id_of = [&](std::size_t i) {
        return std::to_string(ids.empty() ? static_cast<std::uint32_t>(i) : ids[i]);
    };
    std::string out;
    out.reserve(256 + n * 200);
    out += "<?xml version=\"1.0\"?>\n";
    out += "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
    out += "  <PolyData>\n";
    out += "    <FieldData>\n";
    out += fmt::format(
        "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
        "format=\"ascii\">{}</DataArray>\n",
        format_double(time_s));
    out += fmt::format(
        "      <DataArray type=\"Int64\" Name=\"step\" NumberOfTuples=\"1\" "
        "format=\"ascii\">{}</DataArray>\n",
        step);
    out += "    </FieldData>\n";
    out += fmt::format(
        "    <Piece NumberOfPoints=\"{0}\" NumberOfVerts=\"{0}\" NumberOfLines=\"0\" "
        "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
        n);

    out += "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
    scalar_array(out, "Int64", "id", n, id_of);
    scalar_array(out, "Int32", "kind", n,
                 [&](std::size_t i) { return std::string(particles[i].fixed ? "1" : "0"); });
    scalar_array(out, "Float64", "radius", n,
                 [&](std::size_t i) { return format_double(particles[i].radius); });
    vector_array(out, "velocity", particles, [](const ParticleRecord& p) {
        return fmt::format("{} {} 0", format_double(p.vx), format_double(p.vy));
    });
    scalar_array(out, "Float64", "omega", n,
                 [&](std::size_t i) { return format_double(particles[i].omega); });
    vector_array(out, "angular_velocity", particles, [](const ParticleRecord& p) {
        return fmt::format("0 0 {}", format_double(p.omega));
    });
    scalar_array(out, "Float64", "angle", n,
                 [&](std::size_t i) { return format_double(particles[i].angle); });
    out += "      </PointData>\n";

    out += "      <Points>\n";
    vector_array(out, "Points", particles, [](const ParticleRecord& p) {
        return fmt::format("{} {} 0", format_double(p.x), format_double(p.y));
    });
    out += "      </Points>\n";

    // One vertex cell per grain, so ParaView renders the points without a filter.
    out += "      <Verts>\n";
    scalar_array(out, "Int64", "connectivity", n, [](std::size_t i) { return std::to_string(i); });
    scalar_array(out, "Int64", "offsets", n, [](std::size_t i) { return std::to_string(i + 1); });
    out += "      </Verts>\n";
    out += "    </Piece>\n";
    out += "  </PolyData>\n";
    out += "</VTKFile>\n";
    return out;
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
    write_collection();
}

VtkTrajectoryWriter VtkTrajectoryWriter::resume(std::filesystem::path directory,
                                                std::string basename, std::int64_t up_to_step) {
    return VtkTrajectoryWriter(std::move(directory), std::move(basename), up_to_step);
}

std::filesystem::path VtkTrajectoryWriter::collection_path() const {
    return directory_ / (basename_ + ".pvd");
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
    for (const auto& frame : frames_)
        text += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                            format_double(frame.time_s), xml_escape(frame.file));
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

    Frame frame{step, time_s, frame_file_name(basename_, step)};
    write_file_atomically(directory_ / frame.file, frame_text(step, time_s, particles, ids));
    frames_.push_back(std::move(frame));
    write_collection();
}

void VtkTrajectoryWriter::finish() {
    finished_ = true;
}

}  // namespace granpipe
