// HDF5 checkpoint writer/reader; see Checkpoint.hpp for the file layout.
#include "io/Checkpoint.hpp"

#include "io/Hdf5Support.hpp"

#include <Teuchos_XMLParameterListHelpers.hpp>

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace plunge {
namespace {

namespace fs = std::filesystem;
using namespace hdf5;

const char* const kFormat = "plunge checkpoint";
const int kVersion = 1;

// A fixed-length string type of `size` bytes (HDF5 refuses size 0).
Handle stringType(std::size_t size) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (type.valid() && H5Tset_size(type.get(), size > 0 ? size : 1) < 0) return Handle(-1, H5Tclose);
  if (type.valid()) H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  return type;
}

// /bodies/state: one row per body: centre of mass (3), velocity (3), angular velocity (3),
// orientation quaternion w x y z (4), the fluid's stabilised linear and angular acceleration (3 + 3).
const hsize_t kBodyStateColumns = 19;

template <int Dim>
std::vector<double> bodyState(const RigidBodies<Dim>& bodies) {
  std::vector<double> s;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const auto& b = bodies[i];
    for (const auto* v : {&b.X, &b.V, &b.Omega}) s.insert(s.end(), v->begin(), v->end());
    s.insert(s.end(), {b.q.w, b.q.x, b.q.y, b.q.z});
    for (const auto* v : {&b.A, &b.Alpha}) s.insert(s.end(), v->begin(), v->end());
  }
  return s;
}

// ---- writing -------------------------------------------------------------------------------------

struct Writer {
  hid_t dcpl;
  const std::string& path;
  // A distributed run: every rank writes its owned particles at the rows of their global ids, of
  // datasets of fileRows rows (collectively); the scene text is written by rank 0.
  const long long* row = nullptr;
  hsize_t fileRows = 0;
  bool writesShared = true;  // this rank writes the datasets every rank holds the same (the scene)

