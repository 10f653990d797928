// HDF5 output and input: datasets of doubles and integers and string/number attributes, written
// to a temporary file that is renamed into place on commit, so that an interrupted or failed run
// never leaves a broken file where a good one was. Each writer and reader also keeps a digest of
// what passed through it (checkpoints store the writer's and compare it with the reader's).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace shaker {

class H5Writer {
 public:
  // Prepares `path` for writing. Throws InputError (exit 2) if it exists and !overwrite, if it is
  // not a regular file (never replaced, even with overwrite), or if its folder is missing or takes
  // no file; the data goes to "<path>.tmp-<pid>" until commit(). Errors name `path`.
  H5Writer(std::string path, bool overwrite);
  ~H5Writer();  // without commit(): the temporary is removed and `path` is left as it was
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  // Datasets, with intermediate groups created as needed ("/profiles/nu"). dims multiply to size.
  void write(const std::string& name, const std::vector<double>& data, const std::vector<std::size_t>& dims);
  void write(const std::string& name, const std::vector<std::uint64_t>& data,
             const std::vector<std::size_t>& dims);
  void write(const std::string& name, const std::vector<double>& data) { write(name, data, {data.size()}); }
  void write(const std::string& name, const std::vector<std::uint64_t>& data) {
    write(name, data, {data.size()});
  }
  // Attributes on a group (created if needed): "/" or "/run".
  void attribute(const std::string& group, const std::string& name, const std::string& value);
  void attribute(const std::string& group, const std::string& name, double value);
  void attribute(const std::string& group, const std::string& name, std::int64_t value);

  void commit();  // closes and atomically renames into place
  const std::string& path() const { return path_; }
  const std::string& temporary_path() const { return tmp_; }
  // Order-independent digest of every dataset and attribute written so far: the sum over items
  // of FNV-1a 64 over the item's name and its bytes.
  std::uint64_t digest() const { return digest_; }

 private:
  [[noreturn]] void fail(const std::exception& e) const;  // rethrows e's message with the path
  void string_attribute(const std::string& group, const std::string& name, const std::string& value);
  std::int64_t group(const std::string& name);  // hid_t, created with parents
  std::string path_, tmp_;
  std::int64_t file_ = -1;
  bool committed_ = false;
  std::uint64_t digest_ = 0;
};

// One item's share of a digest: FNV-1a 64 over the name and a NUL byte by byte, then over the data
// in native 64-bit words, and its last bytes one by one.
std::uint64_t digest_item(const std::string& name, const void* data, std::size_t bytes);

class H5Reader {
 public:
  explicit H5Reader(const std::string& path);  // throws InputError when missing or not HDF5
  ~H5Reader();
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;

  bool has(const std::string& name) const;
  std::vector<double> read_doubles(const std::string& name, std::vector<std::size_t>* dims = nullptr) const;
  std::vector<std::uint64_t> read_u64(const std::string& name, std::vector<std::size_t>* dims = nullptr) const;
  std::string attribute_string(const std::string& object, const std::string& name) const;
  double attribute_double(const std::string& object, const std::string& name) const;
  std::int64_t attribute_int(const std::string& object, const std::string& name) const;
  const std::string& path() const { return path_; }
  // The digest (as H5Writer::digest) of every item read so far, each counted once per read.
  std::uint64_t digest() const { return digest_; }

 private:
  std::string path_;
  std::int64_t file_ = -1;
  mutable std::uint64_t digest_ = 0;
};

}  // namespace shaker
