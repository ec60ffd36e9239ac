// The H5MD trajectory through HDF5's C API: the layout, one frame appended per call,
// flushed; resumes that set the time-dependent datasets' extent back.
#include "io/h5md_trajectory.hpp"

#include <fmt/format.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace granpipe {
namespace {

namespace fs = std::filesystem;

/// Frames' particle rows per chunk at most: a chunk of one frame of up to 64 Ki particles
/// (1 MiB of positions), so that a frame is written as whole chunks and read back in few.
constexpr hsize_t kMaxChunkRows = 65536;
/// Steps and times per chunk: small, each flush rewrites the last one.
constexpr hsize_t kStepChunk = 256;
constexpr int kGrainSpecies = 1;  // as the LAMMPS dump's atom types
constexpr int kWallSpecies = 2;

/// An HDF5 failure; the public functions turn it into the error their contract names.
class H5Failure : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// HDF5 prints its error stack to stderr by default; granpipe reports errors itself.
void quiet_hdf5() {
    static std::once_flag once;
    std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

/// An HDF5 identifier, closed with its own close function.
class Handle {
  public:
    using Close = herr_t (*)(hid_t);
    Handle() = default;
    Handle(hid_t id, Close closer, const char* what) : id_(id), close_(closer) {
        if (id_ < 0) throw H5Failure(what);
    }
    Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, -1)), close_(o.close_) {}
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, -1);
            close_ = o.close_;
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { reset(); }
    hid_t get() const { return id_; }
    void reset() { close(); }
    /// Closes now; the status of the close function (0 when there was nothing to close).
    herr_t close() {
        const herr_t status = id_ >= 0 && close_ ? close_(id_) : 0;
        id_ = -1;
        return status;
    }

  private:
    hid_t id_ = -1;
    Close close_ = nullptr;
};

void check(herr_t status, const char* what) {
    if (status < 0) throw H5Failure(what);
}

/// Creation properties of `plist_class` without the objects' modification times, which
/// HDF5 records by default: one run, one file, byte for byte.
Handle untimed(hid_t plist_class) {
    Handle plist(H5Pcreate(plist_class), H5Pclose, "property list");
    check(H5Pset_obj_track_times(plist.get(), false), "property list");
    return plist;
}

Handle make_group(hid_t parent, const char* name) {
    const Handle plist = untimed(H5P_GROUP_CREATE);
    return {H5Gcreate2(parent, name, H5P_DEFAULT, plist.get(), H5P_DEFAULT), H5Gclose, name};
}
Handle open_group(hid_t parent, const char* name) {
    return {H5Gopen2(parent, name, H5P_DEFAULT), H5Gclose, name};
}
Handle open_dataset(hid_t parent, const char* name) {
    return {H5Dopen2(parent, name, H5P_DEFAULT), H5Dclose, name};
}
Handle simple_space(std::span<const hsize_t> dims, std::span<const hsize_t> max = {}) {
    return {H5Screate_simple(static_cast<int>(dims.size()), dims.data(),
                             max.empty() ? nullptr : max.data()),
            H5Sclose, "dataspace"};
}
Handle string_type(std::size_t length) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
    check(H5Tset_size(type.get(), length + 1), "string type");
    check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), "string type");
    return type;
}

void string_attribute(hid_t object, const char* name, const std::string& value) {
    const Handle type = string_type(value.size());
    const Handle space(H5Screate(H5S_SCALAR), H5Sclose, "dataspace");
    const Handle attr(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                      H5Aclose, name);
    check(H5Awrite(attr.get(), type.get(), value.c_str()), name);
}

/// A variable-length ASCII string, as H5MD's units module has its `unit` and `system`.
void vlen_string_attribute(hid_t object, const char* name, const char* value) {
    const Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
    check(H5Tset_size(type.get(), H5T_VARIABLE), "string type");
    check(H5Tset_cset(type.get(), H5T_CSET_ASCII), "string type");
    const Handle space(H5Screate(H5S_SCALAR), H5Sclose, "dataspace");
    const Handle attr(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                      H5Aclose, name);
    check(H5Awrite(attr.get(), type.get(), &value), name);
}

