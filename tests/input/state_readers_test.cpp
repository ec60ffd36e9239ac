// The initial-state readers read columns the same way (io/column_map.hpp): by name, in
// any order; `id` kept; a pandas index column ignored; other unknown columns ignored
// with one warning; every missing required column named. Every number must be finite
// and in range, refused with file, line and column.
#include <gtest/gtest.h>

#include <sstream>

#include "io/csv_state.hpp"
#include "io/lammps_data.hpp"
#include "io/lammps_dump.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

using test::input_error;

ParticleFile csv(const std::string& text, const RowLimit& limit = {}) {
    std::istringstream in(text);
    return parse_state_file(in, "state.csv", limit);
}

ParticleFile data(const std::string& atoms, const std::string& velocities = "",
                  const std::string& box = "0 6.66 xlo xhi\n0 0.05 ylo yhi\n") {
    std::istringstream in("title\n\n2 atoms\n\n" + box + "\nAtoms # sphere\n\n" + atoms +
                          (velocities.empty() ? "" : "\nVelocities\n\n" + velocities));
    return parse_lammps_state(in, "state.data");
}

const std::string kDumpHead =
    "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp ff pp\n0 6.66\n"
    "0 0.05\n-0.01 0.01\n";

ParticleFile dump(const std::string& columns, const std::string& atoms) {
    std::istringstream in(kDumpHead + "ITEM: ATOMS " + columns + "\n" + atoms);
    return parse_lammps_dump_state(in, "state.dump");
}

TEST(CsvStateColumns, IdColumnIsKeptAndRowsKeepTheirLines) {
    const ParticleFile f = csv("# ids\nid,x,y,radius\n7,0.5,0.02,0.01\n\n3,0.6,0.03,0.01\n");
    ASSERT_EQ(f.particles.size(), 2u);
    EXPECT_EQ(f.ids, (std::vector<std::int64_t>{7, 3}));
    EXPECT_EQ(f.lines, (std::vector<std::size_t>{3, 5}));
    EXPECT_EQ(f.where(1), "state.csv:5");
    EXPECT_TRUE(f.warnings.empty());
}

TEST(CsvStateColumns, PandasIndexColumnIsIgnored) {
    // DataFrame.to_csv() with its default index: an unnamed first column.
    const ParticleFile unnamed = csv(",x,y,radius,vx\n0,0.5,0.02,0.01,1.5\n1,0.6,0.03,0.01,2\n");
    ASSERT_EQ(unnamed.particles.size(), 2u);
    EXPECT_EQ(unnamed.particles[1].vx, 2.0);
    EXPECT_TRUE(unnamed.ids.empty());
    EXPECT_TRUE(unnamed.warnings.empty());
    // Read back by pandas and written again: "Unnamed: 0".
    const ParticleFile again = csv("Unnamed: 0,x,y,radius\n0,0.5,0.02,0.01\n");
    EXPECT_EQ(again.particles[0].x, 0.5);
    EXPECT_TRUE(again.warnings.empty());
}

TEST(CsvStateColumns, UnknownColumnsAreIgnoredWithOneWarning) {
    const ParticleFile f = csv("x,y,colour,radius,mass\n0.5,0.02,red,0.01,4e-6\n");
    ASSERT_EQ(f.particles.size(), 1u);
    EXPECT_EQ(f.particles[0].radius, 0.01);
    ASSERT_EQ(f.warnings.size(), 1u);
    EXPECT_EQ(f.warnings[0],
              "state.csv:1: ignored columns 'colour', 'mass' (known: id, x, y, radius, vx, vy, "
              "omega, fixed, angle, density)");
}

