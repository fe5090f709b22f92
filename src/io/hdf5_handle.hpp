#pragma once
// What vbi's HDF5 files (io/hdf5_store: spectra; io/history_store: kept histories) share: an
// identifier that closes itself, and failures reported as one line naming the file.

#include <hdf5.h>

#include <string>
#include <utility>

#include "vbi/core/error.hpp"

namespace vbi::hdf5 {

/// HDF5 prints its error stack to stderr by default; vbi reports one line of its own instead.
inline void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

/// An HDF5 identifier closed by its own close function when it goes out of scope.
class Id {
 public:
  Id() = default;
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Id& operator=(Id&& o) noexcept {
    std::swap(id_, o.id_);
    std::swap(close_, o.close_);
    return *this;
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() {
    if (id_ >= 0 && close_) close_(id_);
  }
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

[[noreturn]] inline void fail(const std::string& path, const std::string& what) {
  throw InputError(path, "", what);
}

inline void check(herr_t status, const std::string& path, const char* what) {
  if (status < 0) fail(path, std::string("HDF5: cannot ") + what);
}

inline Id check_id(hid_t id, herr_t (*close)(hid_t), const std::string& path, const char* what) {
  if (id < 0) fail(path, std::string("HDF5: cannot ") + what);
  return Id(id, close);
}

}  // namespace vbi::hdf5