/// Fixed-length strings of one length (the longest), as H5MD's box/boundary is.
void strings_attribute(hid_t object, const char* name, std::span<const std::string> values) {
    std::size_t length = 0;
    for (const auto& v : values) length = std::max(length, v.size());
    std::vector<char> packed(values.size() * (length + 1), '\0');
    for (std::size_t i = 0; i < values.size(); ++i)
        std::copy(values[i].begin(), values[i].end(), packed.begin() + i * (length + 1));
    const Handle type = string_type(length);
    const std::array<hsize_t, 1> dims{values.size()};
    const Handle space = simple_space(dims);
    const Handle attr(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                      H5Aclose, name);
    check(H5Awrite(attr.get(), type.get(), packed.data()), name);
}

void ints_attribute(hid_t object, const char* name, std::span<const int> values, bool scalar) {
    const std::array<hsize_t, 1> dims{values.size()};
    const Handle space =
        scalar ? Handle(H5Screate(H5S_SCALAR), H5Sclose, "dataspace") : simple_space(dims);
    const Handle attr(
        H5Acreate2(object, name, H5T_STD_I32LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
        name);
    check(H5Awrite(attr.get(), H5T_NATIVE_INT, values.data()), name);
}

std::vector<int> read_ints_attribute(hid_t object, const char* name) {
    const Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, name);
    const Handle space(H5Aget_space(attr.get()), H5Sclose, name);
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    if (n < 0) throw H5Failure(name);
    std::vector<int> values(static_cast<std::size_t>(n));
    check(H5Aread(attr.get(), H5T_NATIVE_INT, values.data()), name);
    return values;
}

/// A time-independent dataset of `rows` x `width` values (width 0: one value per row).
template <typename T>
void write_fixed(hid_t group, const char* name, hid_t file_type, hid_t mem_type,
                 const std::vector<T>& values, std::size_t width, const char* unit) {
    std::vector<hsize_t> dims{values.size() / std::max<std::size_t>(width, 1)};
    if (width > 0) dims.push_back(width);
    const Handle space = simple_space(dims);
    const Handle set(H5Dcreate2(group, name, file_type, space.get(), H5P_DEFAULT,
                                untimed(H5P_DATASET_CREATE).get(), H5P_DEFAULT),
                     H5Dclose, name);
    if (!values.empty())
        check(H5Dwrite(set.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), name);
    if (unit) vlen_string_attribute(set.get(), "unit", unit);
}

template <typename T>
std::vector<T> read_all(hid_t parent, const char* name, hid_t mem_type) {
    const Handle set = open_dataset(parent, name);
    const Handle space(H5Dget_space(set.get()), H5Sclose, name);
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    if (n < 0) throw H5Failure(name);
    std::vector<T> values(static_cast<std::size_t>(n));
    if (n > 0)
        check(H5Dread(set.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), name);
    return values;
}

/// The dimensions of a dataset.
std::vector<hsize_t> dims_of(hid_t set) {
    const Handle space(H5Dget_space(set), H5Sclose, "dataspace");
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0) throw H5Failure("dataspace");
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    return dims;
}

/// The names of the time-dependent elements of /particles/grains, and each one's width
/// (0: a scalar per grain).
struct ElementSpec {
    const char* name;
    std::size_t width;
    const char* unit;
};
constexpr std::array<ElementSpec, 4> kElements{
    {{"position", 2, "m"}, {"velocity", 2, "m s-1"}, {"omega", 0, "rad s-1"}, {"angle", 0, "rad"}}};

}  // namespace

