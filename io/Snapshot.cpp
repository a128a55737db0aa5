// HDF5 snapshot writer/reader and XDMF series index; see Snapshot.hpp for the file layout.
#include "io/Snapshot.hpp"

#include "io/Hdf5Support.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace plunge {
namespace {

namespace fs = std::filesystem;
using namespace hdf5;

// ---- writing -------------------------------------------------------------------------------------

struct Writer {
  hid_t file;
  hid_t dcpl;
  const std::string& path;
  const SnapshotFields* distributed = nullptr;  // collective writes of this rank's rows

  // cols == 0: 1-D dataset of `rows`; otherwise rows x cols.
  void dataset(const char* name, hid_t fileType, hid_t memType, const void* data, hsize_t rows,
               hsize_t cols) const {
    const std::string what = std::string("dataset '") + name + "'";
    const hsize_t fileRows = distributed ? distributed->globalRows : rows;
    const hsize_t dims[2] = {fileRows, cols};
    Handle space(H5Screate_simple(cols ? 2 : 1, dims, nullptr), H5Sclose);
    if (!space.valid()) fail("writeSnapshot", path, "creating dataspace of " + what);
    Handle set(H5Dcreate2(file, name, fileType, space.get(), H5P_DEFAULT, dcpl, H5P_DEFAULT),
               H5Dclose);
    if (!set.valid()) fail("writeSnapshot", path, "creating " + what);
    if (!writeRows(set.get(), memType, data, rows, cols, distributed ? distributed->row : nullptr))
      fail("writeSnapshot", path, "writing " + what);
  }

  void attribute(const char* name, hid_t fileType, hid_t memType, const void* value) const {
    const std::string what = std::string("attribute '") + name + "'";
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    if (!space.valid()) fail("writeSnapshot", path, "creating dataspace of " + what);
    Handle attr(H5Acreate2(file, name, fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!attr.valid()) fail("writeSnapshot", path, "creating " + what);
    if (H5Awrite(attr.get(), memType, value) < 0) fail("writeSnapshot", path, "writing " + what);
  }
};

void writeFile(const std::string& tmpPath, const std::string& path, const SnapshotFields& f) {
  // Data set creation properties: contiguous (no chunking, no gzip) and no fill-value pass, since
  // every element is written anyway; both are for speed.
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (!dcpl.valid() || H5Pset_layout(dcpl.get(), H5D_CONTIGUOUS) < 0 ||
      H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER) < 0)
    fail("writeSnapshot", path, "setting dataset properties");

