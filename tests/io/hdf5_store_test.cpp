// The spectra store (io/hdf5_store): rows read back bit for bit, in any order and across the
// chunk boundaries of the file; a store whose writer was killed without closing it still reads
// up to its last flushed chunk; a file of other signals or bins is refused naming the path; a
// chunk whose bytes were overwritten fails its checksum and is never read as spectra.
#include "vbi/io/hdf5_store.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "vbi/core/error.hpp"

namespace fs = std::filesystem;

namespace {

vbi::SampleResult sample(std::size_t index, std::size_t n_bins, bool ok = true) {
  vbi::SampleResult r;
  r.index = index;
  r.status = ok ? vbi::SampleStatus::ok : vbi::SampleStatus::failed;
  r.psd.resize(2);
  // Signal 0 on every bin; signal 1 does not apply to odd indices (empty).
  for (std::size_t b = 0; b < n_bins; ++b)
    r.psd[0].push_back(std::ldexp(1.0 + index, -static_cast<int>(b)) / 3.0);
  if (index % 2 == 0)
    for (std::size_t b = 0; b < n_bins; ++b) r.psd[1].push_back(std::sqrt(index + 0.1 * b));
  return r;
}

}  // namespace

TEST_CASE("spectra store: rows read back exactly, NaN where a sample has none", "[io]") {
  // Plain (the default) and shuffle + deflate 4 (ensemble.spectra_compression) alike.
  const int compression = GENERATE(0, 4);
  const fs::path dir = fs::temp_directory_path() / "vbi_hdf5_store_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "s.h5").string();
  const std::size_t n_bins = 7;
  const std::vector<double> f{0, 1, 2, 3, 4, 5, 6};
  CHECK_THROWS_AS(vbi::SpectraWriter(path, {"a", "b"}, f, 64, 10), vbi::PreconditionError);
  {
    vbi::SpectraWriter w(path, {"a", "b"}, f, 64, compression);
    // 150 rows in chunks of 50 (the file's chunks are 64 rows), indices out of order.
    for (std::size_t c = 0; c < 3; ++c) {
      std::vector<vbi::SampleResult> chunk;
      for (std::size_t k = 0; k < 50; ++k)
        chunk.push_back(sample(1000 - (50 * c + k), n_bins, k != 7));
      CHECK(w.append(chunk) == 50 * c);
    }
    CHECK(w.n_rows() == 150);
    // An existing file is never overwritten.
    CHECK_THROWS_AS(vbi::SpectraWriter(path, {"a", "b"}, f), vbi::InputError);
  }
  vbi::SpectraReader r(path, {"a", "b"}, n_bins);
  REQUIRE(r.n_rows() == 150);
  const std::vector<std::uint64_t> index = r.indices();
  for (std::uint64_t row : {149u, 0u, 64u, 63u, 128u, 7u, 57u}) {
    const std::size_t i = index[row];
    CHECK(i == 1000 - row);
    const bool ok = row % 50 != 7;
    const vbi::SampleResult expected = sample(i, n_bins);
    const std::vector<double> a = r.row(row, 0);
    const std::vector<double> b = r.row(row, 1);
    for (std::size_t k = 0; k < n_bins; ++k) {
      if (ok)
        CHECK(a[k] == expected.psd[0][k]);  // bit for bit
      else
        CHECK(std::isnan(a[k]));  // a failed sample has no spectra
      if (ok && i % 2 == 0)
        CHECK(b[k] == expected.psd[1][k]);
      else
        CHECK(std::isnan(b[k]));
    }
  }
  CHECK_THROWS_AS(r.row(150, 0), vbi::InputError);
  CHECK_THROWS_WITH(vbi::SpectraReader(path, {"a", "c"}, n_bins), Catch::Contains("/psd/c"));
  CHECK_THROWS_WITH(vbi::SpectraReader(path, {"a", "b"}, 8), Catch::Contains("frequency bins"));
  CHECK_THROWS_WITH(vbi::SpectraReader((dir / "none.h5").string(), {"a"}, 1),
                    Catch::Contains("none.h5"));
  fs::remove_all(dir);
}

