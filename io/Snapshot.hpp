// Particle snapshots in HDF5 (one file per output step) and the XDMF 3 index ParaView opens them by.
// Plain HDF5 C API: a file is written by one process, or collectively by all ranks of a distributed
// run (parallel HDF5, MPI-IO), each writing its particles' rows; it is read by one process.
#pragma once

#include <mpi.h>

#include <cstddef>
#include <string>
#include <vector>

namespace plunge {

// One particle snapshot: raw views of the particle arrays (row-major n x dim for vectors).
struct SnapshotFields {
  int dim = 2;                        // 2 or 3
  std::size_t n = 0;                  // particles
  const double* position = nullptr;   // n*dim
  const double* velocity = nullptr;   // n*dim
  const double* pressure = nullptr;   // n
  const double* density = nullptr;    // n
  const int* kind = nullptr;          // n (0 fluid, 1 wall, 2 body)
  const int* body = nullptr;          // n (-1 if none)
  const long long* id = nullptr;      // n (global id)
  double time = 0.0;
  long long step = 0;
  // A distributed run writes collectively over `comm` (every rank calls writeSnapshot): this rank's
  // n particles are the rows row[0..n) of datasets of globalRows rows (their global ids).
  MPI_Comm comm = MPI_COMM_NULL;
  const long long* row = nullptr;
  std::size_t globalRows = 0;
};

// Writes one snapshot file: datasets "position" and "velocity" (n x dim, float64), "pressure" and
// "density" (n, float64), "kind" and "body" (n, int32), "id" (n, int64), all contiguous and
// uncompressed, and root attributes "time" (float64), "step" (int64) and "dimension" (int32).
// A field whose pointer is null is not written. The file is written as "<path>.tmp" and renamed onto
// <path> only once complete and closed, so a snapshot under its final name is never half-written (an
// existing <path> is replaced). On failure the temp file is removed and std::runtime_error is thrown
// naming the path and the failing step; dim other than 2 or 3 throws std::invalid_argument.
// (No fsync: this guards against the process dying mid-write, not against a power cut.)
void writeSnapshot(const std::string& path, const SnapshotFields& fields);

// "particles_000120.h5" for step 120: at least 6 digits, more if needed. step < 0 throws
// std::invalid_argument.
std::string snapshotFileName(long long step);

// A snapshot read back (tests, restart, post-processing). Vectors of absent datasets are empty.
struct SnapshotData {
  int dim = 0;
  std::size_t n = 0;  // from the datasets; 0 if the file holds none
  double time = 0;
  long long step = 0;
  std::vector<double> position, velocity, pressure, density;  // n*dim or n
  std::vector<int> kind, body;
  std::vector<long long> id;
};

// Reads every dataset present. Throws std::runtime_error naming the file if it cannot be opened, lacks
// an attribute, or has datasets of the wrong rank, width, type class or inconsistent lengths.
SnapshotData readSnapshot(const std::string& path);

// One snapshot of a time series; h5File is relative to the .xmf file's directory.
struct XdmfEntry {
  std::string h5File;
  double time;
};

// Writes an XDMF 3 temporal collection: one Uniform grid per entry (Polyvertex topology, geometry
// "XY" or "XYZ" from "position"), one Attribute per other dataset present in `layout` (non-empty
// vectors; "Vector" for velocity, "Scalar" otherwise), DataItems "<h5File>:/<dataset>".
// `layout` (normally readSnapshot of the first entry) supplies dim, n and the dataset list, which are
// assumed to be the same for every entry: a series whose particle count changes needs one layout per
// file and is not supported here. `layout` must hold positions; sizes inconsistent with n and dim throw
// std::invalid_argument. Written via "<xmfPath>.tmp" and rename; I/O failure throws std::runtime_error.
void writeXdmfSeries(const std::string& xmfPath, const std::vector<XdmfEntry>& entries,
                     const SnapshotData& layout);
// The same, with the layout of the snapshot just written (non-null fields are present).
void writeXdmfSeries(const std::string& xmfPath, const std::vector<XdmfEntry>& entries,
                     const SnapshotFields& layout);

}  // namespace plunge