  // cols == 0: 1-D dataset of `rows`; otherwise rows x cols. `shared`: the rows every rank holds
  // the same (the bodies' state), written whole by one rank.
  void dataset(hid_t where, const char* name, hid_t fileType, hid_t memType, const void* data,
               hsize_t rows, hsize_t cols, bool shared = false) const {
    const std::string what = std::string("dataset '") + name + "'";
    const hsize_t dims[2] = {row && !shared ? fileRows : rows, cols};
    Handle space(H5Screate_simple(cols ? 2 : 1, dims, nullptr), H5Sclose);
    if (!space.valid()) fail("writeCheckpoint", path, "creating dataspace of " + what);
    Handle set(H5Dcreate2(where, name, fileType, space.get(), H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose);
    if (!set.valid()) fail("writeCheckpoint", path, "creating " + what);
    const bool written = shared ? !writesShared || writeRows(set.get(), memType, data, rows, cols, nullptr)
                                : writeRows(set.get(), memType, data, rows, cols, row);
    if (!written) fail("writeCheckpoint", path, "writing " + what);
  }

  void text(hid_t where, const char* name, const std::string& value) const {
    const std::string what = std::string("dataset '") + name + "'";
    Handle type = stringType(value.size());
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    if (!type.valid() || !space.valid()) fail("writeCheckpoint", path, "creating the type of " + what);
    Handle set(H5Dcreate2(where, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
               H5Dclose);
    if (!set.valid()) fail("writeCheckpoint", path, "creating " + what);
    const std::string padded = value.empty() ? std::string(1, '\0') : value;
    if (writesShared && H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, padded.data()) < 0)
      fail("writeCheckpoint", path, "writing " + what);
  }

  void attribute(hid_t where, const char* name, hid_t fileType, hid_t memType, const void* value) const {
    const std::string what = std::string("attribute '") + name + "'";
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    if (!space.valid()) fail("writeCheckpoint", path, "creating dataspace of " + what);
    Handle attr(H5Acreate2(where, name, fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!attr.valid()) fail("writeCheckpoint", path, "creating " + what);
    if (H5Awrite(attr.get(), memType, value) < 0) fail("writeCheckpoint", path, "writing " + what);
  }
};

template <int Dim>
void writeFile(const std::string& tmpPath, const std::string& path, const Simulation<Dim>& sim,
               const ParticleSet<Dim>& ps, const std::string& sceneXml) {
  // Contiguous, no fill-value pass: every element is written anyway.
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (!dcpl.valid() || H5Pset_layout(dcpl.get(), H5D_CONTIGUOUS) < 0 ||
      H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER) < 0)
    fail("writeCheckpoint", path, "setting dataset properties");
  const bool distributed = sim.distributed();
  Handle fapl = fileAccess(distributed ? sim.ranks().comm() : MPI_COMM_NULL);
  if (!fapl.valid()) fail("writeCheckpoint", path, "setting file access properties");
  Handle file(H5Fcreate(tmpPath.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
  if (!file.valid()) fail("writeCheckpoint", path, "creating temporary file '" + tmpPath + "'");

  const long long total = sim.count();
  const Writer w{dcpl.get(), path, distributed ? ps.gid.data() : nullptr, static_cast<hsize_t>(total),
                 sim.ranks().root()};
  const hid_t root = file.get();
  {
    Handle type = stringType(std::char_traits<char>::length(kFormat));
    if (!type.valid()) fail("writeCheckpoint", path, "creating the type of attribute 'format'");
    w.attribute(root, "format", type.get(), type.get(), kFormat);
  }
  const int dimension = Dim;
  const long long n = total, step = sim.stepCount();
  const double time = sim.time();
  w.attribute(root, "version", H5T_STD_I32LE, H5T_NATIVE_INT, &kVersion);
  w.attribute(root, "dimension", H5T_STD_I32LE, H5T_NATIVE_INT, &dimension);
  w.attribute(root, "particles", H5T_STD_I64LE, H5T_NATIVE_LLONG, &n);
  w.attribute(root, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &time);
  w.attribute(root, "step", H5T_STD_I64LE, H5T_NATIVE_LLONG, &step);
  w.text(root, "scene", sceneXml);

  Handle group(H5Gcreate2(root, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (!group.valid()) fail("writeCheckpoint", path, "creating group '/particles'");
  const hid_t g = group.get();
  const hsize_t rows = ps.nOwned;
  // LayoutRight views: x.data() is row-major n x Dim, exactly the dataset's layout.
  w.dataset(g, "x", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, ps.x.data(), rows, Dim);
  w.dataset(g, "v", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, ps.v.data(), rows, Dim);
  w.dataset(g, "mass", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, ps.mass.data(), rows, 0);
  w.dataset(g, "rho", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, ps.rho.data(), rows, 0);
  w.dataset(g, "p", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, ps.p.data(), rows, 0);
  w.dataset(g, "kind", H5T_STD_I32LE, H5T_NATIVE_INT, ps.kind.data(), rows, 0);
  w.dataset(g, "body", H5T_STD_I32LE, H5T_NATIVE_INT, ps.body.data(), rows, 0);
  w.dataset(g, "gid", H5T_STD_I64LE, H5T_NATIVE_LLONG, ps.gid.data(), rows, 0);
  group.close();

  const auto& bodies = sim.bodies();
  if (!bodies.empty()) {
    Handle bg(H5Gcreate2(root, "bodies", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!bg.valid()) fail("writeCheckpoint", path, "creating group '/bodies'");
    const std::vector<double> state = bodyState(bodies);
    w.dataset(bg.get(), "state", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, state.data(), bodies.size(), kBodyStateColumns,
              true);
  }

  if (file.close() < 0) fail("writeCheckpoint", path, "closing temporary file '" + tmpPath + "'");
}

// ---- reading -------------------------------------------------------------------------------------

Handle openForReading(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw std::runtime_error("readCheckpoint: '" + path + "': no such checkpoint file");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) fail("readCheckpoint", path, "opening the file as HDF5");
  return file;
}

void readAttribute(hid_t file, const std::string& path, const char* name, hid_t memType, void* value) {
  readScalarAttribute("readCheckpoint", file, path, name, memType, value);
}

std::string readFormat(hid_t file, const std::string& path) {
  if (H5Aexists(file, "format") <= 0) return "";
  Handle attr(H5Aopen(file, "format", H5P_DEFAULT), H5Aclose);
  Handle type(attr.valid() ? H5Aget_type(attr.get()) : -1, H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) != 0)
    return "";
  std::vector<char> buf(H5Tget_size(type.get()) + 1, '\0');
  if (H5Aread(attr.get(), type.get(), buf.data()) < 0) fail("readCheckpoint", path, "reading attribute 'format'");
  return buf.data();
}

CheckpointInfo readInfo(hid_t file, const std::string& path) {
  if (readFormat(file, path) != kFormat)
    throw std::runtime_error("readCheckpoint: '" + path + "' is not a plunge checkpoint (no attribute format = \"" +
                             kFormat + "\"; a particles_*.h5 snapshot cannot be restarted from)");
  int version = 0;
  readAttribute(file, path, "version", H5T_NATIVE_INT, &version);
  if (version != kVersion)
    throw std::runtime_error("readCheckpoint: '" + path + "' has checkpoint format version " +
                             std::to_string(version) + "; this plunge reads version " + std::to_string(kVersion));
  CheckpointInfo info;
  long long n = 0;
  readAttribute(file, path, "dimension", H5T_NATIVE_INT, &info.dimension);
  readAttribute(file, path, "particles", H5T_NATIVE_LLONG, &n);
  readAttribute(file, path, "time", H5T_NATIVE_DOUBLE, &info.time);
  readAttribute(file, path, "step", H5T_NATIVE_LLONG, &info.step);
  if (n < 0) throw std::runtime_error("readCheckpoint: '" + path + "': negative particle count");
  info.particles = static_cast<std::size_t>(n);
  return info;
}

// Reads /GROUP/<name> into `out`: n values (cols == 0) or n x cols, of type class `typeClass`.
void readDataset(hid_t group, const std::string& path, const char* name, hid_t memType,
                 H5T_class_t typeClass, std::size_t n, int cols, void* out, const char* groupName = "particles") {
  const std::string what = std::string("dataset '/") + groupName + "/" + name + "'";
  if (H5Lexists(group, name, H5P_DEFAULT) <= 0) fail("readCheckpoint", path, "finding " + what);
  hsize_t rows = 0;
  Handle set = openDataset("readCheckpoint", group, path, name, what, typeClass, cols, rows);
  if (rows != n) fail("readCheckpoint", path, "checking the shape of " + what);
  if (n > 0 && H5Dread(set.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
    fail("readCheckpoint", path, "reading " + what);
}

}  // namespace

template <int Dim>
void writeCheckpoint(const std::string& path, const Simulation<Dim>& sim, const Teuchos::ParameterList& scene) {
  // Distributed: every rank writes its particles' rows (parallel HDF5, collective).
  const ParticleSet<Dim>& ps = sim.particles();
  const bool root = sim.ranks().root();
  std::ostringstream xml;
  Teuchos::writeParameterListToXmlOStream(scene, xml);
  const QuietHdf5Errors quiet;
  const std::string tmpPath = path + ".tmp";
  try {
    writeFile(tmpPath, path, sim, ps, xml.str());
  } catch (...) {
    std::error_code ignored;
    if (root) fs::remove(tmpPath, ignored);
    throw;
  }
  std::error_code ec;
  if (root) fs::rename(tmpPath, path, ec);
  if (sim.distributed()) sim.ranks().barrier();  // the checkpoint is there for every rank
  if (ec) {
    std::error_code ignored;
    fs::remove(tmpPath, ignored);
    throw std::runtime_error("writeCheckpoint: '" + path + "': renaming '" + tmpPath + "' failed (" +
                             ec.message() + ")");
  }
}

CheckpointInfo readCheckpointInfo(const std::string& path) {
  const QuietHdf5Errors quiet;
  Handle file = openForReading(path);
  return readInfo(file.get(), path);
}

template <int Dim>
void readCheckpoint(const std::string& path, Simulation<Dim>& sim) {
  const QuietHdf5Errors quiet;
  Handle file = openForReading(path);
  const CheckpointInfo info = readInfo(file.get(), path);
  const std::size_t have = static_cast<std::size_t>(sim.count());  // over the ranks
  if (info.dimension != Dim)
    throw std::runtime_error("readCheckpoint: '" + path + "' is a " + std::to_string(info.dimension) +
                             "D checkpoint, but the scene is " + std::to_string(Dim) + "D");
  if (info.particles != have)
    throw std::runtime_error("readCheckpoint: '" + path + "' holds " + std::to_string(info.particles) +
                             " particles, but the scene produced " + std::to_string(have) +
                             " (restart with the scene and the --set overrides that wrote the checkpoint)");

  // Read everything into a fresh set first, so a failure part-way leaves `sim` untouched.
  Handle group(H5Gopen2(file.get(), "particles", H5P_DEFAULT), H5Gclose);
  if (!group.valid()) fail("readCheckpoint", path, "opening group '/particles'");
  const hid_t g = group.get();
  const std::size_t n = info.particles;
  ParticleSet<Dim> in;
  in.allocate(n);
  readDataset(g, path, "x", H5T_NATIVE_DOUBLE, H5T_FLOAT, n, Dim, in.x.data());
  readDataset(g, path, "v", H5T_NATIVE_DOUBLE, H5T_FLOAT, n, Dim, in.v.data());
  readDataset(g, path, "mass", H5T_NATIVE_DOUBLE, H5T_FLOAT, n, 0, in.mass.data());
  readDataset(g, path, "rho", H5T_NATIVE_DOUBLE, H5T_FLOAT, n, 0, in.rho.data());
  readDataset(g, path, "p", H5T_NATIVE_DOUBLE, H5T_FLOAT, n, 0, in.p.data());
  readDataset(g, path, "kind", H5T_NATIVE_INT, H5T_INTEGER, n, 0, in.kind.data());
  readDataset(g, path, "body", H5T_NATIVE_INT, H5T_INTEGER, n, 0, in.body.data());
  readDataset(g, path, "gid", H5T_NATIVE_LLONG, H5T_INTEGER, n, 0, in.gid.data());
  auto& bodies = sim.bodies();
  std::vector<double> state(bodies.size() * kBodyStateColumns);
  if (!bodies.empty()) {
    if (H5Lexists(file.get(), "bodies", H5P_DEFAULT) <= 0)
      throw std::runtime_error("readCheckpoint: '" + path + "' holds no rigid-body state (/bodies), but the scene has " +
                               std::to_string(bodies.size()) + " bodies");
    Handle bg(H5Gopen2(file.get(), "bodies", H5P_DEFAULT), H5Gclose);
    if (!bg.valid()) fail("readCheckpoint", path, "opening group '/bodies'");
    readDataset(bg.get(), path, "state", H5T_NATIVE_DOUBLE, H5T_FLOAT, bodies.size(), kBodyStateColumns,
                state.data(), "bodies");
  }

  if (sim.distributed()) {  // every rank read the whole file: each keeps its share
    sim.adopt(std::move(in));
  } else {
    // Copy into the simulation's own views: its work arrays were sized for them.
    auto& ps = sim.particles();
    Kokkos::deep_copy(ps.x, in.x);
    Kokkos::deep_copy(ps.v, in.v);
    Kokkos::deep_copy(ps.mass, in.mass);
    Kokkos::deep_copy(ps.rho, in.rho);
    Kokkos::deep_copy(ps.p, in.p);
    Kokkos::deep_copy(ps.kind, in.kind);
    Kokkos::deep_copy(ps.body, in.body);
    Kokkos::deep_copy(ps.gid, in.gid);
  }
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const double* r = state.data() + i * kBodyStateColumns;
    auto& b = bodies[i];
    for (int d = 0; d < 3; ++d) {
      b.X[d] = r[d];
      b.V[d] = r[3 + d];
      b.Omega[d] = r[6 + d];
      b.A[d] = r[13 + d];
      b.Alpha[d] = r[16 + d];
    }
    b.q = {r[9], r[10], r[11], r[12]};
  }
  sim.setClock(info.time, info.step);
}

template void writeCheckpoint<2>(const std::string&, const Simulation<2>&, const Teuchos::ParameterList&);
template void writeCheckpoint<3>(const std::string&, const Simulation<3>&, const Teuchos::ParameterList&);
template void readCheckpoint<2>(const std::string&, Simulation<2>&);
template void readCheckpoint<3>(const std::string&, Simulation<3>&);

}  // namespace plunge
