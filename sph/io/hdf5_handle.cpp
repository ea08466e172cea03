#include "sph/io/hdf5_handle.hpp"

#include <cstring>

namespace wec::sph::io::h5 {

void Handle::reset() {
  if (id_ < 0) return;
  QuietErrors quiet;
  switch (H5Iget_type(id_)) {
    case H5I_FILE:
      H5Fclose(id_);
      break;
    case H5I_GROUP:
      H5Gclose(id_);
      break;
    case H5I_DATASET:
      H5Dclose(id_);
      break;
    case H5I_DATASPACE:
      H5Sclose(id_);
      break;
    case H5I_DATATYPE:
      H5Tclose(id_);
      break;
    case H5I_ATTR:
      H5Aclose(id_);
      break;
    case H5I_GENPROP_LST:
      H5Pclose(id_);
      break;
    default:
      H5Idec_ref(id_);
      break;
  }
  id_ = H5I_INVALID_HID;
}

QuietErrors::QuietErrors() {
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietErrors::~QuietErrors() {
  H5Eset_auto2(H5E_DEFAULT, func_, data_);
}

namespace {
herr_t keep_innermost(unsigned n, const H5E_error2_t* err, void* out) {
  // Walking upward, the first entry is the innermost (most specific) reason.
  if (n == 0 && err->desc != nullptr) *static_cast<std::string*>(out) = err->desc;
  return 0;
}
}  // namespace

std::string last_error() {
  std::string message;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &message);
  H5Eclear2(H5E_DEFAULT);
  return message.empty() ? "unknown HDF5 error" : message;
}

Handle check(hid_t id, const std::string& what) {
  if (id < 0) throw IoError(what + ": " + last_error());
  return Handle(id);
}

void check_status(herr_t status, const std::string& what) {
  if (status < 0) throw IoError(what + ": " + last_error());
}

bool exists(hid_t loc, const std::string& name) {
  htri_t r = H5Lexists(loc, name.c_str(), H5P_DEFAULT);
  if (r < 0) H5Eclear2(H5E_DEFAULT);
  return r > 0;
}

Handle create_group(hid_t loc, const std::string& name, bool track_order) {
  Handle gcpl = check(H5Pcreate(H5P_GROUP_CREATE), "HDF5 property list");
  if (track_order) {
    check_status(H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
                 "HDF5 creation order");
  }
  return check(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT),
               "cannot create group '" + name + "'");
}

Handle open_group(hid_t loc, const std::string& name, const std::string& file) {
  return check(H5Gopen2(loc, name.c_str(), H5P_DEFAULT),
               file + ": cannot open group '" + name + "'");
}

namespace {
herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> children(hid_t group, const std::string& file) {
  std::vector<std::string> names;
  H5G_info_t info;
  check_status(H5Gget_info(group, &info), file + ": cannot list group");
  hsize_t idx = 0;
  herr_t status = H5Literate(group, H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collect_name, &names);
  if (status < 0) {  // creation order not tracked: fall back to name order
    H5Eclear2(H5E_DEFAULT);
    names.clear();
    idx = 0;
    check_status(H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_name, &names),
                 file + ": cannot list group");
  }
  return names;
}

