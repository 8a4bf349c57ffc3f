#include "framework/io/h5md.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <hdf5.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "framework/api/error.hpp"

namespace coagulum {
namespace {

// An HDF5 call failed; `what` says what was being done, `reason` why (the
// system's words when a system call failed).
struct H5Failure : std::runtime_error {
  explicit H5Failure(const std::string& m) : std::runtime_error(m) {}
};

herr_t collect_error(unsigned, const H5E_error2_t* e, void* data) {
  static_cast<std::vector<std::string>*>(data)->push_back(e->desc ? e->desc : "");
  return 0;
}

// Reads the error stack of the call that just failed (before any other call
// clears it).
std::string hdf5_reason() {
  std::vector<std::string> d;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect_error, &d);
  for (const auto& s : d) {
    const std::string key = "error message = '";
    const auto p = s.find(key);
    if (p == std::string::npos) continue;
    const auto q = s.find('\'', p + key.size());
    return s.substr(p + key.size(),
                    q == std::string::npos ? std::string::npos : q - p - key.size());
  }
  if (d.empty()) return "unknown HDF5 error";
  return d.front();
}

// HDF5 1.10 frees a file whose closing failed (a full disk while it flushes)
// but keeps its identifier, and its exit handler then closes it again and
// crashes. Every file here is closed explicitly, so the handler is not
// installed; this must precede the first call that starts the library.
void quiet_hdf5() {
  static const bool once = [] {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    // A file that names a filter HDF5 lacks would have it load a library from
    // HDF5_PLUGIN_PATH: data never runs code here (README, Security).
    H5PLset_loading_state(0);
    return true;
  }();
  (void)once;
}

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw H5Failure(fmt::format("{}: {}", what, hdf5_reason()));
  return id;
}
void check_ok(herr_t r, const std::string& what) {
  if (r < 0) throw H5Failure(fmt::format("{}: {}", what, hdf5_reason()));
}

// Owns one HDF5 identifier.
class Id {
 public:
  Id() = default;
  explicit Id(hid_t id) : id_(id) {}
  Id(Id&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)) {}
  Id& operator=(Id&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
    }
    return *this;
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() { reset(); }
  void reset() {
    if (id_ >= 0) H5Idec_ref(id_);
    id_ = H5I_INVALID_HID;
  }
  hid_t release() { return std::exchange(id_, H5I_INVALID_HID); }
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = H5I_INVALID_HID;
};

Id make(hid_t id, const std::string& what) { return Id(check(id, what)); }

Id vlen_string_type() {
  Id t = make(H5Tcopy(H5T_C_S1), "string type");
  check_ok(H5Tset_size(t, H5T_VARIABLE), "string type");
  check_ok(H5Tset_cset(t, H5T_CSET_UTF8), "string type");
  return t;
}

Id create_group(hid_t loc, const char* name) {
  return make(H5Gcreate2(loc, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
              fmt::format("creating group {}", name));
}
Id open_group(hid_t loc, const char* name) {
  return make(H5Gopen2(loc, name, H5P_DEFAULT), fmt::format("opening group {}", name));
}
Id open_dataset(hid_t loc, const std::string& name) {
  return make(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), fmt::format("opening {}", name));
}
bool exists(hid_t loc, const char* name) { return H5Lexists(loc, name, H5P_DEFAULT) > 0; }
bool is_group(hid_t loc, const char* name) {
  Id o(H5Oopen(loc, name, H5P_DEFAULT));
  return o.valid() && H5Iget_type(o) == H5I_GROUP;
}

void write_attr(hid_t obj, const char* name, hid_t file_type, hid_t mem_type,
                const std::vector<hsize_t>& dims, const void* data) {
  Id space = dims.empty()
                 ? make(H5Screate(H5S_SCALAR), "attribute space")
                 : make(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                        "attribute space");
  const std::string what = fmt::format("writing attribute {}", name);
  Id a = H5Aexists(obj, name) > 0
             ? make(H5Aopen(obj, name, H5P_DEFAULT), what)
             : make(H5Acreate2(obj, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT), what);
  check_ok(H5Awrite(a, mem_type, data), what);
}
void write_attr_str(hid_t obj, const char* name, const std::string& v) {
  Id t = vlen_string_type();
  const char* p = v.c_str();
  write_attr(obj, name, t, t, {}, &p);
}
void write_attr_strs(hid_t obj, const char* name, const std::vector<std::string>& v) {
  Id t = vlen_string_type();
  std::vector<const char*> p;
  for (const auto& s : v) p.push_back(s.c_str());
  write_attr(obj, name, t, t, {v.size()}, p.data());
}
// A fixed-length ASCII string, as H5MD's units module asks for.
void write_attr_fixed_str(hid_t obj, const char* name, const std::string& v) {
  Id t = make(H5Tcopy(H5T_C_S1), "string type");
  check_ok(H5Tset_size(t, std::max<std::size_t>(1, v.size())), "string type");
  check_ok(H5Tset_strpad(t, H5T_STR_NULLPAD), "string type");
  write_attr(obj, name, t, t, {}, v.c_str());
}
void write_attr_i64(hid_t obj, const char* name, std::int64_t v) {
  write_attr(obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, {}, &v);
}
void write_attr_u64(hid_t obj, const char* name, std::uint64_t v) {
  write_attr(obj, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, {}, &v);
}
void write_attr_f64(hid_t obj, const char* name, double v) {
  write_attr(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {}, &v);
}

// An integer array attribute of `n` values.
std::vector<int> read_attr_ints(hid_t obj, const char* name, std::size_t n) {
  const std::string what = fmt::format("reading attribute {}", name);
  Id a = make(H5Aopen(obj, name, H5P_DEFAULT), what);
  Id s = make(H5Aget_space(a), what);
  if (H5Sget_simple_extent_npoints(s) != static_cast<hssize_t>(n))
    throw H5Failure(fmt::format("attribute {}: expected {} values", name, n));
  std::vector<int> v(n);
  check_ok(H5Aread(a, H5T_NATIVE_INT, v.data()), what);
  return v;
}

template <class T>
T read_attr_scalar(hid_t obj, const char* name, hid_t mem_type) {
  const std::string what = fmt::format("reading attribute {}", name);
  Id a = make(H5Aopen(obj, name, H5P_DEFAULT), what);
  T v{};
  check_ok(H5Aread(a, mem_type, &v), what);
  return v;
}

// The most a fixed-length string dataset of ours may take in memory: a
// damaged file can give it any size.
constexpr std::size_t kMaxStringBytes = std::size_t{64} << 20;

// Strings, variable or fixed length, scalar or one-dimensional.
std::vector<std::string> read_strings(hid_t obj, hid_t type, hid_t space, bool attribute,
                                      const std::string& what) {
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) throw H5Failure(what + ": bad dataspace");
  std::vector<std::string> out;
  if (H5Tis_variable_str(type) > 0) {
    Id mt = vlen_string_type();
    std::vector<char*> p(static_cast<std::size_t>(n), nullptr);
    check_ok(attribute ? H5Aread(obj, mt, p.data())
                       : H5Dread(obj, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()),
             what);
    for (char* s : p) {
      out.emplace_back(s ? s : "");
      H5free_memory(s);
    }
  } else {
    const std::size_t len = H5Tget_size(type);
    if (len == 0 || len > kMaxStringBytes / static_cast<std::size_t>(std::max<hssize_t>(n, 1)))
      throw H5Failure(fmt::format("{}: strings of {} bytes each, {} of them: not a file of ours",
                                  what, len, n));
    Id mt = make(H5Tcopy(H5T_C_S1), what);
    check_ok(H5Tset_size(mt, len), what);
    std::vector<char> buf(len * static_cast<std::size_t>(n));
    check_ok(attribute ? H5Aread(obj, mt, buf.data())
                       : H5Dread(obj, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()),
             what);
    for (hssize_t k = 0; k < n; ++k) {
      const char* b = buf.data() + static_cast<std::size_t>(k) * len;
      out.emplace_back(b, strnlen(b, len));
    }
  }
  return out;
}
std::vector<std::string> read_attr_strs(hid_t obj, const char* name) {
  const std::string what = fmt::format("reading attribute {}", name);
  Id a = make(H5Aopen(obj, name, H5P_DEFAULT), what);
  Id t = make(H5Aget_type(a), what);
  Id s = make(H5Aget_space(a), what);
  return read_strings(a, t, s, true, what);
}
std::string read_string_dataset(hid_t loc, const char* name) {
  const std::string what = fmt::format("reading {}", name);
  Id d = open_dataset(loc, name);
  Id t = make(H5Dget_type(d), what);
  Id s = make(H5Dget_space(d), what);
  auto v = read_strings(d, t, s, false, what);
  return v.empty() ? std::string() : v.front();
}
void write_string_dataset(hid_t loc, const char* name, const std::string& v) {
  const std::string what = fmt::format("writing {}", name);
  Id t = vlen_string_type();
  Id s = make(H5Screate(H5S_SCALAR), what);
  Id d = make(H5Dcreate2(loc, name, t, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), what);
  const char* p = v.c_str();
  check_ok(H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), what);
}

