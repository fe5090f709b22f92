#include "vbi/io/config.hpp"

#include <algorithm>
#include <boost/program_options.hpp>
#include <filesystem>
#include <fstream>

#include "vbi/core/error.hpp"
#include "vbi/core/text.hpp"
#include "vbi/core/parameter_list.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/io/study_parameters.hpp"

namespace po = boost::program_options;

namespace vbi {
namespace {

po::options_description key_description() {
  po::options_description desc;
  for (const ParameterInfo& k : parameter_infos())
    desc.add_options()(k.key.c_str(), po::value<std::string>(), k.help.c_str());
  return desc;
}

bool is_key(const std::string& key) {
  // study.axis.<key>, ...: checked when the study is read.
  return parameter_info(key) != nullptr || is_open_study_key(key);
}

/// One `name = value` line of a config file: its full key and its line.
struct ConfigLine {
  std::string key;
  int line = 0;
};

/// The keys of a config file with their lines, in file order, read by the rules of Boost's
/// parse_config_file (which reads the values but keeps no line numbers): `#` starts a comment,
/// `[section]` prefixes the names below it, `name = value` splits at the first `=`. A line that
/// is none of these is refused here, with its number.
std::vector<ConfigLine> config_lines(std::istream& in, const std::string& file) {
  std::vector<ConfigLine> lines;
  std::string prefix, text;
  for (int number = 1; std::getline(in, text); ++number) {
    if (const std::size_t hash = text.find('#'); hash != std::string::npos) text.resize(hash);
    text = trim(text);
    if (text.empty()) continue;
    if (text.front() == '[' && text.back() == ']') {
      prefix = text.substr(1, text.size() - 2);  // as Boost: not trimmed
      if (prefix.empty() || prefix.back() != '.') prefix += '.';
      continue;
    }
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || trim(text.substr(0, eq)).empty())
      throw InputError("--config", file,
                       "line " + std::to_string(number) + ", '" + printable(text, 80) +
                           "': expected name = value, [section] or a # comment");
    lines.push_back({prefix + trim(text.substr(0, eq)), number});
  }
  return lines;
}

/// What is wrong with the unknown key `key`, with the nearest keys (or section) it may have meant.
std::string unknown_key_reason(const std::string& key) {
  const std::vector<std::string> keys = declared_keys();
  std::vector<std::string> sections;  // "[bridge]", ...
  for (const std::string& k : keys) {
    const std::string section = "[" + k.substr(0, k.find('.')) + "]";
    if (std::find(sections.begin(), sections.end(), section) == sections.end())
      sections.push_back(section);
  }
  const std::size_t dot = key.find('.');
  const std::string section = "[" + key.substr(0, dot) + "]";
  if (dot != std::string::npos &&
      std::find(sections.begin(), sections.end(), section) == sections.end())
    return "unknown key: vbi has no section " + section + did_you_mean(section, sections) +
           " (vbi --help lists the keys)";
  // vehicle.3.sped: the nearest of the vehicle.<n>.* keys, with its number.
  if (const std::string number = further_vehicle_number(key); !number.empty()) {
    std::vector<std::string> further;
    for (const std::string& k : keys)
      if (k.rfind("vehicle.<n>.", 0) == 0) further.push_back("vehicle." + number + k.substr(11));
    return "unknown key" + did_you_mean(key, further) + " (vbi --help lists the keys)";
  }
  return "unknown key" + did_you_mean(key, keys) + " (vbi --help lists the keys)";
}

/// `value` of the file key `key`, given in the config file `file`, as a path from the working
/// directory: a relative path is taken from the config file's folder.
std::string path_from_config_folder(const std::string& key, const std::string& value,
                                    const std::string& file, const std::string& location) {
  const std::filesystem::path given(value);
  if (value.empty() || value == "none" || given.is_absolute()) return value;
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  if (folder.empty()) return value;
  const std::string resolved = (folder / given).lexically_normal().string();
  // A path written from the working directory, as vbi read them before: say what to write.
  std::error_code ec;
  if (!std::filesystem::exists(resolved, ec) && std::filesystem::exists(given, ec))
    throw InputError(key, value,
                     "no such file beside the config file (" + resolved +
                         "): a path in a config file is taken from that file's folder; write "
                         "it from there, e.g. " +
                         std::filesystem::relative(given, folder, ec).string())
        .at(location);
  return resolved;
}

}  // namespace