struct H5mdTrajectoryWriter::File {
    fs::path path;
    H5mdBox box;
    H5mdOptions options;
    Handle file;
    // After the first frame (or a resume of a file that has one): the open datasets.
    bool has_grains = false;
    Handle step, time;
    std::array<Handle, kElements.size()> values;
    std::size_t frames = 0;
    std::optional<std::int64_t> last_step;
    // The particles written once, to check that every frame has the same.
    std::vector<std::int64_t> grain_ids, wall_ids;
    std::vector<double> grain_radius, wall_radius, wall_position;
    bool finished = false;
    // One frame's values, reused from frame to frame.
    std::array<std::vector<double>, kElements.size()> rows;

    [[noreturn]] void fail(const H5Failure& e) const {
        throw EnvironmentError(
            fmt::format("{}: HDF5 cannot write the trajectory ({})", path.string(), e.what()));
    }

    void write_header();
    void write_box(hid_t group) const;
    void create_grains(std::span<const std::int64_t> ids, std::span<const double> radius);
    void create_walls(std::span<const std::int64_t> ids, std::span<const double> position,
                      std::span<const double> radius);
    void open_existing();
    void append(std::int64_t step_value, double time_s);
};

void H5mdTrajectoryWriter::File::write_header() {
    const Handle h5md = make_group(file.get(), "h5md");
    const std::array<int, 2> version{1, 1};
    ints_attribute(h5md.get(), "version", version, false);
    const Handle author = make_group(h5md.get(), "author");
    string_attribute(author.get(), "name", options.author.empty() ? "unknown" : options.author);
    const Handle creator = make_group(h5md.get(), "creator");
    string_attribute(creator.get(), "name", "granpipe");
    string_attribute(creator.get(), "version", options.creator_version);
    const Handle modules = make_group(h5md.get(), "modules");
    const Handle units = make_group(modules.get(), "units");
    const std::array<int, 2> units_version{1, 0};
    ints_attribute(units.get(), "version", units_version, false);
    vlen_string_attribute(units.get(), "system", "SI");
    const Handle particles = make_group(file.get(), "particles");
}

void H5mdTrajectoryWriter::File::write_box(hid_t group) const {
    const Handle g = make_group(group, "box");
    const std::array<int, 1> dimension{2};
    ints_attribute(g.get(), "dimension", dimension, true);
    const std::array<std::string, 2> boundary{"periodic", "none"};
    strings_attribute(g.get(), "boundary", boundary);
    // Across the pipe the edge is a placeholder (boundary "none"): the pipe's width.
    write_fixed(g.get(), "edges", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                std::vector<double>{box.length_m, box.width_m}, 0, "m");
}