// The latest file format: SWMR needs it, and it checksums all metadata.
// `clear_status`: opens a file whose writer was killed, which still reads as
// open for writing (what h5clear -s does; the caller holds the writer's lock).
Id latest_format(bool clear_status = false) {
  const char* what = "setting up the file access";
  Id p = make(H5Pcreate(H5P_FILE_ACCESS), what);
  check_ok(H5Pset_libver_bounds(p, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST), what);
  if (clear_status) {
    hbool_t clear = true;
    check_ok(H5Pset(p, "clear_status_flags", &clear), what);
  }
  return p;
}

std::vector<hsize_t> extent(hid_t d) {
  Id s = make(H5Dget_space(d), "reading a dataspace");
  const int rank = H5Sget_simple_extent_ndims(s);
  if (rank < 0) throw H5Failure("reading a dataspace: bad rank");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) H5Sget_simple_extent_dims(s, dims.data(), nullptr);
  return dims;
}

// A fixed-size array dataset; `checksum`: one chunk with a Fletcher32
// checksum, which reading verifies.
void write_array(hid_t loc, const char* name, hid_t file_type, hid_t mem_type,
                 const std::vector<hsize_t>& dims, const void* data, bool checksum = false) {
  const std::string what = fmt::format("writing {}", name);
  Id s = make(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), what);
  hsize_t n = 1;
  for (hsize_t x : dims) n *= x;
  Id plist = make(H5Pcreate(H5P_DATASET_CREATE), what);
  if (checksum && n > 0) {
    check_ok(H5Pset_chunk(plist, static_cast<int>(dims.size()), dims.data()), what);
    check_ok(H5Pset_fletcher32(plist), what);
  }
  Id d = make(H5Dcreate2(loc, name, file_type, s, H5P_DEFAULT, plist, H5P_DEFAULT), what);
  if (n > 0) check_ok(H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), what);
}
template <class T>
std::vector<T> read_array(hid_t loc, const char* name, hid_t mem_type,
                          std::vector<hsize_t>* dims_out = nullptr) {
  const std::string what = fmt::format("reading {}", name);
  Id d = open_dataset(loc, name);
  const auto dims = extent(d);
  // No more values than the file stores (the data is unfiltered but for a
  // checksum): a damaged extent must not make the reader allocate for them.
  Id type = make(H5Dget_type(d), what);
  double bytes = static_cast<double>(H5Tget_size(type));
  for (hsize_t x : dims) bytes *= static_cast<double>(x);
  if (bytes > static_cast<double>(H5Dget_storage_size(d)))
    throw H5Failure(fmt::format("{}: its extent claims more data than the file stores", name));
  hsize_t n = 1;
  for (hsize_t x : dims) n *= x;
  std::vector<T> v(static_cast<std::size_t>(n));
  if (n > 0) check_ok(H5Dread(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), what);
  if (dims_out) *dims_out = dims;
  return v;
}

// A time-dependent H5MD element: step, time and value, all extensible along
// the first dimension.
struct Series {
  std::string name;
  Id step, time, value;
  std::vector<hsize_t> inner;  // the value's dimensions after the first
  hid_t mem_type = H5I_INVALID_HID;

  static Series create(hid_t parent, const char* name, hid_t file_type, hid_t mem_type,
                       std::vector<hsize_t> inner) {
    Series s;
    s.name = name;
    s.inner = inner;
    s.mem_type = mem_type;
    Id g = create_group(parent, name);
    s.step = make_extensible(g, "step", H5T_STD_I64LE, {});
    s.time = make_extensible(g, "time", H5T_IEEE_F64LE, {});
    s.value = make_extensible(g, "value", file_type, inner);
    return s;
  }
  static Series open(hid_t parent, const char* name, hid_t mem_type) {
    Series s;
    s.name = name;
    s.mem_type = mem_type;
    Id g = open_group(parent, name);
    s.step = open_dataset(g, "step");
    s.time = open_dataset(g, "time");
    s.value = open_dataset(g, "value");
    // One dimension each: length() reads their first.
    if (extent(s.step).size() != 1)
      throw H5Failure(fmt::format("{}/step: expected a series", name));
    if (extent(s.time).size() != 1)
      throw H5Failure(fmt::format("{}/time: expected a series", name));
    const auto dims = extent(s.value);
    if (dims.empty()) throw H5Failure(fmt::format("{}/value: expected a series", name));
    s.inner.assign(dims.begin() + 1, dims.end());
    return s;
  }

  // Chunks of one sample for particle data (written once, never rewritten),
  // with a Fletcher32 checksum; 1024 samples for scalars (rewritten in place
  // while they fill, so without: a reader of the live file could read one
  // half-rewritten, with the samples it reads intact but not the checksum).
  static Id make_extensible(hid_t g, const char* name, hid_t file_type,
                            const std::vector<hsize_t>& inner) {
    std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{inner.empty() ? 1024u : 1u};
    for (hsize_t d : inner) {
      dims.push_back(d);
      maxdims.push_back(d);
      chunk.push_back(std::max<hsize_t>(1, d));
    }
    const std::string what = fmt::format("creating {}", name);
    Id space =
        make(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()), what);
    Id plist = make(H5Pcreate(H5P_DATASET_CREATE), what);
    check_ok(H5Pset_chunk(plist, static_cast<int>(chunk.size()), chunk.data()), what);
    if (!inner.empty()) check_ok(H5Pset_fletcher32(plist), what);
    return make(H5Dcreate2(g, name, file_type, space, H5P_DEFAULT, plist, H5P_DEFAULT), what);
  }

  // No longer than the rows the file stores: a damaged extent must not make a
  // reader allocate for samples that are not there (the data is unfiltered
  // but for a checksum, so the rows stored fit in the bytes allocated).
  hsize_t length() const {
    return std::min({stored(step, {}), stored(time, {}), stored(value, inner)});
  }
  static hsize_t stored(hid_t d, const std::vector<hsize_t>& inner) {
    Id type = make(H5Dget_type(d), "reading a dataset's type");
    hsize_t row = H5Tget_size(type);
    for (hsize_t x : inner) row *= std::max<hsize_t>(1, x);
    return std::min(extent(d)[0], H5Dget_storage_size(d) / std::max<hsize_t>(1, row));
  }

  static void put(hid_t d, hid_t mem_type, hsize_t k, const std::vector<hsize_t>& inner,
                  const void* data, const std::string& what) {
    std::vector<hsize_t> dims{k + 1}, start{k}, count{1};
    for (hsize_t x : inner) {
      dims.push_back(x);
      start.push_back(0);
      count.push_back(x);
    }
    check_ok(H5Dset_extent(d, dims.data()), what);
    Id fs = make(H5Dget_space(d), what);
    check_ok(H5Sselect_hyperslab(fs, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
             what);
    Id ms = make(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), what);
    check_ok(H5Dwrite(d, mem_type, ms, fs, H5P_DEFAULT, data), what);
  }
  void append(hsize_t k, std::int64_t st, double t, const void* data) {
    const std::string what = fmt::format("writing sample {} of {}", k, name);
    put(value, mem_type, k, inner, data, what);
    put(step, H5T_NATIVE_INT64, k, {}, &st, what);
    put(time, H5T_NATIVE_DOUBLE, k, {}, &t, what);
  }
  void truncate(hsize_t k) {
    const std::string what = fmt::format("truncating {}", name);
    for (hid_t d : {hid_t(step), hid_t(time), hid_t(value)}) {
      auto dims = extent(d);
      if (dims[0] < k)
        throw H5Failure(
            fmt::format("{}: holds {} samples, fewer than the {} to keep", name, dims[0], k));
      dims[0] = k;
      check_ok(H5Dset_extent(d, dims.data()), what);
    }
  }
  template <class T>
  std::vector<T> read_1d(hid_t d, hid_t mt, hsize_t n) const {
    std::vector<T> v(static_cast<std::size_t>(n));
    if (n == 0) return v;
    const std::string what = fmt::format("reading {}", name);
    Id fs = make(H5Dget_space(d), what);
    const hsize_t start = 0, count = n;
    check_ok(H5Sselect_hyperslab(fs, H5S_SELECT_SET, &start, nullptr, &count, nullptr), what);
    Id ms = make(H5Screate_simple(1, &count, nullptr), what);
    check_ok(H5Dread(d, mt, ms, fs, H5P_DEFAULT, v.data()), what);
    return v;
  }
  template <class T>
  std::vector<T> read_sample(hsize_t k, hid_t mt) const {
    std::vector<hsize_t> start{k}, count{1};
    hsize_t n = 1;
    for (hsize_t x : inner) {
      start.push_back(0);
      count.push_back(x);
      n *= x;
    }
    std::vector<T> v(static_cast<std::size_t>(n));
    const std::string what = fmt::format("reading sample {} of {}", k, name);
    Id fs = make(H5Dget_space(value), what);
    check_ok(H5Sselect_hyperslab(fs, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
             what);
    Id ms = make(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), what);
    check_ok(H5Dread(value, mt, ms, fs, H5P_DEFAULT, v.data()), what);
    return v;
  }
};

