// LAMMPS dumps: exact round trips, multi-frame files, the streamed .part, resume after
// a finished or a crashed run, and located errors from the reader.
#include "io/lammps_dump.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "support/input_error_util.hpp"
#include "support/pipe_table.hpp"

namespace granpipe {
namespace {

namespace fs = std::filesystem;

using test::input_error;

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<LammpsDumpFrame> parse(const std::string& text) {
    std::istringstream in(text);
    return parse_lammps_dump(in, "in.dump");
}

std::vector<std::int64_t> steps(const std::vector<LammpsDumpFrame>& frames) {
    std::vector<std::int64_t> s;
    for (const auto& f : frames) s.push_back(f.step);
    return s;
}

/// Values whose decimal forms are long or unusual, so only shortest round-trip text
/// brings back the same bits.
ParticleTable awkward_table(double shift) {
    ParticleTable t;
    t.push_back({0.1 + shift, 1.0 / 3.0, 0.005, 1.5e-300, -0.0, 2.0 / 7.0, 1e300, false, 0.0});
    t.push_back({std::nextafter(1.0, 2.0), -std::numeric_limits<double>::denorm_min(), 0.0041,
                 -6.02214076e23, std::numeric_limits<double>::min(), -12.5, -0.1, false, 0.0});
    t.push_back({6.66 - shift, 0.0, 0.003, 0.0, 0.0, 0.0, 0.0, true, 0.0});
    return t;
}

const std::vector<std::uint32_t> kIds{4, 0, 9};

void expect_same_state(const ParticleTable& got, const ParticleTable& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
        ParticleRecord w = want[i];
        w.density = 0.0;  // not in a dump
        EXPECT_EQ(got[i], w) << "particle " << i;
        EXPECT_EQ(std::signbit(got[i].vy), std::signbit(w.vy)) << "particle " << i;
    }
}

TEST(LammpsDump, WritesTheStandardLayout) {
    test::ScratchDir dir;
    LammpsDumpWriter writer(dir.path() / "run.dump");
    ParticleTable t(2);
    t[0] = {0.5, 0.25, 0.01, 1.0, -2.0, 3.0, 0.5, false, 2500.0};
    t[1] = {0.0, 0.0, 0.02, 0.0, 0.0, 0.0, 0.0, true, 0.0};
    writer.write_frame(100, t, {}, 0.0, 6.66, -0.01, 0.06);
    writer.finish();
    EXPECT_EQ(read_file(dir.path() / "run.dump"),
              "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp ff pp\n"
              "0 6.66\n-0.02 0.26\n-0.02 0.02\n"  // y grown to enclose both particles
              "ITEM: ATOMS id type radius x y z vx vy vz omegaz angle\n"
              "1 1 0.01 0.5 0.25 0 1 -2 0 3 0.5\n"
              "2 2 0.02 0 0 0 0 0 0 0 0\n");
}

TEST(LammpsDump, RoundTripGivesTheSameBits) {
    test::ScratchDir dir;
    const ParticleTable t = awkward_table(0.0);
    LammpsDumpWriter writer(dir.path() / "run.dump");
    writer.write_frame(7, t, kIds, -0.1, 6.66, -0.1, 0.7);
    writer.finish();

    const auto frames = read_lammps_dump(dir.path() / "run.dump");
    ASSERT_EQ(frames.size(), 1u);
    const auto& f = frames[0];
    EXPECT_EQ(f.step, 7);
    EXPECT_EQ(f.box[0], -0.1);
    EXPECT_EQ(f.box[1], 6.66);
    EXPECT_EQ(f.box[2], -0.1);
    EXPECT_EQ(f.box[3], 0.7);
    EXPECT_EQ(f.id, (std::vector<std::int64_t>{5, 1, 10}));  // granpipe id + 1
    EXPECT_EQ(f.type, (std::vector<int>{1, 1, 2}));
    expect_same_state(f.particles, t);
}

TEST(LammpsDump, EveryParticleLiesInsideTheWrittenBox) {
    // The box through the wall grains' centres (0 .. D) would put them on LAMMPS' fixed
    // y boundary, where read_dump drops them.
    test::ScratchDir dir;
    ParticleTable t = test::pipe_table();
    t.push_back({0.5, test::kPipeWidth_m - 0.002, 0.0, 0.0, 0.0, 0.0, 0.0, false, 0.0});  // a point
    LammpsDumpWriter writer(dir.path() / "run.dump");
    writer.write_frame(0, t, {}, 0.0, 1.0, 0.0, 0.05);
    writer.finish();
    const auto frames = read_lammps_dump(dir.path() / "run.dump");
    ASSERT_EQ(frames.size(), 1u);
    const double* box = frames[0].box;
    for (const ParticleRecord& p : frames[0].particles) {
        EXPECT_LE(box[2], p.y - p.radius) << "y = " << p.y;
        EXPECT_GE(box[3], p.y + p.radius) << "y = " << p.y;
        EXPECT_LT(box[2], p.y);
        EXPECT_GT(box[3], p.y);
        EXPECT_LE(box[0], p.x);
        EXPECT_LT(p.x, box[1]);
    }
}

TEST(LammpsDump, MultiFrameFileStreamsThroughPart) {
    test::ScratchDir dir;
    const fs::path file = dir.path() / "run.dump";
    LammpsDumpWriter writer(file);
    ParticleTable t = awkward_table(0.0);
    for (int k = 0; k < 3; ++k) {
        t.resize(3 - static_cast<std::size_t>(k));  // frames may differ in size
        writer.write_frame(1000 * k, t, {}, 0.0, 1.0 + k, 0.0, 0.5);
    }
    EXPECT_FALSE(fs::exists(file));  // only complete files under the real name
    EXPECT_EQ(steps(read_lammps_dump(AtomicFile::temp_path_for(file))),
              (std::vector<std::int64_t>{0, 1000, 2000}));  // flushed frame by frame
    writer.finish();
    EXPECT_FALSE(fs::exists(AtomicFile::temp_path_for(file)));

    const auto frames = read_lammps_dump(file);
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_EQ(steps(frames), (std::vector<std::int64_t>{0, 1000, 2000}));
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(frames[k].box[1], 1.0 + k);
        EXPECT_EQ(frames[k].particles.size(), 3u - k);
    }
    const ParticleTable all = awkward_table(0.0);
    expect_same_state(frames[1].particles, ParticleTable(all.begin(), all.begin() + 2));
}

