// HDF5 snapshots and the XDMF series: exact round trips in 2D and 3D, field selection, the on-disk
// layout other tools rely on, atomic temp+rename writing, error reporting, and the XDMF index
// (structure, references that resolve, xmllint and h5py as independent readers where installed).
#include "io/Snapshot.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace plunge;
namespace fs = std::filesystem;

namespace {

// Owned particle arrays with values that are not round in binary, so a lossy path would show.
struct Particles {
  int dim;
  std::size_t n;
  std::vector<double> position, velocity, pressure, density;
  std::vector<int> kind, body;
  std::vector<long long> id;

  Particles(int dim_, std::size_t n_) : dim(dim_), n(n_) {
    for (std::size_t i = 0; i < n; ++i) {
      for (int c = 0; c < dim; ++c) {
        position.push_back(0.1 * static_cast<double>(i) + c / 3.0 - 1e-17 * c);
        velocity.push_back(-std::sqrt(2.0 + static_cast<double>(i * dim + c)));
      }
      pressure.push_back(1.0e5 / (1.0 + static_cast<double>(i)) + 1e-300);
      density.push_back(1000.0 + std::exp(-static_cast<double>(i)));
      kind.push_back(static_cast<int>(i % 3));
      body.push_back(i % 3 == 2 ? static_cast<int>(i % 5) : -1);
      id.push_back((1LL << 40) + 7 * static_cast<long long>(i));  // beyond int32
    }
  }