void H5mdTrajectoryWriter::File::create_grains(std::span<const std::int64_t> ids,
                                               std::span<const double> radius) {
    const Handle particles = open_group(file.get(), "particles");
    const Handle grains = make_group(particles.get(), "grains");
    write_box(grains.get());
    const std::size_t n = ids.size();
    write_fixed(grains.get(), "id", H5T_STD_I64LE, H5T_NATIVE_INT64,
                std::vector<std::int64_t>(ids.begin(), ids.end()), 0, nullptr);
    write_fixed(grains.get(), "species", H5T_STD_I32LE, H5T_NATIVE_INT,
                std::vector<int>(n, kGrainSpecies), 0, nullptr);
    write_fixed(grains.get(), "radius", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                std::vector<double>(radius.begin(), radius.end()), 0, "m");

    const std::array<hsize_t, 1> no_steps{0}, unlimited{H5S_UNLIMITED}, step_chunk{kStepChunk};
    const Handle series_space = simple_space(no_steps, unlimited);
    const Handle series_plist = untimed(H5P_DATASET_CREATE);
    check(H5Pset_chunk(series_plist.get(), 1, step_chunk.data()), "chunks");
    for (std::size_t e = 0; e < kElements.size(); ++e) {
        const ElementSpec& spec = kElements[e];
        const Handle g = make_group(grains.get(), spec.name);
        if (e == 0) {
            step = Handle(H5Dcreate2(g.get(), "step", H5T_STD_I64LE, series_space.get(),
                                     H5P_DEFAULT, series_plist.get(), H5P_DEFAULT),
                          H5Dclose, "step");
            time = Handle(H5Dcreate2(g.get(), "time", H5T_IEEE_F64LE, series_space.get(),
                                     H5P_DEFAULT, series_plist.get(), H5P_DEFAULT),
                          H5Dclose, "time");
            vlen_string_attribute(time.get(), "unit", "s");
        } else {
            // One time grid for every element: the same datasets, hard-linked.
            check(H5Lcreate_hard(grains.get(), "position/step", g.get(), "step", H5P_DEFAULT,
                                 H5P_DEFAULT),
                  "step link");
            check(H5Lcreate_hard(grains.get(), "position/time", g.get(), "time", H5P_DEFAULT,
                                 H5P_DEFAULT),
                  "time link");
        }
        std::vector<hsize_t> dims{0, n}, max{H5S_UNLIMITED, n},
            chunk{1, std::clamp<hsize_t>(n, 1, kMaxChunkRows)};
        if (spec.width > 0) {
            dims.push_back(spec.width);
            max.push_back(spec.width);
            chunk.push_back(spec.width);
        }
        const Handle space = simple_space(dims, max);
        const Handle plist = untimed(H5P_DATASET_CREATE);
        check(H5Pset_chunk(plist.get(), static_cast<int>(chunk.size()), chunk.data()), "chunks");
        if (options.deflate_level > 0) {
            check(H5Pset_shuffle(plist.get()), "shuffle filter");
            check(H5Pset_deflate(plist.get(), static_cast<unsigned>(options.deflate_level)),
                  "deflate filter");
        }
        values[e] = Handle(H5Dcreate2(g.get(), "value", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                      plist.get(), H5P_DEFAULT),
                           H5Dclose, spec.name);
        vlen_string_attribute(values[e].get(), "unit", spec.unit);
    }
    has_grains = true;
}

