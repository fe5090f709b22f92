// Golden outputs: the cases of tests/golden/cases.txt re-run with this build must write the
// reference files of tests/golden/<case>/ within the tolerance each case states
// (tests/golden/README.md): text fields and integers exactly, a real number within the stated
// fraction of its column's largest |value|. The references were written by one build; another
// compiler, `-march` or a regrouped sum moves the numbers at rounding level, which is no change of
// the results, while any change of a result at the scale of its signal fails. history.csv may
// have columns the reference lacks (probes added since).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "../support/output_comparison.hpp"
#include "../support/run_vbi.hpp"

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

TEST_CASE("golden: outputs match the references within their stated tolerances", "[app][golden]") {
  const std::string dir = std::string(VBI_SOURCE_DIR) + "/tests/golden/";
  const std::string cases_text = vbi::test::read_file(dir + "cases.txt");
  REQUIRE(!cases_text.empty());
  std::istringstream cases(cases_text);
  std::string line;
  int n_cases = 0;
  while (std::getline(cases, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> parts;
    std::istringstream fields(line);
    std::string part;
    while (std::getline(fields, part, '|')) parts.push_back(trim(part));
    REQUIRE(parts.size() == 4);
    const std::string& name = parts[0];
    const auto tolerances = vbi::test::ColumnTolerances::parse(parts[3]);
    REQUIRE(tolerances.largest() < 0.05);  // beyond a few percent a golden would compare nothing
    const std::string out = "golden_" + name;
    REQUIRE(std::system(("rm -rf " + out).c_str()) == 0);
    INFO(name << ": vbi " << parts[1]);
    const auto r = vbi::test::run_vbi(parts[1] + " --out " + out);
    REQUIRE(r.status == 0);
    std::istringstream files(parts[2]);
    std::string file;
    while (files >> file) {
      INFO(file << " (tolerances " << parts[3] << ")");
      const std::string expected = vbi::test::read_file(dir + name + "/" + file);
      const std::string actual = vbi::test::read_file(out + "/" + file);
      REQUIRE(!expected.empty());
      if (ends_with(file, ".csv")) {
        const auto result =
            vbi::test::compare_csv(expected, actual, tolerances, file == "history.csv");
        INFO(result.report());
        CHECK(result.same());
      } else if (ends_with(file, ".json")) {
        const auto result = vbi::test::compare_json(expected, actual, tolerances);
        INFO(result.report());
        CHECK(result.same());
      } else {
        CHECK(actual == expected);  // prose (answer.md): every word and number as written
      }
    }
    REQUIRE(std::system(("rm -rf " + out).c_str()) == 0);
    ++n_cases;
  }
  CHECK(n_cases == 5);
}