Config Config::from_sources(const std::optional<std::string>& config_file,
                            const std::map<std::string, std::string>& overrides) {
  Config config;
  if (config_file) {
    // A directory or a device (/dev/zero) would read as an empty or endless file.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(*config_file, ec))
      throw InputError("--config", *config_file,
                       std::filesystem::exists(*config_file, ec) ? "is not a regular file"
                                                                 : "cannot open the file");
    constexpr std::uintmax_t max_bytes = 16u << 20;
    if (std::filesystem::file_size(*config_file, ec) > max_bytes)
      throw InputError("--config", *config_file, "is larger than 16 MiB: not a config file");
    std::ifstream in(*config_file);
    if (!in) throw InputError("--config", *config_file, "cannot open the file");
    const std::vector<ConfigLine> lines = config_lines(in, *config_file);
    in.clear();
    in.seekg(0);
    const po::options_description desc = key_description();
    po::parsed_options parsed(&desc);
    try {
      // Unregistered options are the open study sections ([study.axis] ...); every one is
      // checked below.
      parsed = po::parse_config_file(in, desc, /*allow_unregistered=*/true);
    } catch (const po::error& e) {
      throw InputError("--config", *config_file, e.what());
    }
    // Boost gives the options in file order, one a `name = value` line. Should a line ever be
    // read otherwise, the keys are still right; their lines are then left out (line 0).
    const bool lines_known = parsed.options.size() == lines.size();
    std::map<std::string, int> first_line;
    for (std::size_t i = 0; i < parsed.options.size(); ++i) {
      const po::option& o = parsed.options[i];
      const std::string& key = o.string_key;
      const int line = lines_known ? lines[i].line : 0;
      const std::string location = *config_file + (line > 0 ? ":" + std::to_string(line) : "");
      if (const std::string reason = removed_key_reason(key); !reason.empty())
        throw InputError(key, "", reason).at(location);
      if (o.unregistered && !is_key(key))
        throw InputError(key, "", unknown_key_reason(key)).at(location);
      if (const auto seen = first_line.find(key); seen != first_line.end())
        throw InputError(
            key, "",
            "given twice in the config file (first at line " + std::to_string(seen->second) + ")")
            .at(location);
      first_line[key] = line;
      std::string value = o.value.empty() ? std::string() : trim(o.value.front());
      if (const ParameterInfo* info = parameter_info(key); info && info->is_file_path)
        value = path_from_config_folder(key, value, *config_file, location);
      try {
        config.set(key, value);
      } catch (const InputError& e) {
        throw e.at(location);
      }
      config.origins_[key] = {*config_file, line};
    }
  }
  for (const auto& [key, value] : overrides) {
    config.set(key, value);
    config.origins_.erase(key);  // the command line wins, and names it itself
  }
  // The levels of a study axis or condition over a file key are file names too.
  for (const auto& [key, origin] : config.origins_) {
    const std::string axis_prefix = "study.axis.";
    std::string varied;
    if (key.rfind(axis_prefix, 0) == 0) varied = key.substr(axis_prefix.size());
    if (key == "study.levels" && config.has("study.condition"))
      varied = config.text("study.condition");
    const ParameterInfo* info = parameter_info(varied);
    if (!info || !info->is_file_path) continue;
    std::vector<std::string> levels = split_levels(key, config.values_[key]);
    for (std::string& level : levels)
      level = path_from_config_folder(key, level, origin.file, config.location(key));
    config.values_[key] = join(levels, " | ");
  }
  return config;
}

std::string Config::location(const std::string& key) const {
  const auto it = origins_.find(key);
  if (it == origins_.end()) return "";
  return it->second.line > 0 ? it->second.file + ":" + std::to_string(it->second.line)
                             : it->second.file;
}

InputError Config::located(const InputError& error) const {
  const std::string where = location(error.key());
  return where.empty() ? error : error.at(where);
}

std::string removed_key_reason(const std::string& key) {
  if (key == "study.bootstrap")
    return "was removed: the intervals of a study's statistics are analytic now (no resampling, "
           "docs/theory.md §9); remove the key (study.false_detection sets their level)";
  return "";
}

namespace {

/// `text` with every byte past ASCII shown as \xNN: a value that is not UTF-8 cannot be echoed.
std::string ascii_escaped(const std::string& text) {
  static const char* const hex = "0123456789abcdef";
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x80) {
      out += c;
    } else {
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    }
  }
  return out;
}

}  // namespace

void Config::set(const std::string& key, const std::string& value) {
  // Keys that were removed, with what replaced them: one line that says so, not "unknown".
  if (const std::string reason = removed_key_reason(key); !reason.empty())
    throw InputError(key, value, reason);
  if (!is_key(key)) throw InputError(key, value, unknown_key_reason(key));
  // Every value is recorded in keys.json and run.json, which are UTF-8 (a file name in another
  // encoding failed there, after the run, with the JSON library's text).
  if (!is_utf8(value))
    throw InputError(key, ascii_escaped(value),
                     "is not UTF-8 text: every value is recorded in keys.json and run.json, which "
                     "are UTF-8; give the value (a file name: rename the file) in UTF-8");
  // An empty value is kept: the key's declaration decides what it means (an empty list is refused
  // where levels are needed, an optional number is unset), never a silent default.
  values_[key] = trim(value);
}

bool Config::has(const std::string& key) const { return values_.count(key) > 0; }

const std::string& Config::text(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw InputError(key, "", "a value is required");
  return it->second;
}

}  // namespace vbi