TEST_CASE("spectra store: ensemble.spectra_compression compresses, 0 stores plain", "[io]") {
  const fs::path dir = fs::temp_directory_path() / "vbi_hdf5_compression_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<double> f(200);
  for (std::size_t b = 0; b < f.size(); ++b) f[b] = static_cast<double>(b);
  std::vector<vbi::SampleResult> rows;
  for (std::size_t i = 0; i < 256; i += 2) rows.push_back(sample(i, f.size()));
  std::uintmax_t size[2] = {};
  for (const int level : {0, 4}) {
    const std::string path = (dir / ("level" + std::to_string(level) + ".h5")).string();
    {
      vbi::SpectraWriter w(path, {"a", "b"}, f, 64, level);
      w.append(rows);
    }
    size[level > 0] = fs::file_size(path);
  }
  // Signal a's rows (1 + i)/3 · 2^-b share their mantissa along a row: shuffled, they deflate to
  // a fraction. 128 rows × 2 signals × 200 bins are 410 kB plain.
  CHECK(size[0] > 128 * 2 * 200 * 8);
  CHECK(size[1] < size[0] / 2);
  fs::remove_all(dir);
}

TEST_CASE("spectra store: a writer killed without closing leaves its flushed rows readable",
          "[io]") {
  const fs::path dir = fs::temp_directory_path() / "vbi_hdf5_kill_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "k.h5").string();
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {  // write two chunks, then die as kill -9 would: no destructor, no close
    vbi::SpectraWriter w(path, {"a", "b"}, {0, 1, 2});
    w.append({sample(3, 3), sample(4, 3)});
    w.append({sample(5, 3)});
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  vbi::SpectraReader r(path, {"a", "b"}, 3);
  REQUIRE(r.n_rows() == 3);
  CHECK(r.indices() == std::vector<std::uint64_t>{3, 4, 5});
  CHECK(r.row(2, 0) == sample(5, 3).psd[0]);
  fs::remove_all(dir);
}

TEST_CASE("spectra store: overwritten bytes of a row fail its chunk's checksum, never read",
          "[io]") {
  const fs::path dir = fs::temp_directory_path() / "vbi_hdf5_damage_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "d.h5").string();
  const std::size_t n_bins = 7;
  {
    vbi::SpectraWriter w(path, {"a", "b"}, {0, 1, 2, 3, 4, 5, 6}, 64, 0);
    std::vector<vbi::SampleResult> rows;
    for (std::size_t i = 0; i < 150; ++i) rows.push_back(sample(i, n_bins));
    w.append(rows);
  }
  {
    vbi::SpectraReader r(path, {"a", "b"}, n_bins);
    CHECK(r.checksummed());
    CHECK(r.damaged_rows().empty());
  }
  // The bytes of row 70's value at bin 3 of signal b (stored plain), overwritten by those of 1.0:
  // still a number, another one.
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const double value = sample(70, n_bins).psd[1][3], one = 1.0;
  const std::string pattern(reinterpret_cast<const char*>(&value), sizeof value);
  const std::size_t at = bytes.find(pattern);
  REQUIRE(at != std::string::npos);
  REQUIRE(bytes.find(pattern, at + 1) == std::string::npos);
  {
    std::fstream out(path, std::ios::binary | std::ios::in | std::ios::out);
    out.seekp(static_cast<std::streamoff>(at));
    out.write(reinterpret_cast<const char*>(&one), sizeof one);
  }
  vbi::SpectraReader r(path, {"a", "b"}, n_bins);
  // The chunk of rows 64-127 fails; the others read as they were written.
  CHECK(r.damaged_rows() == std::vector<std::pair<std::uint64_t, std::uint64_t>>{{64, 128}});
  CHECK_THROWS_WITH(r.row(70, 1), Catch::Contains("d.h5") &&
                                      Catch::Contains("rows 64-127 of /psd/b fail their checksum"));
  CHECK(r.row(62, 1) == sample(62, n_bins).psd[1]);
  CHECK(r.row(128, 1) == sample(128, n_bins).psd[1]);
  CHECK(r.row(70, 0) == sample(70, n_bins).psd[0]);  // signal a's chunk is intact
  CHECK(r.indices().size() == 150);
  fs::remove_all(dir);
}