TEST(CsvStateColumns, MissingRepeatedAndBadColumns) {
    EXPECT_EQ(input_error([] { csv("id,vx\n1,2\n"); }),
              "state.csv:1: missing columns 'x', 'y', 'radius' (required: 'x', 'y', 'radius')");
    EXPECT_EQ(input_error([] { csv("id,x,y,radius,id\n1,1,2,3,1\n"); }),
              "state.csv:1: column 'id' appears twice");
    EXPECT_EQ(input_error([] { csv("id,x,y,radius\n1,1,0.02,0.01\n1,2,0.02,0.01\n"); }),
              "state.csv:3: id 1 appears twice (first at line 2)");
    EXPECT_EQ(input_error([] { csv("id,x,y,radius\n-1,1,0.02,0.01\n"); }),
              "state.csv:2: column 'id': not an integer >= 0: '-1'");
    EXPECT_EQ(input_error([] { csv("id,x,y,radius\n1.5,1,0.02,0.01\n"); }),
              "state.csv:2: column 'id': not an integer >= 0: '1.5'");
}

TEST(CsvStateNumbers, NonFiniteNumbersAreRefusedWithLineAndColumn) {
    EXPECT_EQ(input_error([] { csv("x,y,radius\nnan,0.02,0.01\n"); }),
              "state.csv:2: column 'x': not a finite number: 'nan'");
    EXPECT_EQ(input_error([] { csv("x,y,radius\n1,-inf,0.01\n"); }),
              "state.csv:2: column 'y': not a finite number: '-inf'");
    EXPECT_EQ(input_error([] { csv("x,y,radius,vx\n1,0.02,0.01,1e400\n"); }),
              "state.csv:2: column 'vx': not a number: '1e400'");
    EXPECT_EQ(input_error([] { csv("x,y,radius\n1,0.02,inf\n"); }),
              "state.csv:2: column 'radius': not a finite number: 'inf'");
    EXPECT_EQ(input_error([] { csv("x,y,radius,omega\n1,0.02,0.01,NaN\n"); }),
              "state.csv:2: column 'omega': not a finite number: 'NaN'");
    EXPECT_EQ(input_error([] { csv("x,y,radius,density\n1,0.02,0.01,-1\n"); }),
              "state.csv:2: column 'density' must be >= 0 (got -1)");
}

TEST(CsvStateNumbers, RowsBeyondTheLimitAreRefusedBeforeTheyAreRead) {
    RowLimit limit;
    limit.max_rows = 2;
    limit.reason = "not enough memory";
    EXPECT_EQ(input_error([&] { csv("x,y,radius\n1,2,3\n1,2,3\n1,2,3\n", limit); }),
              "state.csv:4: more than 2 particles: not enough memory");
}

TEST(LammpsDataState, IdsLinesAndBox) {
    const ParticleFile f = data("9 1 0.02 1 0.5 0.025 0\n4 2 0.0066 1 0.1 0 0\n");
    EXPECT_EQ(f.ids, (std::vector<std::int64_t>{4, 9}));  // by id
    EXPECT_EQ(f.lines, (std::vector<std::size_t>{11, 10}));
    ASSERT_TRUE(f.box);
    EXPECT_EQ((*f.box)[1], 6.66);
}

TEST(LammpsDataState, EveryNumberFiniteAndInRange) {
    EXPECT_EQ(input_error([] { data("1 1 0.02 1 nan 0.025 0\n2 1 0.02 1 1 0.025 0\n"); }),
              "state.data:10: x: not a finite number: 'nan'");
    EXPECT_EQ(input_error([] { data("1 1 inf 1 1 0.025 0\n2 1 0.02 1 1 0.025 0\n"); }),
              "state.data:10: diameter: not a finite number: 'inf'");
    EXPECT_EQ(input_error([] {
                  data("1 1 0.02 1 1 0.025 0\n2 1 0.02 1 2 0.025 0\n",
                       "1 0 0 0 0 0 inf\n2 0 0 0 0 0 0\n");
              }),
              "state.data:15: wz: not a finite number: 'inf'");
    EXPECT_EQ(input_error([] { data("0 1 0.02 1 1 0.025 0\n2 1 0.02 1 1 0.025 0\n"); }),
              "state.data:10: atom id must be in [1, 9223372036854775807] (got 0)");
    EXPECT_EQ(input_error([] { data("1 0 0.02 1 1 0.025 0\n2 1 0.02 1 1 0.025 0\n"); }),
              "state.data:10: atom type must be in [1, 2147483647] (got 0)");
    EXPECT_EQ(
        input_error([] { data("1 1 0.02 1 1 0.025 0 9999999999 0 0\n2 1 0.02 1 1 0.025 0\n"); }),
        "state.data:10: image flag ix must be in [-2147483648, 2147483647] (got 9999999999)");
    EXPECT_EQ(
        input_error([] { data("1 1 0.02 1 1 0.025 0\n", "", "6.66 0 xlo xhi\n0 0.05 ylo yhi\n"); }),
        "state.data:5: xlo = 6.66 must be below xhi = 0");
}

