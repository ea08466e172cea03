#pragma once
// Thin RAII layer over the HDF5 C API, shared by run_writer.cpp and checkpoint.cpp: owned ids,
// errors turned into IoError with HDF5's own innermost reason, and the few dataset/attribute
// shapes wecsph writes (scalars, strings, 1-D and 2-D arrays, extendable 1-D series).
#include <hdf5.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "sph/io/io_error.hpp"

namespace wec::sph::io::h5 {

// Owns one HDF5 id and closes it with the matching H5?close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
    }
    return *this;
  }
  ~Handle() { reset(); }
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset();  // closes (errors ignored) and invalidates

 private:
  hid_t id_ = H5I_INVALID_HID;
};

// While alive, HDF5 prints no error stacks (we report them through IoError instead); restores
// the previous setting on destruction, so the library's global state is left as found.
class QuietErrors {
 public:
  QuietErrors();
  ~QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// The innermost message of the current HDF5 error stack (then cleared), or "unknown error".
std::string last_error();
// Throws IoError("<what>: <HDF5 reason>") when id < 0; returns a Handle owning id otherwise.
Handle check(hid_t id, const std::string& what);
void check_status(herr_t status, const std::string& what);

bool exists(hid_t loc, const std::string& name);  // a link of that name in group loc
Handle create_group(hid_t loc, const std::string& name, bool track_order = false);
Handle open_group(hid_t loc, const std::string& name, const std::string& file);
// Child link names of a group, in creation order when tracked, by name otherwise.
std::vector<std::string> children(hid_t group, const std::string& file);

// Every dataset below a group, as paths relative to it ("a", "body/tank"), by name.
std::vector<std::string> datasets_below(hid_t group, const std::string& file);

// Attributes on any object (replace if present).
void write_attribute(hid_t obj, const std::string& name, double value);
void write_attribute(hid_t obj, const std::string& name, long long value);
void write_attribute(hid_t obj, const std::string& name, const std::string& value);
double read_double_attribute(hid_t obj, const std::string& name, const std::string& where);
long long read_integer_attribute(hid_t obj, const std::string& name, const std::string& where);
std::string read_string_attribute(hid_t obj, const std::string& name, const std::string& where);

// Fixed-size arrays: rows x cols (cols 0: 1-D of `rows`). A '/' in name creates the groups on it.
void write_array(hid_t loc, const std::string& name, const double* data, std::size_t rows,
                 std::size_t cols = 0);
void write_array(hid_t loc, const std::string& name, const int* data, std::size_t rows);
void write_array(hid_t loc, const std::string& name, const long long* data, std::size_t rows);
std::vector<double> read_doubles(hid_t loc, const std::string& name, const std::string& where);
std::vector<long long> read_integers(hid_t loc, const std::string& name, const std::string& where);
// Shape of a dataset (one entry per dimension).
std::vector<hsize_t> shape(hid_t loc, const std::string& name, const std::string& where);

// Extendable 1-D double series (chunked, unlimited maximum size).
Handle create_series(hid_t loc, const std::string& name, hsize_t chunk);
void append_series(hid_t dataset, const double* data, hsize_t count, const std::string& where);
void resize_series(hid_t dataset, hsize_t size, const std::string& where);

}  // namespace wec::sph::io::h5