const char* const kObservables[] = {"n_p", "n_p2", "n_aggregates", "largest_aggregate"};

// Lees-Edwards images: the box's attributes naming the axes and the gradient's
// period, and the series of the image offsets (one per particle frame).
constexpr const char* kShearAxes = "lees_edwards_axes";
constexpr const char* kShearPeriod = "lees_edwards_period";
constexpr const char* kShearOffset = "lees_edwards_offset";
// Distinct gradient and flow axes among 0, 1, 2 and a positive period.
bool valid_shear(int gradient, int flow, double period) {
  return gradient >= 0 && gradient <= 2 && flow >= 0 && flow <= 2 && flow != gradient && period > 0;
}

// The trajectory's format (/parameters@format_version): 2 stores 3-component
// vectors, a 3-dimensional box with time-dependent edges and the angular
// velocities; files without the attribute are of format 1 (2 components, a
// 2-dimensional box with a fixed edges dataset, no angular velocities).
constexpr std::int64_t kTrajectoryFormat = 2;

}  // namespace

// ---------------------------------------------------------------- writer

// Disk space: HDF5 allocates the space of a sample while writing it and
// records the new end of the file in the superblock when it flushes. Should a
// write then fail for want of space, the superblock could claim more file than
// there is, and the file would no longer open. So after every commit the
// writer reserves (posix_fallocate) room for the next few samples beyond the
// allocated end: a full disk then fails that reservation, between samples,
// while every write of HDF5 lands on space already held.
struct TrajectoryWriter::Impl {
  Id file, parameters, committed;
  Series position, velocity, spin, aggregate, edges;
  Series obs[4];
  Series shear_offset;  // with Lees-Edwards images (sheared)
  std::size_t n = 0;
  int dim = 2;  // the model's (/parameters@model_dimension)
  bool sheared = false;
  // A file reopened without Lees-Edwards offsets (also one of a sheared run
  // written before they were stored) is continued without: offsets given
  // with its frames are not written.
  bool drop_offsets = false;
  bool periodic = false, periodic_z = false;
  double Lx = 0, Lz = 0;
  // The file's format: 3 components per vector with angular velocities and
  // time-dependent box edges (format 2), or 2 without either (format 1).
  int components = 3;
  bool has_spin = false, has_edges = false;
  double box[9] = {};  // the edges matrix, written with every frame
  std::vector<double> buf;
  int fd = -1;                            // the same file: the lock and the reservation
  hsize_t reserve = 0, base_reserve = 0;  // bytes held beyond the allocated end
  haddr_t last_eoa = 0;                   // allocated end at the last commit

  ~Impl() {
    if (fd >= 0) ::close(fd);
  }
  // HDF5 gives up its own lock on the file once SWMR writing starts, so the
  // writer holds one of its own (an open file description lock, which
  // HDF5's flock does not meet) while it has the file: a second writer
  // would destroy the file.
  void lock(const std::string& path, bool create) {
    fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | (create ? O_CREAT : 0), 0666);
    if (fd < 0)
      throw H5Failure(fmt::format("{}: {}",
                                  create ? "cannot create the trajectory file"
                                         : "cannot open the trajectory to continue it",
                                  std::strerror(errno)));
    struct flock l {};
    l.l_type = F_WRLCK;
    l.l_whence = SEEK_SET;
    if (::fcntl(fd, F_OFD_SETLK, &l) != 0) {
      const int e = errno;
      ::close(fd);
      fd = -1;
      throw H5Failure(e == EAGAIN || e == EACCES
                          ? "another writer has it open (a run still going on in this directory?)"
                          : fmt::format("locking for writing: {}", std::strerror(e)));
    }
    base_reserve = 4 * (n * (3 * 24 + 4) + 5 * 24 + 72) + 256 * 1024;
  }
  // After this only appends and writes of existing datasets: readers may
  // open the file (H5F_ACC_SWMR_READ) while it is written. Files of an
  // older format (before SWMR) are continued without.
  void start_swmr() {
    H5F_info2_t info{};
    check_ok(H5Fget_info2(file, &info), "reading the file's format");
    if (info.super.version >= 3) check_ok(H5Fstart_swmr_write(file), "starting SWMR writing");
  }
  void write_counts(std::size_t samples, std::size_t frames) {
    const std::int64_t v[2] = {static_cast<std::int64_t>(samples),
                               static_cast<std::int64_t>(frames)};
    check_ok(H5Dwrite(committed, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v),
             "writing the committed counts");
  }
  // Closes every identifier; the file last.
  void close_objects() {
    position = Series();
    velocity = Series();
    spin = Series();
    aggregate = Series();
    edges = Series();
    shear_offset = Series();
    for (auto& s : obs) s = Series();
    committed.reset();
    parameters.reset();
  }
  haddr_t eoa() const {
    haddr_t a = 0;
    check_ok(H5Fget_eoa(file, &a), "reading the allocated size");
    return a;
  }
  void reserve_space() {
    const haddr_t a = eoa();
    // Room for a few samples of particle data, a new chunk of every scalar
    // series (8 KiB each, once in 1024 samples) and index nodes, and twice
    // what the last sample took.
    const hsize_t growth = last_eoa > 0 && a > last_eoa ? a - last_eoa : 0;
    reserve = base_reserve + 2 * growth;
    last_eoa = a;
    if (fd < 0) return;
    const int r = ::posix_fallocate(fd, static_cast<off_t>(a), static_cast<off_t>(reserve));
    if (r != 0 && r != EOPNOTSUPP)
      throw H5Failure(fmt::format("no room for the next sample: {}", std::strerror(r)));
  }
  // Gives the reservation back.
  void release_space() {
    if (fd < 0) return;
    haddr_t a = 0;
    if (H5Fflush(file, H5F_SCOPE_LOCAL) >= 0 && H5Fget_eoa(file, &a) >= 0 && a > 0) {
      struct stat st {};
      if (::fstat(fd, &st) == 0 && static_cast<haddr_t>(st.st_size) > a)
        (void)::ftruncate(fd, static_cast<off_t>(a));
    }
    ::close(fd);
    fd = -1;
  }
};

template <class F>
void TrajectoryWriter::guarded(const char* what, F&& f) {
  if (failed_)
    throw Error(
        fmt::format("{}: {}: an earlier write failed; the file is closed to writes", path_, what));
  try {
    f();
  } catch (const H5Failure& e) {
    failed_ = true;
    close();  // quietly, as failed_ is set: the file is let go at once
    throw Error(fmt::format("{}: {}", path_, e.what()));
  }
}

TrajectoryWriter::TrajectoryWriter(std::string path, std::unique_ptr<Impl> impl)
    : path_(std::move(path)), impl_(std::move(impl)) {}

