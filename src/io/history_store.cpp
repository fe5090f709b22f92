#include "vbi/io/history_store.hpp"

#include <omp.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <optional>

#include "hdf5_handle.hpp"
#include "vbi/core/error.hpp"
#include "vbi/io/files.hpp"

namespace vbi {
namespace fs = std::filesystem;
using hdf5::check;
using hdf5::check_id;
using hdf5::fail;
using hdf5::Id;

namespace {

/// Rows a compressed chunk holds: ~64 KiB of values a chunk for the usual few dozen columns.
constexpr hsize_t rows_per_chunk = 1024;

std::string dataset_name(std::size_t index) { return "sample_" + std::to_string(index); }

/// The stored chunks of one history: as HDF5's shuffle and deflate filters would store them, so
/// that any reader decodes them; made on the run's threads (compression is most of the cost of
/// keeping histories), stored as they are by the one writing thread (H5Dwrite_chunk).
using EncodedChunks = std::vector<std::vector<unsigned char>>;

hsize_t chunk_rows_of(const HistoryTable& h) {
  return std::max<hsize_t>(1, std::min<hsize_t>(h.n_rows(), rows_per_chunk));
}

/// Chunk `c` of `h` (its rows, zero-padded to a whole chunk), shuffled then deflated at `level`.
std::vector<unsigned char> encode_chunk(const HistoryTable& h, hsize_t c, int level) {
  const hsize_t chunk_rows = chunk_rows_of(h), n_columns = h.n_columns();
  const hsize_t first = c * chunk_rows, rows = std::min<hsize_t>(chunk_rows, h.n_rows() - first);
  const std::size_t n = chunk_rows * n_columns;
  std::vector<double> values(n, 0.0);
  std::copy_n(h.data() + first * n_columns, rows * n_columns, values.begin());
  // The shuffle filter: byte j of every element, then byte j + 1, ...
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
  std::vector<unsigned char> shuffled(n * sizeof(double));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < sizeof(double); ++j)
      shuffled[j * n + i] = bytes[i * sizeof(double) + j];
  uLongf size = compressBound(static_cast<uLong>(shuffled.size()));
  std::vector<unsigned char> out(size);
  if (compress2(out.data(), &size, shuffled.data(), static_cast<uLong>(shuffled.size()), level) !=
      Z_OK)
    throw std::runtime_error("zlib could not compress a history chunk");
  out.resize(size);
  return out;
}

/// Whether chunks encoded in memory are the file's bytes: the file type is little-endian float64.
bool native_is_file_type() { return H5Tequal(H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE) > 0; }

/// CRC-32 (zlib's) of `n` values as the file stores them, little-endian float64, continuing
/// `crc`. `little_endian`: whether memory holds them so (native_is_file_type()).
uLong values_crc32(uLong crc, const double* values, std::size_t n, bool little_endian) {
  if (little_endian) return crc32_z(crc, reinterpret_cast<const Bytef*>(values), n * sizeof(double));
  for (std::size_t i = 0; i < n; ++i) {
    unsigned char bytes[sizeof(double)];
    std::memcpy(bytes, values + i, sizeof(double));
    std::reverse(std::begin(bytes), std::end(bytes));
    crc = crc32_z(crc, bytes, sizeof(double));
  }
  return crc;
}

/// The checksum of a history's values (rows × columns, row by row), the `crc32` attribute.
std::uint32_t history_crc32(const HistoryTable& h, bool little_endian) {
  return static_cast<std::uint32_t>(
      values_crc32(crc32_z(0L, Z_NULL, 0), h.data(), h.n_rows() * h.n_columns(), little_endian));
}

void write_sample(hid_t file, const std::string& path, std::size_t index,
                  const HistoryTable& history, int level, const EncodedChunks& encoded,
                  std::uint32_t checksum) {
  const hsize_t n_rows = history.n_rows(), n_columns = history.n_columns();
  const hsize_t dims[2] = {n_rows, n_columns};
  const Id space = check_id(H5Screate_simple(2, dims, nullptr), H5Sclose, path, "create a space");
  const Id dcpl = check_id(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, path, "create a property");
  const bool has_values = n_rows > 0 && n_columns > 0;
  if (has_values) {
    const hsize_t chunk[2] = {chunk_rows_of(history), n_columns};
    check(H5Pset_chunk(dcpl, 2, chunk), path, "set the chunks");
    if (level > 0) {
      check(H5Pset_shuffle(dcpl), path, "set the shuffle filter");
      check(H5Pset_deflate(dcpl, static_cast<unsigned>(level)), path, "set the compression");
    }
  }
  const std::string name = dataset_name(index);
  const Id dataset = check_id(
      H5Dcreate2(file, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
      H5Dclose, path, "create a history dataset");
  if (has_values && !encoded.empty()) {
    for (hsize_t c = 0; c < encoded.size(); ++c) {
      const hsize_t offset[2] = {c * chunk_rows_of(history), 0};
      check(H5Dwrite_chunk(dataset, H5P_DEFAULT, 0, offset, encoded[c].size(), encoded[c].data()),
            path, "write a history chunk (disk full?)");
    }
  } else if (has_values) {
    check(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, history.data()), path,
          "write a history (disk full?)");
  }

  // Attributes: the column names (variable-length UTF-8 strings: h5py reads them as str) and
  // the index.
  const Id text = check_id(H5Tcopy(H5T_C_S1), H5Tclose, path, "create a string type");
  check(H5Tset_size(text, H5T_VARIABLE), path, "create a string type");
  check(H5Tset_cset(text, H5T_CSET_UTF8), path, "create a string type");
  std::vector<const char*> names;
  for (const std::string& c : history.columns()) names.push_back(c.c_str());
  const hsize_t n_names[1] = {names.size()};
  const Id names_space =
      check_id(H5Screate_simple(1, n_names, nullptr), H5Sclose, path, "create a space");
  const Id columns =
      check_id(H5Acreate2(dataset, "columns", text, names_space, H5P_DEFAULT, H5P_DEFAULT),
               H5Aclose, path, "create the columns attribute");
  check(H5Awrite(columns, text, names.data()), path, "write the columns attribute");
  const Id scalar = check_id(H5Screate(H5S_SCALAR), H5Sclose, path, "create a space");
  const Id index_attribute =
      check_id(H5Acreate2(dataset, "index", H5T_STD_U64LE, scalar, H5P_DEFAULT, H5P_DEFAULT),
               H5Aclose, path, "create the index attribute");
  const std::uint64_t value = index;
  check(H5Awrite(index_attribute, H5T_NATIVE_UINT64, &value), path, "write the index attribute");
  const Id checksum_attribute =
      check_id(H5Acreate2(dataset, "crc32", H5T_STD_U32LE, scalar, H5P_DEFAULT, H5P_DEFAULT),
               H5Aclose, path, "create the crc32 attribute");
  check(H5Awrite(checksum_attribute, H5T_NATIVE_UINT32, &checksum), path,
        "write the crc32 attribute");
}

}  // namespace

