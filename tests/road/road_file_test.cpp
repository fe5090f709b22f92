// Measured road profiles: the CSV reader (road/road_file) and the library's resampling
// (road/measured_profile), with the errors as a user sees them (InputError naming road.file).
#include "vbi/road/road_file.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/input_error.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/road/measured_profile.hpp"

using vbi::test::input_error_key;

namespace {

class TempFile {
 public:
  TempFile(const std::string& name, const std::string& content)
      : path_(std::filesystem::temp_directory_path() / ("vbi_road_test_" + name)) {
    std::ofstream(path_) << content;
  }
  ~TempFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

/// The reader and the resampling together, as vbi run uses them.
vbi::SampledProfile read_profile_file(const std::string& path, double x0, double x1, double dx) {
  try {
    return vbi::resample(vbi::read_road_file(path), x0, x1, dx);
  } catch (const vbi::XyFileError& e) {
    throw vbi::InputError("road.file", path, e.what());
  } catch (const vbi::SpecError& e) {
    throw vbi::with_key(e);
  }
}

}  // namespace

TEST_CASE("read_profile_file resamples a non-uniform CSV", "[road]") {
  // r = 0.001 + 0.002 x is linear, so any resampling of it is exact.
  const TempFile file("good.csv",
                      "x_m,elevation_m\r\n-1.0,-0.001\r\n0.3,0.0016\n\n2.0, 0.005\n 7.5 ,0.016\n");
  const vbi::SampledProfile p = read_profile_file(file.path(), -0.5, 7.0, 0.1);
  CHECK(p.x_begin() == -0.5);
  CHECK(p.dx() == Approx(0.1).epsilon(1e-12));  // 7.5 m is a multiple of 0.1 m
  CHECK(p.n_samples() == 76);
  CHECK(p.x_end() == Approx(7.0).epsilon(1e-12));
  for (std::size_t i = 0; i < p.n_samples(); ++i) {
    const double x = p.x_begin() + static_cast<double>(i) * p.dx();
    CHECK(p.elevations()[i] == Approx(0.001 + 0.002 * x).margin(1e-15));
  }
  // A range that is not a multiple of dx: the spacing shrinks so the grid ends at x_end.
  const vbi::SampledProfile q = read_profile_file(file.path(), 0.0, 1.0, 0.3);
  CHECK(q.n_samples() == 5);
  CHECK(q.dx() == Approx(0.25).epsilon(1e-14));
  CHECK(q.elevations().back() == Approx(0.003).epsilon(1e-12));
  // The file's own end points are usable.
  CHECK_NOTHROW(read_profile_file(file.path(), -1.0, 7.5, 0.5));
}

TEST_CASE("read_profile_file errors name road.file, the path and the line", "[road]") {
  const auto check_error = [](const std::string& name, const std::string& content,
                              const std::string& expected) {
    const TempFile file(name, content);
    INFO(name);
    try {
      read_profile_file(file.path(), 0.0, 10.0, 0.1);
      FAIL("no exception");
    } catch (const vbi::InputError& e) {
      CHECK(e.key() == "road.file");
      const std::string what = e.what();
      INFO(what);
      CHECK(what.find(file.path()) != std::string::npos);
      CHECK(what.find(expected) != std::string::npos);
    }
  };
  check_error("unsorted.csv", "x_m,elevation_m\n0,0\n5,0.001\n4,0.002\n10,0\n",
              "line 4: x_m = 4 is not greater than the previous x_m = 5");
  check_error("repeated.csv", "x_m,elevation_m\n0,0\n5,0.001\n5,0.002\n10,0\n", "line 4");
  check_error("nan.csv", "x_m,elevation_m\n0,0\n5,nan\n10,0\n",
              "line 3: elevation_m 'nan' is not finite");
  check_error("inf.csv", "x_m,elevation_m\n0,0\ninf,0\n", "line 3: x_m 'inf' is not finite");
  check_error("text.csv", "x_m,elevation_m\n0,0\n5,1e-3mm\n10,0\n", "line 3: elevation_m '1e-3mm'");
  check_error("fields.csv", "x_m,elevation_m\n0,0\n5,0,1\n10,0\n", "line 3: expected two");
  check_error("short.csv", "x_m,elevation_m\n0,0\n9.5,0\n",
              "covers [0, 9.5] m, but the run needs [0, 10] m");
  check_error("late.csv", "x_m,elevation_m\n0.5,0\n20,0\n", "covers [0.5, 20] m");
  check_error("header.csv", "x,elevation\n0,0\n10,0\n", "line 1: the header is 'x,elevation'");
  check_error("noheader.csv", "0,0\n10,0\n", "line 1: the header");
  check_error("empty.csv", "", "the file is empty");
  check_error("onlyheader.csv", "x_m,elevation_m\n", "covers no data");

  const std::string missing =
      (std::filesystem::temp_directory_path() / "vbi_road_test_does_not_exist.csv").string();
  CHECK(input_error_key([&] { read_profile_file(missing, 0.0, 10.0, 0.1); }) == "road.file");
  const TempFile ok("ok.csv", "x_m,elevation_m\n0,0\n10,0\n");
  // dx and the range come from the library (checked keys, the vehicle's path): preconditions.
  CHECK_THROWS_AS(read_profile_file(ok.path(), 0.0, 10.0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(read_profile_file(ok.path(), 5.0, 5.0, 0.1), std::invalid_argument);
}
