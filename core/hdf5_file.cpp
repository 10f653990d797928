// HDF5 writing through a temporary file renamed into place; reading back for checks and resume.
#include "core/hdf5_file.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/interrupt.hpp"

namespace shaker {

namespace fs = std::filesystem;

namespace {

// Silences HDF5's own error printing; we report errors ourselves. No library shutdown at exit:
// a file whose close failed (a full disk) stays in HDF5's tables, and closing it again at exit
// crashes; every file is closed (or its temporary removed) by its owner before then.
struct QuietHdf5 {
  QuietHdf5() {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
};
const QuietHdf5 quiet_hdf5;

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what);
}
hid_t check_id(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: " + what);
  return id;
}

std::pair<std::string, std::string> split(const std::string& name) {
  const auto slash = name.rfind('/');
  if (slash == std::string::npos) return {"/", name};
  return {slash == 0 ? "/" : name.substr(0, slash), name.substr(slash + 1)};
}

// where: the dataset's full name and the file, for messages ("/raw of out.h5").
void write_dataset(hid_t file_group, const std::string& leaf, hid_t memtype, const void* data,
                   const std::vector<std::size_t>& dims, std::size_t size, const std::string& where) {
  std::size_t total = 1;
  std::vector<hsize_t> hd;
  for (auto d : dims) {
    total *= d;
    hd.push_back(d);
  }
  if (total != size) throw std::invalid_argument("HDF5: dataset " + where + ": dims do not match the data size");
  const hid_t space =
      check_id(H5Screate_simple(static_cast<int>(hd.size()), hd.data(), nullptr), "dataspace of dataset " + where);
  const hid_t ds = H5Dcreate2(file_group, leaf.c_str(), memtype, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Sclose(space);
  check_id(ds, "cannot create dataset " + where + " (disk full or file unwritable?)");
  const herr_t st = total ? H5Dwrite(ds, memtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : 0;
  H5Dclose(ds);
  check(st, "cannot write dataset " + where + " (disk full or file unwritable?)");
}

}  // namespace

std::uint64_t digest_item(const std::string& name, const void* data, std::size_t bytes) {
  constexpr std::uint64_t kPrime = 1099511628211ULL;
  std::uint64_t h = 14695981039346656037ULL;
  auto add_bytes = [&](const unsigned char* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * kPrime;
  };
  add_bytes(reinterpret_cast<const unsigned char*>(name.c_str()), name.size() + 1);
  // The data a 64-bit word at a time (a byte at a time made checkpoints measurably slower); any
  // change of one word still changes the digest, as each step is a bijection of h.
  const auto* p = static_cast<const unsigned char*>(data);
  const std::size_t words = bytes / 8;
  for (std::size_t i = 0; i < words; ++i) {
    std::uint64_t w;
    std::memcpy(&w, p + 8 * i, 8);
    h = (h ^ w) * kPrime;
  }
  add_bytes(p + 8 * words, bytes - 8 * words);
  return h;
}

H5Writer::H5Writer(std::string path, bool overwrite) : path_(std::move(path)) {
  const fs::path p(path_);
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw InputError(path_, "", "not a regular file (a directory or a device): never replaced, even with --force");
  if (fs::exists(st) && !overwrite) {
    throw InputError(path_, "", "output file exists (use --force to overwrite it)");
  }
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir)) throw InputError(path_, "", "the output folder does not exist");
  tmp_ = path_ + ".tmp-" + std::to_string(::getpid());
  register_file(tmp_);
  file_ = H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) {
    std::remove(tmp_.c_str());  // a failed create may leave an empty file behind
    unregister_file(tmp_);
    throw InputError(path_, "", "cannot create the file (folder not writable, or disk full)");
  }
}

H5Writer::~H5Writer() {
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
  if (!committed_) std::remove(tmp_.c_str());
  unregister_file(tmp_);
}

void H5Writer::fail(const std::exception& e) const {
  throw std::runtime_error(path_ + ": " + e.what() + " (is the disk full?)");
}