TrajectoryWriter::TrajectoryWriter(const std::string& path, const TrajectoryHeader& h)
    : path_(path), impl_(std::make_unique<Impl>()) {
  quiet_hdf5();
  if (h.particles == 0) throw Error(fmt::format("{}: a trajectory needs particles", path));
  if (h.dimension != 2 && h.dimension != 3)
    throw Error(fmt::format("{}: a model of dimension {} (2 or 3)", path, h.dimension));
  Impl& m = *impl_;
  m.n = h.particles;
  m.dim = h.dimension;
  m.periodic = h.periodic_x;
  m.periodic_z = h.dimension == 3 && h.periodic_z;
  m.Lx = h.Lx;
  m.Lz = h.Lz;
  bool made = !std::filesystem::exists(path);  // the file here is this writer's to remove
  try {
    m.lock(path, true);
    m.file = make(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, latest_format()),
                  "cannot create the trajectory file");
    made = true;
    m.reserve_space();  // before HDF5 writes anything
    {
      Id g = create_group(m.file, "h5md");
      const int version[2] = {1, 1};
      write_attr(g, "version", H5T_STD_I32LE, H5T_NATIVE_INT, {2}, version);
      Id author = create_group(g, "author");
      write_attr_str(author, "name", h.author);
      Id creator = create_group(g, "creator");
      write_attr_str(creator, "name", "coagulum");
      write_attr_str(creator, "version", COAGULUM_VERSION);
      // H5MD's units module: every value is in SI units. The datasets carry
      // no `unit` attribute: MDAnalysis 2.4 refuses a file whose position
      // unit it does not know ("m" among them) and reads the fixed-length
      // strings the module prescribes as bytes it does not recognise.
      Id modules = create_group(g, "modules");
      Id units = create_group(modules, "units");
      const int module_version[2] = {1, 0};
      write_attr(units, "version", H5T_STD_I32LE, H5T_NATIVE_INT, {2}, module_version);
      write_attr_fixed_str(units, "system", "SI");
    }
    Id particles = create_group(m.file, "particles");
    Id all = create_group(particles, "all");
    const hsize_t n = h.particles;
    {
      // Three dimensions whatever the model's: the discs of a 2D run lie in
      // the plane z = 0, and the box's z edge is the slab they fill (2 R_p,
      // not periodic); a 3D shear cell's z edge is its period W. MDAnalysis
      // reads only 3-dimensional boxes, and edges only as a time-dependent
      // element of box vectors (which a sheared box in 3D needs anyway).
      Id box = create_group(all, "box");
      const int dim = 3;
      write_attr(box, "dimension", H5T_STD_I32LE, H5T_NATIVE_INT, {}, &dim);
      write_attr_strs(
          box, "boundary",
          {h.periodic_x ? "periodic" : "none", "none", m.periodic_z ? "periodic" : "none"});
      if (h.periodic_x || m.periodic_z) {
        m.has_edges = true;
        m.box[0] = h.Lx;
        m.box[4] = h.Ly;
        m.box[8] = h.Lz;
        m.edges = Series::create(box, "edges", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {3, 3});
      }
      if (h.shear_gradient >= 0) {
        if (h.dimension != 3 || !valid_shear(h.shear_gradient, h.shear_flow, h.shear_period))
          throw H5Failure(fmt::format(
              "Lees-Edwards images need a 3D model, distinct gradient and flow axes among 0, 1, "
              "2 and a positive period (not {}D, axes {} and {}, period {:g})",
              h.dimension, h.shear_gradient, h.shear_flow, h.shear_period));
        const int axes[2] = {h.shear_gradient, h.shear_flow};
        write_attr(box, kShearAxes, H5T_STD_I32LE, H5T_NATIVE_INT, {2}, axes);
        write_attr_f64(box, kShearPeriod, h.shear_period);
        m.sheared = true;
      }
    }
    m.position = Series::create(all, "position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {n, 3});
    m.velocity = Series::create(all, "velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {n, 3});
    m.spin = Series::create(all, "angular_velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {n, 3});
    m.has_spin = true;
    m.aggregate = Series::create(all, "aggregate", H5T_STD_I32LE, H5T_NATIVE_INT, {n});
    Id obs = create_group(m.file, "observables");
    for (int k = 0; k < 4; ++k)
      m.obs[k] = Series::create(obs, kObservables[k], H5T_STD_I64LE, H5T_NATIVE_INT64, {});
    if (m.sheared)
      m.shear_offset = Series::create(obs, kShearOffset, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {});
    m.parameters = create_group(m.file, "parameters");
    write_string_dataset(m.parameters, "scenario_yaml", h.scenario_yaml);
    write_string_dataset(m.parameters, "version", COAGULUM_VERSION);
    if (!h.run_id.empty()) write_attr_str(m.parameters, "run_id", h.run_id);
    write_attr_i64(m.parameters, "format_version", kTrajectoryFormat);
    write_attr_i64(m.parameters, "model_dimension", h.dimension);
    const std::int64_t none[2] = {0, 0};
    write_array(m.parameters, "committed", H5T_STD_I64LE, H5T_NATIVE_INT64, {2}, none);
    m.committed = open_dataset(m.parameters, "committed");
    check_ok(H5Fflush(m.file, H5F_SCOPE_LOCAL), "flushing");
    m.reserve_space();
    m.start_swmr();
  } catch (const H5Failure& e) {
    // What there is of the file is of no use: it goes, and so does the lock.
    const bool mine = made && m.fd >= 0;
    m.close_objects();
    m.file.reset();
    impl_.reset();
    std::error_code ec;
    if (mine) std::filesystem::remove(path, ec);
    throw Error(fmt::format("{}: {}", path, e.what()));
  }
}

std::unique_ptr<TrajectoryWriter> TrajectoryWriter::reopen(const std::string& path,
                                                           std::size_t samples, std::size_t frames,
                                                           const std::string& scenario_yaml) {
  quiet_hdf5();
  auto m = std::make_unique<Impl>();
  try {
    m->lock(path, false);
    // A writer killed in SWMR mode leaves the file marked as open for writing.
    m->file = make(H5Fopen(path.c_str(), H5F_ACC_RDWR, latest_format(true)),
                   "cannot open the trajectory to continue it");
    Id all = open_group(m->file, "particles/all");
    m->position = Series::open(all, "position", H5T_NATIVE_DOUBLE);
    m->velocity = Series::open(all, "velocity", H5T_NATIVE_DOUBLE);
    m->aggregate = Series::open(all, "aggregate", H5T_NATIVE_INT);
    Id obs = open_group(m->file, "observables");
    for (int k = 0; k < 4; ++k) m->obs[k] = Series::open(obs, kObservables[k], H5T_NATIVE_INT64);
    m->n = m->position.inner.at(0);
    m->components = static_cast<int>(m->position.inner.at(1));
    if ((m->components != 2 && m->components != 3) || m->velocity.inner != m->position.inner)
      throw H5Failure("/particles/all/position and velocity: expected [T, N, 2] or [T, N, 3]");
    if (m->components == 3) {
      m->spin = Series::open(all, "angular_velocity", H5T_NATIVE_DOUBLE);
      if (m->spin.inner != m->position.inner)
        throw H5Failure("/particles/all/angular_velocity: expected [T, N, 3]");
      m->has_spin = true;
    }
    {
      Id box = open_group(all, "box");
      const auto b = read_attr_strs(box, "boundary");
      m->periodic = !b.empty() && b[0] == "periodic";
      m->periodic_z = b.size() > 2 && b[2] == "periodic";
      if ((m->periodic || m->periodic_z) && is_group(box, "edges")) {
        // Format 2: the box with every frame; it is the same in each.
        m->edges = Series::open(box, "edges", H5T_NATIVE_DOUBLE);
        if (m->edges.inner != std::vector<hsize_t>{3, 3} || m->edges.length() == 0)
          throw H5Failure("/particles/all/box/edges: expected a frame of [3, 3] box vectors");
        const auto e = m->edges.read_sample<double>(0, H5T_NATIVE_DOUBLE);
        std::copy(e.begin(), e.end(), m->box);
        m->has_edges = true;
        m->Lx = m->box[0];
        m->Lz = m->box[8];
      } else if (m->periodic) {
        m->Lx = read_array<double>(box, "edges", H5T_NATIVE_DOUBLE).at(0);
      }
      if (H5Aexists(box, kShearAxes) > 0) {
        m->shear_offset = Series::open(obs, kShearOffset, H5T_NATIVE_DOUBLE);
        if (!m->shear_offset.inner.empty())
          throw H5Failure(fmt::format("/observables/{}/value: expected [T]", kShearOffset));
        m->sheared = true;
      }
      m->drop_offsets = !m->sheared;
    }
    m->parameters = open_group(m->file, "parameters");
    if (H5Aexists(m->parameters, "model_dimension") > 0)
      m->dim = static_cast<int>(
          read_attr_scalar<std::int64_t>(m->parameters, "model_dimension", H5T_NATIVE_INT64));
    if (m->dim != 2 && !(m->dim == 3 && m->components == 3 && m->has_spin))
      throw H5Failure(fmt::format(
          "/parameters@model_dimension = {}: expected 2, or 3 with [T, N, 3] vectors and spins",
          m->dim));
    std::int64_t have_s = 0, have_f = 0;
    if (exists(m->parameters, "committed")) {
      const auto v = read_array<std::int64_t>(m->parameters, "committed", H5T_NATIVE_INT64);
      have_s = v.at(0);
      have_f = v.at(1);
    } else {  // a file of an older version: the counts only as attributes
      have_s = read_attr_scalar<std::int64_t>(m->parameters, "samples", H5T_NATIVE_INT64);
      have_f = read_attr_scalar<std::int64_t>(m->parameters, "frames", H5T_NATIVE_INT64);
      const std::int64_t none[2] = {0, 0};
      write_array(m->parameters, "committed", H5T_STD_I64LE, H5T_NATIVE_INT64, {2}, none);
    }
    m->committed = open_dataset(m->parameters, "committed");
    if (static_cast<std::size_t>(have_s) < samples || static_cast<std::size_t>(have_f) < frames)
      throw H5Failure(
          fmt::format("holds {} samples and {} frames, fewer than the checkpoint's {} and {}",
                      have_s, have_f, samples, frames));
    for (auto* s : {&m->position, &m->velocity, &m->aggregate}) s->truncate(frames);
    if (m->has_spin) m->spin.truncate(frames);
    if (m->has_edges) m->edges.truncate(frames);
    if (m->sheared) m->shear_offset.truncate(frames);
    for (auto& s : m->obs) s.truncate(samples);
    m->write_counts(samples, frames);
    // The counts live in /parameters/committed now (attributes cannot change
    // while SWMR readers follow the file).
    for (const char* a : {"samples", "frames"})
      if (H5Aexists(m->parameters, a) > 0)
        check_ok(H5Adelete(m->parameters, a), fmt::format("removing attribute {}", a));
    if (!scenario_yaml.empty()) {
      Id d = open_dataset(m->parameters, "scenario_yaml");
      Id t = vlen_string_type();
      const char* p = scenario_yaml.c_str();
      check_ok(H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), "writing scenario_yaml");
    }
    check_ok(H5Fflush(m->file, H5F_SCOPE_LOCAL), "flushing");
    m->reserve_space();
    m->start_swmr();
  } catch (const H5Failure& e) {
    throw Error(fmt::format("{}: {}", path, e.what()));
  }
  std::unique_ptr<TrajectoryWriter> w(new TrajectoryWriter(path, std::move(m)));
  w->samples_ = w->pending_samples_ = samples;
  w->frames_ = w->pending_frames_ = frames;
  return w;
}

TrajectoryWriter::~TrajectoryWriter() {
  try {
    close();
  } catch (...) {
  }
}

void TrajectoryWriter::append_frame(std::int64_t step, double t, const State& s,
                                    const std::vector<int>& labels,
                                    std::optional<double> shear_offset) {
  guarded("appending a frame", [&] {
    Impl& m = *impl_;
    if (s.size() != m.n || labels.size() != m.n)
      throw H5Failure(fmt::format("a frame of {} particles (labels {}) in a trajectory of {}",
                                  s.size(), labels.size(), m.n));
    if (s.dim != m.dim)
      throw H5Failure(
          fmt::format("a frame of a {}D state in a trajectory of a {}D model", s.dim, m.dim));
    if (m.sheared && !shear_offset)
      throw H5Failure("a frame of a trajectory with Lees-Edwards images needs its image offset");
    if (!m.sheared && shear_offset && !m.drop_offsets)
      throw H5Failure("an image offset for a trajectory without Lees-Edwards images");
    if (shear_offset && !std::isfinite(*shear_offset))
      throw H5Failure(fmt::format("an image offset that is not finite ({})", *shear_offset));
    const hsize_t k = pending_frames_;
    const std::size_t c = static_cast<std::size_t>(m.components);
    const bool three = m.dim == 3;
    // A periodic coordinate taken into [0, L).
    auto wrap = [](double x, double L) {
      x -= L * std::floor(x / L);
      if (x >= L) x -= L;  // rounding of a tiny negative x
      if (x < 0) x = 0;
      return x;
    };
    // z components (format 2): 0 for the positions and velocities of a 2D
    // run, whose spins are about z.
    m.buf.assign(c * m.n, 0.0);
    for (std::size_t i = 0; i < m.n; ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      const double x = s.x[j];
      m.buf[c * i] = m.periodic ? wrap(x, m.Lx) : x;
      m.buf[c * i + 1] = s.y[j];
      if (three) m.buf[c * i + 2] = m.periodic_z ? wrap(s.z[j], m.Lz) : s.z[j];
    }
    m.position.append(k, step, t, m.buf.data());
    for (std::size_t i = 0; i < m.n; ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      m.buf[c * i] = s.vx[j];
      m.buf[c * i + 1] = s.vy[j];
      if (three) m.buf[c * i + 2] = s.vz[j];
    }
    m.velocity.append(k, step, t, m.buf.data());
    if (m.has_spin) {
      for (std::size_t i = 0; i < m.n; ++i) {
        const auto j = static_cast<Eigen::Index>(i);
        m.buf[c * i] = three ? s.omega_x[j] : 0.0;
        m.buf[c * i + 1] = three ? s.omega_y[j] : 0.0;
        m.buf[c * i + 2] = s.omega[j];
      }
      m.spin.append(k, step, t, m.buf.data());
    }
    m.aggregate.append(k, step, t, labels.data());
    if (m.has_edges) m.edges.append(k, step, t, m.box);
    if (m.sheared) m.shear_offset.append(k, step, t, &*shear_offset);
    ++pending_frames_;
  });
}

void TrajectoryWriter::append_observables(std::int64_t step, double t, const ClusterStats& c) {
  guarded("appending observables", [&] {
    Impl& m = *impl_;
    const hsize_t k = pending_samples_;
    const std::int64_t v[4] = {static_cast<std::int64_t>(c.n_p), static_cast<std::int64_t>(c.n_p2),
                               static_cast<std::int64_t>(c.n_aggregates),
                               static_cast<std::int64_t>(c.largest)};
    for (int j = 0; j < 4; ++j) m.obs[j].append(k, step, t, &v[j]);
    ++pending_samples_;
  });
}

void TrajectoryWriter::commit() {
  guarded("committing a sample", [&] {
    Impl& m = *impl_;
    // The data first, the counts that make it count only after it is on disk.
    check_ok(H5Fflush(m.file, H5F_SCOPE_LOCAL), "flushing");
    m.write_counts(pending_samples_, pending_frames_);
    check_ok(H5Fflush(m.file, H5F_SCOPE_LOCAL), "flushing");
    samples_ = pending_samples_;
    frames_ = pending_frames_;
    m.reserve_space();
  });
}

void TrajectoryWriter::close() {
  if (!impl_) return;
  std::unique_ptr<Impl> m = std::move(impl_);
  const bool failed = failed_;
  failed_ = true;
  m->close_objects();
  m->release_space();
  const hid_t f = m->file.release();
  if (f < 0) return;
  if (H5Fclose(f) < 0 && !failed) throw Error(fmt::format("{}: closing: {}", path_, hdf5_reason()));
}

// ---------------------------------------------------------------- reader

struct TrajectoryReader::Impl {
  Id file;
  Series position, velocity, spin, aggregate;
  Series obs[4];
  Series shear_offset;
  bool has_shear_offset = false;
  std::size_t components = 2;  // of each stored vector
};

TrajectoryReader::TrajectoryReader(const std::string& path)
    : path_(path), impl_(std::make_unique<Impl>()) {
  quiet_hdf5();
  Impl& m = *impl_;
  try {
    if (!std::filesystem::exists(path)) throw H5Failure("no such file");
    // SWMR reading: the file may be open for writing by a run.
    m.file = make(H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT),
                  "cannot open as an HDF5 trajectory");
    if (!exists(m.file, "particles") || !exists(m.file, "observables"))
      throw H5Failure("not an H5MD trajectory of coagulum (no /particles or /observables)");
    Id all = open_group(m.file, "particles/all");
    m.position = Series::open(all, "position", H5T_NATIVE_DOUBLE);
    m.velocity = Series::open(all, "velocity", H5T_NATIVE_DOUBLE);
    m.aggregate = Series::open(all, "aggregate", H5T_NATIVE_INT);
    Id obs = open_group(m.file, "observables");
    for (int k = 0; k < 4; ++k) m.obs[k] = Series::open(obs, kObservables[k], H5T_NATIVE_INT64);
    if (m.position.inner.size() != 2 || (m.position.inner[1] != 2 && m.position.inner[1] != 3))
      throw H5Failure("/particles/all/position/value: expected [T, N, 2] or [T, N, 3]");
    m.components = m.position.inner[1];
    particles_ = m.position.inner[0];
    if (m.velocity.inner != m.position.inner)
      throw H5Failure("/particles/all/velocity/value: expected the shape of position/value");
    if (m.aggregate.inner != std::vector<hsize_t>{particles_})
      throw H5Failure("/particles/all/aggregate/value: expected [T, N]");
    hsize_t frames = std::min({m.position.length(), m.velocity.length(), m.aggregate.length()});
    if (m.components == 3 && exists(all, "angular_velocity")) {
      m.spin = Series::open(all, "angular_velocity", H5T_NATIVE_DOUBLE);
      if (m.spin.inner != m.position.inner)
        throw H5Failure("/particles/all/angular_velocity/value: expected [T, N, 3]");
      has_spins_ = true;
      frames = std::min(frames, m.spin.length());
    }
    {
      Id box = open_group(all, "box");
      const auto b = read_attr_strs(box, "boundary");
      periodic_x_ = !b.empty() && b[0] == "periodic";
      periodic_z_ = b.size() > 2 && b[2] == "periodic";
      if (exists(box, "edges") && is_group(box, "edges")) {
        // Format 2: box vectors with every frame (the same in each here).
        Series edges = Series::open(box, "edges", H5T_NATIVE_DOUBLE);
        if (edges.inner != std::vector<hsize_t>{3, 3})
          throw H5Failure("/particles/all/box/edges/value: expected [T, 3, 3]");
        const hsize_t rows = edges.length();
        frames = std::min(frames, rows);
        if (rows > 0) {
          const auto e = edges.read_sample<double>(0, H5T_NATIVE_DOUBLE);
          Lx_ = e[0];
          Ly_ = e[4];
          Lz_ = e[8];
        }
      } else if (exists(box, "edges")) {  // format 1: [L, L/2]
        const auto e = read_array<double>(box, "edges", H5T_NATIVE_DOUBLE);
        if (e.size() >= 2) {
          Lx_ = e[0];
          Ly_ = e[1];
        }
      }
      if (H5Aexists(box, kShearAxes) > 0) {
        const auto a = read_attr_ints(box, kShearAxes, 2);
        const double period = H5Aexists(box, kShearPeriod) > 0
                                  ? read_attr_scalar<double>(box, kShearPeriod, H5T_NATIVE_DOUBLE)
                                  : 0.0;
        if (!valid_shear(a[0], a[1], period))
          throw H5Failure(fmt::format(
              "/particles/all/box@{} = [{}, {}], @{} = {:g}: expected distinct axes among 0, 1, "
              "2 and a positive period",
              kShearAxes, a[0], a[1], kShearPeriod, period));
        shear_gradient_ = a[0];
        shear_flow_ = a[1];
        shear_period_ = period;
      }
    }
    if (exists(obs, kShearOffset)) {
      m.shear_offset = Series::open(obs, kShearOffset, H5T_NATIVE_DOUBLE);
      if (!m.shear_offset.inner.empty())
        throw H5Failure(fmt::format("/observables/{}/value: expected [T]", kShearOffset));
      m.has_shear_offset = true;
      frames = std::min(frames, m.shear_offset.length());
    }
    hsize_t samples = m.obs[0].length();
    for (auto& s : m.obs) samples = std::min(samples, s.length());
    if (exists(m.file, "parameters/committed")) {
      const auto v = read_array<std::int64_t>(m.file, "parameters/committed", H5T_NATIVE_INT64);
      if (v.size() != 2) throw H5Failure("/parameters/committed: expected [samples, frames]");
      samples = std::min<hsize_t>(samples, static_cast<hsize_t>(std::max<std::int64_t>(0, v[0])));
      frames = std::min<hsize_t>(frames, static_cast<hsize_t>(std::max<std::int64_t>(0, v[1])));
    } else if (exists(m.file, "parameters")) {  // written before the counts were a dataset
      Id p = open_group(m.file, "parameters");
      if (H5Aexists(p, "frames") > 0)
        frames = std::min<hsize_t>(
            frames, static_cast<hsize_t>(std::max<std::int64_t>(
                        0, read_attr_scalar<std::int64_t>(p, "frames", H5T_NATIVE_INT64))));
      if (H5Aexists(p, "samples") > 0)
        samples = std::min<hsize_t>(
            samples, static_cast<hsize_t>(std::max<std::int64_t>(
                         0, read_attr_scalar<std::int64_t>(p, "samples", H5T_NATIVE_INT64))));
    }
    frames_ = frames;
    samples_ = samples;
    if (exists(m.file, "parameters")) {
      Id p = open_group(m.file, "parameters");
      if (H5Aexists(p, "format_version") > 0)
        format_version_ =
            static_cast<int>(read_attr_scalar<std::int64_t>(p, "format_version", H5T_NATIVE_INT64));
      if (H5Aexists(p, "model_dimension") > 0)
        model_dimension_ = static_cast<int>(
            read_attr_scalar<std::int64_t>(p, "model_dimension", H5T_NATIVE_INT64));
    }
    if (model_dimension_ != 2 && !(model_dimension_ == 3 && m.components == 3 && has_spins_))
      throw H5Failure(fmt::format(
          "/parameters@model_dimension = {}: expected 2, or 3 with [T, N, 3] vectors and spins",
          model_dimension_));
  } catch (const H5Failure& e) {
    throw Error(fmt::format("{}: {}", path, e.what()));
  }
}