/// The text of a finished dump with one frame per step.
std::string dump_text(const fs::path& dir, const std::vector<std::int64_t>& frame_steps,
                      double shift = 0.0) {
    const fs::path file = dir / "scratch.dump";
    {
        LammpsDumpWriter writer(file);
        for (const auto step : frame_steps)
            writer.write_frame(step, awkward_table(shift), kIds, 0.0, 6.66, 0.0, 1.0);
        writer.finish();
    }
    std::string text = read_file(file);
    fs::remove(file);
    return text;
}

TEST(LammpsDump, ResumeTruncatesAFinishedDump) {
    test::ScratchDir dir;
    const fs::path file = dir.path() / "run.dump";
    dir.write("run.dump", dump_text(dir.path(), {0, 10, 20, 30}));

    LammpsDumpWriter resumed = LammpsDumpWriter::resume(file, 15);
    EXPECT_EQ(resumed.last_step(), 10);
    EXPECT_THROW(resumed.write_frame(10, awkward_table(0.0), kIds, 0, 1, 0, 1),
                 std::invalid_argument);
    resumed.write_frame(20, awkward_table(0.5), kIds, 0.0, 6.66, 0.0, 1.0);
    resumed.finish();

    const auto frames = read_lammps_dump(file);
    EXPECT_EQ(steps(frames), (std::vector<std::int64_t>{0, 10, 20}));
    expect_same_state(frames[0].particles, awkward_table(0.0));
    expect_same_state(frames[2].particles, awkward_table(0.5));  // the new frame 20
}