const char* to_string(HistoryFormat format) {
  return format == HistoryFormat::csv ? "csv" : "hdf5";
}

void write_history_file(const std::string& path, const std::vector<SampleResult>& samples,
                        int compression, int n_threads) {
  if (compression < 0 || compression > 9)
    throw PreconditionError("write_history_file", std::to_string(compression),
                            "the compression level must be 0 to 9");
  hdf5::quiet();
  // The chunks compressed first, on `n_threads` threads, with the checksum of each chunk's rows;
  // a history's checksum is theirs combined.
  const bool little_endian = native_is_file_type();
  const bool encode = compression > 0 && little_endian;
  std::vector<EncodedChunks> encoded(samples.size());
  std::vector<std::vector<uLong>> chunk_crc(samples.size());
  std::vector<std::pair<std::size_t, hsize_t>> tasks;  // (sample, chunk)
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const HistoryTable* h = samples[k].history.get();
    if (!h || h->n_rows() == 0 || h->n_columns() == 0) continue;
    const hsize_t n_chunks = (h->n_rows() + chunk_rows_of(*h) - 1) / chunk_rows_of(*h);
    chunk_crc[k].resize(n_chunks);
    if (encode) encoded[k].resize(n_chunks);
    for (hsize_t c = 0; c < n_chunks; ++c) tasks.emplace_back(k, c);
  }
  bool encode_failed = false;