TrajectoryReader::~TrajectoryReader() = default;

namespace {
template <class F>
auto reading(const std::string& path, F&& f) {
  try {
    return f();
  } catch (const H5Failure& e) {
    throw Error(fmt::format("{}: {}", path, e.what()));
  }
}
}  // namespace

std::string TrajectoryReader::scenario_yaml() const {
  return reading(path_,
                 [&] { return read_string_dataset(impl_->file, "parameters/scenario_yaml"); });
}
std::string TrajectoryReader::version() const {
  return reading(path_, [&] { return read_string_dataset(impl_->file, "parameters/version"); });
}
std::string TrajectoryReader::creator_version() const {
  return reading(path_, [&] {
    Id g = open_group(impl_->file, "h5md/creator");
    const auto v = read_attr_strs(g, "version");
    return v.empty() ? std::string() : v.front();
  });
}

std::string TrajectoryReader::run_id() const {
  return reading(path_, [&] {
    Id p = open_group(impl_->file, "parameters");
    return H5Aexists(p, "run_id") > 0 ? read_attr_strs(p, "run_id").at(0) : std::string();
  });
}

std::vector<std::int64_t> TrajectoryReader::frame_steps() const {
  return reading(path_, [&] {
    return impl_->position.read_1d<std::int64_t>(impl_->position.step, H5T_NATIVE_INT64, frames_);
  });
}
std::vector<double> TrajectoryReader::frame_times() const {
  return reading(path_, [&] {
    return impl_->position.read_1d<double>(impl_->position.time, H5T_NATIVE_DOUBLE, frames_);
  });
}
std::vector<double> TrajectoryReader::lees_edwards_offsets() const {
  if (!impl_->has_shear_offset)
    throw Error(fmt::format(
        "{}: /observables/{}: no such dataset (the Lees-Edwards image offset of each frame)", path_,
        kShearOffset));
  return reading(path_, [&] {
    return impl_->shear_offset.read_1d<double>(impl_->shear_offset.value, H5T_NATIVE_DOUBLE,
                                               frames_);
  });
}
std::vector<std::int64_t> TrajectoryReader::observable_steps() const {
  return reading(path_, [&] {
    return impl_->obs[0].read_1d<std::int64_t>(impl_->obs[0].step, H5T_NATIVE_INT64, samples_);
  });
}
std::vector<double> TrajectoryReader::observable_times() const {
  return reading(path_, [&] {
    return impl_->obs[0].read_1d<double>(impl_->obs[0].time, H5T_NATIVE_DOUBLE, samples_);
  });
}
std::vector<std::int64_t> TrajectoryReader::observable(const std::string& name) const {
  for (int k = 0; k < 4; ++k)
    if (name == kObservables[k])
      return reading(path_, [&] {
        return impl_->obs[k].read_1d<std::int64_t>(impl_->obs[k].value, H5T_NATIVE_INT64, samples_);
      });
  throw Error(fmt::format("{}: no observable '{}' (n_p, n_p2, n_aggregates, largest_aggregate)",
                          path_, name));
}

