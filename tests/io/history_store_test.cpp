// Kept histories (io/history_store): a chunk's histories read back bit for bit with their column
// names, at any compression level (chunks deflated on several threads and written as they are);
// a sample without a history (failed) is not written; the file appears whole or not at
// all; `vbi merge`'s gathering names the parts' files apart; and a study that keeps histories
// records, in its parallel run, exactly what a serial rerun of each sample records. A history
// whose stored bytes were overwritten fails its checksum: never read as a history.
#include "vbi/io/history_store.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "vbi/core/error.hpp"
#include "vbi/io/study_parameters.hpp"

namespace fs = std::filesystem;
using namespace vbi;

namespace {

fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Sample `index`: rows × 3 columns of values that use every bit of a double, NaN in one cell.
SampleResult sample_with_history(std::size_t index, std::size_t rows) {
  SampleResult r;
  r.index = index;
  r.status = SampleStatus::ok;
  auto h = std::make_shared<HistoryTable>(std::vector<std::string>{"t", "axle1_acc", "büro"}, rows);
  for (std::size_t i = 0; i < rows; ++i) {
    double* row = h->append_row();
    row[0] = 1e-3 * static_cast<double>(i);
    row[1] = std::sin(0.37 * static_cast<double>(i * (index + 1))) / 3.0;
    row[2] = i == 5 ? std::numeric_limits<double>::quiet_NaN() : std::ldexp(1.0, -1060 + int(i % 30));
  }
  r.history = h;
  return r;
}

bool same_table(const HistoryTable& a, const HistoryTable& b) {
  if (a.columns() != b.columns() || a.n_rows() != b.n_rows()) return false;
  for (std::size_t i = 0; i < a.n_rows(); ++i)
    for (std::size_t j = 0; j < a.n_columns(); ++j)
      if (!(a(i, j) == b(i, j) || (std::isnan(a(i, j)) && std::isnan(b(i, j))))) return false;
  return true;
}

}  // namespace

TEST_CASE("history store: a chunk's histories read back exactly, failed samples left out",
          "[io]") {
  const fs::path dir = fresh_folder("vbi_history_store_test");
  // 2 500 rows: three compressed chunks of 1 024 rows, the last one partial.
  std::vector<SampleResult> chunk{sample_with_history(7, 2500), sample_with_history(3, 10),
                                  sample_with_history(12, 0)};
  SampleResult failed;
  failed.index = 5;
  failed.status = SampleStatus::failed;
  chunk.push_back(failed);
  const std::string path = (dir / "a.h5").string();
  write_history_file(path, chunk);
  CHECK(history_file_indices(path) == std::vector<std::size_t>{3, 7, 12});
  for (std::size_t k : {0, 1, 2}) {
    INFO("sample " << chunk[k].index);
    CHECK(same_table(read_history_file(path, chunk[k].index), *chunk[k].history));
  }
  CHECK_THROWS_WITH(read_history_file(path, 5), Catch::Contains("holds no history of sample 5"));
  // Nothing but the file itself: no temporary left behind.
  std::size_t n_files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n_files;
  CHECK(n_files == 1);
  // Uncompressed and at the highest level, the chunks encoded on 2 threads: the same values.
  for (int level : {0, 9}) {
    const std::string other = (dir / ("level" + std::to_string(level) + ".h5")).string();
    write_history_file(other, chunk, level, 2);
    for (std::size_t k : {0, 1, 2}) {
      INFO("level " << level << ", sample " << chunk[k].index);
      CHECK(same_table(read_history_file(other, chunk[k].index), *chunk[k].history));
    }
    fs::remove(other);
  }
  CHECK_THROWS_AS(write_history_file(path + "x", chunk, 10, 1), PreconditionError);
  // An unwritable place: one line naming the file, and nothing written.
  CHECK_THROWS_AS(write_history_file((dir / "no" / "b.h5").string(), chunk), InputError);
  CHECK_FALSE(fs::exists(dir / "no"));
}

