// VTK trajectories: every .vtp is well-formed XML whose arrays match NumberOfPoints,
// the .pvd lists every frame with its time after each write, resume() keeps the
// frames up to a step and deletes the later ones.
#include "io/vtk_trajectory.hpp"

#include <gtest/gtest.h>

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

/// The arrays of one .vtp by name (values as text), after checking its structure:
/// well-formed, one Piece, every point/vertex array holding NumberOfPoints tuples, and
/// every required array present with the right type and width.
std::map<std::string, std::vector<std::string>> checked_vtp(const fs::path& path) {
    std::map<std::string, std::vector<std::string>> arrays;
    const XmlDocument doc = parse_xml(read_file(path));
    EXPECT_TRUE(doc.errors.empty()) << path << ": " << testing::PrintToString(doc.errors);
    const auto pieces = doc.named("Piece");
    EXPECT_EQ(pieces.size(), 1u) << path;
    if (pieces.size() != 1) return arrays;
    const auto n = std::stoul(pieces[0]->attributes.at("NumberOfPoints"));
    EXPECT_EQ(pieces[0]->attributes.at("NumberOfVerts"), std::to_string(n));
    std::map<std::string, std::pair<std::string, std::size_t>> shape;  // name -> type, width
    for (const XmlElement* array : doc.named("DataArray")) {
        const auto& a = array->attributes;
        const std::string name = a.at("Name");
        const std::size_t width =
            a.contains("NumberOfComponents") ? std::stoul(a.at("NumberOfComponents")) : 1;
        const std::size_t tuples =
            array->parent == "FieldData" ? std::stoul(a.at("NumberOfTuples")) : n;
        arrays[name] = words(array->text);
        shape[name] = {a.at("type"), width};
        EXPECT_EQ(a.at("format"), "ascii") << name;
        EXPECT_EQ(arrays[name].size(), tuples * width) << path << ": array " << name;
    }
    const std::map<std::string, std::pair<std::string, std::size_t>> required{
        {"id", {"Int64", 1}},          {"kind", {"Int32", 1}},
        {"radius", {"Float64", 1}},    {"velocity", {"Float64", 3}},
        {"omega", {"Float64", 1}},     {"angular_velocity", {"Float64", 3}},
        {"angle", {"Float64", 1}},     {"Points", {"Float64", 3}},
        {"TimeValue", {"Float64", 1}}, {"connectivity", {"Int64", 1}},
        {"offsets", {"Int64", 1}}};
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

std::vector<CollectionEntry> checked_pvd(const fs::path& path) {
    const XmlDocument doc = parse_xml(read_file(path));
    EXPECT_TRUE(doc.errors.empty()) << testing::PrintToString(doc.errors);
    EXPECT_EQ(doc.named("VTKFile").at(0)->attributes.at("type"), "Collection");
    std::vector<CollectionEntry> entries;
    for (const XmlElement* d : doc.named("DataSet")) {
        EXPECT_EQ(d->parent, "Collection");
        entries.push_back({*parse_double(d->attributes.at("timestep")), d->attributes.at("file")});
    }
    return entries;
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

TEST(VtkTrajectory, FramesAreWellFormedWithEveryArray) {
    test::ScratchDir dir;
    VtkTrajectoryWriter writer(dir.path() / "vtk");
    const ParticleTable t = sample(0.0);
    writer.write_frame(500, 0.25, t, kIds);
    writer.finish();

    auto a = checked_vtp(dir.path() / "vtk" / "trajectory_0000000500.vtp");
    EXPECT_EQ(a["id"], (std::vector<std::string>{"7", "3", "11"}));
    EXPECT_EQ(a["kind"], (std::vector<std::string>{"0", "0", "1"}));
    EXPECT_EQ(a["TimeValue"], (std::vector<std::string>{"0.25"}));
    EXPECT_EQ(a["step"], (std::vector<std::string>{"500"}));
    for (std::size_t i = 0; i < t.size(); ++i) {
        // Shortest round-trip text: the same bits come back.
        EXPECT_EQ(*parse_double(a["Points"][3 * i]), t[i].x);
        EXPECT_EQ(*parse_double(a["Points"][3 * i + 1]), t[i].y);
        EXPECT_EQ(a["Points"][3 * i + 2], "0");
        EXPECT_EQ(*parse_double(a["radius"][i]), t[i].radius);
        EXPECT_EQ(*parse_double(a["velocity"][3 * i]), t[i].vx);
        EXPECT_EQ(*parse_double(a["velocity"][3 * i + 1]), t[i].vy);
        EXPECT_EQ(a["velocity"][3 * i + 2], "0");
        EXPECT_EQ(*parse_double(a["omega"][i]), t[i].omega);
        EXPECT_EQ(a["angular_velocity"][3 * i], "0");
        EXPECT_EQ(a["angular_velocity"][3 * i + 1], "0");
        EXPECT_EQ(*parse_double(a["angular_velocity"][3 * i + 2]), t[i].omega);
        EXPECT_EQ(*parse_double(a["angle"][i]), t[i].angle);
        EXPECT_EQ(a["connectivity"][i], std::to_string(i));
        EXPECT_EQ(a["offsets"][i], std::to_string(i + 1));
    }
}

TEST(VtkTrajectory, EmptyIdsMeanTableOrderAndEmptyTablesAreValid) {
    test::ScratchDir dir;
    VtkTrajectoryWriter writer(dir.path(), "run");
    writer.write_frame(0, 0.0, sample(0.0), {});
    writer.write_frame(1, 0.1, ParticleTable{}, {});
    EXPECT_EQ(checked_vtp(dir.path() / "run_0000000000.vtp")["id"],
              (std::vector<std::string>{"0", "1", "2"}));
    EXPECT_TRUE(checked_vtp(dir.path() / "run_0000000001.vtp")["Points"].empty());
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
    dir.write("trajectory_notes.vtp", "not a frame name");
    VtkTrajectoryWriter writer(dir.path());
    EXPECT_FALSE(fs::exists(dir.path() / "trajectory_0000000900.vtp"));
    EXPECT_TRUE(fs::exists(dir.path() / "trajectory_notes.vtp"));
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
