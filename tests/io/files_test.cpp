// Atomic output files: the whole new file or the old one, never a partial; errors name the path
// and the system's reason.
#include "vbi/io/files.hpp"

#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vbi/core/error.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool has_partial(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().find("partial") != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("files: a write replaces the old file whole and leaves no temporary", "[io]") {
  const fs::path dir = fs::temp_directory_path() / "vbi_files_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "run.json").string();
  vbi::write_file_atomically(path, "old\n");
  vbi::write_file_atomically(path, "new\n");
  CHECK(slurp(path) == "new\n");
  CHECK_FALSE(has_partial(dir));

  vbi::HistoryTable table({"t", "x"}, 3);
  for (int i = 0; i < 3; ++i) {
    double* row = table.append_row();
    row[0] = 0.1 * i;
    row[1] = 1.0 / 3.0;
  }
  vbi::write_csv(table, (dir / "h.csv").string());
  CHECK(slurp(dir / "h.csv") ==
        "t,x\n0,0.3333333333333333\n0.1,0.3333333333333333\n0.2,0.3333333333333333\n");
  fs::remove_all(dir);
}

TEST_CASE("files: a write that cannot happen names the path and the reason", "[io]") {
  const fs::path missing = fs::temp_directory_path() / "vbi_no_such_folder" / "run.json";
  try {
    vbi::write_file_atomically(missing.string(), "x");
    FAIL("no exception");
  } catch (const vbi::InputError& e) {
    CHECK(e.key() == missing.string());
    CHECK_THAT(e.what(), Catch::Contains("No such file or directory"));
  }
}

TEST_CASE("atomic files: a link is written through, a device or FIFO in place, never replaced",
          "[io]") {
  const fs::path dir = fs::temp_directory_path() / "vbi_files_links_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A link to a regular file: the target gets the new text, the link stays a link.
  {
    std::ofstream(dir / "real.csv") << "old\n";
  }
  fs::create_symlink("real.csv", dir / "link.csv");
  vbi::write_file_atomically((dir / "link.csv").string(), "new\n");
  CHECK(fs::is_symlink(fs::symlink_status(dir / "link.csv")));
  CHECK(slurp(dir / "real.csv") == "new\n");
  // A dangling link: its target is created.
  fs::create_symlink("made.csv", dir / "dangling.csv");
  vbi::write_file_atomically((dir / "dangling.csv").string(), "made\n");
  CHECK(fs::is_symlink(fs::symlink_status(dir / "dangling.csv")));
  CHECK(slurp(dir / "made.csv") == "made\n");
  // A character device: written in place, still a device (as root this was replaced by a file).
  vbi::write_file_atomically("/dev/null", "nothing\n");
  CHECK(fs::is_character_file(fs::status("/dev/null")));
  // A FIFO no process reads: refused at once (an open would block), left as it was.
  REQUIRE(::mkfifo((dir / "pipe").c_str(), 0644) == 0);
  CHECK_THROWS_WITH(vbi::write_file_atomically((dir / "pipe").string(), "x"),
                    Catch::Contains("is a FIFO no process reads"));
  CHECK(fs::is_fifo(fs::status(dir / "pipe")));
  // A folder: refused.
  fs::create_directories(dir / "folder");
  CHECK_THROWS_WITH(vbi::write_file_atomically((dir / "folder").string(), "x"),
                    Catch::Contains("is a folder, not a file to write"));
  CHECK(fs::is_directory(dir / "folder"));
  // No temporary is left anywhere.
  for (const auto& e : fs::directory_iterator(dir))
    CHECK(e.path().filename().string().find(".partial.") == std::string::npos);
  fs::remove_all(dir);
}
