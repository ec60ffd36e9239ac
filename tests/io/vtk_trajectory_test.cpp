// VTK trajectories: every .vtp is well-formed XML with zlib-compressed appended arrays
// (decoded here, independently of the writer) that match NumberOfPoints; the walls are
// written once and listed at every time; the .pvd lists every frame with its time after
// each write; resume() keeps the frames up to a step and deletes the later ones.
#include "io/vtk_trajectory.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "io/number_text.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// --- a tiny XML checker, enough for the files we write -------------------------------

struct XmlElement {
    std::string name;
    std::map<std::string, std::string> attributes;
    std::string parent;  ///< name of the enclosing element
    std::string text;    ///< character data directly inside
};

struct XmlDocument {
    std::vector<XmlElement> elements;  ///< in document order
    std::vector<std::string> errors;   ///< empty: balanced and parsable

    std::vector<const XmlElement*> named(std::string_view name) const {
        std::vector<const XmlElement*> found;
        for (const auto& e : elements)
            if (e.name == name) found.push_back(&e);
        return found;
    }
};

std::map<std::string, std::string> parse_attributes(std::string_view text,
                                                    std::vector<std::string>& errors) {
    std::map<std::string, std::string> attributes;
    std::size_t i = 0;
    while (true) {
        while (i < text.size() && text[i] == ' ') ++i;
        if (i >= text.size()) break;
        const auto eq = text.find("=\"", i);
        const auto close = eq == std::string_view::npos ? eq : text.find('"', eq + 2);
        if (close == std::string_view::npos) {
            errors.push_back("bad attributes: " + std::string(text));
            break;
        }
        attributes[std::string(text.substr(i, eq - i))] =
            std::string(text.substr(eq + 2, close - eq - 2));
        i = close + 1;
    }
    return attributes;
}

/// Checks that tags are balanced and collects every element with its attributes.
XmlDocument parse_xml(const std::string& text) {
    XmlDocument doc;
    std::vector<std::size_t> open;  // indices into doc.elements
    std::size_t pos = 0;
    if (text.starts_with("<?xml")) pos = text.find("?>") + 2;
    while (true) {
        const auto lt = text.find('<', pos);
        const std::string between = text.substr(pos, lt == std::string::npos ? lt : lt - pos);
        if (!open.empty())
            doc.elements[open.back()].text += between;
        else if (between.find_first_not_of(" \n") != std::string::npos)
            doc.errors.push_back("text outside the root: " + between);
        if (lt == std::string::npos) break;
        const auto gt = text.find('>', lt);
        if (gt == std::string::npos) {
            doc.errors.push_back("unterminated tag");
            break;
        }
        std::string_view tag(text.data() + lt + 1, gt - lt - 1);
        pos = gt + 1;
        if (tag.starts_with('/')) {
            const std::string name(tag.substr(1));
            if (open.empty() || doc.elements[open.back()].name != name)
                doc.errors.push_back("unbalanced </" + name + ">");
            else
                open.pop_back();
            continue;
        }
        const bool self_closing = tag.ends_with('/');
        if (self_closing) tag.remove_suffix(1);
        const auto space = tag.find(' ');
        XmlElement element;
        element.name = std::string(tag.substr(0, space));
        if (space != std::string_view::npos)
            element.attributes = parse_attributes(tag.substr(space + 1), doc.errors);
        element.parent = open.empty() ? "" : doc.elements[open.back()].name;
        doc.elements.push_back(std::move(element));
        if (!self_closing) open.push_back(doc.elements.size() - 1);
    }
    if (!open.empty()) doc.errors.push_back("unclosed <" + doc.elements[open.back()].name + ">");
    return doc;
}