  SnapshotFields fields(double time, long long step) const {
    SnapshotFields f;
    f.dim = dim;
    f.n = n;
    f.position = position.data();
    f.velocity = velocity.data();
    f.pressure = pressure.data();
    f.density = density.data();
    f.kind = kind.data();
    f.body = body.data();
    f.id = id.data();
    f.time = time;
    f.step = step;
    return f;
  }
};

void expectSameAsWritten(const SnapshotData& s, const Particles& p, double time, long long step) {
  EXPECT_EQ(s.dim, p.dim);
  EXPECT_EQ(s.n, p.n);
  EXPECT_EQ(s.time, time);  // exact: a double attribute must round-trip bit for bit
  EXPECT_EQ(s.step, step);
  EXPECT_EQ(s.position, p.position);
  EXPECT_EQ(s.velocity, p.velocity);
  EXPECT_EQ(s.pressure, p.pressure);
  EXPECT_EQ(s.density, p.density);
  EXPECT_EQ(s.kind, p.kind);
  EXPECT_EQ(s.body, p.body);
  EXPECT_EQ(s.id, p.id);
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t countOccurrences(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++count;
  return count;
}

// Whether an HDF5 link exists in the file, checked with HDF5 directly rather than readSnapshot.
bool hasDataset(const fs::path& file, const char* name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0);
  const bool e = H5Lexists(f, name, H5P_DEFAULT) > 0;
  H5Fclose(f);
  return e;
}

// Runs a shell command; true when it exits with status 0.
bool runsOk(const std::string& command) { return std::system(command.c_str()) == 0; }

class SnapshotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("plunge_snapshot_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  fs::path dir_;
};

TEST_F(SnapshotTest, RoundTripAllFields2D) {
  const Particles p(2, 37);
  const std::string path = (dir_ / snapshotFileName(120)).string();
  writeSnapshot(path, p.fields(0.1 + 0.2, 120));
  expectSameAsWritten(readSnapshot(path), p, 0.1 + 0.2, 120);
}

TEST_F(SnapshotTest, RoundTripAllFields3D) {
  const Particles p(3, 41);
  const std::string path = (dir_ / snapshotFileName(7)).string();
  const long long step = (1LL << 35) + 3;  // step attribute is int64
  writeSnapshot(path, p.fields(1.0 / 3.0, step));
  expectSameAsWritten(readSnapshot(path), p, 1.0 / 3.0, step);
}

TEST_F(SnapshotTest, RoundTripEmptySnapshot) {
  // Empty vectors' data() may be null, which would mean "not written": point at dummies instead.
  const double d = 0.0;
  const long long i = 0;
  SnapshotFields f;
  f.dim = 3;
  f.n = 0;
  f.position = &d;
  f.id = &i;
  f.time = 2.5;
  const std::string path = (dir_ / "empty.h5").string();
  writeSnapshot(path, f);
  const SnapshotData s = readSnapshot(path);
  EXPECT_EQ(s.n, 0u);
  EXPECT_EQ(s.dim, 3);
  EXPECT_EQ(s.time, 2.5);
  EXPECT_TRUE(hasDataset(path, "position"));
  EXPECT_TRUE(hasDataset(path, "id"));
}

TEST_F(SnapshotTest, NullFieldsAreNotWritten) {
  const Particles p(2, 10);
  SnapshotFields f = p.fields(1.5, 3);
  f.velocity = nullptr;
  f.body = nullptr;
  f.id = nullptr;
  const fs::path path = dir_ / "selected.h5";
  writeSnapshot(path.string(), f);

  EXPECT_FALSE(hasDataset(path, "velocity"));
  EXPECT_FALSE(hasDataset(path, "body"));
  EXPECT_FALSE(hasDataset(path, "id"));
  EXPECT_TRUE(hasDataset(path, "position"));
  EXPECT_TRUE(hasDataset(path, "kind"));

  const SnapshotData s = readSnapshot(path.string());
  EXPECT_EQ(s.n, 10u);
  EXPECT_TRUE(s.velocity.empty());
  EXPECT_TRUE(s.body.empty());
  EXPECT_TRUE(s.id.empty());
  EXPECT_EQ(s.position, p.position);
  EXPECT_EQ(s.pressure, p.pressure);
  EXPECT_EQ(s.density, p.density);
  EXPECT_EQ(s.kind, p.kind);
}

// Other tools (h5py, ParaView) read the files directly, so the on-disk form is part of the contract.
TEST_F(SnapshotTest, OnDiskLayoutTypesAndShapes) {
  const Particles p(3, 12);
  const fs::path path = dir_ / "layout.h5";
  writeSnapshot(path.string(), p.fields(0.0, 1));

  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  struct Expected { const char* name; int rank; H5T_class_t cls; std::size_t size; };
  const Expected expected[] = {
      {"position", 2, H5T_FLOAT, 8}, {"velocity", 2, H5T_FLOAT, 8}, {"pressure", 1, H5T_FLOAT, 8},
      {"density", 1, H5T_FLOAT, 8},  {"kind", 1, H5T_INTEGER, 4},   {"body", 1, H5T_INTEGER, 4},
      {"id", 1, H5T_INTEGER, 8}};
  for (const Expected& e : expected) {
    SCOPED_TRACE(e.name);
    const hid_t set = H5Dopen2(file, e.name, H5P_DEFAULT);
    ASSERT_GE(set, 0);
    const hid_t type = H5Dget_type(set);
    EXPECT_EQ(H5Tget_class(type), e.cls);
    EXPECT_EQ(H5Tget_size(type), e.size);
    if (e.cls == H5T_INTEGER) {
      EXPECT_EQ(H5Tget_sign(type), H5T_SGN_2);
    }
    const hid_t space = H5Dget_space(set);
    hsize_t dims[2] = {0, 0};
    EXPECT_EQ(H5Sget_simple_extent_ndims(space), e.rank);
    H5Sget_simple_extent_dims(space, dims, nullptr);
    EXPECT_EQ(dims[0], 12u);
    if (e.rank == 2) {
      EXPECT_EQ(dims[1], 3u);
    }
    const hid_t dcpl = H5Dget_create_plist(set);
    EXPECT_EQ(H5Pget_layout(dcpl), H5D_CONTIGUOUS);
    EXPECT_EQ(H5Pget_nfilters(dcpl), 0);  // no gzip
    H5Pclose(dcpl);
    H5Sclose(space);
    H5Tclose(type);
    H5Dclose(set);
  }
  struct ExpectedAttr { const char* name; H5T_class_t cls; std::size_t size; };
  for (const ExpectedAttr& e : {ExpectedAttr{"time", H5T_FLOAT, 8}, ExpectedAttr{"step", H5T_INTEGER, 8},
                                ExpectedAttr{"dimension", H5T_INTEGER, 4}}) {
    SCOPED_TRACE(e.name);
    const hid_t attr = H5Aopen(file, e.name, H5P_DEFAULT);
    ASSERT_GE(attr, 0);
    const hid_t type = H5Aget_type(attr);
    EXPECT_EQ(H5Tget_class(type), e.cls);
    EXPECT_EQ(H5Tget_size(type), e.size);
    H5Tclose(type);
    H5Aclose(attr);
  }
  H5Fclose(file);
}

TEST_F(SnapshotTest, NoTempFileLeftAndExistingSnapshotReplaced) {
  const std::string path = (dir_ / "particles_000001.h5").string();
  writeSnapshot(path, Particles(2, 5).fields(1.0, 1));
  const Particles second(2, 8);
  writeSnapshot(path, second.fields(2.0, 2));
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  expectSameAsWritten(readSnapshot(path), second, 2.0, 2);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 1u);
}

