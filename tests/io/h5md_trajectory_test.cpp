// The H5MD trajectory, read back through HDF5's C API independently of the writer: the
// layout of H5MD 1.1 (the h5md group, boxes, time-dependent elements with shared step and
// time, the walls once), every value bit for bit, with and without the deflate filter;
// frames appended one by one; a writer killed by SIGKILL leaves a readable file with
// every frame written; a resume keeps the frames up to its step and continues; a resume
// refused (no file, a damaged one, a frame missing) says why.
#include "io/h5md_trajectory.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

namespace fs = std::filesystem;

constexpr double kLength = 2.5, kWidth = 0.3;

/// Three grains (ids 0..2) and two wall grains (ids 3, 4); `t` moves the grains.
ParticleTable sample(double t) {
    ParticleTable table;
    for (int i = 0; i < 3; ++i) {
        ParticleRecord r;
        r.x = 0.1 + 0.7 * i + t;
        r.y = 0.05 + 0.1 * i - 0.5 * t;
        r.radius = 0.01 * (1 + i);
        r.vx = 1.0 / 3.0 + t;
        r.vy = -0.2 * i;
        r.omega = 7.0 * i - t;
        r.angle = 0.1 * i + t * t;
        table.push_back(r);
    }
    for (int i = 0; i < 2; ++i) {
        ParticleRecord w;
        w.x = 0.9 * i;
        w.y = i == 0 ? 0.0 : kWidth;
        w.radius = 0.005;
        w.fixed = true;
        table.push_back(w);
    }
    return table;
}

H5mdOptions options(int deflate = 0) {
    H5mdOptions o;
    o.creator_version = "9.8.7";
    o.author = "tester";
    o.deflate_level = deflate;
    return o;
}

// --- a reader on the C API --------------------------------------------------------------

