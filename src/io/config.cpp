#include "vbi/io/config.hpp"

#include <boost/program_options.hpp>
#include <filesystem>
#include <fstream>

#include "vbi/core/error.hpp"
#include "vbi/io/parameter_list.hpp"
#include "vbi/io/parameters.hpp"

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
  for (const ParameterInfo& k : parameter_infos())
    if (k.key == key) return true;
  return is_open_study_key(key);  // study.axis.<key>, ...: checked when the study is read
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
    const po::options_description desc = key_description();
    po::parsed_options parsed(&desc);
    try {
      // Unregistered options are the open study sections ([study.axis] ...); every one is
      // checked below.
      parsed = po::parse_config_file(in, desc, /*allow_unregistered=*/true);
    } catch (const po::unknown_option& e) {
      throw InputError(e.get_option_name(), *config_file,
                       "unknown key in the config file (see vbi --help for the keys)");
    } catch (const po::error& e) {
      throw InputError("--config", *config_file, e.what());
    }
    std::map<std::string, bool> seen;
    for (const po::option& o : parsed.options) {
      if (const std::string reason = removed_key_reason(o.string_key); !reason.empty())
        throw InputError(o.string_key, *config_file, reason);
      if (o.unregistered && !is_key(o.string_key))
        throw InputError(o.string_key, *config_file,
                         "unknown key in the config file (see vbi --help for the keys)");
      if (seen[o.string_key])
        throw InputError(o.string_key, *config_file, "key given twice in the config file");
      seen[o.string_key] = true;
      config.set(o.string_key, o.value.empty() ? std::string() : o.value.front());
    }
  }
  for (const auto& [key, value] : overrides) config.set(key, value);
  return config;
}

std::string removed_key_reason(const std::string& key) {
  if (key == "study.bootstrap")
    return "was removed: the intervals of a study's statistics are analytic now (no resampling, "
           "docs/theory.md §9); remove the key (study.false_detection sets their level)";
  return "";
}

void Config::set(const std::string& key, const std::string& value) {
  // Keys that were removed, with what replaced them: one line that says so, not "unknown".
  if (const std::string reason = removed_key_reason(key); !reason.empty())
    throw InputError(key, value, reason);
  if (!is_key(key)) throw InputError(key, value, "unknown key (see vbi --help for the keys)");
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