std::vector<std::string> words(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

// --- the appended, zlib-compressed data (VTK's vtkZLibDataCompressor, UInt64 header) ---

constexpr std::string_view kAppendedStart = "<AppendedData encoding=\"raw\">\n   _";
constexpr std::string_view kAppendedEnd = "\n  </AppendedData>\n</VTKFile>\n";

/// A .vtp split into its XML (with the appended element emptied) and the raw data.
struct VtpParts {
    std::string xml;
    std::string data;
};

VtpParts split_vtp(const std::string& text) {
    const auto start = text.find(kAppendedStart);
    EXPECT_NE(start, std::string::npos) << "no <AppendedData encoding=\"raw\">";
    EXPECT_TRUE(text.ends_with(kAppendedEnd)) << "the file does not end after the data";
    if (start == std::string::npos || !text.ends_with(kAppendedEnd)) return {text, {}};
    const std::size_t begin = start + kAppendedStart.size();
    return {text.substr(0, start) + "<AppendedData encoding=\"raw\"></AppendedData>\n</VTKFile>\n",
            text.substr(begin, text.size() - kAppendedEnd.size() - begin)};
}

std::uint64_t little_endian(std::string_view bytes) {
    std::uint64_t v = 0;
    for (std::size_t i = bytes.size(); i-- > 0;)
        v = (v << 8) | static_cast<unsigned char>(bytes[i]);
    return v;
}

/// One array's uncompressed bytes at `offset` of the data; `end` is set to the first
/// byte after it.
std::string inflate_array(const std::string& data, std::size_t offset, std::size_t& end) {
    const auto word = [&](std::size_t k) {
        return little_endian(std::string_view(data).substr(offset + 8 * k, 8));
    };
    EXPECT_LE(offset + 24, data.size());
    if (offset + 24 > data.size()) return {};
    const std::uint64_t blocks = word(0), block_size = word(1), last = word(2);
    EXPECT_EQ(block_size, 32768u);
    std::size_t at = offset + 24 + 8 * blocks;
    std::string raw;
    for (std::uint64_t b = 0; b < blocks; ++b) {
        const std::uint64_t compressed = word(3 + b);
        uLongf size = (b + 1 == blocks && last != 0) ? last : block_size;
        const uLongf expected = size;
        std::string block(size, '\0');
        EXPECT_LE(at + compressed, data.size());
        EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(block.data()), &size,
                             reinterpret_cast<const Bytef*>(data.data() + at), compressed),
                  Z_OK);
        EXPECT_EQ(size, expected) << "block " << b << " inflates to another size";
        raw += block;
        at += compressed;
    }
    end = at;
    return raw;
}

/// The values of a decoded array as text (Float64 in shortest round-trip form).
std::vector<std::string> values_as_text(const std::string& raw, const std::string& type) {
    std::vector<std::string> out;
    const std::size_t width = type == "Int32" ? 4 : 8;
    EXPECT_EQ(raw.size() % width, 0u);
    for (std::size_t i = 0; i + width <= raw.size(); i += width) {
        const std::uint64_t bits = little_endian(std::string_view(raw).substr(i, width));
        if (type == "Float64")
            out.push_back(format_double(std::bit_cast<double>(bits)));
        else if (type == "Int64")
            out.push_back(std::to_string(static_cast<std::int64_t>(bits)));
        else
            out.push_back(std::to_string(static_cast<std::int32_t>(bits)));
    }
    return out;
}