namespace {
herr_t collect_dataset(hid_t, const char* name, const H5O_info_t* info, void* out) {
  if (info->type == H5O_TYPE_DATASET)
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> datasets_below(hid_t group, const std::string& file) {
  std::vector<std::string> names;
  check_status(
      H5Ovisit2(group, H5_INDEX_NAME, H5_ITER_INC, collect_dataset, &names, H5O_INFO_BASIC),
      file + ": cannot list datasets");
  return names;
}

namespace {
Handle scalar_space() {
  return check(H5Screate(H5S_SCALAR), "HDF5 dataspace");
}

Handle string_type() {
  Handle type = check(H5Tcopy(H5T_C_S1), "HDF5 string type");
  check_status(H5Tset_size(type, H5T_VARIABLE), "HDF5 string type");
  check_status(H5Tset_cset(type, H5T_CSET_UTF8), "HDF5 string type");
  return type;
}

Handle fresh_attribute(hid_t obj, const std::string& name, hid_t type) {
  if (H5Aexists(obj, name.c_str()) > 0) {
    check_status(H5Adelete(obj, name.c_str()), "cannot replace attribute '" + name + "'");
  }
  Handle space = scalar_space();
  return check(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
               "cannot create attribute '" + name + "'");
}

Handle open_attribute(hid_t obj, const std::string& name, const std::string& where) {
  if (H5Aexists(obj, name.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    throw IoError(where + ": attribute '" + name + "' is missing");
  }
  return check(H5Aopen(obj, name.c_str(), H5P_DEFAULT),
               where + ": cannot open attribute '" + name + "'");
}
}  // namespace

void write_attribute(hid_t obj, const std::string& name, double value) {
  Handle attr = fresh_attribute(obj, name, H5T_NATIVE_DOUBLE);
  check_status(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "cannot write attribute '" + name + "'");
}

void write_attribute(hid_t obj, const std::string& name, long long value) {
  Handle attr = fresh_attribute(obj, name, H5T_STD_I64LE);
  check_status(H5Awrite(attr, H5T_NATIVE_LLONG, &value), "cannot write attribute '" + name + "'");
}

void write_attribute(hid_t obj, const std::string& name, const std::string& value) {
  Handle type = string_type();
  Handle attr = fresh_attribute(obj, name, type);
  const char* text = value.c_str();
  check_status(H5Awrite(attr, type, &text), "cannot write attribute '" + name + "'");
}

double read_double_attribute(hid_t obj, const std::string& name, const std::string& where) {
  Handle attr = open_attribute(obj, name, where);
  double value = 0;
  check_status(H5Aread(attr, H5T_NATIVE_DOUBLE, &value),
               where + ": cannot read attribute '" + name + "'");
  return value;
}

long long read_integer_attribute(hid_t obj, const std::string& name, const std::string& where) {
  Handle attr = open_attribute(obj, name, where);
  long long value = 0;
  check_status(H5Aread(attr, H5T_NATIVE_LLONG, &value),
               where + ": cannot read attribute '" + name + "'");
  return value;
}

std::string read_string_attribute(hid_t obj, const std::string& name, const std::string& where) {
  Handle attr = open_attribute(obj, name, where);
  Handle stored = check(H5Aget_type(attr), where + ": attribute '" + name + "'");
  if (H5Tget_class(stored) != H5T_STRING) {
    throw IoError(where + ": attribute '" + name + "' is not a string");
  }
  if (H5Tis_variable_str(stored) > 0) {
    Handle type = string_type();
    // HDF5 converts no string between character sets: read in the one it was written in
    check_status(H5Tset_cset(type, H5Tget_cset(stored)), "HDF5 string type");
    char* text = nullptr;
    check_status(H5Aread(attr, type, &text), where + ": cannot read attribute '" + name + "'");
    std::string value = text ? text : "";
    Handle space = scalar_space();
    H5Dvlen_reclaim(type, space, H5P_DEFAULT, &text);
    return value;
  }
  std::size_t size = H5Tget_size(stored);
  std::string value(size, '\0');
  check_status(H5Aread(attr, stored, value.data()),
               where + ": cannot read attribute '" + name + "'");
  value.resize(std::strlen(value.c_str()));
  return value;
}

namespace {
template <class T>
void write_typed(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type, const T* data,
                 std::size_t rows, std::size_t cols) {
  hsize_t dims[2] = {rows, cols};
  Handle space = check(H5Screate_simple(cols == 0 ? 1 : 2, dims, nullptr), "HDF5 dataspace");
  // a name with '/' (e.g. "body/tank") creates the groups on its path
  Handle lcpl = check(H5Pcreate(H5P_LINK_CREATE), "HDF5 link property list");
  check_status(H5Pset_create_intermediate_group(lcpl, 1), "HDF5 intermediate groups");
  Handle ds = check(H5Dcreate2(loc, name.c_str(), file_type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT),
                    "cannot create dataset '" + name + "'");
  if (rows > 0) {
    check_status(H5Dwrite(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
                 "cannot write dataset '" + name + "'");
  }
}

// A dataset and its dataspace, opened together.
struct OpenDataset {
  Handle dataset, space;
};

OpenDataset open_dataset(hid_t loc, const std::string& name, const std::string& where) {
  if (!exists(loc, name)) throw IoError(where + ": dataset '" + name + "' is missing");
  Handle ds = check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT),
                    where + ": cannot open dataset '" + name + "'");
  Handle space = check(H5Dget_space(ds), where + ": dataset '" + name + "'");
  return {std::move(ds), std::move(space)};
}

template <class T>
std::vector<T> read_typed(hid_t loc, const std::string& name, hid_t mem_type,
                          const std::string& where) {
  auto [ds, space] = open_dataset(loc, name, where);
  hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) throw IoError(where + ": dataset '" + name + "' has no extent");
  std::vector<T> out(static_cast<std::size_t>(n));
  if (n > 0) {
    check_status(H5Dread(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
                 where + ": cannot read dataset '" + name + "'");
  }
  return out;
}
}  // namespace

void write_array(hid_t loc, const std::string& name, const double* data, std::size_t rows,
                 std::size_t cols) {
  write_typed(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, rows, cols);
}

void write_array(hid_t loc, const std::string& name, const int* data, std::size_t rows) {
  write_typed(loc, name, H5T_STD_I32LE, H5T_NATIVE_INT, data, rows, 0);
}

void write_array(hid_t loc, const std::string& name, const long long* data, std::size_t rows) {
  write_typed(loc, name, H5T_STD_I64LE, H5T_NATIVE_LLONG, data, rows, 0);
}

std::vector<double> read_doubles(hid_t loc, const std::string& name, const std::string& where) {
  return read_typed<double>(loc, name, H5T_NATIVE_DOUBLE, where);
}

std::vector<long long> read_integers(hid_t loc, const std::string& name, const std::string& where) {
  return read_typed<long long>(loc, name, H5T_NATIVE_LLONG, where);
}

std::vector<hsize_t> shape(hid_t loc, const std::string& name, const std::string& where) {
  auto [ds, space] = open_dataset(loc, name, where);
  int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) throw IoError(where + ": dataset '" + name + "' has no shape");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

Handle create_series(hid_t loc, const std::string& name, hsize_t chunk) {
  hsize_t dims[1] = {0}, maxdims[1] = {H5S_UNLIMITED}, chunks[1] = {chunk};
  Handle space = check(H5Screate_simple(1, dims, maxdims), "HDF5 dataspace");
  Handle dcpl = check(H5Pcreate(H5P_DATASET_CREATE), "HDF5 property list");
  check_status(H5Pset_chunk(dcpl, 1, chunks), "HDF5 chunking");
  return check(H5Dcreate2(loc, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
               "cannot create series '" + name + "'");
}

void append_series(hid_t dataset, const double* data, hsize_t count, const std::string& where) {
  if (count == 0) return;
  Handle space = check(H5Dget_space(dataset), where);
  hsize_t old_size = 0;
  H5Sget_simple_extent_dims(space, &old_size, nullptr);
  hsize_t new_size = old_size + count;
  check_status(H5Dset_extent(dataset, &new_size), where + ": cannot extend");
  Handle file_space = check(H5Dget_space(dataset), where);
  hsize_t start = old_size;
  check_status(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &start, nullptr, &count, nullptr),
               where + ": cannot select rows");
  Handle mem_space = check(H5Screate_simple(1, &count, nullptr), where);
  check_status(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, mem_space, file_space, H5P_DEFAULT, data),
               where + ": cannot write rows");
}

void resize_series(hid_t dataset, hsize_t size, const std::string& where) {
  check_status(H5Dset_extent(dataset, &size), where + ": cannot truncate");
}

}  // namespace wec::sph::io::h5
