// Restart checkpoints: the complete state a Simulation needs to continue bit-for-bit, in one HDF5
// file (plain C API; written collectively by the ranks of a distributed run, like the snapshots).
//
// Layout (version 1):
//   /                    attributes "format" (string "plunge checkpoint"), "version" (int32, 1),
//                        "dimension" (int32), "particles" (int64), "time" (float64), "step" (int64)
//   /scene               dataset, one fixed-length string: the resolved scene XML the run used.
//                        For information only (h5dump it to see how a run was set up); the restart
//                        takes its parameters from the scene given on the command line.
//   /particles/x, v      n x dim float64 (full precision, the particle order of the run)
//   /particles/mass, rho, p   n float64
//   /particles/kind, body     n int32
//   /particles/gid            n int64
//   /bodies/state        scenes with rigid bodies: n_bodies x 19 float64, per body its centre of
//                        mass (3), velocity (3), angular velocity (3), orientation quaternion
//                        w, x, y, z (4) and the fluid's part of the linear and angular
//                        acceleration, as stabilised (3 + 3; physics/RigidBodies.hpp). Readers ignore groups they do not know, so version-1
//                        checkpoints without bodies read as before.
// Everything else a step uses (neighbour lists, PPE graph, preconditioner) is rebuilt from these.
#pragma once

#include "physics/Simulation.hpp"

#include <Teuchos_ParameterList.hpp>

#include <cstddef>
#include <string>

namespace plunge {

// Writes the checkpoint of `sim` (run from `scene`, recorded as /scene) as "<path>.tmp" and renames
// it onto `path` once complete, so an existing checkpoint is replaced atomically: a run killed
// mid-write leaves the previous one intact. Throws std::runtime_error naming the path on failure.
// Collective in a distributed run: every rank writes its particles at the rows of their global ids
// (parallel HDF5), so the file does not depend on the number of ranks.
template <int Dim>
void writeCheckpoint(const std::string& path, const Simulation<Dim>& sim,
                     const Teuchos::ParameterList& scene);

// The root attributes of a checkpoint.
struct CheckpointInfo {
  int dimension = 0;
  std::size_t particles = 0;
  double time = 0.0;
  long long step = 0;
};

// Reads only the root attributes. Throws std::runtime_error naming the file if it is missing,
// not HDF5, not a plunge checkpoint or of an unknown version.
CheckpointInfo readCheckpointInfo(const std::string& path);

// Overwrites the particle arrays and the clock of `sim` (built from the scene that wrote the
// checkpoint) with the checkpoint's. Refuses, naming the file and both values, a checkpoint of
// another dimension or another particle count than `sim` holds; any read error leaves `sim` as it
// was. Throws std::runtime_error. Distributed runs: every rank reads the file and keeps its share, so a
// checkpoint restarts on any number of ranks.
template <int Dim>
void readCheckpoint(const std::string& path, Simulation<Dim>& sim);

}  // namespace plunge