/// The arrays of one .vtp by name (values as text), after checking its structure:
/// well-formed, binary and compressed as VTK's zlib compressor writes it, one Piece,
/// every point/vertex array holding NumberOfPoints tuples and every byte of the data in
/// one array, and every required array present with the right type and width (the time
/// only in frames, not in the walls file).
std::map<std::string, std::vector<std::string>> checked_vtp(const fs::path& path,
                                                            bool frame = true) {
    std::map<std::string, std::vector<std::string>> arrays;
    const VtpParts parts = split_vtp(read_file(path));
    const XmlDocument doc = parse_xml(parts.xml);
    EXPECT_TRUE(doc.errors.empty()) << path << ": " << testing::PrintToString(doc.errors);
    const auto& file = doc.named("VTKFile").at(0)->attributes;
    EXPECT_EQ(file.at("version"), "1.0");
    EXPECT_EQ(file.at("header_type"), "UInt64");
    EXPECT_EQ(file.at("compressor"), "vtkZLibDataCompressor");
    const auto pieces = doc.named("Piece");
    EXPECT_EQ(pieces.size(), 1u) << path;
    if (pieces.size() != 1) return arrays;
    const auto n = std::stoul(pieces[0]->attributes.at("NumberOfPoints"));
    EXPECT_EQ(pieces[0]->attributes.at("NumberOfVerts"), std::to_string(n));
    std::map<std::string, std::pair<std::string, std::size_t>> shape;  // name -> type, width
    std::map<std::size_t, std::size_t> extents;                        // offset -> end
    for (const XmlElement* array : doc.named("DataArray")) {
        const auto& a = array->attributes;
        const std::string name = a.at("Name");
        const std::size_t width =
            a.contains("NumberOfComponents") ? std::stoul(a.at("NumberOfComponents")) : 1;
        const bool field = array->parent == "FieldData";
        const std::size_t tuples = field ? std::stoul(a.at("NumberOfTuples")) : n;
        if (field) {
            EXPECT_EQ(a.at("format"), "ascii") << name;
            arrays[name] = words(array->text);
        } else {
            EXPECT_EQ(a.at("format"), "appended") << name;
            const std::size_t offset = std::stoul(a.at("offset"));
            std::size_t end = offset;
            arrays[name] = values_as_text(inflate_array(parts.data, offset, end), a.at("type"));
            extents[offset] = end;
        }
        shape[name] = {a.at("type"), width};
        EXPECT_EQ(arrays[name].size(), tuples * width) << path << ": array " << name;
    }
    std::size_t covered = 0;
    for (const auto& [offset, end] : extents) {
        EXPECT_EQ(offset, covered) << path << ": a gap or an overlap in the data";
        covered = end;
    }
    EXPECT_EQ(covered, parts.data.size()) << path << ": bytes after the last array";
    std::map<std::string, std::pair<std::string, std::size_t>> required{
        {"id", {"Int64", 1}},           {"kind", {"Int32", 1}},
        {"radius", {"Float64", 1}},     {"velocity", {"Float64", 3}},
        {"omega", {"Float64", 1}},      {"angular_velocity", {"Float64", 3}},
        {"angle", {"Float64", 1}},      {"Points", {"Float64", 3}},
        {"connectivity", {"Int64", 1}}, {"offsets", {"Int64", 1}}};
    if (frame) required["TimeValue"] = {"Float64", 1};
    for (const auto& [name, expected] : required) {
        EXPECT_TRUE(shape.contains(name)) << path << ": no array " << name;
        if (shape.contains(name)) {
            EXPECT_EQ(shape[name], expected) << name;
        }
    }
    return arrays;
}

struct CollectionEntry {
    double time_s;
    std::string file;
    bool operator==(const CollectionEntry&) const = default;
};

struct Collection {
    std::vector<CollectionEntry> grains;  ///< part 0, one per frame
    std::vector<CollectionEntry> walls;   ///< part 1
};

Collection checked_collection(const fs::path& path) {
    const XmlDocument doc = parse_xml(read_file(path));
    EXPECT_TRUE(doc.errors.empty()) << testing::PrintToString(doc.errors);
    EXPECT_EQ(doc.named("VTKFile").at(0)->attributes.at("type"), "Collection");
    Collection c;
    for (const XmlElement* d : doc.named("DataSet")) {
        EXPECT_EQ(d->parent, "Collection");
        const auto& a = d->attributes;
        const bool walls = a.contains("part") && a.at("part") == "1";
        if (walls) {
            EXPECT_EQ(a.at("name"), "walls");
        }
        (walls ? c.walls : c.grains).push_back({*parse_double(a.at("timestep")), a.at("file")});
    }
    return c;
}

