// What the HDF5 writers and readers (snapshots, checkpoints) share: an owning handle, quiet error
// stacks, checked attribute and dataset access, and failures as exceptions that name the file, the
// step and HDF5's most specific reason.
#pragma once

#include <hdf5.h>
#include <mpi.h>

#include <vector>

#include <stdexcept>
#include <string>

namespace plunge::hdf5 {

// Owns one HDF5 identifier so every exit path, including exceptions, releases it.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { close(); }
  bool valid() const { return id_ >= 0; }
  hid_t get() const { return id_; }
  // Explicit close for the file, whose close is where buffered data is written and can fail.
  herr_t close() {
    const herr_t status = id_ >= 0 ? closer_(id_) : 0;
    id_ = H5I_INVALID_HID;
    return status;
  }

 private:
  hid_t id_;
  Closer closer_;
};

// Keeps HDF5 from printing its error stack: failures reach the caller as exceptions only.
class QuietHdf5Errors {
 public:
  QuietHdf5Errors() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  QuietHdf5Errors(const QuietHdf5Errors&) = delete;
  QuietHdf5Errors& operator=(const QuietHdf5Errors&) = delete;
  ~QuietHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// The most specific description on HDF5's error stack (e.g. the OS error of an open); clears it.
inline std::string hdf5ErrorDetail() {
  std::string detail;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned, const H5E_error2_t* err, void* out) -> herr_t {
        auto& s = *static_cast<std::string*>(out);
        if (s.empty() && err->desc && *err->desc) s = err->desc;
        return 0;
      },
      &detail);
  H5Eclear2(H5E_DEFAULT);
  return detail;
}

[[noreturn]] inline void fail(const char* function, const std::string& path, const std::string& step) {
  std::string msg = std::string(function) + ": '" + path + "': " + step + " failed";
  const std::string detail = hdf5ErrorDetail();
  if (!detail.empty()) msg += " (" + detail + ")";
  throw std::runtime_error(msg);
}

// Reads a one-element attribute `name` of `object` into `value`; `function` and `path` name the
// caller and the file in the error.
inline void readScalarAttribute(const char* function, hid_t object, const std::string& path, const char* name,
                                hid_t memType, void* value) {
  const std::string what = std::string("attribute '") + name + "'";
  if (H5Aexists(object, name) <= 0) fail(function, path, "finding " + what);
  Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) fail(function, path, "opening " + what);
  // Exactly one element, or H5Aread would overrun `value`.
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  if (!space.valid() || H5Sget_simple_extent_npoints(space.get()) != 1)
    fail(function, path, "checking the shape of " + what);
  if (H5Aread(attr.get(), memType, value) < 0) fail(function, path, "reading " + what);
}

// Opens dataset `name` of `object` and checks its element type class and its shape: rank 1
// (cols == 0) or rank 2 with `cols` columns. `rows` receives its length; `what` names it in errors.
inline Handle openDataset(const char* function, hid_t object, const std::string& path, const char* name,
                          const std::string& what, H5T_class_t typeClass, int cols, hsize_t& rows) {
  Handle set(H5Dopen2(object, name, H5P_DEFAULT), H5Dclose);
  if (!set.valid()) fail(function, path, "opening " + what);
  Handle type(H5Dget_type(set.get()), H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != typeClass)
    fail(function, path, "checking the element type of " + what);
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  hsize_t dims[2] = {0, 0};
  if (rank != (cols ? 2 : 1) || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0 ||
      (cols && dims[1] != static_cast<hsize_t>(cols)))
    fail(function, path, "checking the shape of " + what);
  rows = dims[0];
  return set;
}

// Writes rows x max(cols, 1) values of `memType` into dataset `set` (rows x cols, or rows for cols
// == 0): the whole dataset when `row` is null, else, collectively over the file's MPI communicator
// (every rank calls it), the rows row[0..rows) of a dataset with more rows (a distributed run's
// particles at their global ids; a rank with none takes part selecting nothing). False on failure.
inline bool writeRows(hid_t set, hid_t memType, const void* data, hsize_t rows, hsize_t cols, const long long* row) {
  static const double none = 0.0;  // HDF5 rejects a null buffer even for zero elements
  if (!row) return rows == 0 || H5Dwrite(set, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0;
  const hsize_t width = cols ? cols : 1, count = rows * width;
  std::vector<hsize_t> at;
  at.reserve(count * (cols ? 2 : 1));
  for (hsize_t i = 0; i < rows; ++i)
    for (hsize_t c = 0; c < width; ++c) {
      at.push_back(static_cast<hsize_t>(row[i]));
      if (cols) at.push_back(c);
    }
  Handle space(H5Dget_space(set), H5Sclose);
  Handle memory(H5Screate_simple(1, &count, nullptr), H5Sclose);
  Handle dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  if (!space.valid() || !memory.valid() || !dxpl.valid() || H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE) < 0)
    return false;
  if (count > 0 ? H5Sselect_elements(space.get(), H5S_SELECT_SET, count, at.data()) < 0
                : (H5Sselect_none(space.get()) < 0 || H5Sselect_none(memory.get()) < 0))
    return false;
  return H5Dwrite(set, memType, memory.get(), space.get(), dxpl.get(), count > 0 ? data : &none) >= 0;
}

// A file access property list: MPI-IO over `comm` (collective access by its ranks), or the default
// for MPI_COMM_NULL.
inline Handle fileAccess(MPI_Comm comm) {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (fapl.valid() && comm != MPI_COMM_NULL && H5Pset_fapl_mpio(fapl.get(), comm, MPI_INFO_NULL) < 0)
    return Handle(H5I_INVALID_HID, H5Pclose);
  return fapl;
}

}  // namespace plunge::hdf5