class Reader {
  public:
    explicit Reader(const fs::path& path)
        : file_(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
    ~Reader() {
        if (file_ >= 0) H5Fclose(file_);
    }
    bool ok() const { return file_ >= 0; }
    bool exists(const char* path) const { return H5Lexists(file_, path, H5P_DEFAULT) > 0; }

    std::vector<hsize_t> dims(const char* path) const {
        const hid_t set = H5Dopen2(file_, path, H5P_DEFAULT);
        const hid_t space = H5Dget_space(set);
        std::vector<hsize_t> d(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
        H5Sget_simple_extent_dims(space, d.data(), nullptr);
        H5Sclose(space);
        H5Dclose(set);
        return d;
    }
    std::vector<double> doubles(const char* path) const {
        return read<double>(path, H5T_NATIVE_DOUBLE);
    }
    std::vector<long long> ints(const char* path) const {
        return read<long long>(path, H5T_NATIVE_LLONG);
    }
    int filters(const char* path) const {
        const hid_t set = H5Dopen2(file_, path, H5P_DEFAULT);
        const hid_t plist = H5Dget_create_plist(set);
        const int n = H5Pget_nfilters(plist);
        H5Pclose(plist);
        H5Dclose(set);
        return n;
    }
    /// A string attribute (fixed length) of the object at `path`, or its elements.
    std::vector<std::string> strings(const char* path, const char* name) const {
        const hid_t attr = H5Aopen_by_name(file_, path, name, H5P_DEFAULT, H5P_DEFAULT);
        const hid_t type = H5Aget_type(attr);
        const hid_t space = H5Aget_space(attr);
        const std::size_t size = H5Tget_size(type);
        const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
        std::vector<std::string> out;
        if (H5Tis_variable_str(type) > 0) {
            std::vector<char*> text(n);
            H5Aread(attr, type, text.data());
            for (char* t : text) {
                out.emplace_back(t);
                H5free_memory(t);
            }
        } else {
            std::vector<char> raw(size * n);
            H5Aread(attr, type, raw.data());
            for (std::size_t i = 0; i < n; ++i) out.emplace_back(raw.data() + i * size);  // to NUL
        }
        H5Sclose(space);
        H5Tclose(type);
        H5Aclose(attr);
        return out;
    }
    bool variable_string(const char* path, const char* name) const {
        const hid_t attr = H5Aopen_by_name(file_, path, name, H5P_DEFAULT, H5P_DEFAULT);
        const hid_t type = H5Aget_type(attr);
        const bool variable = H5Tis_variable_str(type) > 0;
        H5Tclose(type);
        H5Aclose(attr);
        return variable;
    }
    std::vector<int> int_attribute(const char* path, const char* name) const {
        const hid_t attr = H5Aopen_by_name(file_, path, name, H5P_DEFAULT, H5P_DEFAULT);
        const hid_t space = H5Aget_space(attr);
        std::vector<int> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
        H5Aread(attr, H5T_NATIVE_INT, v.data());
        H5Sclose(space);
        H5Aclose(attr);
        return v;
    }
    bool scalar_attribute(const char* path, const char* name) const {
        const hid_t attr = H5Aopen_by_name(file_, path, name, H5P_DEFAULT, H5P_DEFAULT);
        const hid_t space = H5Aget_space(attr);
        const bool scalar = H5Sget_simple_extent_type(space) == H5S_SCALAR;
        H5Sclose(space);
        H5Aclose(attr);
        return scalar;
    }
    /// Whether two paths name the same object (hard links).
    bool same_object(const char* a, const char* b) const {
        H5O_info_t ia, ib;
        H5Oget_info_by_name(file_, a, &ia, H5P_DEFAULT);
        H5Oget_info_by_name(file_, b, &ib, H5P_DEFAULT);
        return ia.addr == ib.addr;
    }

  private:
    template <typename T>
    std::vector<T> read(const char* path, hid_t type) const {
        const hid_t set = H5Dopen2(file_, path, H5P_DEFAULT);
        const hid_t space = H5Dget_space(set);
        std::vector<T> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
        if (!v.empty()) H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        H5Sclose(space);
        H5Dclose(set);
        return v;
    }
    hid_t file_;
};

/// The grains' values of `table` for one element, as the file lays them out.
std::vector<double> expected(const ParticleTable& table, const std::string& element) {
    std::vector<double> v;
    for (const auto& r : table) {
        if (r.fixed) continue;
        if (element == "position") v.insert(v.end(), {r.x, r.y});
        if (element == "velocity") v.insert(v.end(), {r.vx, r.vy});
        if (element == "omega") v.push_back(r.omega);
        if (element == "angle") v.push_back(r.angle);
    }
    return v;
}

/// The frames of `times` concatenated, for one element.
std::vector<double> expected(const std::vector<double>& times, const std::string& element) {
    std::vector<double> v;
    for (double t : times) {
        const auto frame = expected(sample(t), element);
        v.insert(v.end(), frame.begin(), frame.end());
    }
    return v;
}

void write_frames(H5mdTrajectoryWriter& w, const std::vector<long long>& steps,
                  const std::vector<double>& times) {
    for (std::size_t i = 0; i < steps.size(); ++i)
        w.write_frame(steps[i], 0.5 * times[i], sample(times[i]), {});
}

TEST(H5mdTrajectory, LayoutIsH5md11WithTheWallsOnce) {
    test::ScratchDir dir;
    const fs::path file = dir.path() / "t.h5";
    H5mdTrajectoryWriter w(file, {kLength, kWidth}, options());
    write_frames(w, {0, 100, 200}, {0.0, 0.25, 0.5});
    w.finish();

    Reader r(file);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.int_attribute("/h5md", "version"), (std::vector<int>{1, 1}));
    EXPECT_EQ(r.strings("/h5md/author", "name"), std::vector<std::string>{"tester"});
    EXPECT_EQ(r.strings("/h5md/creator", "name"), std::vector<std::string>{"granpipe"});
    EXPECT_EQ(r.strings("/h5md/creator", "version"), std::vector<std::string>{"9.8.7"});
    EXPECT_EQ(r.int_attribute("/h5md/modules/units", "version"), (std::vector<int>{1, 0}));
    EXPECT_EQ(r.strings("/h5md/modules/units", "system"), std::vector<std::string>{"SI"});
    EXPECT_TRUE(r.variable_string("/h5md/modules/units", "system"));
    EXPECT_TRUE(r.variable_string("/particles/grains/position/value", "unit"));
    EXPECT_FALSE(r.variable_string("/particles/grains/box", "boundary"));
    for (const char* group : {"/particles/grains/box", "/particles/walls/box"}) {
        EXPECT_EQ(r.int_attribute(group, "dimension"), std::vector<int>{2}) << group;
        EXPECT_TRUE(r.scalar_attribute(group, "dimension")) << group;
        EXPECT_EQ(r.strings(group, "boundary"), (std::vector<std::string>{"periodic", "none"}));
    }
    EXPECT_EQ(r.doubles("/particles/grains/box/edges"), (std::vector<double>{kLength, kWidth}));

    EXPECT_EQ(r.ints("/particles/grains/id"), (std::vector<long long>{0, 1, 2}));
    EXPECT_EQ(r.ints("/particles/grains/species"), (std::vector<long long>{1, 1, 1}));
    EXPECT_EQ(r.doubles("/particles/grains/radius"), (std::vector<double>{0.01, 0.02, 0.03}));
    EXPECT_EQ(r.dims("/particles/grains/position/value"), (std::vector<hsize_t>{3, 3, 2}));
    EXPECT_EQ(r.dims("/particles/grains/velocity/value"), (std::vector<hsize_t>{3, 3, 2}));
    EXPECT_EQ(r.dims("/particles/grains/omega/value"), (std::vector<hsize_t>{3, 3}));
    EXPECT_EQ(r.dims("/particles/grains/angle/value"), (std::vector<hsize_t>{3, 3}));
    EXPECT_EQ(r.ints("/particles/grains/position/step"), (std::vector<long long>{0, 100, 200}));
    EXPECT_EQ(r.doubles("/particles/grains/position/time"),
              (std::vector<double>{0.0, 0.125, 0.25}));
    for (const char* e : {"velocity", "omega", "angle"}) {
        const std::string g = std::string("/particles/grains/") + e;
        EXPECT_TRUE(r.same_object((g + "/step").c_str(), "/particles/grains/position/step")) << e;
        EXPECT_TRUE(r.same_object((g + "/time").c_str(), "/particles/grains/position/time")) << e;
    }
    EXPECT_EQ(r.strings("/particles/grains/position/value", "unit"), std::vector<std::string>{"m"});
    EXPECT_EQ(r.strings("/particles/grains/velocity/value", "unit"),
              std::vector<std::string>{"m s-1"});
    EXPECT_EQ(r.strings("/particles/grains/position/time", "unit"), std::vector<std::string>{"s"});

    // The walls: time-independent, plain datasets.
    EXPECT_EQ(r.dims("/particles/walls/position"), (std::vector<hsize_t>{2, 2}));
    EXPECT_EQ(r.doubles("/particles/walls/position"), (std::vector<double>{0.0, 0.0, 0.9, kWidth}));
    EXPECT_EQ(r.ints("/particles/walls/id"), (std::vector<long long>{3, 4}));
    EXPECT_EQ(r.ints("/particles/walls/species"), (std::vector<long long>{2, 2}));
    EXPECT_EQ(r.doubles("/particles/walls/radius"), (std::vector<double>{0.005, 0.005}));
    EXPECT_FALSE(r.exists("/particles/walls/velocity"));
}

TEST(H5mdTrajectory, ValuesRoundTripBitForBitWithAndWithoutDeflate) {
    for (int deflate : {0, 6}) {
        test::ScratchDir dir;
        const fs::path file = dir.path() / "t.h5";
        H5mdTrajectoryWriter w(file, {kLength, kWidth}, options(deflate));
        const std::vector<double> times{0.0, 0.125, 1.0 / 7.0, 3.5};
        write_frames(w, {0, 10, 20, 30}, times);
        EXPECT_EQ(w.frames(), 4u);
        w.finish();
        Reader r(file);
        for (const char* e : {"position", "velocity", "omega", "angle"}) {
            const std::string path = std::string("/particles/grains/") + e + "/value";
            EXPECT_EQ(r.doubles(path.c_str()), expected(times, e)) << e << ", deflate " << deflate;
            EXPECT_EQ(r.filters(path.c_str()), deflate > 0 ? 2 : 0) << e;  // shuffle + deflate
        }
    }
}

TEST(H5mdTrajectory, TheSameFramesGiveTheSameBytes) {
    // No modification times in the objects' headers: one run, one file, byte for byte.
    test::ScratchDir dir;
    std::string bytes[2];
    for (int k = 0; k < 2; ++k) {
        const fs::path file = dir.path() / ("t" + std::to_string(k) + ".h5");
        H5mdTrajectoryWriter w(file, {kLength, kWidth}, options());
        write_frames(w, {0, 10, 20}, {0.0, 0.5, 1.0});
        w.finish();
        std::ifstream in(file, std::ios::binary);
        bytes[k].assign(std::istreambuf_iterator<char>(in), {});
        if (k == 0) ::sleep(1);  // HDF5's times have a resolution of one second
    }
    EXPECT_FALSE(bytes[0].empty());
    EXPECT_TRUE(bytes[0] == bytes[1]);
}

TEST(H5mdTrajectory, FramesAreReadableAfterEachWriteAndAfterSigkill) {
    test::ScratchDir dir;
    const fs::path file = dir.path() / "t.h5";
    {
        H5mdTrajectoryWriter w(file, {kLength, kWidth}, options());
        write_frames(w, {0, 10}, {0.0, 0.5});
        EXPECT_EQ(w.frames(), 2u);
    }
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        // No destructor, no close: the file is as a killed run leaves it.
        H5mdTrajectoryWriter w(file, {kLength, kWidth}, options());
        write_frames(w, {0, 10, 20}, {0.0, 0.5, 1.0});
        std::raise(SIGKILL);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    Reader r(file);
    ASSERT_TRUE(r.ok()) << "the file a killed writer left is not readable";
    EXPECT_EQ(r.ints("/particles/grains/position/step"), (std::vector<long long>{0, 10, 20}));
    EXPECT_EQ(r.doubles("/particles/grains/position/value"),
              expected(std::vector<double>{0.0, 0.5, 1.0}, "position"));
    const H5mdResume plan = H5mdTrajectoryWriter::prepare_resume(file, 20, 20);
    EXPECT_EQ(plan.frames, 3u);
}

TEST(H5mdTrajectory, ResumeDropsTheLaterFramesAndContinues) {
    test::ScratchDir dir;
    const fs::path file = dir.path() / "t.h5";
    {
        H5mdTrajectoryWriter w(file, {kLength, kWidth}, options());
        write_frames(w, {0, 10, 20, 30, 40}, {0.0, 0.1, 0.2, 0.3, 0.4});
        w.finish();
    }
    const H5mdResume plan = H5mdTrajectoryWriter::prepare_resume(file, 25, 20);
    EXPECT_EQ(plan.frames, 3u);
    {
        Reader unchanged(file);  // preparing changes nothing
        EXPECT_EQ(unchanged.dims("/particles/grains/omega/value"), (std::vector<hsize_t>{5, 3}));
    }
    H5mdTrajectoryWriter w = H5mdTrajectoryWriter::resume(plan, options());
    EXPECT_EQ(w.frames(), 3u);
    EXPECT_THROW(w.write_frame(20, 0.0, sample(0.0), {}), std::invalid_argument);
    write_frames(w, {30, 40}, {0.9, 1.9});
    w.finish();

    Reader r(file);
    EXPECT_EQ(r.ints("/particles/grains/position/step"),
              (std::vector<long long>{0, 10, 20, 30, 40}));
    EXPECT_EQ(r.ints("/particles/grains/velocity/step"),
              (std::vector<long long>{0, 10, 20, 30, 40}));
    const std::vector<double> times{0.0, 0.1, 0.2, 0.9, 1.9};
    for (const char* e : {"position", "velocity", "omega", "angle"})
        EXPECT_EQ(r.doubles((std::string("/particles/grains/") + e + "/value").c_str()),
                  expected(times, e))
            << e;
    EXPECT_EQ(r.doubles("/particles/walls/position"), (std::vector<double>{0.0, 0.0, 0.9, kWidth}));
}

TEST(H5mdTrajectory, ResumeToBeforeTheFirstFrameKeepsNone) {
    test::ScratchDir dir;
    const fs::path file = dir.path() / "t.h5";
    {
        H5mdTrajectoryWriter w(file, {kLength, kWidth}, options());
        write_frames(w, {10, 20}, {0.0, 0.1});
        w.finish();
    }
    H5mdTrajectoryWriter w =
        H5mdTrajectoryWriter::resume(H5mdTrajectoryWriter::prepare_resume(file, 5), options());
    EXPECT_EQ(w.frames(), 0u);
    write_frames(w, {7}, {0.3});
    w.finish();
    Reader r(file);
    EXPECT_EQ(r.ints("/particles/grains/position/step"), std::vector<long long>{7});
    EXPECT_EQ(r.doubles("/particles/grains/omega/value"), expected(sample(0.3), "omega"));
}

TEST(H5mdTrajectory, RefusedResumesSayWhy) {
    test::ScratchDir dir;
    const fs::path file = dir.path() / "t.h5";
    EXPECT_EQ(test::input_error([&] { H5mdTrajectoryWriter::prepare_resume(file, 10); }),
              file.string() + ": cannot resume the trajectory at step 10: the file does not exist");

    const fs::path junk = dir.write("junk.h5", std::string(4096, 'x'));
    EXPECT_NE(test::input_error([&] { H5mdTrajectoryWriter::prepare_resume(junk, 10); })
                  .find(junk.string() + ": cannot resume the trajectory at step 10: HDF5 cannot "
                                        "read it"),
              std::string::npos);

    {
        H5mdTrajectoryWriter w(file, {kLength, kWidth}, options());
        write_frames(w, {0, 10, 20}, {0.0, 0.1, 0.2});
        w.finish();
    }
    EXPECT_EQ(test::input_error([&] { H5mdTrajectoryWriter::prepare_resume(file, 35, 30); }),
              file.string() +
                  ": cannot resume the trajectory at step 35: the frame of step 30 is missing "
                  "(the file's frames at or before step 35 end at step 20)");

    // A file cut short (the end lost with the metadata written last) is damaged.
    const auto size = fs::file_size(file);
    fs::copy_file(file, dir.path() / "cut.h5");
    fs::resize_file(dir.path() / "cut.h5", size / 2);
    EXPECT_NE(test::input_error([&] {
                  H5mdTrajectoryWriter::prepare_resume(dir.path() / "cut.h5", 20);
              }).find("damaged"),
              std::string::npos);

    // An HDF5 file that is not an H5MD trajectory.
    const fs::path other = dir.path() / "other.h5";
    H5Fclose(H5Fcreate(other.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    EXPECT_NE(test::input_error([&] {
                  H5mdTrajectoryWriter::prepare_resume(other, 20);
              }).find("not an H5MD file"),
              std::string::npos);
}

TEST(H5mdTrajectory, MisuseThrows) {
    test::ScratchDir dir;
    H5mdTrajectoryWriter w(dir.path() / "t.h5", {kLength, kWidth}, options());
    const std::vector<std::uint32_t> two_ids{0, 1};
    EXPECT_THROW(w.write_frame(0, 0.0, sample(0.0), two_ids), std::invalid_argument);
    EXPECT_THROW(w.write_frame(-1, 0.0, sample(0.0), {}), std::invalid_argument);
    EXPECT_THROW(w.write_frame(0, std::nan(""), sample(0.0), {}), std::invalid_argument);
    w.write_frame(10, 0.0, sample(0.0), {});
    EXPECT_THROW(w.write_frame(10, 0.0, sample(0.0), {}), std::invalid_argument);
    ParticleTable moved_wall = sample(0.1);
    moved_wall.back().y += 1e-9;
    EXPECT_THROW(w.write_frame(20, 0.0, moved_wall, {}), std::logic_error);
    ParticleTable fewer = sample(0.1);
    fewer.erase(fewer.begin());
    EXPECT_THROW(w.write_frame(20, 0.0, fewer, {}), std::logic_error);
    EXPECT_THROW(H5mdTrajectoryWriter(dir.path() / "u.h5", {kLength, kWidth}, options(10)),
                 std::invalid_argument);
    EXPECT_THROW(
        H5mdTrajectoryWriter(dir.path() / "missing" / "u.h5", {kLength, kWidth}, options()),
        EnvironmentError);
    w.finish();
    EXPECT_THROW(w.write_frame(30, 0.0, sample(0.0), {}), std::logic_error);
}

}  // namespace
}  // namespace granpipe
