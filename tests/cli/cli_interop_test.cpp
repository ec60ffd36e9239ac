// Files that other programs read: VTK's own reader opens the trajectory with the values
// of the snapshot; the LAMMPS dump and final.data hold every particle inside their box
// (LAMMPS drops atoms outside a fixed boundary), final.data is the same state as
// final.csv, and LAMMPS itself, when installed, keeps every atom of both.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_test_util.hpp"
#include "io/csv_state.hpp"
#include "io/lammps_data.hpp"
#include "io/lammps_dump.hpp"

namespace granpipe::testing {
namespace {

const std::string kQuick = " -q --no-figures --no-analysis";

/// One short run of the paper's scenario with trajectories in every format, shared by
/// the tests of this file.
class Interop : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        scratch_ = new ScratchDir("interop");
        const CliResult r = run_cli(
            "run --steps 2000 --out r --set output.trajectory_every=1000"
            " --set output.trajectory_format=all --set output.snapshot_every=1000" +
                kQuick,
            scratch_->path());
        ASSERT_EQ(r.status, 0) << r.output;
    }
    static void TearDownTestSuite() {
        delete scratch_;
        scratch_ = nullptr;
    }
    static fs::path run_dir() { return scratch_->path() / "r"; }
    static ScratchDir* scratch_;
};

ScratchDir* Interop::scratch_ = nullptr;

void expect_inside_y(double ylo, double yhi, const ParticleTable& particles) {
    for (const ParticleRecord& p : particles) {
        ASSERT_LE(ylo, p.y - p.radius) << "y = " << p.y << ", r = " << p.radius;
        ASSERT_GE(yhi, p.y + p.radius) << "y = " << p.y << ", r = " << p.radius;
    }
}

TEST_F(Interop, EveryDumpFrameEnclosesEveryParticle) {
    const auto frames = read_lammps_dump(run_dir() / "trajectory" / "trajectory.lammpstrj");
    ASSERT_EQ(frames.size(), 3u);
    for (const auto& f : frames) {
        ASSERT_EQ(f.particles.size(), read_state_csv(run_dir() / "final.csv").size());
        expect_inside_y(f.box[2], f.box[3], f.particles);
        for (const auto& p : f.particles) {
            ASSERT_LE(f.box[0], p.x);
            ASSERT_LT(p.x, f.box[1]);
        }
    }
}

TEST_F(Interop, FinalDataIsFinalCsvInsideItsBox) {
    const LammpsData data = read_lammps_data(run_dir() / "final.data");
    const ParticleTable csv = read_state_csv(run_dir() / "final.csv");
    ASSERT_EQ(data.particles.size(), csv.size());
    for (std::size_t i = 0; i < csv.size(); ++i) {
        const ParticleRecord& a = data.particles[i];
        const ParticleRecord& b = csv[i];
        ASSERT_EQ(a.x, b.x) << i;
        ASSERT_EQ(a.y, b.y) << i;
        ASSERT_EQ(a.radius, b.radius) << i;
        ASSERT_EQ(a.vx, b.vx) << i;
        ASSERT_EQ(a.vy, b.vy) << i;
        ASSERT_EQ(a.omega, b.omega) << i;
        ASSERT_EQ(a.fixed, b.fixed) << i;
        ASSERT_EQ(data.types[i], b.fixed ? 2 : 1) << i;
        ASSERT_EQ(a.density, 1.0) << i;  // grains.density_kg_m3 of poschel1992
    }
    EXPECT_EQ(data.box.xlo, 0.0);
    EXPECT_EQ(data.box.xhi, 6.66);
    expect_inside_y(data.box.ylo, data.box.yhi, data.particles);
}

TEST_F(Interop, ARunFromFinalDataIsTheRunFromFinalCsv) {
    ScratchDir dir;
    const fs::path r = run_dir();
    ASSERT_EQ(run_cli("run --steps 500 --out a --set grains.initial_state=" +
                          (r / "final.data").string() + kQuick,
                      dir.path())
                  .status,
              0);
    ASSERT_EQ(run_cli("run --steps 500 --out b --set grains.initial_state=" +
                          (r / "final.csv").string() + kQuick,
                      dir.path())
                  .status,
              0);
    EXPECT_EQ(read_text(dir / "a" / "energies.csv"), read_text(dir / "b" / "energies.csv"));
    EXPECT_EQ(read_text(dir / "a" / "final.data"), read_text(dir / "b" / "final.data"));
}

