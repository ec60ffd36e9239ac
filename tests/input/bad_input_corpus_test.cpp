// The bad-input corpus: every line of tests/input/bad_inputs/*.cases is one malformed
// input (a state file, a scenario file, a --set, a flag), run through the granpipe
// binary. Each must exit with status 2, with a message holding every expected piece
// (the file and line, key or flag it names), and leave no run directory behind (or, for
// a resume, every file of the existing run unchanged).
//
// A case line:   <expected> | <input>
//   <expected>   pieces the message must contain, separated by " && "
//   <input>      by file: csv_state, lammps_data, lammps_dump and scenario_toml cases
//                are file contents (\n, \t and \\ escaped) run from that file (a
//                scenario without a [scenario] table gets one with steps = 5 appended);
//                set_overrides cases are one --set assignment; flags and resume cases
//                are granpipe arguments (shell text; resume cases get an existing run
//                directory `r`).
// Lines starting with '#' and blank lines are skipped.
//
// GRANPIPE_BIN picks the binary (an older one, to count what it refused cleanly;
// GRANPIPE_CORPUS_LOOSE then asks only for the location, not today's wording);
// GRANPIPE_CORPUS_TIMEOUT_S (default 60) bounds each case, GRANPIPE_CORPUS_VMEM_KB (if
// set) limits its address space, for binaries that would try to allocate what was
// asked.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_test_util.hpp"

namespace granpipe::testing {
namespace {

struct Case {
    std::string kind;  ///< the file's stem: csv_state, flags, ...
    std::size_t line = 0;
    std::vector<std::string> expected;
    std::string input;
};

// A case as gtest prints it: where it is and what it runs.
void PrintTo(const Case& c, std::ostream* os) {
    *os << c.kind << ".cases:" << c.line << " " << c.input;
}

std::string trim(std::string s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::string unescape(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '\\' || i + 1 == s.size()) {
            out += s[i];
            continue;
        }
        const char c = s[++i];
        out += c == 'n' ? '\n' : c == 't' ? '\t' : c;
    }
    return out;
}

std::vector<Case> load_cases() {
    std::vector<Case> cases;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(GRANPIPE_CORPUS_DIR))
        if (entry.path().extension() == ".cases") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
        std::ifstream in(file);
        std::string text;
        for (std::size_t n = 1; std::getline(in, text); ++n) {
            const std::string t = trim(text);
            if (t.empty() || t.front() == '#') continue;
            const auto bar = t.find(" | ");
            if (bar == std::string::npos) {
                ADD_FAILURE() << file << ":" << n << ": no ' | ' between expected and input";
                continue;
            }
            Case c{file.stem().string(), n, {}, t.substr(bar + 3)};
            std::string expected = t.substr(0, bar);
            for (std::size_t at = 0;;) {
                const auto sep = expected.find(" && ", at);
                c.expected.push_back(trim(expected.substr(at, sep - at)));
                if (sep == std::string::npos) break;
                at = sep + 4;
            }
            cases.push_back(std::move(c));
        }
    }
    return cases;
}

