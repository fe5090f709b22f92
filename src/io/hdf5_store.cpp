#include "vbi/io/hdf5_store.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "hdf5_handle.hpp"
#include "vbi/core/error.hpp"

namespace vbi {
namespace {
using hdf5::check;
using hdf5::check_id;
using hdf5::fail;
using hdf5::Id;

/// /index is read in slabs of this many rows: one read over thousands of chunks makes HDF5 hold
/// per-chunk bookkeeping for all of them at once (tens of MB at 10^6 rows).
constexpr hsize_t index_slab = 1 << 16;

/// The extent of a dataset's first dimension.
hsize_t rows_of(hid_t dataset, const std::string& path) {
  const Id space = check_id(H5Dget_space(dataset), H5Sclose, path, "read a dataset's shape");
  hsize_t dims[2] = {0, 0};
  if (H5Sget_simple_extent_dims(space, dims, nullptr) < 0) fail(path, "HDF5: cannot read a shape");
  return dims[0];
}

/// Whether `dataset` stores its chunks with HDF5's Fletcher-32 checksum.
bool has_checksums(hid_t dataset) {
  const Id dcpl(H5Dget_create_plist(dataset), H5Pclose);
  if (!dcpl.valid() || H5Pget_layout(dcpl) != H5D_CHUNKED) return false;
  unsigned flags = 0;
  std::size_t n_values = 0;
  return H5Pget_filter_by_id2(dcpl, H5Z_FILTER_FLETCHER32, &flags, &n_values, nullptr, 0, nullptr,
                              nullptr) >= 0;
}

/// The rows of a chunk of `dataset` (its first dimension; `fallback` for a contiguous one).
hsize_t chunk_rows(hid_t dataset, int rank, hsize_t fallback) {
  const Id dcpl(H5Dget_create_plist(dataset), H5Pclose);
  hsize_t chunk[2] = {0, 0};
  if (dcpl.valid() && H5Pget_layout(dcpl) == H5D_CHUNKED && H5Pget_chunk(dcpl, rank, chunk) == rank &&
      chunk[0] > 0)
    return chunk[0];
  return fallback;
}

/// Reads rows [first, first + count) of the 1-D uint64 dataset into `out`; false if HDF5 cannot.
bool read_index_rows(hid_t dataset, hsize_t first, hsize_t count, std::uint64_t* out) {
  const Id file_space(H5Dget_space(dataset), H5Sclose);
  const hsize_t start[1] = {first}, counts[1] = {count};
  if (!file_space.valid() ||
      H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, counts, nullptr) < 0)
    return false;
  const Id memory(H5Screate_simple(1, counts, nullptr), H5Sclose);
  return memory.valid() &&
         H5Dread(dataset, H5T_NATIVE_UINT64, memory, file_space, H5P_DEFAULT, out) >= 0;
}

}  // namespace

struct SpectraWriter::Handles {
  Id file, index;
  std::vector<Id> psd;
};

