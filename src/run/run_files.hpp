// The names of the files in a run directory (README.md, "Outputs", documents each).
#pragma once

namespace granpipe::run_files {

inline constexpr const char* kRun = "run.json";               ///< run id: written first
inline constexpr const char* kConfig = "config.toml";         ///< resolved scenario
inline constexpr const char* kEnergies = "energies.csv";      ///< energies every N steps
inline constexpr const char* kDensity = "density.csv";        ///< area fraction along x
inline constexpr const char* kProfile = "profile.csv";        ///< axial velocity across y
inline constexpr const char* kWindows = "windows.csv";        ///< grains in fixed windows
inline constexpr const char* kFinal = "final.csv";            ///< final state (an input too)
inline constexpr const char* kFinalData = "final.data";       ///< final state for LAMMPS
inline constexpr const char* kCheckpoint = "checkpoint.bin";  ///< restart file
inline constexpr const char* kSummary = "summary.json";       ///< written last
inline constexpr const char* kAnalysis = "analysis.json";     ///< granpipe analyze
inline constexpr const char* kSnapshots = "snapshots";        ///< particle CSVs at chosen steps
inline constexpr const char* kTrajectory = "trajectory";      ///< VTK / LAMMPS dump frames
inline constexpr const char* kFigures = "figures";            ///< PNG/SVG/PDF

}  // namespace granpipe::run_files