namespace {
void check_frame(const std::string& path, std::size_t k, std::size_t frames) {
  if (k >= frames)
    throw Error(fmt::format("{}: frame {} requested, the file holds {}", path, k, frames));
}
}  // namespace

namespace {
// The components of a sample of stored vectors ([N, c]): component a into
// out[a] for each non-null out[a] (zeros for a component the file lacks).
void unpack(const std::vector<double>& v, std::size_t n, std::size_t c,
            const std::array<Eigen::ArrayXd*, 3>& out) {
  const auto m = static_cast<Eigen::Index>(n);
  for (std::size_t a = 0; a < 3; ++a) {
    if (!out[a]) continue;
    Eigen::ArrayXd& o = *out[a];
    o.setZero(m);
    if (a >= c) continue;
    for (std::size_t i = 0; i < n; ++i) o[static_cast<Eigen::Index>(i)] = v[c * i + a];
  }
}
}  // namespace

void TrajectoryReader::positions(std::size_t k, Eigen::ArrayXd& x, Eigen::ArrayXd& y) const {
  check_frame(path_, k, frames_);
  const auto v =
      reading(path_, [&] { return impl_->position.read_sample<double>(k, H5T_NATIVE_DOUBLE); });
  unpack(v, particles_, impl_->components, {&x, &y, nullptr});
}
void TrajectoryReader::positions(std::size_t k, Eigen::ArrayXd& x, Eigen::ArrayXd& y,
                                 Eigen::ArrayXd& z) const {
  check_frame(path_, k, frames_);
  const auto v =
      reading(path_, [&] { return impl_->position.read_sample<double>(k, H5T_NATIVE_DOUBLE); });
  unpack(v, particles_, impl_->components, {&x, &y, &z});
}
void TrajectoryReader::velocities(std::size_t k, Eigen::ArrayXd& vx, Eigen::ArrayXd& vy) const {
  check_frame(path_, k, frames_);
  const auto v =
      reading(path_, [&] { return impl_->velocity.read_sample<double>(k, H5T_NATIVE_DOUBLE); });
  unpack(v, particles_, impl_->components, {&vx, &vy, nullptr});
}
void TrajectoryReader::velocities(std::size_t k, Eigen::ArrayXd& vx, Eigen::ArrayXd& vy,
                                  Eigen::ArrayXd& vz) const {
  check_frame(path_, k, frames_);
  const auto v =
      reading(path_, [&] { return impl_->velocity.read_sample<double>(k, H5T_NATIVE_DOUBLE); });
  unpack(v, particles_, impl_->components, {&vx, &vy, &vz});
}
void TrajectoryReader::spins(std::size_t k, Eigen::ArrayXd& omega) const {
  Eigen::ArrayXd wx, wy;
  spins(k, wx, wy, omega);
}
void TrajectoryReader::spins(std::size_t k, Eigen::ArrayXd& omega_x, Eigen::ArrayXd& omega_y,
                             Eigen::ArrayXd& omega) const {
  check_frame(path_, k, frames_);
  if (!has_spins_)
    throw Error(fmt::format("{}: holds no angular velocities (a file of format 1)", path_));
  const auto v =
      reading(path_, [&] { return impl_->spin.read_sample<double>(k, H5T_NATIVE_DOUBLE); });
  unpack(v, particles_, 3, {&omega_x, &omega_y, &omega});
}
State TrajectoryReader::state(std::size_t k) const {
  check_frame(path_, k, frames_);
  State s;
  s.resize(particles_, model_dimension_);
  if (three_d()) {
    positions(k, s.x, s.y, s.z);
    velocities(k, s.vx, s.vy, s.vz);
    if (has_spins_) spins(k, s.omega_x, s.omega_y, s.omega);
  } else {
    positions(k, s.x, s.y);
    velocities(k, s.vx, s.vy);
    if (has_spins_) spins(k, s.omega);
  }
  s.t = reading(path_, [&] {
    const auto v = impl_->position.read_1d<double>(impl_->position.time, H5T_NATIVE_DOUBLE, k + 1);
    return v.at(k);
  });
  return s;
}
std::vector<int> TrajectoryReader::aggregates(std::size_t k) const {
  check_frame(path_, k, frames_);
  return reading(path_, [&] { return impl_->aggregate.read_sample<int>(k, H5T_NATIVE_INT); });
}