SpectraWriter::SpectraWriter(const std::string& path, const std::vector<std::string>& signals,
                             const std::vector<double>& frequency_hz, std::size_t rows_per_chunk,
                             int compression)
    : h_(std::make_unique<Handles>()), path_(path), n_bins_(frequency_hz.size()) {
  if (rows_per_chunk == 0) rows_per_chunk = 64;
  if (compression < 0 || compression > 9)
    throw PreconditionError("SpectraWriter", std::to_string(compression),
                            "the deflate level must be 0 to 9");
  hdf5::quiet();
  // The latest format: single-writer/multiple-reader mode needs it.
  const Id fapl = check_id(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, path, "create a property list");
  check(H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST), path, "set the format");
  h_->file = check_id(H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, fapl), H5Fclose, path,
                      "create the file (it exists, or the folder cannot be written)");

  const hsize_t n_bins = n_bins_;
  {
    const hsize_t dims[1] = {0}, max[1] = {H5S_UNLIMITED}, chunk[1] = {rows_per_chunk};
    static_assert(sizeof(hsize_t) >= sizeof(std::size_t));
    const Id space = check_id(H5Screate_simple(1, dims, max), H5Sclose, path, "create a space");
    const Id dcpl = check_id(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, path, "create a property");
    check(H5Pset_chunk(dcpl, 1, chunk), path, "set the chunks");
    check(H5Pset_deflate(dcpl, 4), path, "set the compression");
    check(H5Pset_fletcher32(dcpl), path, "set the checksums");
    h_->index = check_id(
        H5Dcreate2(h_->file, "index", H5T_STD_U64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
        H5Dclose, path, "create /index");
  }
  {
    const hsize_t dims[1] = {n_bins};
    const Id space = check_id(H5Screate_simple(1, dims, nullptr), H5Sclose, path, "create a space");
    const Id f = check_id(H5Dcreate2(h_->file, "frequency_hz", H5T_IEEE_F64LE, space, H5P_DEFAULT,
                                     H5P_DEFAULT, H5P_DEFAULT),
                          H5Dclose, path, "create /frequency_hz");
    check(H5Dwrite(f, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, frequency_hz.data()), path,
          "write /frequency_hz");
  }
  const Id group = check_id(H5Gcreate2(h_->file, "psd", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                            H5Gclose, path, "create /psd");
  for (const std::string& name : signals) {
    const hsize_t dims[2] = {0, n_bins}, max[2] = {H5S_UNLIMITED, n_bins},
                  chunk[2] = {rows_per_chunk, std::max<hsize_t>(n_bins, 1)};
    const Id space = check_id(H5Screate_simple(2, dims, max), H5Sclose, path, "create a space");
    const Id dcpl = check_id(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, path, "create a property");
    check(H5Pset_chunk(dcpl, 2, chunk), path, "set the chunks");
    // Shuffle first: the bytes of doubles of similar magnitude then compress far better. Even so
    // the spectra's full mantissas keep most of their size, for several times the time of a
    // plain write, and the write runs between the study's chunks while its threads wait: plain
    // is the default.
    if (compression > 0) {
      check(H5Pset_shuffle(dcpl), path, "set the shuffle filter");
      check(H5Pset_deflate(dcpl, static_cast<unsigned>(compression)), path, "set the compression");
    }
    // Every chunk carries its checksum (verified by HDF5 on every read, h5py's too): a row whose
    // bytes were overwritten is never read as spectra.
    check(H5Pset_fletcher32(dcpl), path, "set the checksums");
    h_->psd.push_back(check_id(
        H5Dcreate2(group, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
        H5Dclose, path, "create a /psd dataset"));
  }
  check(H5Fstart_swmr_write(h_->file), path, "start single-writer mode");
}

SpectraWriter::~SpectraWriter() = default;

std::uint64_t SpectraWriter::append(const std::vector<SampleResult>& results) {
  const std::uint64_t first = n_rows_;
  const hsize_t k = results.size(), n_bins = n_bins_;
  if (k == 0) return first;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> block(k * n_bins_);
  // The spectra first, the index last: a reader takes the rows every dataset holds.
  for (std::size_t j = 0; j < h_->psd.size(); ++j) {
    for (std::size_t r = 0; r < k; ++r) {
      const SampleResult& s = results[r];
      const bool has =
          s.status == SampleStatus::ok && j < s.psd.size() && s.psd[j].size() == n_bins_;
      for (std::size_t b = 0; b < n_bins_; ++b) block[r * n_bins_ + b] = has ? s.psd[j][b] : nan;
    }
    const hsize_t size[2] = {first + k, n_bins};
    check(H5Dset_extent(h_->psd[j], size), path_, "extend a /psd dataset");
    const Id file_space = check_id(H5Dget_space(h_->psd[j]), H5Sclose, path_, "select rows");
    const hsize_t start[2] = {first, 0}, count[2] = {k, n_bins};
    check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr), path_,
          "select rows");
    const Id memory = check_id(H5Screate_simple(2, count, nullptr), H5Sclose, path_, "select rows");
    check(H5Dwrite(h_->psd[j], H5T_NATIVE_DOUBLE, memory, file_space, H5P_DEFAULT, block.data()),
          path_, "write spectra (disk full?)");
  }
  std::vector<std::uint64_t> index(k);
  for (std::size_t r = 0; r < k; ++r) index[r] = results[r].index;
  const hsize_t size[1] = {first + k};
  check(H5Dset_extent(h_->index, size), path_, "extend /index");
  const Id file_space = check_id(H5Dget_space(h_->index), H5Sclose, path_, "select rows");
  const hsize_t start[1] = {first}, count[1] = {k};
  check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr), path_,
        "select rows");
  const Id memory = check_id(H5Screate_simple(1, count, nullptr), H5Sclose, path_, "select rows");
  check(H5Dwrite(h_->index, H5T_NATIVE_UINT64, memory, file_space, H5P_DEFAULT, index.data()),
        path_, "write /index (disk full?)");
  check(H5Fflush(h_->file, H5F_SCOPE_GLOBAL), path_, "flush the file (disk full?)");
  n_rows_ = first + k;
  return first;
}

struct SpectraReader::Handles {
  Id file, index;
  std::vector<Id> psd;
};