/// Python run with /usr/bin/python3 (the Debian interpreter with python3-vtk9).
CliResult run_python(const std::string& code, const fs::path& cwd, const std::string& name) {
    return run_script("/usr/bin/python3", code, cwd, name);
}

// VTK's own XML reader (the one ParaView uses) on the data sets the .pvd lists at its
// last time, as ParaView's collection reader picks them.
constexpr const char* kReadWithVtk = R"(
import json, vtk
import xml.etree.ElementTree as ET
from vtk.util.numpy_support import vtk_to_numpy
sets = list(ET.parse('trajectory/trajectory.pvd').iter('DataSet'))
last = sets[-1].get('timestep')
out = {'time': float(last)}
for d in sets:
    if d.get('timestep') != last:
        continue
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName('trajectory/' + d.get('file'))
    r.Update()
    if r.GetErrorCode() != 0:
        raise SystemExit('vtk could not read ' + d.get('file'))
    m = r.GetOutput()
    a = lambda name: vtk_to_numpy(m.GetPointData().GetArray(name))
    points = vtk_to_numpy(m.GetPoints().GetData())
    out[d.get('name')] = {
        'n': m.GetNumberOfPoints(), 'verts': m.GetNumberOfVerts(),
        'id': a('id').tolist(), 'kind': a('kind').tolist(),
        'x': points[:, 0].tolist(), 'y': points[:, 1].tolist(), 'z': points[:, 2].tolist(),
        'radius': a('radius').tolist(), 'vx': a('velocity')[:, 0].tolist(),
        'vy': a('velocity')[:, 1].tolist(), 'omega': a('omega').tolist(),
        'wz': a('angular_velocity')[:, 2].tolist(), 'angle': a('angle').tolist()}
    t = m.GetFieldData().GetArray('TimeValue')
    if t is not None:
        out[d.get('name')]['TimeValue'] = t.GetValue(0)
print(json.dumps(out))
)";

TEST_F(Interop, VtksReaderOpensTheLastFrameAndTheWalls) {
    const CliResult r = run_python(kReadWithVtk, run_dir(), "read_vtk.py");
    ASSERT_EQ(r.status, 0) << "VTK's reader failed (python3-vtk9, which `make` installs, is "
                              "needed by this test):\n"
                           << r.output;
    const auto j = nlohmann::json::parse(r.output);
    const ParticleTable snap = read_state_csv(run_dir() / "snapshots" / "step_0000002000.csv");
    EXPECT_EQ(j["time"], 0.02);  // step 2000 at dt = 1e-5 s
    std::size_t row = 0;
    for (const char* part : {"grains", "walls"}) {
        ASSERT_TRUE(j.contains(part)) << part;
        const auto& p = j[part];
        const std::size_t n = p["n"];
        EXPECT_EQ(p["verts"], n);
        for (std::size_t i = 0; i < n; ++i, ++row) {
            ASSERT_LT(row, snap.size());
            const ParticleRecord& s = snap[row];
            ASSERT_EQ(p["id"][i], row) << part << " " << i;
            ASSERT_EQ(p["kind"][i], s.fixed ? 1 : 0) << part << " " << i;
            ASSERT_EQ(p["x"][i], s.x) << part << " " << i;
            ASSERT_EQ(p["y"][i], s.y) << part << " " << i;
            ASSERT_EQ(p["z"][i], 0.0);
            ASSERT_EQ(p["radius"][i], s.radius) << part << " " << i;
            ASSERT_EQ(p["vx"][i], s.vx) << part << " " << i;
            ASSERT_EQ(p["vy"][i], s.vy) << part << " " << i;
            ASSERT_EQ(p["omega"][i], s.omega) << part << " " << i;
            ASSERT_EQ(p["wz"][i], s.omega) << part << " " << i;
            ASSERT_EQ(p["angle"][i], s.angle) << part << " " << i;
        }
    }
    EXPECT_EQ(row, snap.size());  // every particle, each once
    EXPECT_EQ(j["grains"]["TimeValue"], 0.02);
    EXPECT_EQ(j["grains"]["n"], 600);
}