std::int64_t H5Writer::group(const std::string& name) {
  if (name.empty() || name == "/") return H5Gopen2(static_cast<hid_t>(file_), "/", H5P_DEFAULT);
  std::string partial;
  hid_t g = -1;
  std::size_t pos = 0;
  while (pos != std::string::npos) {
    const auto next = name.find('/', pos + 1);
    partial = name.substr(0, next);
    if (!partial.empty() && partial != "/") {
      if (g >= 0) H5Gclose(g);
      if (H5Lexists(static_cast<hid_t>(file_), partial.c_str(), H5P_DEFAULT) > 0) {
        g = H5Gopen2(static_cast<hid_t>(file_), partial.c_str(), H5P_DEFAULT);
      } else {
        g = H5Gcreate2(static_cast<hid_t>(file_), partial.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      }
      check_id(g, "cannot create group " + partial + " of " + path_);
    }
    pos = next;
  }
  return g;
}

void H5Writer::write(const std::string& name, const std::vector<double>& data,
                     const std::vector<std::size_t>& dims) {
  try {
    const auto [parent, leaf] = split(name);
    const hid_t g = static_cast<hid_t>(group(parent));
    try {
      write_dataset(g, leaf, H5T_NATIVE_DOUBLE, data.data(), dims, data.size(), name);
    } catch (...) {
      H5Gclose(g);
      throw;
    }
    H5Gclose(g);
  } catch (const std::runtime_error& e) {
    fail(e);
  }
  digest_ += digest_item(name, data.data(), data.size() * sizeof(double));
}

void H5Writer::write(const std::string& name, const std::vector<std::uint64_t>& data,
                     const std::vector<std::size_t>& dims) {
  try {
    const auto [parent, leaf] = split(name);
    const hid_t g = static_cast<hid_t>(group(parent));
    try {
      write_dataset(g, leaf, H5T_NATIVE_UINT64, data.data(), dims, data.size(), name);
    } catch (...) {
      H5Gclose(g);
      throw;
    }
    H5Gclose(g);
  } catch (const std::runtime_error& e) {
    fail(e);
  }
  digest_ += digest_item(name, data.data(), data.size() * sizeof(std::uint64_t));
}

void H5Writer::attribute(const std::string& grp, const std::string& name, const std::string& value) {
  digest_ += digest_item(grp + ":" + name, value.data(), value.size());
  try {
    string_attribute(grp, name, value);
  } catch (const std::runtime_error& e) {
    fail(e);
  }
}

void H5Writer::string_attribute(const std::string& grp, const std::string& name, const std::string& value) {
  const hid_t g = static_cast<hid_t>(group(grp));
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(g, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t st = a >= 0 ? H5Awrite(a, type, value.c_str()) : -1;
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  H5Gclose(g);
  check(st, "cannot write attribute " + grp + ":" + name + " of " + path_);
}

template <class T>
static void write_scalar_attr(hid_t g, const std::string& name, hid_t type, T value, const std::string& where) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(g, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t st = a >= 0 ? H5Awrite(a, type, &value) : -1;
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  check(st, "cannot write attribute " + where);
}

void H5Writer::attribute(const std::string& grp, const std::string& name, double value) {
  digest_ += digest_item(grp + ":" + name, &value, sizeof value);
  try {
    const hid_t g = static_cast<hid_t>(group(grp));
    write_scalar_attr(g, name, H5T_NATIVE_DOUBLE, value, grp + ":" + name);
    H5Gclose(g);
  } catch (const std::runtime_error& e) {
    fail(e);
  }
}

void H5Writer::attribute(const std::string& grp, const std::string& name, std::int64_t value) {
  digest_ += digest_item(grp + ":" + name, &value, sizeof value);
  try {
    const hid_t g = static_cast<hid_t>(group(grp));
    write_scalar_attr(g, name, H5T_NATIVE_INT64, value, grp + ":" + name);
    H5Gclose(g);
  } catch (const std::runtime_error& e) {
    fail(e);
  }
}

void H5Writer::commit() {
  try {
    check(H5Fflush(static_cast<hid_t>(file_), H5F_SCOPE_GLOBAL), "flush (disk full?)");
    const herr_t closed = H5Fclose(static_cast<hid_t>(file_));
    file_ = -1;
    check(closed, "close (disk full?)");
  } catch (const std::runtime_error& e) {
    fail(e);
  }
  std::error_code ec;
  fs::rename(tmp_, path_, ec);  // atomic on one file system
  if (ec) throw std::runtime_error("cannot move " + tmp_ + " to " + path_ + ": " + ec.message());
  committed_ = true;
}

H5Reader::H5Reader(const std::string& path) : path_(path) {
  if (!fs::exists(path)) throw InputError(path, "", "file not found");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path, "", "not an HDF5 file");
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) throw InputError(path, "", "cannot open the HDF5 file");
}