void H5mdTrajectoryWriter::File::create_walls(std::span<const std::int64_t> ids,
                                              std::span<const double> position,
                                              std::span<const double> radius) {
    if (ids.empty()) return;
    const Handle particles = open_group(file.get(), "particles");
    const Handle walls = make_group(particles.get(), "walls");
    write_box(walls.get());
    write_fixed(walls.get(), "id", H5T_STD_I64LE, H5T_NATIVE_INT64,
                std::vector<std::int64_t>(ids.begin(), ids.end()), 0, nullptr);
    write_fixed(walls.get(), "species", H5T_STD_I32LE, H5T_NATIVE_INT,
                std::vector<int>(ids.size(), kWallSpecies), 0, nullptr);
    write_fixed(walls.get(), "radius", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                std::vector<double>(radius.begin(), radius.end()), 0, "m");
    write_fixed(walls.get(), "position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                std::vector<double>(position.begin(), position.end()), 2, "m");
}

void H5mdTrajectoryWriter::File::open_existing() {
    if (H5Lexists(file.get(), "particles/grains", H5P_DEFAULT) <= 0) return;
    const Handle grains = open_group(file.get(), "particles/grains");
    step = open_dataset(grains.get(), "position/step");
    time = open_dataset(grains.get(), "position/time");
    for (std::size_t e = 0; e < kElements.size(); ++e)
        values[e] = open_dataset(grains.get(), fmt::format("{}/value", kElements[e].name).c_str());
    grain_ids = read_all<std::int64_t>(grains.get(), "id", H5T_NATIVE_INT64);
    grain_radius = read_all<double>(grains.get(), "radius", H5T_NATIVE_DOUBLE);
    if (H5Lexists(file.get(), "particles/walls", H5P_DEFAULT) > 0) {
        const Handle walls = open_group(file.get(), "particles/walls");
        wall_ids = read_all<std::int64_t>(walls.get(), "id", H5T_NATIVE_INT64);
        wall_radius = read_all<double>(walls.get(), "radius", H5T_NATIVE_DOUBLE);
        wall_position = read_all<double>(walls.get(), "position", H5T_NATIVE_DOUBLE);
    }
    has_grains = true;
}

/// Extends every time-dependent dataset by one frame and writes `rows` into it.
void H5mdTrajectoryWriter::File::append(std::int64_t step_value, double time_s) {
    const hsize_t t = frames;
    const hsize_t n = grain_ids.size();
    const std::array<hsize_t, 1> series_dims{t + 1}, at{t}, one{1};
    for (hid_t set : {step.get(), time.get()})
        check(H5Dset_extent(set, series_dims.data()), "extent");
    const Handle one_space = simple_space(one);
    auto write_point = [&](hid_t set, hid_t mem_type, const void* value) {
        const Handle space(H5Dget_space(set), H5Sclose, "dataspace");
        check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, at.data(), nullptr, one.data(),
                                  nullptr),
              "selection");
        check(H5Dwrite(set, mem_type, one_space.get(), space.get(), H5P_DEFAULT, value), "write");
    };
    write_point(step.get(), H5T_NATIVE_INT64, &step_value);
    write_point(time.get(), H5T_NATIVE_DOUBLE, &time_s);
    for (std::size_t e = 0; e < kElements.size(); ++e) {
        std::vector<hsize_t> dims{t + 1, n}, start{t, 0}, count{1, n};
        if (kElements[e].width > 0) {
            dims.push_back(kElements[e].width);
            start.push_back(0);
            count.push_back(kElements[e].width);
        }
        const hid_t set = values[e].get();
        check(H5Dset_extent(set, dims.data()), "extent");
        const Handle space(H5Dget_space(set), H5Sclose, "dataspace");
        check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(),
                                  nullptr),
              "selection");
        const Handle mem = simple_space(std::span<const hsize_t>(count).subspan(1));
        check(H5Dwrite(set, H5T_NATIVE_DOUBLE, mem.get(), space.get(), H5P_DEFAULT, rows[e].data()),
              kElements[e].name);
    }
    check(H5Fflush(file.get(), H5F_SCOPE_LOCAL), "flush");
    ++frames;
    last_step = step_value;
}

H5mdTrajectoryWriter::H5mdTrajectoryWriter(std::unique_ptr<File> file) : file_(std::move(file)) {}

H5mdTrajectoryWriter::H5mdTrajectoryWriter(fs::path path, H5mdBox box, H5mdOptions options) {
    quiet_hdf5();
    if (options.deflate_level < 0 || options.deflate_level > 9)
        throw std::invalid_argument(
            fmt::format("H5mdTrajectoryWriter: deflate level {} (0..9)", options.deflate_level));
    file_ = std::make_unique<File>();
    file_->path = std::move(path);
    file_->box = box;
    file_->options = std::move(options);
    try {
        // The HDF5 1.8 file format (superblock version 2): readable by every HDF5 since
        // 1.8, and without the "open for writing" flags of the 1.10 format, which would
        // make the file unreadable after a crash until h5clear cleared them.
        const Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "property list");
        check(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18), "file format");
        const Handle fcpl = untimed(H5P_FILE_CREATE);  // the root group's times
        file_->file = Handle(H5Fcreate(file_->path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()),
                             H5Fclose, "create the file");
        file_->write_header();
        check(H5Fflush(file_->file.get(), H5F_SCOPE_LOCAL), "flush");
    } catch (const H5Failure& e) {
        file_->fail(e);
    }
}

H5mdTrajectoryWriter::H5mdTrajectoryWriter(H5mdTrajectoryWriter&&) noexcept = default;
H5mdTrajectoryWriter& H5mdTrajectoryWriter::operator=(H5mdTrajectoryWriter&&) noexcept = default;
H5mdTrajectoryWriter::~H5mdTrajectoryWriter() = default;

