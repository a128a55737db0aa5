// `plunge run`: builds the simulation of a validated scene and runs it to the end time, with
// a progress line, diagnostics.csv, HDF5 snapshots and a summary of where the time went.
#pragma once

#include "io/Scene.hpp"

#include <string>

namespace plunge {

struct RunOptions {
  std::string outputDir;  // empty: the scene's Output/Directory
  int threads = 0;        // 0: OpenMP's default
};

// Returns the process exit status (0 on success). Errors during the run are reported on stderr
// with the step, time and offending particle; the last good state is written as a snapshot.
int runScene(const SceneInput& scene, const RunOptions& options);

}  // namespace plunge