/// The frames of a collection; the walls, when listed, are listed at every frame's time.
std::vector<CollectionEntry> checked_pvd(const fs::path& path) {
    const Collection c = checked_collection(path);
    if (!c.walls.empty()) {
        EXPECT_EQ(c.walls.size(), c.grains.size()) << path;
        for (std::size_t i = 0; i < std::min(c.walls.size(), c.grains.size()); ++i) {
            EXPECT_EQ(c.walls[i].time_s, c.grains[i].time_s) << path;
            EXPECT_EQ(c.walls[i].file, "trajectory_walls.vtp") << path;
        }
    }
    return c.grains;
}

ParticleTable sample(double shift) {
    ParticleTable t(3);
    t[0] = {0.1 + shift, 0.02, 0.005, 1.5, -0.25, 3.0, 0.7, false, 0.0};
    t[1] = {1.0 / 3.0 + shift, 1e-7, 0.004, -2e-5, 0.0, -12.5, -0.1, false, 0.0};
    t[2] = {0.05, -0.001, 0.003, 0.0, 0.0, 0.0, 0.0, true, 0.0};
    return t;
}

const std::vector<std::uint32_t> kIds{7, 3, 11};

TEST(VtkTrajectory, FrameFileNamesArePadded) {
    EXPECT_EQ(VtkTrajectoryWriter::frame_file_name("trajectory", 42), "trajectory_0000000042.vtp");
    EXPECT_EQ(VtkTrajectoryWriter::frame_file_name("run", 0), "run_0000000000.vtp");
}

/// Every value of particle `row` in decoded arrays at index `i` is the table's, bit
/// for bit.
void expect_particle(std::map<std::string, std::vector<std::string>>& a, std::size_t i,
                     const ParticleRecord& p) {
    EXPECT_EQ(*parse_double(a["Points"][3 * i]), p.x);
    EXPECT_EQ(*parse_double(a["Points"][3 * i + 1]), p.y);
    EXPECT_EQ(a["Points"][3 * i + 2], "0");
    EXPECT_EQ(*parse_double(a["radius"][i]), p.radius);
    EXPECT_EQ(*parse_double(a["velocity"][3 * i]), p.vx);
    EXPECT_EQ(*parse_double(a["velocity"][3 * i + 1]), p.vy);
    EXPECT_EQ(a["velocity"][3 * i + 2], "0");
    EXPECT_EQ(*parse_double(a["omega"][i]), p.omega);
    EXPECT_EQ(a["angular_velocity"][3 * i], "0");
    EXPECT_EQ(a["angular_velocity"][3 * i + 1], "0");
    EXPECT_EQ(*parse_double(a["angular_velocity"][3 * i + 2]), p.omega);
    EXPECT_EQ(*parse_double(a["angle"][i]), p.angle);
    EXPECT_EQ(a["connectivity"][i], std::to_string(i));
    EXPECT_EQ(a["offsets"][i], std::to_string(i + 1));
}

TEST(VtkTrajectory, FramesAreBinaryCompressedWithEveryArray) {
    test::ScratchDir dir;
    VtkTrajectoryWriter writer(dir.path() / "vtk");
    const ParticleTable t = sample(0.0);
    writer.write_frame(500, 0.25, t, kIds);
    writer.finish();

    // The moving grains in the frame, the fixed one in the walls file.
    auto a = checked_vtp(dir.path() / "vtk" / "trajectory_0000000500.vtp");
    EXPECT_EQ(a["id"], (std::vector<std::string>{"7", "3"}));
    EXPECT_EQ(a["kind"], (std::vector<std::string>{"0", "0"}));
    EXPECT_EQ(a["TimeValue"], (std::vector<std::string>{"0.25"}));
    EXPECT_EQ(a["step"], (std::vector<std::string>{"500"}));
    for (std::size_t i = 0; i < 2; ++i) expect_particle(a, i, t[i]);
    auto w = checked_vtp(dir.path() / "vtk" / "trajectory_walls.vtp", /*frame=*/false);
    EXPECT_EQ(w["id"], (std::vector<std::string>{"11"}));
    EXPECT_EQ(w["kind"], (std::vector<std::string>{"1"}));
    expect_particle(w, 0, t[2]);
}