H5mdResume H5mdTrajectoryWriter::prepare_resume(const fs::path& path, std::int64_t up_to_step,
                                                std::optional<std::int64_t> last_frame_step) {
    quiet_hdf5();
    auto refuse = [&](const std::string& why) {
        return InputError(fmt::format("{}: cannot resume the trajectory at step {}: {}",
                                      path.string(), up_to_step, why));
    };
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw refuse("the file does not exist");
    std::vector<std::int64_t> steps;
    try {
        const Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open");
        try {
            const Handle h5md = open_group(file.get(), "h5md");
            if (read_ints_attribute(h5md.get(), "version") != std::vector<int>{1, 1})
                throw refuse("not an H5MD 1.1 file");
        } catch (const H5Failure&) {
            throw refuse("no /h5md group with a version: not an H5MD file");
        }
        if (H5Lexists(file.get(), "particles/grains", H5P_DEFAULT) > 0) {
            const Handle grains = open_group(file.get(), "particles/grains");
            steps = read_all<std::int64_t>(grains.get(), "position/step", H5T_NATIVE_INT64);
            const std::size_t n =
                read_all<std::int64_t>(grains.get(), "id", H5T_NATIVE_INT64).size();
            const Handle time = open_dataset(grains.get(), "position/time");
            if (dims_of(time.get()) != std::vector<hsize_t>{steps.size()})
                throw refuse(
                    fmt::format("position/time does not hold the {} frames of "
                                "position/step",
                                steps.size()));
            for (const ElementSpec& spec : kElements) {
                const Handle set =
                    open_dataset(grains.get(), fmt::format("{}/value", spec.name).c_str());
                std::vector<hsize_t> want{steps.size(), n};
                if (spec.width > 0) want.push_back(spec.width);
                if (dims_of(set.get()) != want)
                    throw refuse(fmt::format("{}/value does not hold {} frames of {} grains",
                                             spec.name, steps.size(), n));
            }
        }
    } catch (const H5Failure& e) {
        throw refuse(fmt::format(
            "HDF5 cannot read it ({}): the file is damaged, perhaps by a crash while a frame "
            "was being written",
            e.what()));
    }
    std::size_t kept = 0;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        if (i > 0 && steps[i] <= steps[i - 1])
            throw refuse(fmt::format("its steps do not increase (frame {}: step {} after {})", i,
                                     steps[i], steps[i - 1]));
        if (steps[i] <= up_to_step) kept = i + 1;
    }
    if (last_frame_step) {
        const std::int64_t last = kept > 0 ? steps[kept - 1] : -1;
        if (last != *last_frame_step)
            throw refuse(fmt::format(
                "the frame of step {} is missing (the file's frames at or "
                "before step {} end {})",
                *last_frame_step, up_to_step,
                kept > 0 ? fmt::format("at step {}", last) : std::string("before they begin")));
    }
    return {path, kept};
}

