// CsvTableWriter: invisible until finished, exact numbers, resume truncation; and
// read_numeric_csv errors.
#include "io/csv_table.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/atomic_file.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

using test::input_error;

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

const std::vector<std::string> kColumns{"step", "e_kin", "e_rot"};

void write_steps(CsvTableWriter& w, std::int64_t from, std::int64_t to) {
    for (std::int64_t s = from; s <= to; s += 100)
        w.add_row({CsvCell{s}, CsvCell{0.1 * static_cast<double>(s)}, CsvCell{1.0 / 3.0}});
}

TEST(CsvTable, AppearsOnlyWhenFinished) {
    const test::ScratchDir dir;
    const auto path = dir.path() / "energies.csv";
    CsvTableWriter w(path, kColumns);
    write_steps(w, 0, 200);
    w.flush();
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_TRUE(std::filesystem::exists(AtomicFile::temp_path_for(path)));
    w.finish();
    EXPECT_FALSE(std::filesystem::exists(AtomicFile::temp_path_for(path)));
    EXPECT_EQ(slurp(path),
              "step,e_kin,e_rot\n"
              "0,0,0.3333333333333333\n"
              "100,10,0.3333333333333333\n"
              "200,20,0.3333333333333333\n");
    EXPECT_EQ(w.rows_written(), 3u);
}

TEST(CsvTable, DoubleRowsAndReaderRoundTrip) {
    const test::ScratchDir dir;
    const auto path = dir.path() / "t.csv";
    CsvTableWriter w(path, {"a", "b"});
    const std::vector<double> row{5e-324, -1.7976931348623157e308};
    w.add_row(row);
    w.finish();
    const NumericTable t = read_numeric_csv(path);
    EXPECT_EQ(t.header, (std::vector<std::string>{"a", "b"}));
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_EQ(t.rows[0], row);
}

TEST(CsvTable, WrongRowWidthIsAProgrammingError) {
    const test::ScratchDir dir;
    CsvTableWriter w(dir.path() / "t.csv", kColumns);
    EXPECT_THROW(w.add_row({CsvCell{1.0}}), std::invalid_argument);
}

TEST(CsvTable, ResumeFinishedTableDropsRowsAfterTheCheckpoint) {
    const test::ScratchDir dir;
    const auto path = dir.path() / "energies.csv";
    {
        CsvTableWriter w(path, kColumns);
        write_steps(w, 0, 500);
        w.finish();
    }
    CsvTableWriter w = CsvTableWriter::resume(path, kColumns, 250);
    EXPECT_EQ(w.rows_written(), 3u);                    // steps 0, 100, 200
    EXPECT_EQ(read_numeric_csv(path).rows.size(), 6u);  // still the old file
    write_steps(w, 300, 400);
    w.finish();
    const NumericTable t = read_numeric_csv(path);
    ASSERT_EQ(t.rows.size(), 5u);
    for (std::size_t i = 0; i < t.rows.size(); ++i) EXPECT_EQ(t.rows[i][0], 100.0 * i);
}

TEST(CsvTable, ResumeAfterACrashUsesThePartFileAndDropsATornLine) {
    const test::ScratchDir dir;
    const auto path = dir.path() / "energies.csv";
    {
        CsvTableWriter w(path, kColumns);  // destroyed unfinished: a crash
        write_steps(w, 0, 300);
        w.flush();
    }
    ASSERT_FALSE(std::filesystem::exists(path));
    std::ofstream(AtomicFile::temp_path_for(path), std::ios::app) << "400,4";  // torn
    CsvTableWriter w = CsvTableWriter::resume(path, kColumns, 1000);
    EXPECT_EQ(w.rows_written(), 4u);
    write_steps(w, 400, 400);
    w.finish();
    const NumericTable t = read_numeric_csv(path);
    ASSERT_EQ(t.rows.size(), 5u);
    EXPECT_EQ(t.rows[4], (std::vector<double>{400, 40, 1.0 / 3.0}));
}