TEST(LammpsDump, ResumePrefersACrashedPartAndDropsItsCutFrame) {
    test::ScratchDir dir;
    const fs::path file = dir.path() / "run.dump";
    dir.write("run.dump", dump_text(dir.path(), {0}));  // an older finished run
    std::string crashed = dump_text(dir.path(), {0, 10, 20}, 0.25);
    const std::string cut = dump_text(dir.path(), {30});
    crashed += cut.substr(0, cut.size() - 20);  // a crash in the middle of an atom line
    dir.write("run.dump.part", crashed);

    LammpsDumpWriter resumed = LammpsDumpWriter::resume(file, 1000);
    EXPECT_EQ(resumed.last_step(), 20);
    EXPECT_FALSE(fs::exists(dir.path() / "run.dump.resume"));
    resumed.write_frame(30, awkward_table(1.0), kIds, 0.0, 6.66, 0.0, 1.0);
    resumed.finish();

    const auto frames = read_lammps_dump(file);
    EXPECT_EQ(steps(frames), (std::vector<std::int64_t>{0, 10, 20, 30}));
    expect_same_state(frames[0].particles, awkward_table(0.25));
    expect_same_state(frames[3].particles, awkward_table(1.0));
}

TEST(LammpsDump, ResumeDropsAFrameCutAtAnyLine) {
    test::ScratchDir dir;
    const std::string whole = dump_text(dir.path(), {0, 10});
    const std::size_t second = whole.find("ITEM: TIMESTEP", 1);
    // Cut the second frame at each line's start, middle and just before its newline:
    // only frame 0 survives, a cut exactly at the end keeps both.
    std::vector<std::size_t> cuts;
    for (std::size_t start = second; start < whole.size();) {
        const std::size_t newline = whole.find('\n', start);
        cuts.insert(cuts.end(), {start, (start + newline) / 2, newline});
        start = newline + 1;
    }
    for (const std::size_t end : cuts) {
        dir.write("run.dump.part", whole.substr(0, end));
        const auto resumed = LammpsDumpWriter::resume(dir.path() / "run.dump", 1000);
        EXPECT_EQ(resumed.last_step(), 0) << "cut at " << end;
    }
    dir.write("run.dump.part", whole);
    EXPECT_EQ(LammpsDumpWriter::resume(dir.path() / "run.dump", 1000).last_step(), 10);
}

TEST(LammpsDump, ResumeAfterACrashedResumeUsesItsCopy) {
    test::ScratchDir dir;
    const fs::path file = dir.path() / "run.dump";
    dir.write("run.dump.resume", dump_text(dir.path(), {0, 10, 20}));
    dir.write("run.dump.part", dump_text(dir.path(), {0}));  // the copy had just begun
    LammpsDumpWriter resumed = LammpsDumpWriter::resume(file, 1000);
    EXPECT_EQ(resumed.last_step(), 20);
    resumed.finish();
    EXPECT_FALSE(fs::exists(dir.path() / "run.dump.resume"));
    EXPECT_EQ(steps(read_lammps_dump(file)), (std::vector<std::int64_t>{0, 10, 20}));
}

TEST(LammpsDump, ResumeWithoutADumpStartsEmpty) {
    test::ScratchDir dir;
    LammpsDumpWriter resumed = LammpsDumpWriter::resume(dir.path() / "run.dump", 50);
    EXPECT_FALSE(resumed.last_step().has_value());
    resumed.write_frame(60, awkward_table(0.0), kIds, 0, 1, 0, 1);
    resumed.finish();
    EXPECT_EQ(steps(read_lammps_dump(dir.path() / "run.dump")), (std::vector<std::int64_t>{60}));
}