TEST(VtkTrajectory, ArraysOfSeveralBlocksRoundTrip) {
    // 4,096 radii fill exactly one 32 KiB block (the header's last-block size is 0); the
    // 3-component arrays take three; 5,000 grains leave a partial last block.
    for (const std::size_t n : {std::size_t{4096}, std::size_t{5000}}) {
        test::ScratchDir dir;
        ParticleTable t(n);
        for (std::size_t i = 0; i < n; ++i)
            t[i] = {0.001 * static_cast<double>(i),
                    0.02 + 1e-9 * static_cast<double>(i % 7),
                    0.01,
                    std::sin(static_cast<double>(i)),
                    0.5,
                    -1.0 / (1.0 + i),
                    0.1,
                    false,
                    0.0};
        VtkTrajectoryWriter writer(dir.path());
        writer.write_frame(1, 0.5, t, {});
        auto a = checked_vtp(dir.path() / "trajectory_0000000001.vtp");
        ASSERT_EQ(a["id"].size(), n);
        for (std::size_t i = 0; i < n; i += 97) expect_particle(a, i, t[i]);
        expect_particle(a, n - 1, t[n - 1]);
    }
}

TEST(VtkTrajectory, EmptyIdsMeanTableOrderAndEmptyTablesAreValid) {
    test::ScratchDir dir;
    VtkTrajectoryWriter writer(dir.path(), "run");
    writer.write_frame(0, 0.0, sample(0.0), {});
    EXPECT_EQ(checked_vtp(dir.path() / "run_0000000000.vtp")["id"],
              (std::vector<std::string>{"0", "1"}));
    EXPECT_EQ(checked_vtp(dir.path() / "run_walls.vtp", false)["id"],
              (std::vector<std::string>{"2"}));
    test::ScratchDir empty;
    VtkTrajectoryWriter none(empty.path(), "run");
    none.write_frame(1, 0.1, ParticleTable{}, {});
    EXPECT_TRUE(checked_vtp(empty.path() / "run_0000000001.vtp")["Points"].empty());
    EXPECT_FALSE(fs::exists(empty.path() / "run_walls.vtp"));  // no fixed particles
    EXPECT_TRUE(checked_collection(empty.path() / "run.pvd").walls.empty());
}

TEST(VtkTrajectory, WallsAreWrittenOnceAndListedAtEveryTime) {
    test::ScratchDir dir;
    VtkTrajectoryWriter writer(dir.path());
    writer.write_frame(0, 0.0, sample(0.0), kIds);
    const fs::path walls = dir.path() / "trajectory_walls.vtp";
    checked_vtp(walls, false);
    dir.write("trajectory_walls.vtp", "written once");  // a second write would replace it
    for (int k = 1; k < 4; ++k) writer.write_frame(10 * k, 0.1 * k, sample(0.01 * k), kIds);
    EXPECT_EQ(read_file(walls), "written once");
    const Collection c = checked_collection(dir.path() / "trajectory.pvd");
    ASSERT_EQ(c.grains.size(), 4u);
    ASSERT_EQ(c.walls.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(c.walls[i].time_s, c.grains[i].time_s);
        EXPECT_EQ(c.walls[i].file, "trajectory_walls.vtp");
    }
}

TEST(VtkTrajectory, FixedParticlesThatMoveAreRefused) {
    test::ScratchDir dir;
    VtkTrajectoryWriter writer(dir.path());
    writer.write_frame(0, 0.0, sample(0.0), kIds);
    ParticleTable moved = sample(0.0);
    moved[2].x += 1e-3;
    EXPECT_THROW(writer.write_frame(1, 0.1, moved, kIds), std::logic_error);
    ParticleTable fewer = sample(0.0);
    fewer[2].fixed = false;
    EXPECT_THROW(writer.write_frame(2, 0.2, fewer, kIds), std::logic_error);
}