TEST(CsvTable, ResumePrefersTheNewerPartToTheFinishedTable) {
    // A finished run extended: its .part holds the finished rows and newer ones; a kill
    // after the checkpoint of step 700 leaves both. The finished table alone would lose
    // the rows 600 and 700.
    const test::ScratchDir dir;
    const auto path = dir.path() / "energies.csv";
    {
        CsvTableWriter w(path, kColumns);
        write_steps(w, 0, 500);
        w.finish();
    }
    {
        CsvTableWriter w = CsvTableWriter::resume(path, kColumns, 500);
        write_steps(w, 600, 900);
        w.flush();  // then killed
    }
    CsvTableWriter w = CsvTableWriter::resume(path, kColumns, 700);
    EXPECT_EQ(w.rows_written(), 8u);  // 0 .. 700
    write_steps(w, 800, 800);
    w.finish();
    const NumericTable t = read_numeric_csv(path);
    ASSERT_EQ(t.rows.size(), 9u);
    for (std::size_t i = 0; i < t.rows.size(); ++i) EXPECT_EQ(t.rows[i][0], 100.0 * i);
}

TEST(CsvTable, PrepareResumeWritesNothingAndRefusesMissingRows) {
    const test::ScratchDir dir;
    const auto path = dir.path() / "energies.csv";
    {
        CsvTableWriter w(path, kColumns);
        write_steps(w, 0, 300);
        w.finish();
    }
    const std::string before = slurp(path);
    const CsvTableResume plan = CsvTableWriter::prepare_resume(path, kColumns, 250, 200);
    EXPECT_EQ(plan.rows.size(), 3u);
    EXPECT_EQ(plan.source, path);
    EXPECT_EQ(slurp(path), before);
    EXPECT_FALSE(std::filesystem::exists(AtomicFile::temp_path_for(path)));
    // The checkpoint of step 450 needs the row of step 400, which the table lacks.
    const std::string missing =
        input_error([&] { CsvTableWriter::prepare_resume(path, kColumns, 450, 400); });
    EXPECT_NE(missing.find("must reach step 400"), std::string::npos) << missing;
    EXPECT_NE(missing.find("ends at step 300"), std::string::npos) << missing;
}

TEST(CsvTable, RollbackDropsTheRowsSinceTheMark) {
    const test::ScratchDir dir;
    const auto path = dir.path() / "energies.csv";
    CsvTableWriter w(path, kColumns);
    write_steps(w, 0, 200);
    w.mark();
    write_steps(w, 300, 500);
    w.flush();
    w.rollback();
    EXPECT_EQ(w.rows_written(), 3u);
    write_steps(w, 300, 300);
    w.rollback();  // back to the same mark
    w.mark();
    w.rollback();  // nothing since
    w.finish();
    EXPECT_EQ(slurp(path),
              "step,e_kin,e_rot\n"
              "0,0,0.3333333333333333\n"
              "100,10,0.3333333333333333\n"
              "200,20,0.3333333333333333\n");
}

TEST(CsvTable, ResumeErrors) {
    const test::ScratchDir dir;
    const auto path = dir.path() / "energies.csv";
    const std::string none = input_error([&] { CsvTableWriter::resume(path, kColumns, 0); });
    EXPECT_NE(none.find("cannot resume"), std::string::npos) << none;
    {
        CsvTableWriter w(path, {"step", "other"});
        w.finish();
    }
    EXPECT_EQ(input_error([&] { CsvTableWriter::resume(path, kColumns, 0); }),
              path.string() +
                  ":1: cannot resume: header 'step,other' differs from "
                  "'step,e_kin,e_rot'");
}

TEST(CsvTable, ReaderErrorsNameFileAndLine) {
    const test::ScratchDir dir;
    const auto bad = dir.write("bad.csv", "step,e\n# note\n0,1\n100,x\n");
    EXPECT_EQ(input_error([&] { read_numeric_csv(bad); }),
              bad.string() + ":4: column 'e': not a number: 'x'");
    const auto short_row = dir.write("short.csv", "step,e\n0\n");
    EXPECT_EQ(input_error([&] { read_numeric_csv(short_row); }),
              short_row.string() + ":2: expected 2 fields, found 1");
    const auto empty = dir.write("empty.csv", "");
    EXPECT_EQ(input_error([&] { read_numeric_csv(empty); }),
              empty.string() + ": empty table, no header");
    const std::string missing = input_error([] { read_numeric_csv("/no/such.csv"); });
    EXPECT_EQ(missing.rfind("/no/such.csv: cannot read table", 0), 0u) << missing;
}

}  // namespace
}  // namespace granpipe