#pragma omp parallel for schedule(dynamic) num_threads(std::max(1, n_threads))
  for (long t = 0; t < static_cast<long>(tasks.size()); ++t) {
    const auto [k, c] = tasks[static_cast<std::size_t>(t)];
    const HistoryTable& h = *samples[k].history;
    const hsize_t first = c * chunk_rows_of(h), rows = std::min(chunk_rows_of(h), h.n_rows() - first);
    chunk_crc[k][c] = values_crc32(crc32_z(0L, Z_NULL, 0), h.data() + first * h.n_columns(),
                                   rows * h.n_columns(), little_endian);
    if (!encode) continue;
    try {
      encoded[k][c] = encode_chunk(h, c, compression);
    } catch (const std::exception&) {
#pragma omp atomic write
      encode_failed = true;
    }
  }
  std::vector<std::uint32_t> checksum(samples.size(), 0);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (chunk_crc[k].empty()) continue;
    const HistoryTable& h = *samples[k].history;
    uLong crc = chunk_crc[k].front();
    for (hsize_t c = 1; c < chunk_crc[k].size(); ++c) {
      const hsize_t rows = std::min(chunk_rows_of(h), h.n_rows() - c * chunk_rows_of(h));
      crc = crc32_combine(crc, chunk_crc[k][c],
                          static_cast<z_off_t>(rows * h.n_columns() * sizeof(double)));
    }
    checksum[k] = static_cast<std::uint32_t>(crc);
  }
  if (encode_failed) fail(path, "zlib could not compress a history");
  const std::string temporary = path + ".partial." + std::to_string(::getpid());
  try {
    {
      const Id file =
          check_id(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                   path, "create the file (can the folder be written?)");
      for (std::size_t k = 0; k < samples.size(); ++k)
        if (samples[k].history)
          write_sample(file, path, samples[k].index, *samples[k].history, compression, encoded[k],
                       checksum[k]);
      check(H5Fflush(file, H5F_SCOPE_GLOBAL), path, "flush the file (disk full?)");
    }  // closed
    sync_file(temporary);
    std::error_code ec;
    fs::rename(temporary, path, ec);
    if (ec)
      throw InputError(path, "", "cannot rename " + temporary + " into place: " + ec.message());
    sync_folder_of(path);
  } catch (...) {
    std::error_code ec;
    fs::remove(temporary, ec);
    throw;
  }
}

std::vector<std::size_t> history_file_indices(const std::string& path) {
  hdf5::quiet();
  const Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) fail(path, "is not a readable HDF5 history file");
  H5G_info_t info{};
  check(H5Gget_info(file, &info), path, "list the file");
  std::vector<std::size_t> indices;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char name[64] = {};
    if (H5Lget_name_by_idx(file, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name,
                           H5P_DEFAULT) < 0)
      fail(path, "HDF5: cannot list the file");
    const Id dataset(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
    const Id attribute(dataset.valid() ? H5Aopen(dataset, "index", H5P_DEFAULT) : -1, H5Aclose);
    std::uint64_t index = 0;
    if (!attribute.valid() || H5Aread(attribute, H5T_NATIVE_UINT64, &index) < 0)
      fail(path, "holds /" + std::string(name) + " without an index: not a vbi history file");
    indices.push_back(index);
  }
  std::sort(indices.begin(), indices.end());
  return indices;
}

namespace {

/// The history /sample_<index> of the open file (which holds it).
HistoryTable read_sample(const Id& file, const std::string& path, std::size_t index) {
  const std::string name = dataset_name(index);
  const Id dataset =
      check_id(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose, path, "open a history");
  const Id space = check_id(H5Dget_space(dataset), H5Sclose, path, "read a shape");
  hsize_t dims[2] = {0, 0};
  if (H5Sget_simple_extent_ndims(space) != 2 || H5Sget_simple_extent_dims(space, dims, nullptr) < 0)
    fail(path, "/" + name + " is not a table of rows × columns");

  const Id attribute = check_id(H5Aopen(dataset, "columns", H5P_DEFAULT), H5Aclose, path,
                                "read the columns attribute");
  const Id text = check_id(H5Tcopy(H5T_C_S1), H5Tclose, path, "create a string type");
  check(H5Tset_size(text, H5T_VARIABLE), path, "create a string type");
  check(H5Tset_cset(text, H5T_CSET_UTF8), path, "create a string type");
  std::vector<char*> names(dims[1], nullptr);
  const Id names_space = check_id(H5Aget_space(attribute), H5Sclose, path, "read a shape");
  if (H5Sget_simple_extent_npoints(names_space) != static_cast<hssize_t>(dims[1]))
    fail(path, "/" + name + " has not one column name per column");
  check(H5Aread(attribute, text, names.data()), path, "read the column names");
  std::vector<std::string> columns(names.begin(), names.end());
  H5Dvlen_reclaim(text, names_space, H5P_DEFAULT, names.data());

  HistoryTable table(columns, dims[0]);
  std::vector<double> values(dims[0] * dims[1]);
  if (!values.empty() &&
      H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    fail(path, "/" + name + " cannot be read (damaged)");
  for (hsize_t i = 0; i < dims[0]; ++i)
    std::copy_n(values.begin() + static_cast<long>(i * dims[1]), dims[1], table.append_row());
  // A history of a vbi before the checksums has none: read as it is.
  if (H5Aexists(dataset, "crc32") > 0) {
    const Id checksum_attribute = check_id(H5Aopen(dataset, "crc32", H5P_DEFAULT), H5Aclose, path,
                                           "read the crc32 attribute");
    std::uint32_t stored = 0;
    check(H5Aread(checksum_attribute, H5T_NATIVE_UINT32, &stored), path,
          "read the crc32 attribute");
    if (stored != history_crc32(table, native_is_file_type()))
      fail(path, "/" + name + " fails its checksum (damaged)");
  }
  return table;
}

}  // namespace

HistoryTable read_history_file(const std::string& path, std::size_t index) {
  hdf5::quiet();
  const Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) fail(path, "is not a readable HDF5 history file");
  if (H5Lexists(file, dataset_name(index).c_str(), H5P_DEFAULT) <= 0)
    fail(path, "holds no history of sample " + std::to_string(index));
  return read_sample(file, path, index);
}