TEST_F(SnapshotTest, WriteIntoMissingDirectoryThrowsNamingPathAndLeavesNoFile) {
  const fs::path path = dir_ / "no_such_dir" / "particles_000002.h5";
  try {
    writeSnapshot(path.string(), Particles(2, 4).fields(0.0, 2));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

// A failure after the temp file was complete (here the rename onto a directory) must clean up too.
TEST_F(SnapshotTest, FailedRenameRemovesTempFile) {
  const fs::path path = dir_ / "occupied";
  fs::create_directories(path / "child");  // a non-empty directory cannot be replaced by a file
  try {
    writeSnapshot(path.string(), Particles(2, 4).fields(0.0, 2));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(path / "child"));
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

// An HDF5 failure after the temp file exists: a dataset whose byte size overflows 64 bits is
// refused at creation (before any data is read from the pointer), and the temp file must go.
TEST_F(SnapshotTest, Hdf5FailureMidWriteRemovesTempFile) {
  const double dummy = 0.0;
  SnapshotFields f;
  f.n = std::size_t{1} << 62;
  f.pressure = &dummy;
  const std::string path = (dir_ / "huge.h5").string();
  try {
    writeSnapshot(path, f);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("pressure"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST_F(SnapshotTest, InvalidDimensionThrows) {
  SnapshotFields f = Particles(2, 3).fields(0.0, 0);
  f.dim = 4;
  const std::string path = (dir_ / "bad.h5").string();
  EXPECT_THROW(writeSnapshot(path, f), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(SnapshotTest, ReadMissingFileThrowsNamingIt) {
  const std::string path = (dir_ / "missing.h5").string();
  try {
    readSnapshot(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST_F(SnapshotTest, ReadGarbageFileThrowsNamingIt) {
  const std::string path = (dir_ / "garbage.h5").string();
  std::ofstream(path) << "this is not an HDF5 file\n";
  try {
    readSnapshot(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// A valid HDF5 file that is not a snapshot (no "dimension" attribute) is rejected, not half-read.
TEST_F(SnapshotTest, ReadFileWithoutAttributesThrows) {
  const std::string path = (dir_ / "foreign.h5").string();
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  H5Fclose(f);
  try {
    readSnapshot(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("time"), std::string::npos) << e.what();
  }
}

// Errors come out only as exceptions: nothing on stderr, and the caller's handler is restored.
TEST_F(SnapshotTest, Hdf5ErrorStackIsSilencedAndRestored) {
  H5E_auto2_t before = nullptr;
  void* beforeData = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &before, &beforeData);
  ASSERT_NE(before, nullptr) << "HDF5's default error printer should be on at test start";

  ::testing::internal::CaptureStderr();
  EXPECT_THROW(readSnapshot((dir_ / "missing.h5").string()), std::runtime_error);
  EXPECT_THROW(writeSnapshot((dir_ / "none" / "x.h5").string(), Particles(2, 2).fields(0, 0)),
               std::runtime_error);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err, "");

  H5E_auto2_t after = nullptr;
  void* afterData = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &after, &afterData);
  EXPECT_EQ(after, before);
  EXPECT_EQ(afterData, beforeData);
}

TEST(SnapshotFileName, SixDigitsOrMore) {
  EXPECT_EQ(snapshotFileName(0), "particles_000000.h5");
  EXPECT_EQ(snapshotFileName(120), "particles_000120.h5");
  EXPECT_EQ(snapshotFileName(999999), "particles_999999.h5");
  EXPECT_EQ(snapshotFileName(1234567), "particles_1234567.h5");
  EXPECT_THROW(snapshotFileName(-1), std::invalid_argument);
}

// Writes snapshots for `steps` into dir and an index over them; returns the .xmf path.
fs::path writeSeries(const fs::path& dir, int dim, std::size_t n, const std::vector<long long>& steps,
                     const std::vector<double>& times) {
  std::vector<XdmfEntry> entries;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const std::string file = snapshotFileName(steps[k]);
    writeSnapshot((dir / file).string(), Particles(dim, n).fields(times[k], steps[k]));
    entries.push_back({file, times[k]});
  }
  const fs::path xmf = dir / "particles.xmf";
  writeXdmfSeries(xmf.string(), entries, readSnapshot((dir / entries.front().h5File).string()));
  return xmf;
}

TEST_F(SnapshotTest, XdmfSeriesStructure2D) {
  const std::vector<long long> steps = {0, 10, 20};
  const std::vector<double> times = {0.0, 0.1, 0.30000000000000004};
  const fs::path xmf = writeSeries(dir_, 2, 25, steps, times);
  ASSERT_TRUE(fs::exists(xmf));
  EXPECT_FALSE(fs::exists(xmf.string() + ".tmp"));
  const std::string text = readText(xmf);

  EXPECT_NE(text.find("<Xdmf"), std::string::npos);
  EXPECT_NE(text.find("Version=\"3.0\""), std::string::npos);
  EXPECT_EQ(countOccurrences(text, "CollectionType=\"Temporal\""), 1u);
  EXPECT_EQ(countOccurrences(text, "<Grid "), steps.size() + 1);  // the collection + one per entry
  EXPECT_EQ(countOccurrences(text, "GridType=\"Uniform\""), steps.size());
  EXPECT_EQ(countOccurrences(text, "TopologyType=\"Polyvertex\""), steps.size());
  EXPECT_EQ(countOccurrences(text, "GeometryType=\"XY\""), steps.size());
  EXPECT_EQ(countOccurrences(text, "Dimensions=\"25 2\""), 2 * steps.size());  // position, velocity
  for (const char* t : {"<Time Value=\"0\"/>", "<Time Value=\"0.1\"/>",
                        "<Time Value=\"0.30000000000000004\"/>"})
    EXPECT_NE(text.find(t), std::string::npos) << t;
  for (const long long step : steps)
    for (const char* ds : {"position", "velocity", "pressure", "density", "kind", "body", "id"}) {
      const std::string ref = snapshotFileName(step) + ":/" + ds + "</DataItem>";
      EXPECT_EQ(countOccurrences(text, ref), 1u) << ref;
    }
  EXPECT_EQ(countOccurrences(text, "AttributeType=\"Vector\""), steps.size());      // velocity
  EXPECT_EQ(countOccurrences(text, "AttributeType=\"Scalar\""), 5 * steps.size());  // p, rho, kind, body, id
}

TEST_F(SnapshotTest, XdmfSeries3DUsesXYZAndOnlyPresentFields) {
  std::vector<XdmfEntry> entries;
  const Particles p(3, 6);
  SnapshotFields f = p.fields(0.5, 5);
  f.velocity = nullptr;
  f.density = nullptr;
  writeSnapshot((dir_ / snapshotFileName(5)).string(), f);
  entries.push_back({snapshotFileName(5), 0.5});
  const fs::path xmf = dir_ / "series.xmf";
  writeXdmfSeries(xmf.string(), entries, readSnapshot((dir_ / snapshotFileName(5)).string()));
  const std::string text = readText(xmf);
  EXPECT_NE(text.find("GeometryType=\"XYZ\""), std::string::npos);
  EXPECT_NE(text.find("Dimensions=\"6 3\""), std::string::npos);
  EXPECT_EQ(text.find("velocity"), std::string::npos);
  EXPECT_EQ(text.find("density"), std::string::npos);
  EXPECT_NE(text.find("particles_000005.h5:/pressure"), std::string::npos);
  EXPECT_NE(text.find("Precision=\"8\" Format=\"HDF\">particles_000005.h5:/id"), std::string::npos);
}

// Every DataItem must name an existing file (relative to the .xmf) and dataset with that shape.
TEST_F(SnapshotTest, XdmfReferencesResolveRelativeToXmf) {
  const fs::path sub = dir_ / "out";
  fs::create_directories(sub);
  const fs::path xmf = writeSeries(sub, 3, 9, {1, 2}, {0.25, 0.5});
  const std::string text = readText(xmf);
  const std::regex item("<DataItem Dimensions=\"([0-9 ]+)\"[^>]*>([^<:]+):/([^<]+)</DataItem>");
  std::size_t checked = 0;
  for (std::sregex_iterator it(text.begin(), text.end(), item), end; it != end; ++it, ++checked) {
    const std::string dims = (*it)[1], file = (*it)[2], name = (*it)[3];
    SCOPED_TRACE(file + ":/" + name);
    const fs::path h5 = xmf.parent_path() / file;
    ASSERT_TRUE(fs::exists(h5));
    const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t set = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
    EXPECT_GE(set, 0);
    if (set >= 0) {
      const hid_t space = H5Dget_space(set);
      hsize_t d[2] = {0, 0};
      const int rank = H5Sget_simple_extent_dims(space, d, nullptr);
      EXPECT_EQ(dims, rank == 2 ? std::to_string(d[0]) + " " + std::to_string(d[1])
                                : std::to_string(d[0]));
      H5Sclose(space);
      H5Dclose(set);
    }
    H5Fclose(f);
  }
  EXPECT_EQ(checked, 2u * 7u);
}

TEST_F(SnapshotTest, XdmfRejectsLayoutWithoutPositionsOrWithWrongSizes) {
  SnapshotData layout;
  layout.dim = 2;
  layout.n = 3;
  layout.pressure = {1, 2, 3};
  const std::string xmf = (dir_ / "bad.xmf").string();
  EXPECT_THROW(writeXdmfSeries(xmf, {{"a.h5", 0.0}}, layout), std::invalid_argument);
  layout.position = {1, 2, 3, 4, 5, 6};
  layout.velocity = {1, 2, 3};  // n*dim = 6 expected
  EXPECT_THROW(writeXdmfSeries(xmf, {{"a.h5", 0.0}}, layout), std::invalid_argument);
  EXPECT_FALSE(fs::exists(xmf));
}

TEST_F(SnapshotTest, XdmfIntoMissingDirectoryThrowsNamingPath) {
  SnapshotData layout;
  layout.dim = 2;
  layout.n = 1;
  layout.position = {0.0, 1.0};
  const fs::path xmf = dir_ / "no_such_dir" / "p.xmf";
  try {
    writeXdmfSeries(xmf.string(), {{"a.h5", 0.0}}, layout);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(xmf.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(xmf));
}

TEST_F(SnapshotTest, XdmfIsWellFormedPerXmllint) {
  if (!fs::exists("/usr/bin/xmllint")) GTEST_SKIP() << "/usr/bin/xmllint not installed";
  std::vector<long long> steps = {0, 1};
  const fs::path xmf = writeSeries(dir_, 2, 4, steps, {0.0, 1e-3});
  // A file name with XML special characters checks the escaping too.
  std::vector<XdmfEntry> entries = {{"a&b<c>.h5", 0.0}};
  const fs::path odd = dir_ / "odd.xmf";
  writeXdmfSeries(odd.string(), entries, readSnapshot((dir_ / snapshotFileName(0)).string()));
  EXPECT_TRUE(runsOk("/usr/bin/xmllint --noout '" + xmf.string() + "'"));
  EXPECT_TRUE(runsOk("/usr/bin/xmllint --noout '" + odd.string() + "'"));
}

// An independent reader (h5py) sees the same values, shapes and attributes.
TEST_F(SnapshotTest, H5pyReadsSnapshot) {
  if (!runsOk("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1"))
    GTEST_SKIP() << "/usr/bin/python3 cannot import h5py";
  const Particles p(2, 20);
  const double time = 0.1 + 0.2;
  const fs::path path = dir_ / snapshotFileName(42);
  writeSnapshot(path.string(), p.fields(time, 42));

  const fs::path script = dir_ / "check.py";
  std::ofstream(script) << R"(import sys, h5py
path, time, p3, vy7, id19 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5])
with h5py.File(path, "r") as f:
    checks = [
        f.attrs["time"] == time, f.attrs["step"] == 42, f.attrs["dimension"] == 2,
        f["position"].shape == (20, 2), f["pressure"].shape == (20,),
        f["pressure"][3] == p3, f["velocity"][7, 1] == vy7, f["id"][19] == id19,
        str(f["kind"].dtype) == "int32", str(f["id"].dtype) == "int64",
    ]
if not all(checks):
    print("h5py check failed:", checks)
    sys.exit(1)
)";
  char args[200];
  std::snprintf(args, sizeof args, " %.17g %.17g %.17g %lld", time, p.pressure[3],
                p.velocity[7 * 2 + 1], p.id[19]);
  EXPECT_TRUE(runsOk("/usr/bin/python3 '" + script.string() + "' '" + path.string() + "'" + args));
}

// A 2D snapshot with all fields holds 64 bytes of data per particle; the header must stay small.
TEST_F(SnapshotTest, FileSizeIsRawDataPlusSmallHeader) {
  const std::size_t n = 100000;
  const Particles p(2, n);
  const fs::path path = dir_ / "big.h5";
  writeSnapshot(path.string(), p.fields(1.0, 1));
  const double size = static_cast<double>(fs::file_size(path));
  const double perParticle = size / static_cast<double>(n);
  std::cout << "2D snapshot, all fields, n = " << n << ": " << fs::file_size(path) << " bytes, "
            << perParticle << " bytes/particle\n";
  RecordProperty("bytes_per_particle", std::to_string(perParticle));
  EXPECT_GE(size, 64.0 * n);
  EXPECT_LT(size, 64.0 * n + 16384);
}

}  // namespace