std::string shell_quoted(const std::string& s) {
    std::string q = "'";
    for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

/// The granpipe arguments of a case, after writing its file into `dir`.
std::string arguments(const Case& c, const fs::path& dir) {
    static const std::map<std::string, std::string> state_file{
        {"csv_state", "state.csv"}, {"lammps_data", "state.data"}, {"lammps_dump", "state.dump"}};
    const std::string quiet = " --steps 5 --out r -q --no-figures --no-analysis";
    if (const auto it = state_file.find(c.kind); it != state_file.end()) {
        std::ofstream(dir / it->second, std::ios::binary) << unescape(c.input);
        return "run --set grains.initial_state=" + it->second + quiet;
    }
    if (c.kind == "scenario_toml") {
        // The file's own scenario.steps counts (a --steps would override it); a file that
        // does not set it runs 5 steps if accepted, from a table after its lines.
        std::string text = unescape(c.input);
        if (text.find("[scenario]") == std::string::npos) text += "\n[scenario]\nsteps = 5\n";
        std::ofstream(dir / "s.toml", std::ios::binary) << text;
        return "run s.toml --out r -q --no-figures --no-analysis";
    }
    if (c.kind == "set_overrides") return "run --set " + shell_quoted(c.input) + quiet;
    return c.input;  // flags, resume
}

/// Every file under `dir` with its bytes.
std::map<std::string, std::string> contents(const fs::path& dir) {
    std::map<std::string, std::string> files;
    if (!fs::exists(dir)) return files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = read_text(e.path());
    return files;
}

/// `granpipe ARGS` bounded in time (and address space, if asked).
CliResult run_bounded(const std::string& args, const fs::path& cwd) {
    const char* timeout = std::getenv("GRANPIPE_CORPUS_TIMEOUT_S");
    const char* vmem = std::getenv("GRANPIPE_CORPUS_VMEM_KB");
    std::string prefix = "timeout -k 5 " + std::string(timeout ? timeout : "60") + " ";
    if (vmem) prefix = "ulimit -v " + std::string(vmem) + "; " + prefix;
    const fs::path log = cwd / ".cli-output";
    const std::string cmd = "cd '" + cwd.string() + "' && " + prefix + "'" + granpipe_bin() + "' " +
                            args + " > '" + log.string() + "' 2>&1 < /dev/null";
    const int raw = std::system(cmd.c_str());
    CliResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.output = read_text(log);
    fs::remove(log);
    return r;
}

class BadInput : public ::testing::TestWithParam<Case> {
  protected:
    // One finished run, copied into each resume case's directory.
    static void SetUpTestSuite() {
        base_ = std::make_unique<ScratchDir>("bad-input-base");
        const CliResult r = run_cli(
            "run --steps 20 --out r -q --no-figures --no-analysis --set output.energies_every=10",
            base_->path());
        ASSERT_EQ(r.status, 0) << r.output;
    }
    static void TearDownTestSuite() { base_.reset(); }
    static std::unique_ptr<ScratchDir> base_;
};
std::unique_ptr<ScratchDir> BadInput::base_;

TEST_P(BadInput, ExitsTwoNamingTheProblemAndWritesNothing) {
    const Case& c = GetParam();
    if (!GRANPIPE_HAS_BENCH && c.input.rfind("bench", 0) == 0)
        GTEST_SKIP() << "built without the bench suite (GRANPIPE_BUILD_BENCH=OFF)";
    const std::string where =
        std::string(GRANPIPE_CORPUS_DIR) + "/" + c.kind + ".cases:" + std::to_string(c.line);
    ScratchDir dir("bad-input-" + c.kind + "-" + std::to_string(c.line));
    const bool resume = c.kind == "resume";
    if (resume) fs::copy(base_->path() / "r", dir / "r", fs::copy_options::recursive);
    const auto before = contents(dir / "r");
    const CliResult r = run_bounded(arguments(c, dir.path()), dir.path());
    std::printf("corpus case %s.cases:%zu exit status %d\n", c.kind.c_str(), c.line, r.status);
    EXPECT_EQ(r.status, 2) << where << "\n" << r.output;
    // GRANPIPE_CORPUS_LOOSE: only where the problem is (the first piece up to ": "), not
    // the wording; for counting what an older binary refused with a located message.
    const bool loose = std::getenv("GRANPIPE_CORPUS_LOOSE") != nullptr;
    const std::string location = c.expected.front().substr(0, c.expected.front().find(": "));
    for (const std::string& piece : loose ? std::vector<std::string>{location} : c.expected)
        EXPECT_NE(r.output.find(piece), std::string::npos)
            << where << ": the message lacks '" << piece << "'\n"
            << r.output;
    EXPECT_NE(r.output.find("granpipe: error: "), std::string::npos) << where << "\n" << r.output;
    if (resume) {
        EXPECT_TRUE(contents(dir / "r") == before) << where << ": the run directory changed";
    } else {
        EXPECT_FALSE(fs::exists(dir / "r")) << where << ": a run directory was left behind";
    }
    EXPECT_FALSE(fs::exists(dir / "runs")) << where << ": a run directory was left behind";
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
    return info.param.kind + "_" + std::to_string(info.param.line);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(load_cases()), case_name);

TEST(BadInputCorpus, HasAtLeast150CasesAcrossEveryReaderAndFlag) {
    const std::vector<Case> cases = load_cases();
    std::map<std::string, std::size_t> per_kind;
    for (const Case& c : cases) ++per_kind[c.kind];
    EXPECT_GE(cases.size(), 150u);
    for (const char* kind : {"csv_state", "lammps_data", "lammps_dump", "scenario_toml",
                             "set_overrides", "flags", "resume"})
        EXPECT_GE(per_kind[kind], 5u) << kind;
}

}  // namespace
}  // namespace granpipe::testing