TEST(LammpsDump, ReaderFindsColumnsByName) {
    // As LAMMPS writes `dump custom ... id type x y z radius`: other order, no velocities.
    const auto frames = parse(
        "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n"
        "0 1\n0 2\n-0.5 0.5\nITEM: ATOMS x y z radius type id\n"
        "0.25 0.5 0 0.01 2 7\n0.75 1.5 0 0.02 1 3\n");
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0].id, (std::vector<std::int64_t>{7, 3}));
    EXPECT_EQ(frames[0].type, (std::vector<int>{2, 1}));
    EXPECT_TRUE(frames[0].particles[0].fixed);
    EXPECT_FALSE(frames[0].particles[1].fixed);
    EXPECT_EQ(frames[0].particles[1].x, 0.75);
    EXPECT_EQ(frames[0].particles[1].radius, 0.02);
    EXPECT_EQ(frames[0].particles[1].vx, 0.0);
    EXPECT_EQ(frames[0].box[3], 2.0);
}

TEST(LammpsDump, ReaderErrorsNameFileAndLine) {
    const std::string head =
        "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp ff pp\n0 1\n0 1\n"
        "-1 1\nITEM: ATOMS id type radius x y z vx vy vz omegaz angle\n";
    const std::string good = "1 1 0.1 0.5 0.5 0 0 0 0 0 0\n";
    EXPECT_EQ(input_error([&] { parse(head + good + "2 1 0.1 abc 0.5 0 0 0 0 0 0\n"); }),
              "in.dump:11: x: not a number: 'abc'");
    EXPECT_EQ(input_error([&] { parse(head + good + "2 1 0.1 0.5\n"); }),
              "in.dump:11: atom line: expected 11 columns, found 4");
    EXPECT_EQ(input_error([&] { parse(head + good); }),
              "in.dump:11: the file ends inside a frame (expected atom 2 of 2)");
    EXPECT_EQ(input_error([&] { parse("ITEM: TIMESTEP\nten\n"); }),
              "in.dump:2: timestep: not an integer: 'ten'");
    EXPECT_EQ(input_error([&] { parse("hello\n"); }),
              "in.dump:1: expected 'ITEM: TIMESTEP', found 'hello'");
    EXPECT_EQ(input_error([&] {
                  parse(
                      "ITEM: TIMESTEP\n1\nITEM: NUMBER OF ATOMS\n0\nITEM: BOX BOUNDS pp ff "
                      "pp\n0 1\n0 1\n0 1\nITEM: ATOMS id x y\n");
              }),
              "in.dump:9: ITEM: ATOMS: missing column 'type' (required: 'id', 'type', 'x', 'y')");
    EXPECT_EQ(input_error([&] { read_lammps_dump("/nonexistent/run.dump"); }),
              "/nonexistent/run.dump: cannot open the dump file");
}

TEST(LammpsDump, ResumeRefusesAMalformedCompleteFrame) {
    test::ScratchDir dir;
    std::string text = dump_text(dir.path(), {0, 10});
    text.replace(text.find("ITEM: NUMBER OF ATOMS"), 21, "ITEM: NUMBER OF ATOMz");
    dir.write("run.dump", text);
    const std::string message =
        input_error([&] { LammpsDumpWriter::resume(dir.path() / "run.dump", 100); });
    EXPECT_NE(message.find("run.dump:3: expected 'ITEM: NUMBER OF ATOMS'"), std::string::npos)
        << message;
}

TEST(LammpsDump, RefusesMisuse) {
    test::ScratchDir dir;
    LammpsDumpWriter writer(dir.path() / "run.dump");
    const std::vector<std::uint32_t> two{1, 2};
    EXPECT_THROW(writer.write_frame(0, awkward_table(0.0), two, 0, 1, 0, 1), std::invalid_argument);
    writer.write_frame(0, awkward_table(0.0), kIds, 0, 1, 0, 1);
    EXPECT_THROW(writer.write_frame(0, awkward_table(0.0), kIds, 0, 1, 0, 1),
                 std::invalid_argument);
    writer.finish();
    EXPECT_THROW(writer.write_frame(1, awkward_table(0.0), kIds, 0, 1, 0, 1), std::logic_error);
}

}  // namespace
}  // namespace granpipe