H5Reader::~H5Reader() {
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
}

bool H5Reader::has(const std::string& name) const {
  // Check each level: H5Lexists fails on a missing intermediate group.
  std::size_t pos = 0;
  while (true) {
    const auto next = name.find('/', pos + 1);
    const std::string partial = name.substr(0, next);
    if (!partial.empty() && partial != "/" &&
        H5Lexists(static_cast<hid_t>(file_), partial.c_str(), H5P_DEFAULT) <= 0)
      return false;
    if (next == std::string::npos) return true;
    pos = next;
  }
}

template <class T>
static std::vector<T> read_any(hid_t file, const std::string& path, const std::string& name, hid_t memtype,
                               std::vector<std::size_t>* dims) {
  const hid_t ds = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (ds < 0) throw InputError(path, name, "dataset missing");
  const hid_t space = H5Dget_space(ds);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> hd(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space, hd.data(), nullptr);
  std::size_t total = 1;
  if (dims) dims->clear();
  for (auto d : hd) {
    total *= d;
    if (dims) dims->push_back(d);
  }
  std::vector<T> out(total);
  const herr_t st = total ? H5Dread(ds, memtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) : 0;
  H5Sclose(space);
  H5Dclose(ds);
  if (st < 0) throw InputError(path, name, "cannot read dataset");
  return out;
}

std::vector<double> H5Reader::read_doubles(const std::string& name, std::vector<std::size_t>* dims) const {
  auto v = read_any<double>(static_cast<hid_t>(file_), path_, name, H5T_NATIVE_DOUBLE, dims);
  digest_ += digest_item(name, v.data(), v.size() * sizeof(double));
  return v;
}

std::vector<std::uint64_t> H5Reader::read_u64(const std::string& name, std::vector<std::size_t>* dims) const {
  auto v = read_any<std::uint64_t>(static_cast<hid_t>(file_), path_, name, H5T_NATIVE_UINT64, dims);
  digest_ += digest_item(name, v.data(), v.size() * sizeof(std::uint64_t));
  return v;
}

std::string H5Reader::attribute_string(const std::string& object, const std::string& name) const {
  const hid_t a = H5Aopen_by_name(static_cast<hid_t>(file_), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) throw InputError(path_, object + ":" + name, "attribute missing");
  const hid_t type = H5Aget_type(a);
  // One byte more than stored: a fixed-length string written null-padded (h5py) fills its size.
  const std::size_t size = H5Tget_size(type) + 1;
  std::string s(size, '\0');
  const hid_t mem = H5Tcopy(H5T_C_S1);
  H5Tset_size(mem, size);
  const herr_t st = H5Aread(a, mem, s.data());
  H5Tclose(mem);
  H5Tclose(type);
  H5Aclose(a);
  if (st < 0) throw InputError(path_, object + ":" + name, "cannot read attribute");
  s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
  digest_ += digest_item(object + ":" + name, s.data(), s.size());
  return s;
}

template <class T>
static T read_scalar_attr(hid_t file, const std::string& path, const std::string& object,
                          const std::string& name, hid_t type) {
  const hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) throw InputError(path, object + ":" + name, "attribute missing");
  T v{};
  const herr_t st = H5Aread(a, type, &v);
  H5Aclose(a);
  if (st < 0) throw InputError(path, object + ":" + name, "cannot read attribute");
  return v;
}

double H5Reader::attribute_double(const std::string& object, const std::string& name) const {
  const double v = read_scalar_attr<double>(static_cast<hid_t>(file_), path_, object, name, H5T_NATIVE_DOUBLE);
  digest_ += digest_item(object + ":" + name, &v, sizeof v);
  return v;
}

std::int64_t H5Reader::attribute_int(const std::string& object, const std::string& name) const {
  const auto v = read_scalar_attr<std::int64_t>(static_cast<hid_t>(file_), path_, object, name, H5T_NATIVE_INT64);
  digest_ += digest_item(object + ":" + name, &v, sizeof v);
  return v;
}

}  // namespace shaker
