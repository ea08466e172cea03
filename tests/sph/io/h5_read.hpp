#pragma once
// Independent HDF5 reads for the sph/io tests: plain C API calls, not the library's helpers, so a
// writer bug cannot be mirrored by the same bug in the reader.
#include <hdf5.h>

#include <string>
#include <vector>

namespace wec::sph::io::testing {

class H5File {
 public:
  explicit H5File(const std::string& path)
      : id_(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~H5File() {
    if (id_ >= 0) H5Fclose(id_);
  }
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;
  bool ok() const { return id_ >= 0; }
  hid_t id() const { return id_; }

  bool has(const std::string& path) const { return H5Lexists(id_, path.c_str(), H5P_DEFAULT) > 0; }
  std::vector<hsize_t> dims(const std::string& path) const {
    hid_t ds = H5Dopen2(id_, path.c_str(), H5P_DEFAULT);
    hid_t sp = H5Dget_space(ds);
    std::vector<hsize_t> d(static_cast<std::size_t>(H5Sget_simple_extent_ndims(sp)));
    H5Sget_simple_extent_dims(sp, d.data(), nullptr);
    H5Sclose(sp);
    H5Dclose(ds);
    return d;
  }
  template <class T>
  std::vector<T> read(const std::string& path, hid_t mem_type) const {
    hid_t ds = H5Dopen2(id_, path.c_str(), H5P_DEFAULT);
    hid_t sp = H5Dget_space(ds);
    std::vector<T> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp)));
    if (!v.empty()) H5Dread(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(sp);
    H5Dclose(ds);
    return v;
  }
  std::vector<double> doubles(const std::string& path) const {
    return read<double>(path, H5T_NATIVE_DOUBLE);
  }
  std::vector<int> ints(const std::string& path) const { return read<int>(path, H5T_NATIVE_INT); }

  double attr_double(const std::string& obj, const std::string& name) const {
    double v = -1;
    hid_t a = H5Aopen_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    H5Aread(a, H5T_NATIVE_DOUBLE, &v);
    H5Aclose(a);
    return v;
  }
  long long attr_int(const std::string& obj, const std::string& name) const {
    long long v = -1;
    hid_t a = H5Aopen_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    H5Aread(a, H5T_NATIVE_LLONG, &v);
    H5Aclose(a);
    return v;
  }
  std::string attr_string(const std::string& obj, const std::string& name) const {
    hid_t a = H5Aopen_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    hid_t stored = H5Aget_type(a);
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    H5Tset_cset(t, H5Tget_cset(stored));  // HDF5 converts no string between character sets
    H5Tclose(stored);
    char* text = nullptr;
    H5Aread(a, t, &text);
    std::string v = text ? text : "";
    H5free_memory(text);
    H5Tclose(t);
    H5Aclose(a);
    return v;
  }

 private:
  hid_t id_;
};

}  // namespace wec::sph::io::testing