TEST(VtkTrajectory, CollectionListsEveryFrameAfterEachWrite) {
    test::ScratchDir dir;
    VtkTrajectoryWriter writer(dir.path());
    EXPECT_TRUE(checked_pvd(dir.path() / "trajectory.pvd").empty());  // valid from the start
    std::vector<CollectionEntry> expected;
    for (int k = 0; k < 4; ++k) {
        const double time = 1e-4 * k + 0.1;  // not exactly representable
        writer.write_frame(1000 * k, time, sample(0.01 * k), kIds);
        expected.push_back({time, VtkTrajectoryWriter::frame_file_name("trajectory", 1000 * k)});
        EXPECT_EQ(checked_pvd(writer.collection_path()), expected);
        checked_vtp(dir.path() / expected.back().file);
    }
    writer.finish();
    EXPECT_FALSE(fs::exists(dir.path() / "trajectory.pvd.part"));
    EXPECT_EQ(checked_pvd(dir.path() / "trajectory.pvd"), expected);
}

TEST(VtkTrajectory, ResumeDeletesLaterFramesAndContinues) {
    test::ScratchDir dir;
    {
        VtkTrajectoryWriter writer(dir.path());
        for (int k = 0; k < 4; ++k) writer.write_frame(100 * k, 0.5 * k, sample(0.0), kIds);
        writer.finish();
    }
    const auto file = [](int step) {
        return VtkTrajectoryWriter::frame_file_name("trajectory", step);
    };
    dir.write("other_0000000300.vtp", "not ours");  // another basename: untouched

    VtkTrajectoryWriter resumed = VtkTrajectoryWriter::resume(dir.path(), "trajectory", 150);
    EXPECT_TRUE(fs::exists(dir.path() / file(0)));
    EXPECT_TRUE(fs::exists(dir.path() / file(100)));
    EXPECT_FALSE(fs::exists(dir.path() / file(200)));
    EXPECT_FALSE(fs::exists(dir.path() / file(300)));
    EXPECT_TRUE(fs::exists(dir.path() / "other_0000000300.vtp"));
    EXPECT_EQ(checked_pvd(dir.path() / "trajectory.pvd"),
              (std::vector<CollectionEntry>{{0.0, file(0)}, {0.5, file(100)}}));

    EXPECT_THROW(resumed.write_frame(100, 0.5, sample(0.0), kIds), std::invalid_argument);
    resumed.write_frame(150, 0.75, sample(0.0), kIds);
    resumed.finish();
    EXPECT_EQ(checked_pvd(dir.path() / "trajectory.pvd"),
              (std::vector<CollectionEntry>{{0.0, file(0)}, {0.5, file(100)}, {0.75, file(150)}}));
}

TEST(VtkTrajectory, ResumeRecoversAFrameThePvdMissedAndDropsLeftovers) {
    test::ScratchDir dir;
    {
        VtkTrajectoryWriter writer(dir.path());
        writer.write_frame(0, 0.0, sample(0.0), kIds);
        writer.write_frame(10, 0.125, sample(0.0), kIds);
    }
    // A crash after the frame was renamed into place but before the .pvd was rewritten,
    // and one in the middle of writing the next frame.
    dir.write("trajectory.pvd",
              "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
              "  <Collection>\n    <DataSet timestep=\"0\" group=\"\" part=\"0\" "
              "file=\"trajectory_0000000000.vtp\"/>\n  </Collection>\n</VTKFile>\n");
    dir.write("trajectory_0000000020.vtp.part", "<?xml version=\"1.0\"?>\n<VTKFile");
    dir.write("trajectory.pvd.part", "<?xml");

    const auto resumed = VtkTrajectoryWriter::resume(dir.path(), "trajectory", 1000);
    EXPECT_EQ(resumed.frames(),
              (std::vector<VtkTrajectoryWriter::Frame>{{0, 0.0, "trajectory_0000000000.vtp"},
                                                       {10, 0.125, "trajectory_0000000010.vtp"}}));
    EXPECT_EQ(checked_pvd(dir.path() / "trajectory.pvd").size(), 2u);
    EXPECT_FALSE(fs::exists(dir.path() / "trajectory_0000000020.vtp.part"));
    EXPECT_FALSE(fs::exists(dir.path() / "trajectory.pvd.part"));
}

