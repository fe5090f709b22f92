// Golden outputs: the cases of tests/golden/cases.txt re-run with this build must write the same
// bytes as vbi 0.1.0 wrote before the parameters refactor (issue 9): every output of the seed
// study's commands (history, PSDs, ensemble samples, PSD quantiles, summary without its wall
// time) is unchanged by the restructuring. history.csv is compared column by column (columns
// added since, bridge_quarter_*, are allowed); every other file byte for byte.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/run_vbi.hpp"

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

/// The columns of a CSV as text, by header name.
std::vector<std::pair<std::string, std::vector<std::string>>> csv_columns(const std::string& text) {
  std::vector<std::pair<std::string, std::vector<std::string>>> columns;
  std::istringstream in(text);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string field;
    std::size_t j = 0;
    while (std::getline(fields, field, ',')) {
      if (header)
        columns.push_back({field, {}});
      else if (j < columns.size())
        columns[j].second.push_back(field);
      ++j;
    }
    header = false;
  }
  return columns;
}

std::string without_wall_time(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("\"wall_time_s\"") == std::string::npos) out += line + "\n";
  return out;
}

}  // namespace

TEST_CASE("golden: outputs are byte-identical to the pre-refactor reference", "[app][golden]") {
  const std::string dir = std::string(VBI_SOURCE_DIR) + "/tests/golden/";
  std::ifstream cases(dir + "cases.txt");
  REQUIRE(cases);
  std::string line;
  int n_cases = 0;
  while (std::getline(cases, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> parts;
    std::istringstream fields(line);
    std::string part;
    while (std::getline(fields, part, '|')) parts.push_back(trim(part));
    REQUIRE(parts.size() == 3);
    const std::string& name = parts[0];
    const std::string out = "golden_" + name;
    std::system(("rm -rf " + out).c_str());
    INFO(name << ": vbi " << parts[1]);
    const auto r = vbi::test::run_vbi(parts[1] + " --out " + out);
    REQUIRE(r.status == 0);
    std::istringstream files(parts[2]);
    std::string file;
    while (files >> file) {
      INFO(file);
      std::string expected = vbi::test::read_file(dir + name + "/" + file);
      std::string actual = vbi::test::read_file(out + "/" + file);
      if (file == "summary.json") actual = without_wall_time(actual);
      CHECK(!expected.empty());
      if (file == "history.csv") {
        // Columns added since the reference (the quarter-span probes) are allowed; every
        // reference column must be there with the same bytes.
        const auto now = csv_columns(actual);
        for (const auto& [name, values] : csv_columns(expected)) {
          INFO("column " << name);
          bool found = false;
          for (const auto& [now_name, now_values] : now)
            if (now_name == name) {
              found = true;
              CHECK(now_values == values);
            }
          CHECK(found);
        }
      } else {
        CHECK(actual == expected);
      }
    }
    std::system(("rm -rf " + out).c_str());
    ++n_cases;
  }
  CHECK(n_cases == 5);
}