// ---------------------------------------------------------------- checkpoint

namespace {

// FNV-1a (64 bits) over every value of a checkpoint, in a fixed order:
// Fletcher32 covers the arrays as HDF5 reads them, this everything, the
// attributes and strings too.
class Digest {
 public:
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) h_ = (h_ ^ b[k]) * 0x100000001b3ULL;
  }
  template <class T>
  void value(T v) {
    bytes(&v, sizeof v);
  }
  void text(const std::string& s) {
    value<std::uint64_t>(s.size());
    bytes(s.data(), s.size());
  }
  void doubles(const double* p, std::size_t n) {
    value<std::uint64_t>(n);
    bytes(p, n * sizeof(double));
  }
  std::uint64_t get() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

std::uint64_t checkpoint_digest(const Checkpoint& c) {
  Digest d;
  d.text(c.scenario_yaml);
  d.text(c.integrator_kind);
  d.text(c.run_id);
  d.value<std::int64_t>(c.threads);
  d.value<std::uint64_t>(c.samples);
  d.value<std::uint64_t>(c.frames);
  d.value(c.steps);
  d.value(c.rhs_evaluations);
  d.value(c.wall_s);
  d.value(c.state.t);
  for (const Eigen::ArrayXd* a : {&c.state.x, &c.state.y, &c.state.vx, &c.state.vy, &c.state.omega})
    d.doubles(a->data(), static_cast<std::size_t>(a->size()));
  if (c.state.three_d()) {  // format 3; a 2D checkpoint's digest is that of format 2
    d.value<std::int64_t>(3);
    for (const Eigen::ArrayXd* a : {&c.state.z, &c.state.vz, &c.state.omega_x, &c.state.omega_y})
      d.doubles(a->data(), static_cast<std::size_t>(a->size()));
  }
  d.value<std::uint64_t>(c.contacts.size());
  for (const Contact& k : c.contacts) {
    d.value<std::uint32_t>(k.i);
    d.value<std::uint32_t>(k.j);
    d.value<std::uint64_t>(k.offset);
  }
  d.doubles(c.history.data(), c.history.size());
  d.doubles(c.integrator_state.data(), c.integrator_state.size());
  d.value<std::uint64_t>(c.series.size());
  for (const SeriesPoint& p : c.series) {
    d.value(p.t);
    for (std::size_t v : {p.s.n_p, p.s.n_p2, p.s.n_aggregates, p.s.largest})
      d.value<std::int64_t>(static_cast<std::int64_t>(v));
  }
  return d.get();
}

// The checkpoint is made in memory (HDF5's core driver) and written out as
// one image: a full disk fails a plain write, never HDF5 amid its file.
// (In the earliest format: HDF5 1.10 gets the superblock checksum of a later
// one wrong in the image; the digest covers what that would have.)
std::vector<char> checkpoint_image(const std::string& name, const Checkpoint& c) {
  const char* what = "setting up the file access";
  Id fapl = make(H5Pcreate(H5P_FILE_ACCESS), what);
  check_ok(H5Pset_fapl_core(fapl, 1 << 20, false), what);
  Id f = make(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl),
              "cannot create the checkpoint in memory");
  // Format 2 for a 2D state (as before 3D existed), 3 for a 3D one.
  const bool three = c.state.three_d();
  write_attr_str(f, "format", "coagulum checkpoint");
  write_attr_i64(f, "format_version", three ? 3 : 2);
  if (three) write_attr_i64(f, "dimension", 3);
  write_attr_str(f, "version", COAGULUM_VERSION);
  write_attr_str(f, "integrator", c.integrator_kind);
  if (!c.run_id.empty()) write_attr_str(f, "run_id", c.run_id);
  write_attr_i64(f, "threads", c.threads);
  write_attr_u64(f, "samples", c.samples);
  write_attr_u64(f, "frames", c.frames);
  write_attr_u64(f, "steps", c.steps);
  write_attr_u64(f, "rhs_evaluations", c.rhs_evaluations);
  write_attr_f64(f, "wall_s", c.wall_s);
  write_attr_f64(f, "t", c.state.t);
  write_attr_u64(f, "checksum", checkpoint_digest(c));
  write_string_dataset(f, "scenario_yaml", c.scenario_yaml);

  Id st = create_group(f, "state");
  const hsize_t n = c.state.size();
  write_array(st, "x", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {n}, c.state.x.data(), true);
  write_array(st, "y", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {n}, c.state.y.data(), true);
  write_array(st, "vx", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {n}, c.state.vx.data(), true);
  write_array(st, "vy", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {n}, c.state.vy.data(), true);
  write_array(st, "omega", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {n}, c.state.omega.data(), true);
  if (three) {
    const Eigen::ArrayXd* a3[] = {&c.state.z, &c.state.vz, &c.state.omega_x, &c.state.omega_y};
    const char* names[] = {"z", "vz", "omega_x", "omega_y"};
    for (int k = 0; k < 4; ++k) {
      if (static_cast<hsize_t>(a3[k]->size()) != n)
        throw H5Failure(
            fmt::format("state/{}: {} values for {} particles", names[k], a3[k]->size(), n));
      write_array(st, names[k], H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {n}, a3[k]->data(), true);
    }
  }

  Id ct = create_group(f, "contacts");
  const hsize_t nc = c.contacts.size();
  std::vector<std::uint32_t> pairs;
  std::vector<std::uint64_t> offsets;
  for (const Contact& k : c.contacts) {
    pairs.push_back(k.i);
    pairs.push_back(k.j);
    offsets.push_back(k.offset);
  }
  write_array(ct, "pairs", H5T_STD_U32LE, H5T_NATIVE_UINT32, {nc, 2}, pairs.data(), true);
  write_array(ct, "offset", H5T_STD_U64LE, H5T_NATIVE_UINT64, {nc}, offsets.data(), true);
  write_array(ct, "history", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {c.history.size()},
              c.history.data(), true);

  write_array(f, "integrator_state", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {c.integrator_state.size()},
              c.integrator_state.data(), true);

  Id se = create_group(f, "series");
  const hsize_t ns = c.series.size();
  std::vector<double> t;
  std::vector<std::int64_t> v[4];
  for (const SeriesPoint& p : c.series) {
    t.push_back(p.t);
    v[0].push_back(static_cast<std::int64_t>(p.s.n_p));
    v[1].push_back(static_cast<std::int64_t>(p.s.n_p2));
    v[2].push_back(static_cast<std::int64_t>(p.s.n_aggregates));
    v[3].push_back(static_cast<std::int64_t>(p.s.largest));
  }
  write_array(se, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {ns}, t.data(), true);
  for (int k = 0; k < 4; ++k)
    write_array(se, kObservables[k], H5T_STD_I64LE, H5T_NATIVE_INT64, {ns}, v[k].data(), true);
  st.reset();
  ct.reset();
  se.reset();
  check_ok(H5Fflush(f, H5F_SCOPE_LOCAL), "flushing the checkpoint in memory");
  const ssize_t size = H5Fget_file_image(f, nullptr, 0);
  if (size <= 0) throw H5Failure(fmt::format("the checkpoint image: {}", hdf5_reason()));
  std::vector<char> image(static_cast<std::size_t>(size));
  if (H5Fget_file_image(f, image.data(), image.size()) != size)
    throw H5Failure(fmt::format("the checkpoint image: {}", hdf5_reason()));
  return image;
}