TEST(VtkTrajectory, ResumeOfNothingStartsEmpty) {
    test::ScratchDir dir;
    const auto resumed = VtkTrajectoryWriter::resume(dir.path() / "new", "trajectory", 100);
    EXPECT_TRUE(resumed.frames().empty());
    EXPECT_TRUE(checked_pvd(dir.path() / "new" / "trajectory.pvd").empty());
}

TEST(VtkTrajectory, ResumeNamesAFrameWithoutATime) {
    test::ScratchDir dir;
    dir.write("trajectory_0000000005.vtp", "<VTKFile/>");
    const std::string message =
        test::input_error([&] { VtkTrajectoryWriter::resume(dir.path(), "trajectory", 10); });
    EXPECT_NE(message.find("trajectory_0000000005.vtp: no time"), std::string::npos) << message;
}

TEST(VtkTrajectory, NewWriterRemovesStaleFramesOfItsBasename) {
    test::ScratchDir dir;
    dir.write("trajectory_0000000900.vtp", "stale");
    dir.write("trajectory_walls.vtp", "stale walls");
    dir.write("trajectory_walls.vtp.part", "stale walls");
    dir.write("trajectory_notes.vtp", "not a frame name");
    VtkTrajectoryWriter writer(dir.path());
    EXPECT_FALSE(fs::exists(dir.path() / "trajectory_0000000900.vtp"));
    EXPECT_FALSE(fs::exists(dir.path() / "trajectory_walls.vtp"));
    EXPECT_FALSE(fs::exists(dir.path() / "trajectory_walls.vtp.part"));
    EXPECT_TRUE(fs::exists(dir.path() / "trajectory_notes.vtp"));
}

TEST(VtkTrajectory, ResumeKeepsTheWallsAndWritesTheSameBytes) {
    test::ScratchDir dir;
    {
        VtkTrajectoryWriter writer(dir.path());
        for (int k = 0; k < 3; ++k) writer.write_frame(100 * k, 0.5 * k, sample(0.0), kIds);
    }
    const fs::path walls = dir.path() / "trajectory_walls.vtp";
    const std::string before = read_file(walls);
    VtkTrajectoryWriter resumed = VtkTrajectoryWriter::resume(dir.path(), "trajectory", 100);
    EXPECT_EQ(read_file(walls), before);
    EXPECT_EQ(checked_collection(dir.path() / "trajectory.pvd").walls.size(), 2u);
    resumed.write_frame(200, 1.0, sample(0.0), kIds);
    EXPECT_EQ(read_file(walls), before);
    EXPECT_EQ(checked_collection(dir.path() / "trajectory.pvd").walls.size(), 3u);
}

TEST(VtkTrajectory, RefusesMisuse) {
    test::ScratchDir dir;
    EXPECT_THROW(VtkTrajectoryWriter(dir.path(), "a/b"), std::invalid_argument);
    EXPECT_THROW(VtkTrajectoryWriter(dir.path(), ""), std::invalid_argument);
    VtkTrajectoryWriter writer(dir.path());
    const std::vector<std::uint32_t> two{1, 2};
    EXPECT_THROW(writer.write_frame(0, 0.0, sample(0.0), two), std::invalid_argument);
    EXPECT_THROW(writer.write_frame(-1, 0.0, sample(0.0), kIds), std::invalid_argument);
    EXPECT_THROW(writer.write_frame(0, std::nan(""), sample(0.0), kIds), std::invalid_argument);
    writer.write_frame(5, 0.0, sample(0.0), kIds);
    EXPECT_THROW(writer.write_frame(5, 1.0, sample(0.0), kIds), std::invalid_argument);
    writer.finish();
    EXPECT_THROW(writer.write_frame(6, 1.0, sample(0.0), kIds), std::logic_error);
}

}  // namespace
}  // namespace granpipe