/// LAMMPS' count of atoms after `commands` and `run 0` (which drops the atoms outside a
/// fixed boundary), from its own output.
long lammps_atoms_after(const std::string& commands, const fs::path& cwd) {
    const CliResult r =
        run_lammps("units si\ndimension 2\nboundary p f p\natom_style sphere\n" + commands +
                       "thermo_modify lost warn\nrun 0\nprint \"ATOMS_LEFT $(atoms)\"\n",
                   cwd, "in.count");
    std::smatch m;
    static const std::regex count("ATOMS_LEFT ([0-9]+)");
    return r.status == 0 && std::regex_search(r.output, m, count) ? std::stol(m[1]) : -1;
}

TEST_F(Interop, LammpsKeepsEveryAtomOfTheDumpAndOfFinalData) {
    if (!lammps_installed())
        GTEST_SKIP() << "LAMMPS (lmp) is not installed; the box tests above still ran";
    const long atoms = static_cast<long>(read_state_csv(run_dir() / "final.csv").size());
    const std::string dump = (run_dir() / "trajectory" / "trajectory.lammpstrj").string();
    EXPECT_EQ(lammps_atoms_after("region b block 0 6.66 0 0.05 -0.01 0.01\ncreate_box 2 b\n"
                                 "read_dump " +
                                     dump + " 2000 x y vx vy box yes add yes\n",
                                 scratch_->path()),
              atoms);
    EXPECT_EQ(lammps_atoms_after("read_data " + (run_dir() / "final.data").string() + "\n",
                                 scratch_->path()),
              atoms);
}

/// The code blocks of docs/trajectories.md fenced as ```<language>.
std::vector<std::string> doc_blocks(const std::string& language) {
    const char* source = std::getenv("GRANPIPE_SOURCE");
    const std::string doc = read_text(fs::path(source ? source : ".") / "docs" / "trajectories.md");
    EXPECT_FALSE(doc.empty()) << "docs/trajectories.md not found (GRANPIPE_SOURCE)";
    std::vector<std::string> blocks;
    const std::string open = "```" + language + "\n";
    for (auto at = doc.find(open); at != std::string::npos; at = doc.find(open, at)) {
        const auto begin = at + open.size();
        const auto end = doc.find("```", begin);
        if (end == std::string::npos) break;
        blocks.push_back(doc.substr(begin, end - begin));
        at = end + 3;
    }
    return blocks;
}

TEST_F(Interop, TheDocumentedPythonSnippetsRunOnARunDirectory) {
    const auto blocks = doc_blocks("python");
    ASSERT_GE(blocks.size(), 3u) << "the VTK, the .pvd and the dump snippets";
    for (std::size_t k = 0; k < blocks.size(); ++k) {
        const CliResult r =
            run_python(blocks[k], run_dir(), "doc_snippet_" + std::to_string(k) + ".py");
        EXPECT_EQ(r.status, 0) << "snippet " << k << ":\n" << blocks[k] << "\n" << r.output;
        EXPECT_NE(r.output.find('\n'), std::string::npos) << "snippet " << k << " printed nothing";
    }
}

TEST_F(Interop, TheDocumentedLammpsInputsRunOnARunDirectory) {
    if (!lammps_installed()) GTEST_SKIP() << "LAMMPS (lmp) is not installed";
    const auto blocks = doc_blocks("lammps");
    ASSERT_GE(blocks.size(), 2u) << "the dump and the final.data inputs";
    const std::string atoms =
        std::to_string(read_state_csv(run_dir() / "final.csv").size()) + " atoms in LAMMPS";
    for (std::size_t k = 0; k < blocks.size(); ++k) {
        const CliResult r = run_lammps(blocks[k], run_dir(), "in.doc_" + std::to_string(k));
        EXPECT_EQ(r.status, 0) << "input " << k << ":\n" << blocks[k] << "\n" << r.output;
        EXPECT_NE(r.output.find(atoms), std::string::npos) << "input " << k << ":\n" << r.output;
    }
}

}  // namespace
}  // namespace granpipe::testing
