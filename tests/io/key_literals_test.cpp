// The library names a refused parameter by its key (SpecError::key), spelt where the check is:
// every string literal in src/ that is a key's spelling must be a declared key, so that a typo
// or a renamed key cannot reach a user's error line.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "vbi/io/config.hpp"
#include "vbi/io/parameters.hpp"

using namespace vbi;

TEST_CASE("key literals: every key spelt in the sources is declared", "[io][parameters]") {
  const std::filesystem::path root(VBI_SOURCE_DIR);
  // A literal that is exactly section.name (or section.name.more), not a prefix or a sentence.
  const std::regex literal(
      "\"((bridge|vehicle|traffic|road|solver|output|psd|ensemble|study)\\.[a-z_0-9]+"
      "(\\.[a-z_0-9]+)*)\"");
  int checked = 0;
  for (const char* folder : {"src", "include", "python"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root / folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".cpp" && ext != ".hpp" && ext != ".inc") continue;
      std::ifstream in(entry.path());
      std::stringstream text;
      text << in.rdbuf();
      std::string source = text.str();
      // Comments may quote misspelt keys (the "did you mean" examples): only code counts.
      source = std::regex_replace(source, std::regex("//[^\n]*"), "");
      for (std::sregex_iterator m(source.begin(), source.end(), literal), end; m != end; ++m) {
        const std::string key = (*m)[1];
        // File names (psd.csv), and the removed keys vbi still recognises to say what replaced
        // them, are not keys.
        if (std::regex_match(key, std::regex(".*\\.(csv|json|h5|ini)"))) continue;
        if (!removed_key_reason(key).empty()) continue;
        INFO(entry.path().string() << ": \"" << key << "\"");
        // A key, an open prefix ("study.axis." + key) or an open section's name ("study.axis").
        CHECK((parameter_info(key) != nullptr || is_open_study_key(key + "x") ||
               is_open_study_key(key + ".x")));
        ++checked;
      }
    }
  }
  CHECK(checked > 100);
}
