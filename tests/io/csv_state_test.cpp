// State CSV: exact round trips, tolerant column order, and located errors.
#include "io/csv_state.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <fstream>
#include <sstream>

#include "core/random.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

using test::input_error;

ParticleTable parse(const std::string& text) {
    std::istringstream in(text);
    return parse_state_csv(in, "state.csv");
}

// Doubles from random bit patterns (finite ones): the hardest case for formatting.
double random_double(Random& rng) {
    while (true) {
        const double d = std::bit_cast<double>(rng.next_u64());
        if (std::isfinite(d)) return d;
    }
}

ParticleTable random_table(Random& rng, std::size_t n) {
    ParticleTable t(n);
    for (auto& p : t) {
        p.x = random_double(rng);
        p.y = random_double(rng);
        p.radius = std::abs(random_double(rng)) + 1e-300;
        p.vx = random_double(rng);
        p.vy = random_double(rng);
        p.omega = random_double(rng);
        p.angle = random_double(rng);
        p.fixed = rng.uniform() < 0.3;
    }
    return t;
}

void expect_same_bits(const ParticleTable& a, const ParticleTable& b, bool with_angle) {
    ASSERT_EQ(a.size(), b.size());
    const auto bits = [](double d) { return std::bit_cast<std::uint64_t>(d); };
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(bits(a[i].x), bits(b[i].x));
        EXPECT_EQ(bits(a[i].y), bits(b[i].y));
        EXPECT_EQ(bits(a[i].radius), bits(b[i].radius));
        EXPECT_EQ(bits(a[i].vx), bits(b[i].vx));
        EXPECT_EQ(bits(a[i].vy), bits(b[i].vy));
        EXPECT_EQ(bits(a[i].omega), bits(b[i].omega));
        EXPECT_EQ(a[i].fixed, b[i].fixed);
        EXPECT_EQ(bits(with_angle ? a[i].angle : 0.0), bits(b[i].angle));
    }
}

TEST(CsvState, RoundTripIsExact) {
    Random rng(11);
    const ParticleTable table = random_table(rng, 200);
    const test::ScratchDir dir;
    for (const bool with_angle : {false, true}) {
        const auto path = dir.path() / "final.csv";
        write_state_csv(path, table, with_angle);
        expect_same_bits(table, read_state_csv(path), with_angle);
    }
}

TEST(CsvState, HeaderIsExactlyTheDocumentedOne) {
    ParticleTable t(1);
    t[0] = {0.5, 0.025, 0.01, 1.0, -0.25, 3.0, 0.75, true, 2.0};
    std::ostringstream out;
    write_state_csv(out, t);
    EXPECT_EQ(out.str(), "x,y,radius,vx,vy,omega,fixed\n0.5,0.025,0.01,1,-0.25,3,1\n");
    std::ostringstream with_angle;
    write_state_csv(with_angle, t, true);
    EXPECT_EQ(with_angle.str(),
              "x,y,radius,vx,vy,omega,fixed,angle\n0.5,0.025,0.01,1,-0.25,3,1,0.75\n");
}

TEST(CsvState, AnyColumnOrderCommentsAndDefaults) {
    const ParticleTable t =
        parse("# made by hand\nradius, y ,x\n\n0.01,0.02,0.03\n# more\n0.02,1e-3,-4\n");
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[0].x, 0.03);
    EXPECT_EQ(t[0].y, 0.02);
    EXPECT_EQ(t[0].radius, 0.01);
    EXPECT_EQ(t[0].vx, 0.0);
    EXPECT_EQ(t[0].omega, 0.0);
    EXPECT_FALSE(t[0].fixed);
    EXPECT_EQ(t[1].x, -4.0);
    EXPECT_EQ(t[1].y, 1e-3);
}

TEST(CsvState, OptionalDensityColumn) {
    const ParticleTable t = parse("x,y,radius,density\n1,2,3,2.5\n");
    EXPECT_EQ(t[0].density, 2.5);
    EXPECT_EQ(parse("x,y,radius\n1,2,3\n")[0].density, 0.0);
    EXPECT_EQ(input_error([] { parse("x,y,radius,density\n1,2,3,-1\n"); }),
              "state.csv:2: column 'density' must be >= 0 (got -1)");
}

TEST(CsvState, AcceptsWindowsLineEnds) {
    const ParticleTable t = parse("x,y,radius,fixed\r\n1,2,3,1\r\n");
    ASSERT_EQ(t.size(), 1u);
    EXPECT_TRUE(t[0].fixed);
}

TEST(CsvState, Errors) {
    EXPECT_EQ(input_error([] { parse("x,y\n1,2\n"); }),
              "state.csv:1: missing column 'radius' (required: 'x', 'y', 'radius')");
    EXPECT_EQ(input_error([] { parse("vx,x\n1,2\n"); }),
              "state.csv:1: missing columns 'y', 'radius' (required: 'x', 'y', 'radius')");
    EXPECT_EQ(input_error([] { parse("x,y,radius,x\n1,2,3,4\n"); }),
              "state.csv:1: column 'x' appears twice");
    EXPECT_EQ(input_error([] { parse("# c\nx,y,radius\n1,2,3\n1,abc,3\n"); }),
              "state.csv:4: column 'y': not a number: 'abc'");
    EXPECT_EQ(input_error([] { parse("x,y,radius\n1,2,\n"); }),
              "state.csv:2: column 'radius': not a number: ''");
    EXPECT_EQ(input_error([] { parse("x,y,radius\n1,2,3\n1,2,0\n"); }),
              "state.csv:3: column 'radius' must be > 0 (got 0)");
    EXPECT_EQ(input_error([] { parse("x,y,radius,fixed\n1,2,3,2\n"); }),
              "state.csv:2: column 'fixed' must be 0 or 1 (got 2)");
    EXPECT_EQ(input_error([] { parse("x,y,radius\n1,2,3,4\n"); }),
              "state.csv:2: expected 3 fields, found 4");
    EXPECT_EQ(input_error([] { parse("x,y,radius\n"); }),
              "state.csv: no particles (only a header)");
    EXPECT_EQ(input_error([] { parse("# nothing\n\n"); }),
              "state.csv: empty file, expected the header x,y,radius,vx,vy,omega,fixed");
    const std::string missing = input_error([] { read_state_csv("/no/such/state.csv"); });
    EXPECT_EQ(missing.rfind("/no/such/state.csv: cannot read state file", 0), 0u) << missing;
}

TEST(CsvState, FileErrorsNameTheFile) {
    const test::ScratchDir dir;
    const auto path = dir.write("start.csv", "x,y,radius\n1,2,-1\n");
    EXPECT_EQ(input_error([&] { read_state_csv(path); }),
              path.string() + ":2: column 'radius' must be > 0 (got -1)");
}

}  // namespace
}  // namespace granpipe