  const bool distributed = f.comm != MPI_COMM_NULL;
  if (distributed)
    for (std::size_t i = 0; i < f.n; ++i)
      if (f.row[i] < 0 || static_cast<std::size_t>(f.row[i]) >= f.globalRows)
        fail("writeSnapshot", path, "row " + std::to_string(f.row[i]) + " of a particle is outside the " +
                                        std::to_string(f.globalRows) + " rows (global ids must be 0 .. N-1)");
  Handle fapl = fileAccess(f.comm);
  if (!fapl.valid()) fail("writeSnapshot", path, "setting file access properties");
  Handle file(H5Fcreate(tmpPath.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
  if (!file.valid()) fail("writeSnapshot", path, "creating temporary file '" + tmpPath + "'");

  const Writer w{file.get(), dcpl.get(), path, distributed ? &f : nullptr};
  // Explicit little-endian file types keep the files identical across platforms.
  const int dimension = f.dim;
  const long long step = f.step;
  w.attribute("time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &f.time);
  w.attribute("step", H5T_STD_I64LE, H5T_NATIVE_LLONG, &step);
  w.attribute("dimension", H5T_STD_I32LE, H5T_NATIVE_INT, &dimension);

  const hsize_t n = f.n;
  const hsize_t d = static_cast<hsize_t>(f.dim);
  if (f.position) w.dataset("position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, f.position, n, d);
  if (f.velocity) w.dataset("velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, f.velocity, n, d);
  if (f.pressure) w.dataset("pressure", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, f.pressure, n, 0);
  if (f.density) w.dataset("density", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, f.density, n, 0);
  if (f.kind) w.dataset("kind", H5T_STD_I32LE, H5T_NATIVE_INT, f.kind, n, 0);
  if (f.body) w.dataset("body", H5T_STD_I32LE, H5T_NATIVE_INT, f.body, n, 0);
  if (f.id) w.dataset("id", H5T_STD_I64LE, H5T_NATIVE_LLONG, f.id, n, 0);

  if (file.close() < 0) fail("writeSnapshot", path, "closing temporary file '" + tmpPath + "'");
}

// Renames a complete temp file onto its final name; on failure removes it and throws.
void commit(const char* function, const std::string& tmpPath, const std::string& path) {
  std::error_code ec;
  fs::rename(tmpPath, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmpPath, ignored);
    throw std::runtime_error(std::string(function) + ": '" + path + "': renaming '" + tmpPath +
                             "' failed (" + ec.message() + ")");
  }
}

// ---- reading -------------------------------------------------------------------------------------

struct Reader {
  hid_t file;
  const std::string& path;
  int dim = 0;
  std::size_t n = 0;
  bool haveN = false;  // n is fixed by the first dataset read; the rest must agree

  bool exists(const char* name) const {
    const htri_t e = H5Lexists(file, name, H5P_DEFAULT);
    if (e < 0) fail("readSnapshot", path, std::string("looking up dataset '") + name + "'");
    return e > 0;
  }

  // Reads dataset `name` if present: rank 1 for vector == false, otherwise n x dim.
  template <class T>
  std::vector<T> dataset(const char* name, bool vector, hid_t memType, H5T_class_t typeClass) {
    std::vector<T> out;
    if (!exists(name)) return out;
    const std::string what = std::string("dataset '") + name + "'";
    hsize_t rows = 0;
    Handle set = openDataset("readSnapshot", file, path, name, what, typeClass, vector ? dim : 0, rows);
    if (haveN && rows != n) fail("readSnapshot", path, "checking the length of " + what);
    n = rows;
    haveN = true;
    out.resize(n * (vector ? dim : 1));
    if (!out.empty() &&
        H5Dread(set.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
      fail("readSnapshot", path, "reading " + what);
    return out;
  }

  void attribute(const char* name, hid_t memType, void* value) const {
    readScalarAttribute("readSnapshot", file, path, name, memType, value);
  }
};

// ---- XDMF ----------------------------------------------------------------------------------------

std::string xmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// Shortest text that reads back as exactly the same double, so ParaView's times match the files'.
std::string exactDouble(double x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

struct XdmfField {
  const char* name;
  bool vector;
  const char* numberType;
  int precision;
  std::size_t size;  // elements in layout
};

}  // namespace

void writeSnapshot(const std::string& path, const SnapshotFields& fields) {
  if (fields.dim != 2 && fields.dim != 3)
    throw std::invalid_argument("writeSnapshot: '" + path + "': dimension must be 2 or 3, not " +
                                std::to_string(fields.dim));
  const QuietHdf5Errors quiet;
  const std::string tmpPath = path + ".tmp";
  int rank = 0;
  if (fields.comm != MPI_COMM_NULL) MPI_Comm_rank(fields.comm, &rank);
  try {
    writeFile(tmpPath, path, fields);
  } catch (...) {
    std::error_code ignored;
    if (rank == 0) fs::remove(tmpPath, ignored);
    throw;
  }
  if (rank == 0) commit("writeSnapshot", tmpPath, path);
  if (fields.comm != MPI_COMM_NULL) MPI_Barrier(fields.comm);  // the file is there for every rank
}

std::string snapshotFileName(long long step) {
  if (step < 0)
    throw std::invalid_argument("snapshotFileName: negative step " + std::to_string(step));
  char buf[40];
  std::snprintf(buf, sizeof buf, "particles_%06lld.h5", step);
  return buf;
}

SnapshotData readSnapshot(const std::string& path) {
  const QuietHdf5Errors quiet;
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) fail("readSnapshot", path, "opening the file");

  SnapshotData s;
  Reader r{file.get(), path};
  r.attribute("time", H5T_NATIVE_DOUBLE, &s.time);
  r.attribute("step", H5T_NATIVE_LLONG, &s.step);
  r.attribute("dimension", H5T_NATIVE_INT, &s.dim);
  if (s.dim != 2 && s.dim != 3)
    throw std::runtime_error("readSnapshot: '" + path + "': attribute 'dimension' is " +
                             std::to_string(s.dim) + ", not 2 or 3");
  r.dim = s.dim;

  s.position = r.dataset<double>("position", true, H5T_NATIVE_DOUBLE, H5T_FLOAT);
  s.velocity = r.dataset<double>("velocity", true, H5T_NATIVE_DOUBLE, H5T_FLOAT);
  s.pressure = r.dataset<double>("pressure", false, H5T_NATIVE_DOUBLE, H5T_FLOAT);
  s.density = r.dataset<double>("density", false, H5T_NATIVE_DOUBLE, H5T_FLOAT);
  s.kind = r.dataset<int>("kind", false, H5T_NATIVE_INT, H5T_INTEGER);
  s.body = r.dataset<int>("body", false, H5T_NATIVE_INT, H5T_INTEGER);
  s.id = r.dataset<long long>("id", false, H5T_NATIVE_LLONG, H5T_INTEGER);
  s.n = r.n;
  return s;
}

namespace {
// sizes: values of position, velocity, pressure, density, kind, body, id (0: not written).
void writeXdmf(const std::string& xmfPath, const std::vector<XdmfEntry>& entries, int dim, std::size_t n,
               const std::size_t (&sizes)[7]) {
  const std::size_t d = static_cast<std::size_t>(dim);
  if (d != 2 && d != 3)
    throw std::invalid_argument("writeXdmfSeries: '" + xmfPath + "': layout dimension must be 2 or 3");
  const XdmfField fields[] = {
      {"position", true, "Float", 8, sizes[0]}, {"velocity", true, "Float", 8, sizes[1]},
      {"pressure", false, "Float", 8, sizes[2]}, {"density", false, "Float", 8, sizes[3]},
      {"kind", false, "Int", 4, sizes[4]},       {"body", false, "Int", 4, sizes[5]},
      {"id", false, "Int", 8, sizes[6]},
  };
  if (sizes[0] == 0)
    throw std::invalid_argument("writeXdmfSeries: '" + xmfPath + "': layout has no positions");
  for (const XdmfField& f : fields)
    if (f.size != 0 && f.size != n * (f.vector ? d : 1))
      throw std::invalid_argument("writeXdmfSeries: '" + xmfPath + "': layout '" + f.name +
                                  "' has " + std::to_string(f.size) + " values for n = " +
                                  std::to_string(n));

  const std::string tmpPath = xmfPath + ".tmp";
  {
    std::ofstream out(tmpPath, std::ios::trunc);
    if (!out)
      throw std::runtime_error("writeXdmfSeries: '" + xmfPath + "': creating '" + tmpPath +
                               "' failed");
    const std::string N = std::to_string(n);
    const std::string vecDims = N + " " + std::to_string(d);
    out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
        << "<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"3.0\">\n"
        << "  <Domain>\n"
        << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const XdmfEntry& e : entries) {
      const std::string file = xmlEscape(e.h5File);
      const std::string name = xmlEscape(fs::path(e.h5File).stem().string());
      auto dataItem = [&](const XdmfField& f) {
        out << "<DataItem Dimensions=\"" << (f.vector ? vecDims : N) << "\" NumberType=\""
            << f.numberType << "\" Precision=\"" << f.precision << "\" Format=\"HDF\">" << file
            << ":/" << f.name << "</DataItem>\n";
      };
      out << "      <Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
          << "        <Time Value=\"" << exactDouble(e.time) << "\"/>\n"
          << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << N
          << "\" NodesPerElement=\"1\"/>\n"
          << "        <Geometry GeometryType=\"" << (d == 2 ? "XY" : "XYZ") << "\">\n"
          << "          ";
      dataItem(fields[0]);
      out << "        </Geometry>\n";
      for (const XdmfField& f : fields) {
        if (f.size == 0 || f.name == fields[0].name) continue;
        out << "        <Attribute Name=\"" << f.name << "\" AttributeType=\""
            << (f.vector ? "Vector" : "Scalar") << "\" Center=\"Node\">\n"
            << "          ";
        dataItem(f);
        out << "        </Attribute>\n";
      }
      out << "      </Grid>\n";
    }
    out << "    </Grid>\n"
        << "  </Domain>\n"
        << "</Xdmf>\n";
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(tmpPath, ignored);
      throw std::runtime_error("writeXdmfSeries: '" + xmfPath + "': writing '" + tmpPath +
                               "' failed");
    }
  }
  commit("writeXdmfSeries", tmpPath, xmfPath);
}
}  // namespace

void writeXdmfSeries(const std::string& xmfPath, const std::vector<XdmfEntry>& entries,
                     const SnapshotData& layout) {
  const std::size_t sizes[7] = {layout.position.size(), layout.velocity.size(), layout.pressure.size(),
                                layout.density.size(),  layout.kind.size(),     layout.body.size(),
                                layout.id.size()};
  writeXdmf(xmfPath, entries, layout.dim, layout.n, sizes);
}

void writeXdmfSeries(const std::string& xmfPath, const std::vector<XdmfEntry>& entries,
                     const SnapshotFields& layout) {
  const std::size_t n = layout.n, v = n * static_cast<std::size_t>(layout.dim);
  const std::size_t sizes[7] = {layout.position ? v : 0, layout.velocity ? v : 0, layout.pressure ? n : 0,
                                layout.density ? n : 0,  layout.kind ? n : 0,     layout.body ? n : 0,
                                layout.id ? n : 0};
  writeXdmf(xmfPath, entries, layout.dim, n, sizes);
}

}  // namespace plunge