H5mdTrajectoryWriter H5mdTrajectoryWriter::resume(const H5mdResume& plan, H5mdOptions options) {
    quiet_hdf5();
    auto file = std::make_unique<File>();
    file->path = plan.file;
    file->options = std::move(options);
    try {
        file->file = Handle(H5Fopen(plan.file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose,
                            "open the file");
        file->open_existing();
        if (file->has_grains) {
            const std::array<hsize_t, 1> kept{plan.frames};
            for (hid_t set : {file->step.get(), file->time.get()})
                check(H5Dset_extent(set, kept.data()), "extent");
            for (std::size_t e = 0; e < kElements.size(); ++e) {
                std::vector<hsize_t> dims = dims_of(file->values[e].get());
                dims[0] = plan.frames;
                check(H5Dset_extent(file->values[e].get(), dims.data()), "extent");
            }
            file->frames = plan.frames;
            if (plan.frames > 0) {
                const auto steps = read_all<std::int64_t>(
                    file->file.get(), "particles/grains/position/step", H5T_NATIVE_INT64);
                file->last_step = steps.back();
            }
        }
        check(H5Fflush(file->file.get(), H5F_SCOPE_LOCAL), "flush");
    } catch (const H5Failure& e) {
        file->fail(e);
    }
    return H5mdTrajectoryWriter(std::move(file));
}

void H5mdTrajectoryWriter::write_frame(std::int64_t step, double time_s,
                                       const ParticleTable& particles,
                                       std::span<const std::uint32_t> ids) {
    File& f = *file_;
    if (f.finished) throw std::logic_error("H5mdTrajectoryWriter::write_frame after finish()");
    if (!ids.empty() && ids.size() != particles.size())
        throw std::invalid_argument(fmt::format("H5mdTrajectoryWriter: {} ids for {} particles",
                                                ids.size(), particles.size()));
    if (step < 0)
        throw std::invalid_argument(fmt::format("H5mdTrajectoryWriter: step {} < 0", step));
    if (f.last_step && step <= *f.last_step)
        throw std::invalid_argument(fmt::format(
            "H5mdTrajectoryWriter: step {} does not follow step {}", step, *f.last_step));
    if (!std::isfinite(time_s))
        throw std::invalid_argument("H5mdTrajectoryWriter: time is not finite");

    std::vector<std::int64_t> grain_ids, wall_ids;
    std::vector<double> grain_radius, wall_radius, wall_position;
    for (auto& r : f.rows) r.clear();
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const ParticleRecord& p = particles[i];
        const std::int64_t id = ids.empty() ? static_cast<std::int64_t>(i) : ids[i];
        if (p.fixed) {
            wall_ids.push_back(id);
            wall_radius.push_back(p.radius);
            wall_position.insert(wall_position.end(), {p.x, p.y});
            continue;
        }
        grain_ids.push_back(id);
        grain_radius.push_back(p.radius);
        f.rows[0].insert(f.rows[0].end(), {p.x, p.y});
        f.rows[1].insert(f.rows[1].end(), {p.vx, p.vy});
        f.rows[2].push_back(p.omega);
        f.rows[3].push_back(p.angle);
    }
    try {
        if (!f.has_grains) {
            f.create_grains(grain_ids, grain_radius);
            f.create_walls(wall_ids, wall_position, wall_radius);
            f.grain_ids = grain_ids;
            f.grain_radius = grain_radius;
            f.wall_ids = wall_ids;
            f.wall_radius = wall_radius;
            f.wall_position = wall_position;
        } else if (grain_ids != f.grain_ids || grain_radius != f.grain_radius) {
            throw std::logic_error(
                fmt::format("H5mdTrajectoryWriter: the grains changed ({} written once, {} now)",
                            f.grain_ids.size(), grain_ids.size()));
        } else if (wall_ids != f.wall_ids || wall_radius != f.wall_radius ||
                   wall_position != f.wall_position) {
            throw std::logic_error(fmt::format(
                "H5mdTrajectoryWriter: the fixed particles changed ({} written once, {} now)",
                f.wall_ids.size(), wall_ids.size()));
        }
        f.append(step, time_s);
    } catch (const H5Failure& e) {
        f.fail(e);
    }
}

void H5mdTrajectoryWriter::flush() {
    File& f = *file_;
    if (f.finished) return;
    try {
        check(H5Fflush(f.file.get(), H5F_SCOPE_LOCAL), "flush");
        void* handle = nullptr;
        check(H5Fget_vfd_handle(f.file.get(), H5P_DEFAULT, &handle), "file descriptor");
        if (handle && ::fsync(*static_cast<int*>(handle)) != 0) throw H5Failure("fsync");
    } catch (const H5Failure& e) {
        f.fail(e);
    }
}

void H5mdTrajectoryWriter::finish() {
    File& f = *file_;
    if (f.finished) return;
    flush();
    f.step.reset();
    f.time.reset();
    for (auto& v : f.values) v.reset();
    f.finished = true;
    if (f.file.close() < 0) f.fail(H5Failure("close"));
}

std::size_t H5mdTrajectoryWriter::frames() const {
    return file_->frames;
}

}  // namespace granpipe
