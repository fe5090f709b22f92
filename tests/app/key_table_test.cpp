// The key table of docs/interface.md, the one reference of the keys, is generated from the
// parameter declarations (`vbi --help-keys=markdown`); this test fails when the document and the
// declarations differ.
#include <catch2/catch.hpp>
#include <string>

#include "../support/run_vbi.hpp"
#include "vbi/io/parameters.hpp"

namespace {

/// The text between the marker lines `<!-- keys:begin ...-->` and `<!-- keys:end -->`.
std::string generated_block(const std::string& document) {
  const std::string begin = "<!-- keys:begin";
  const auto b = document.find(begin);
  const auto e = document.find("<!-- keys:end -->");
  if (b == std::string::npos || e == std::string::npos || e < b) return "(no keys block)";
  const auto start = document.find('\n', b) + 1;
  return document.substr(start, e - start);
}

}  // namespace

TEST_CASE("docs/interface.md lists exactly the declared keys", "[app][docs]") {
  const std::string table = vbi::parameter_table_markdown();
  const auto r = vbi::test::run_vbi("--help-keys=markdown");
  REQUIRE(r.status == 0);
  CHECK(r.out == table);
  INFO("docs/interface.md: regenerate the block with `build/release/vbi --help-keys=markdown`");
  CHECK(generated_block(vbi::test::read_file(std::string(VBI_SOURCE_DIR) + "/docs/interface.md")) ==
        table);
  // Every declared key appears in the table with its default.
  for (const vbi::ParameterInfo& info : vbi::parameter_infos())
    CHECK(table.find("| `" + info.key + "` |") != std::string::npos);
}