TEST(LammpsDataState, AtomCountBeyondTheLimitIsRefusedAtTheHeader) {
    std::istringstream in("title\n\n100000000000 atoms\n");
    RowLimit limit;
    limit.max_rows = 1000;
    limit.reason = "memory";
    EXPECT_EQ(input_error([&] { parse_lammps_state(in, "big.data", limit); }),
              "big.data:3: 100000000000 atoms, more than 1000: memory");
}

TEST(LammpsDumpState, ColumnsByNameUnknownOnesWarnedLastFrameKept) {
    const ParticleFile f =
        dump("fx radius type x id y omegaz", "9 0.01 1 0.5 4 0.02 3\n0 0.01 2 0.1 7 0 0\n");
    ASSERT_EQ(f.particles.size(), 2u);
    EXPECT_EQ(f.ids, (std::vector<std::int64_t>{4, 7}));
    EXPECT_EQ(f.particles[0].omega, 3.0);
    EXPECT_TRUE(f.particles[1].fixed);
    EXPECT_EQ(f.lines, (std::vector<std::size_t>{10, 11}));
    ASSERT_EQ(f.warnings.size(), 1u);
    EXPECT_EQ(f.warnings[0],
              "state.dump:9: ignored column 'fx' (known: id, type, x, y, radius, vx, vy, omegaz, "
              "angle, z, vz)");
    // granpipe's own layout warns of nothing.
    EXPECT_TRUE(dump("id type radius x y z vx vy vz omegaz angle",
                     "1 1 0.01 0.5 0.02 0 0 0 0 0 0\n2 1 0.01 0.6 0.03 0 0 0 0 0 0\n")
                    .warnings.empty());
}

TEST(LammpsDumpState, RadiusRequiredIdsUniqueNumbersFinite) {
    EXPECT_EQ(input_error([] { dump("id type x y", "1 1 0.5 0.02\n2 1 0.6 0.02\n"); }),
              "state.dump:9: ITEM: ATOMS: missing column 'radius' (required: 'id', 'type', 'x', "
              "'y', 'radius')");
    EXPECT_EQ(
        input_error([] { dump("id type radius x y", "1 1 0.01 0.5 0.02\n1 1 0.01 0.6 0.02\n"); }),
        "state.dump:11: atom id 1 appears twice (first at line 10)");
    EXPECT_EQ(
        input_error([] { dump("id type radius x y", "1 1 0.01 inf 0.02\n2 1 0.01 0.6 0.02\n"); }),
        "state.dump:10: x: not a finite number: 'inf'");
    EXPECT_EQ(
        input_error([] { dump("id type radius x y", "1 1 0 0.5 0.02\n2 1 0.01 0.6 0.02\n"); }),
        "state.dump:10: radius must be > 0 (got 0)");
}

TEST(LammpsDumpState, AHugeAtomCountDoesNotReserveMemory) {
    // 1e18 atoms announced, two present: the frame ends early, reported as such (the
    // count alone once reserved 1e18 entries: length_error, "internal error").
    std::istringstream in(
        "ITEM: TIMESTEP\n1\nITEM: NUMBER OF ATOMS\n1000000000000000000\nITEM: BOX BOUNDS pp "
        "ff pp\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y\n1 1 0.5 0.5\n");
    const std::string m = input_error([&] { parse_lammps_dump(in, "big.dump"); });
    EXPECT_EQ(m,
              "big.dump:11: the file ends inside a frame (expected atom 2 of "
              "1000000000000000000)");
}

}  // namespace
}  // namespace granpipe