void write_synced(const std::string& path, const std::vector<char>& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw H5Failure(fmt::format("creating {}: {}", path, std::strerror(errno)));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t r = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) {
      const int e = r < 0 ? errno : ENOSPC;
      ::close(fd);
      throw H5Failure(fmt::format("writing {}: {}", path, std::strerror(e)));
    }
    done += static_cast<std::size_t>(r);
  }
  const int r = ::fsync(fd);
  const int e = errno;
  if (::close(fd) != 0 || r != 0)
    throw H5Failure(fmt::format("syncing {}: {}", path, std::strerror(r != 0 ? e : errno)));
}

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  quiet_hdf5();
  const std::string tmp = path + ".tmp";
  try {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    write_synced(tmp, checkpoint_image(tmp, c));
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw H5Failure(fmt::format("renaming {} to {}: {}", tmp, path, std::strerror(errno)));
    // The rename itself is durable once the directory is synced.
    const auto dir = std::filesystem::path(path).parent_path();
    const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (fd >= 0) {
      ::fsync(fd);
      ::close(fd);
    }
  } catch (const H5Failure& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw Error(fmt::format("{}: writing the checkpoint failed: {}", path, e.what()));
  }
}

Checkpoint read_checkpoint(const std::string& path) {
  quiet_hdf5();
  Checkpoint c;
  bool known = false;  // a checkpoint of a known format: a failure from here on is damage
  try {
    if (!std::filesystem::exists(path)) throw H5Failure("no such file");
    Id f = make(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot open the checkpoint");
    if (H5Aexists(f, "format") <= 0 || read_attr_strs(f, "format").at(0) != "coagulum checkpoint")
      throw H5Failure("not a coagulum checkpoint");
    const auto fv = read_attr_scalar<std::int64_t>(f, "format_version", H5T_NATIVE_INT64);
    if (fv != 1 && fv != 2 && fv != 3)
      throw H5Failure(fmt::format("checkpoint format {} is not known here", fv));
    known = true;
    const std::int64_t dim =
        fv >= 3 ? read_attr_scalar<std::int64_t>(f, "dimension", H5T_NATIVE_INT64) : 2;
    if (dim != 2 && dim != 3) throw H5Failure(fmt::format("a state of dimension {} (2 or 3)", dim));
    c.state.dim = static_cast<int>(dim);
    c.integrator_kind = read_attr_strs(f, "integrator").at(0);
    if (H5Aexists(f, "run_id") > 0) c.run_id = read_attr_strs(f, "run_id").at(0);
    c.threads = static_cast<int>(read_attr_scalar<std::int64_t>(f, "threads", H5T_NATIVE_INT64));
    c.samples = read_attr_scalar<std::uint64_t>(f, "samples", H5T_NATIVE_UINT64);
    c.frames = read_attr_scalar<std::uint64_t>(f, "frames", H5T_NATIVE_UINT64);
    c.steps = read_attr_scalar<std::uint64_t>(f, "steps", H5T_NATIVE_UINT64);
    c.rhs_evaluations = read_attr_scalar<std::uint64_t>(f, "rhs_evaluations", H5T_NATIVE_UINT64);
    c.wall_s = read_attr_scalar<double>(f, "wall_s", H5T_NATIVE_DOUBLE);
    c.state.t = read_attr_scalar<double>(f, "t", H5T_NATIVE_DOUBLE);
    c.scenario_yaml = read_string_dataset(f, "scenario_yaml");

    auto arr = [&](const char* name) {
      const auto v = read_array<double>(f, name, H5T_NATIVE_DOUBLE);
      return Eigen::Map<const Eigen::ArrayXd>(v.data(), static_cast<Eigen::Index>(v.size())).eval();
    };
    c.state.x = arr("state/x");
    c.state.y = arr("state/y");
    c.state.vx = arr("state/vx");
    c.state.vy = arr("state/vy");
    c.state.omega = arr("state/omega");
    const auto n = c.state.x.size();
    if (c.state.y.size() != n || c.state.vx.size() != n || c.state.vy.size() != n ||
        c.state.omega.size() != n)
      throw H5Failure("the state arrays differ in length");
    if (dim == 3) {
      c.state.z = arr("state/z");
      c.state.vz = arr("state/vz");
      c.state.omega_x = arr("state/omega_x");
      c.state.omega_y = arr("state/omega_y");
      if (c.state.z.size() != n || c.state.vz.size() != n || c.state.omega_x.size() != n ||
          c.state.omega_y.size() != n)
        throw H5Failure("the state arrays differ in length");
    }

    const auto pairs = read_array<std::uint32_t>(f, "contacts/pairs", H5T_NATIVE_UINT32);
    const auto offsets = read_array<std::uint64_t>(f, "contacts/offset", H5T_NATIVE_UINT64);
    if (pairs.size() != 2 * offsets.size()) throw H5Failure("contacts: pairs and offsets differ");
    for (std::size_t k = 0; k < offsets.size(); ++k)
      c.contacts.push_back({pairs[2 * k], pairs[2 * k + 1], static_cast<std::size_t>(offsets[k])});
    c.history = read_array<double>(f, "contacts/history", H5T_NATIVE_DOUBLE);
    c.integrator_state = read_array<double>(f, "integrator_state", H5T_NATIVE_DOUBLE);

    const auto t = read_array<double>(f, "series/time", H5T_NATIVE_DOUBLE);
    std::vector<std::int64_t> v[4];
    for (int k = 0; k < 4; ++k)
      v[k] = read_array<std::int64_t>(f, (std::string("series/") + kObservables[k]).c_str(),
                                      H5T_NATIVE_INT64);
    for (std::size_t k = 0; k < t.size(); ++k) {
      SeriesPoint p;
      p.t = t[k];
      p.s.n_p = static_cast<std::size_t>(v[0].at(k));
      p.s.n_p2 = static_cast<std::size_t>(v[1].at(k));
      p.s.n_aggregates = static_cast<std::size_t>(v[2].at(k));
      p.s.largest = static_cast<std::size_t>(v[3].at(k));
      c.series.push_back(p);
    }
    if (fv >= 2 &&
        read_attr_scalar<std::uint64_t>(f, "checksum", H5T_NATIVE_UINT64) != checkpoint_digest(c))
      throw H5Failure("its checksum does not match its contents");
  } catch (const H5Failure& e) {
    // HDF5 reports a failed checksum (metadata or Fletcher32) in its words.
    const bool damaged = known || std::string(e.what()).find("checksum") != std::string::npos;
    throw Error(
        fmt::format("{}: {}{}", path, damaged ? "the checkpoint is damaged: " : "", e.what()));
  } catch (const std::out_of_range&) {
    throw Error(fmt::format("{}: the checkpoint is damaged: incomplete", path));
  }
  return c;
}

}  // namespace coagulum