SpectraReader::SpectraReader(const std::string& path, const std::vector<std::string>& signals,
                             std::size_t n_bins)
    : h_(std::make_unique<Handles>()), path_(path), signals_(signals), n_bins_(n_bins) {
  hdf5::quiet();
  h_->file = Id(H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT), H5Fclose);
  if (!h_->file.valid()) fail(path, "is not a readable HDF5 spectra file");
  h_->index = Id(H5Dopen2(h_->file, "index", H5P_DEFAULT), H5Dclose);
  if (!h_->index.valid()) fail(path, "has no /index dataset: not a vbi spectra file");
  n_rows_ = rows_of(h_->index, path);
  const Id group(H5Gopen2(h_->file, "psd", H5P_DEFAULT), H5Gclose);
  if (!group.valid()) fail(path, "has no /psd group: not a vbi spectra file");
  for (const std::string& signal : signals) {
    const char* name = signal.c_str();
    h_->psd.emplace_back(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
    if (!h_->psd.back().valid())
      fail(path, "has no /psd/" + signal + ": spectra of another plan's signals");
    const Id space = check_id(H5Dget_space(h_->psd.back()), H5Sclose, path, "read a shape");
    hsize_t dims[2] = {0, 0};
    if (H5Sget_simple_extent_ndims(space) != 2 ||
        H5Sget_simple_extent_dims(space, dims, nullptr) < 0 || dims[1] != n_bins)
      fail(path, "/psd/" + std::string(name) + " is not on the plan's " + std::to_string(n_bins) +
                     " frequency bins");
    n_rows_ = std::min<std::uint64_t>(n_rows_, dims[0]);
  }
  // Blocks of the file's own chunk rows: one decompression (and one checksum) a block.
  rows_per_block_ = h_->psd.empty() ? 64 : chunk_rows(h_->psd.front(), 2, 64);
  checksummed_ = has_checksums(h_->index) &&
                 std::all_of(h_->psd.begin(), h_->psd.end(),
                             [](const Id& dataset) { return has_checksums(dataset); });
  block_start_.assign(signals.size(), std::numeric_limits<std::uint64_t>::max());
  block_.resize(signals.size());
}

SpectraReader::~SpectraReader() = default;

std::vector<std::uint64_t> SpectraReader::indices() const {
  std::vector<std::uint64_t> index(n_rows_);
  const hsize_t rows_per_chunk = chunk_rows(h_->index, 1, index_slab);
  for (hsize_t first = 0; first < n_rows_; first += index_slab) {
    const hsize_t count = std::min<hsize_t>(index_slab, n_rows_ - first);
    if (read_index_rows(h_->index, first, count, index.data() + first)) continue;
    // A chunk of the slab fails its checksum: read it chunk by chunk, and the rows of a chunk
    // that fails have no index (their records do not count).
    for (hsize_t c = first; c < first + count; c += rows_per_chunk) {
      const hsize_t k = std::min<hsize_t>(rows_per_chunk, first + count - c);
      if (!read_index_rows(h_->index, c, k, index.data() + c))
        std::fill_n(index.begin() + static_cast<long>(c), k, unknown_index);
    }
  }
  return index;
}

bool SpectraReader::read_rows(std::size_t signal, std::uint64_t start, std::uint64_t count,
                              std::vector<double>& values) const {
  const hsize_t n_bins = n_bins_;
  values.resize(count * n_bins_);
  const Id file_space(H5Dget_space(h_->psd[signal]), H5Sclose);
  const hsize_t first[2] = {start, 0}, counts[2] = {count, n_bins};
  if (!file_space.valid() ||
      H5Sselect_hyperslab(file_space, H5S_SELECT_SET, first, nullptr, counts, nullptr) < 0)
    return false;
  const Id memory(H5Screate_simple(2, counts, nullptr), H5Sclose);
  return memory.valid() && H5Dread(h_->psd[signal], H5T_NATIVE_DOUBLE, memory, file_space,
                                   H5P_DEFAULT, values.data()) >= 0;
}

std::vector<std::pair<std::uint64_t, std::uint64_t>> SpectraReader::damaged_rows() const {
  std::vector<bool> damaged_block((n_rows_ + rows_per_block_ - 1) / rows_per_block_, false);
  std::vector<double> values;
  for (std::size_t signal = 0; signal < h_->psd.size(); ++signal)
    for (std::uint64_t b = 0; b < damaged_block.size(); ++b) {
      const std::uint64_t start = b * rows_per_block_;
      if (!damaged_block[b] &&
          !read_rows(signal, start, std::min(rows_per_block_, n_rows_ - start), values))
        damaged_block[b] = true;
    }
  std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges;
  for (std::uint64_t b = 0; b < damaged_block.size(); ++b) {
    if (!damaged_block[b]) continue;
    const std::uint64_t start = b * rows_per_block_,
                        end = std::min(start + rows_per_block_, n_rows_);
    if (!ranges.empty() && ranges.back().second == start)
      ranges.back().second = end;
    else
      ranges.emplace_back(start, end);
  }
  return ranges;
}

const std::vector<double>& SpectraReader::row(std::uint64_t row, std::size_t signal) {
  if (row >= n_rows_ || signal >= h_->psd.size())
    throw InputError(path_, std::to_string(row), "has no such row of spectra");
  const std::uint64_t start = row / rows_per_block_ * rows_per_block_;
  if (block_start_[signal] != start) {
    const std::uint64_t k = std::min(rows_per_block_, n_rows_ - start);
    block_start_[signal] = std::numeric_limits<std::uint64_t>::max();
    if (!read_rows(signal, start, k, block_[signal]))
      fail(path_, "rows " + std::to_string(start) + "-" + std::to_string(start + k - 1) + " of /psd/" +
                      signals_[signal] + " fail their checksum or cannot be read (damaged)");
    block_start_[signal] = start;
  }
  const auto begin = block_[signal].begin() + static_cast<long>((row - start) * n_bins_);
  row_.assign(begin, begin + static_cast<long>(n_bins_));
  return row_;
}

}  // namespace vbi
