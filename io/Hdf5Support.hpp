// What the HDF5 writers (snapshots, checkpoints) share: an owning handle, quiet error stacks,
// and failures as exceptions that name the file, the step and HDF5's most specific reason.
#pragma once

#include <hdf5.h>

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

}  // namespace plunge::hdf5