TEST_CASE("history store: the writer's files, the folder lookup and merge's gathering", "[io]") {
  const fs::path one = fresh_folder("vbi_history_store_one"), two = fresh_folder("vbi_history_store_two");
  const fs::path out = fresh_folder("vbi_history_store_out");
  {
    // What a killed writer of this name left: removed; another writer's is not touched.
    fs::create_directories(one / "histories");
    std::ofstream(one / "histories" / "main.1.3.h5.partial.99") << "half";
    std::ofstream(one / "histories" / "rank1.1.1.h5.partial.98") << "half";
    HistoryStoreWriter w(one.string(), "main", 2, HistoryOptions{HistoryFormat::hdf5, 1, 2});
    CHECK_FALSE(fs::exists(one / "histories" / "main.1.3.h5.partial.99"));
    CHECK(fs::exists(one / "histories" / "rank1.1.1.h5.partial.98"));
    fs::remove(one / "histories" / "rank1.1.1.h5.partial.98");
    w.append({sample_with_history(1, 4)});
    w.append({sample_with_history(2, 4), sample_with_history(4, 4)});
    CHECK(fs::exists(one / "histories" / "main.2.1.h5"));
    CHECK(fs::exists(one / "histories" / "main.2.2.h5"));
  }
  HistoryStoreWriter(two.string(), "main", 1, HistoryOptions{HistoryFormat::hdf5, 1, 2}).append({sample_with_history(3, 6)});
  CHECK(same_table(read_history(one.string(), 4), *sample_with_history(4, 4).history));
  CHECK_THROWS_WITH(read_history(one.string(), 3), Catch::Contains("no kept history"));
  CHECK(gather_histories({one.string(), two.string()}, out.string()) == 3);
  CHECK(fs::exists(out / "histories" / "part1.main.2.1.h5"));
  CHECK(fs::exists(out / "histories" / "part2.main.1.1.h5"));
  for (std::size_t i : {1, 2, 4}) CHECK(same_table(read_history(out.string(), i), *sample_with_history(i, 4).history));
  CHECK(same_table(read_history(out.string(), 3), *sample_with_history(3, 6).history));
  // The CSV format: one file a sample.
  HistoryStoreWriter(two.string(), "main", 2, HistoryOptions{HistoryFormat::csv, 1, 1}).append({sample_with_history(9, 3)});
  CHECK(fs::exists(two / "histories" / "sample_9.csv"));
}

TEST_CASE("kept histories: the parallel run records what a serial rerun of each sample does",
          "[io][study]") {
  Config c;
  for (const auto& [k, v] : std::vector<std::pair<std::string, std::string>>{
           {"road.profile", "iso8608"}, {"vehicle.model", "half_car"}, {"vehicle.start", "-3"},
           {"ensemble.damping_ratios", "0,0.05"}, {"ensemble.profiles", "5"},
           {"ensemble.noise", "0.01"}, {"ensemble.keep_histories", "true"}})
    c.set(k, v);
  const StudyInput in = read_study(c);
  const Study study = make_study(in);
  std::vector<std::size_t> all(study.plan().n_samples());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  std::vector<SampleResult> results;
  const std::atomic<bool> stop{false};
  study.run(all, 2, [&](std::vector<SampleResult>& chunk) {
    for (auto& r : chunk) results.push_back(r);
  }, stop);
  REQUIRE(results.size() == 10);
  for (const SampleResult& r : results) {
    INFO("sample " << r.index);
    REQUIRE(r.status == SampleStatus::ok);
    REQUIRE(r.history);
    HistoryTable serial({}, 0);
    study.run_sample(r.index, &serial);
    CHECK(same_table(*r.history, serial));
    CHECK(r.history->columns().front() == "t");
    CHECK((*r.history)(0, 0) == 0.0);  // from t = 0, the approach included
  }
}

TEST_CASE("history store: a history whose bytes were overwritten fails its checksum", "[io]") {
  const fs::path dir = fresh_folder("vbi_history_damage_test");
  fs::create_directories(dir / "histories");
  const std::string path = (dir / "histories" / "main.1.1.h5").string();
  // Stored plain, so that the bytes of a value can be found: row 1 500 (the second chunk).
  write_history_file(path, {sample_with_history(7, 2500), sample_with_history(3, 10)}, 0, 2);
  CHECK(kept_histories({dir.string()}, 10).intact ==
        std::vector<bool>{false, false, false, true, false, false, false, true, false, false});
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const double value = (*sample_with_history(7, 2500).history)(1500, 1), other = 0.25;
  const std::string pattern(reinterpret_cast<const char*>(&value), sizeof value);
  const std::size_t at = bytes.find(pattern);
  REQUIRE(at != std::string::npos);
  REQUIRE(bytes.find(pattern, at + 1) == std::string::npos);
  {
    std::fstream out(path, std::ios::binary | std::ios::in | std::ios::out);
    out.seekp(static_cast<std::streamoff>(at));
    out.write(reinterpret_cast<const char*>(&other), sizeof other);
  }
  CHECK_THROWS_WITH(read_history_file(path, 7),
                    Catch::Contains("main.1.1.h5") && Catch::Contains("/sample_7 fails its checksum"));
  CHECK_THROWS_WITH(read_history(dir.string(), 7), Catch::Contains("/sample_7 fails its checksum"));
  CHECK(same_table(read_history_file(path, 3), *sample_with_history(3, 10).history));
  KeptHistories kept = kept_histories({dir.string()}, 10);
  CHECK(kept.intact[3]);
  CHECK_FALSE(kept.intact[7]);
  REQUIRE(kept.damaged.count(7) == 1);
  CHECK_THAT(kept.damaged.at(7), Catch::Contains("/sample_7 fails its checksum"));
  // The sample run again into a later file: that copy is read, and counts as intact.
  write_history_file((dir / "histories" / "main.2.1.h5").string(), {sample_with_history(7, 2500)});
  CHECK(same_table(read_history(dir.string(), 7), *sample_with_history(7, 2500).history));
  kept = kept_histories({dir.string()}, 10);
  CHECK(kept.intact[7]);
  CHECK(kept.damaged.empty());
  fs::remove_all(dir);
}