HistoryTable read_history(const std::string& folder, std::size_t index) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(folder) / "histories", ec))
    if (entry.path().extension() == ".h5") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  hdf5::quiet();
  const std::string name = dataset_name(index);
  // A sample run again (after a kill, or because its kept history was damaged) is in two files:
  // the first copy that passes its checksum.
  std::optional<InputError> damaged;
  for (const std::string& path : files) {
    const Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file.valid() || H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) continue;
    try {
      return read_sample(file, path, index);  // the file already open, not opened again
    } catch (const InputError& e) {
      if (!damaged) damaged = e;
    }
  }
  if (damaged) throw *damaged;
  throw InputError(folder, std::to_string(index),
                   "no kept history of this sample in its histories/ (was "
                   "ensemble.keep_histories true, with ensemble.history_format hdf5?)");
}

KeptHistories kept_histories(const std::vector<std::string>& folders, std::size_t n_samples) {
  KeptHistories kept;
  kept.intact.assign(n_samples, false);
  hdf5::quiet();
  for (const std::string& folder : folders) {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(fs::path(folder) / "histories", ec))
      if (entry.path().extension() == ".h5" &&
          entry.path().filename().string().find(".partial.") == std::string::npos)
        files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    for (const std::string& path : files) {
      std::vector<std::size_t> indices;
      try {
        indices = history_file_indices(path);
      } catch (const InputError& e) {
        kept.unreadable.push_back(e.what());
        continue;
      }
      const Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
      for (std::size_t index : indices) {
        if (index >= n_samples || kept.intact[index]) continue;
        try {
          read_sample(file, path, index);
          kept.intact[index] = true;
          kept.damaged.erase(index);
        } catch (const InputError& e) {
          kept.damaged.emplace(index, e.what());
        }
      }
    }
  }
  return kept;
}

std::size_t gather_histories(const std::vector<std::string>& folders, const std::string& out) {
  const fs::path target = fs::path(out) / "histories";
  std::size_t n_files = 0;
  for (std::size_t k = 0; k < folders.size(); ++k) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(fs::path(folders[k]) / "histories", ec)) {
      const std::string name = entry.path().filename().string();
      const std::string extension = entry.path().extension().string();
      if (name.find(".partial.") == std::string::npos &&
          (extension == ".h5" || extension == ".csv"))
        files.push_back(entry.path());
    }
    if (files.empty()) continue;
    fs::create_directories(target, ec);
    if (ec) throw InputError("--out", out, "cannot create its histories/ folder: " + ec.message());
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
      const std::string name = file.filename().string();
      const fs::path to =
          target / (file.extension() == ".h5" ? "part" + std::to_string(k + 1) + "." + name : name);
      if (fs::exists(to, ec)) continue;  // a CSV history of a sample found twice
      fs::create_hard_link(file, to, ec);
      if (ec) fs::copy_file(file, to, ec);
      if (ec) throw InputError("--out", out, "cannot copy " + file.string() + ": " + ec.message());
      ++n_files;
    }
  }
  return n_files;
}

HistoryStoreWriter::HistoryStoreWriter(const std::string& folder, const std::string& writer,
                                       int session, const HistoryOptions& options)
    : folder_((fs::path(folder) / "histories").string()),
      prefix_(writer + "." + std::to_string(session) + "."),
      format_(options.format),
      compression_(options.compression),
      n_threads_(options.n_threads > 0 ? options.n_threads : omp_get_max_threads()) {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) throw InputError("--out", folder, "cannot create its histories/ folder: " + ec.message());
  // What a killed writer of this name left half-written (this process holds the folder's lock).
  for (const auto& entry : fs::directory_iterator(folder_, ec)) {
    const std::string file = entry.path().filename().string();
    if (file.rfind(writer + ".", 0) == 0 && file.find(".partial.") != std::string::npos)
      fs::remove(entry.path(), ec);
  }
}

void HistoryStoreWriter::append(const std::vector<SampleResult>& chunk) {
  if (format_ == HistoryFormat::csv) {
    for (const SampleResult& s : chunk)
      if (s.history)
        write_csv(*s.history,
                  (fs::path(folder_) / ("sample_" + std::to_string(s.index) + ".csv")).string());
    return;
  }
  if (std::none_of(chunk.begin(), chunk.end(), [](const SampleResult& s) { return s.history; }))
    return;
  write_history_file((fs::path(folder_) / (prefix_ + std::to_string(++n_files_) + ".h5")).string(),
                     chunk, compression_, n_threads_);
}

}  // namespace vbi
