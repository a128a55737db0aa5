// `plunge run`: builds the simulation of a validated scene and runs it to the end time, with
// a progress line, diagnostics.csv, HDF5 snapshots, restart checkpoints and a summary of where the
// time went. SIGINT/SIGTERM stop it cleanly after the current step with a checkpoint.
#pragma once

#include "io/Scene.hpp"

#include <string>
#include <vector>

namespace plunge {

struct RunOptions {
  std::string outputDir;               // empty: the scene's Output/Directory
  int threads = 0;                     // 0: OpenMP's default
  std::string restartFile;             // non-empty: continue from this checkpoint
  std::vector<std::string> overrides;  // the --set options, only to print the resume command
};

// Returns the process exit status: 0 on success; 1 on an error during the run, reported on stderr
// with the step, time and offending particle, the last good state written as a snapshot; 128 + the
// signal (130 SIGINT, 143 SIGTERM) when a signal stopped it, after writing a checkpoint.
// A restart loads the checkpoint into the simulation built from `scene` (same dimension and
// particle count), appends to diagnostics.csv and continues the snapshot series of the output
// folder; its Maximum Steps still counts from step 0.
int runScene(const SceneInput& scene, const RunOptions& options);

}  // namespace plunge
