#include "command_line.hpp"

#include <boost/program_options.hpp>
#include <sstream>

#include "vbi/core/error.hpp"
#include "vbi/core/text.hpp"
#include "vbi/io/config.hpp"
#include "vbi/io/parameters.hpp"

namespace po = boost::program_options;

namespace vbi::app {
namespace {

const char* const commands[] = {"run", "study", "ensemble", "merge", "modes"};

bool is_command(const std::string& word) {
  for (const char* c : commands)
    if (word == c) return true;
  return false;
}

po::options_description command_options(const std::string& command) {
  po::options_description desc("Options");
  desc.add_options()("help", "this help")("config", po::value<std::string>(),
                                          "INI file with [section] key = value lines");
  if (!command.empty())
    desc.add_options()("max-memory", po::value<std::string>(),
                       "refuse a run estimated to need more memory [GiB] (default 8)")(
        "max-time", po::value<std::string>(),
        "refuse a crossing estimated to take longer [s] (default 86400)");
  const bool study = command == "study";
  if (command == "run" || study || command == "merge")
    desc.add_options()("out", po::value<std::string>(),
                       ("output folder (default " + default_out_dir(command) + "/)").c_str());
  if (study || command == "merge")
    desc.add_options()("overwrite",
                       "replace the study already in --out (its files are removed first); "
                       "without it such a folder is refused");
  if (command == "modes")
    desc.add_options()("count", po::value<std::string>(), "number of modes to print (default 10)")(
        "shapes", po::value<std::string>(),
        "also write the mode shapes to this CSV (deflection and rotation at every node)");
  if (study || command == "merge")
    desc.add_options()("threads", po::value<std::string>(),
                       "OpenMP threads (per MPI rank; default: all cores)");
  if (study)
    desc.add_options()(
        "resume", "continue an interrupted study in --out without recomputing finished samples")(
        "part", po::value<std::string>(),
        "k/N: run only part k of N of the sample indices (index mod N = k - 1); merge the parts' "
        "folders with vbi merge")(
        "indices", po::value<std::string>(),
        "run only these global sample indices, e.g. 0-99,250 (a rerun of missing or failed "
        "samples; merge its folder with the others)");
  return desc;
}

po::options_description key_options() {
  po::options_description desc("Keys (config file [section] key = value, or --section.key VALUE)");
  for (const ParameterInfo& k : parameter_infos())
    desc.add_options()(k.key.c_str(), po::value<std::string>(), k.help.c_str());
  return desc;
}

}  // namespace

std::string default_out_dir(const std::string& command) {
  if (command == "run") return "out/run";
  if (command == "study") return "out/study";
  if (command == "merge") return "out/merge";
  return "out";
}

std::string help_text(const std::string& command) {
  std::ostringstream out;
  if (command.empty()) {
    out << "vbi - vehicle-bridge interaction and drive-by bridge monitoring\n\n"
           "Usage:\n"
           "  vbi run      [--config FILE] [--SECTION.KEY VALUE ...] [--out DIR]   one crossing "
           "(default out/run)\n"
           "  vbi study    [--config FILE] [--SECTION.KEY VALUE ...] [--out DIR] [--threads N] "
           "[--resume | --overwrite]\n"
           "               [--part K/N | --indices LIST]   a Monte Carlo study (old name: vbi "
           "ensemble;\n"
           "               under mpirun -n N it runs across the ranks)\n"
           "               (default out/study)\n"
           "  vbi merge    --out DIR [--overwrite] [--threads N] FOLDER...   the outputs of parts "
           "run apart\n"
           "  vbi modes    [--config FILE] [--SECTION.KEY VALUE ...] [--count N] [--shapes FILE]   "
           "bridge natural frequencies (and mode shapes)\n"
           "  vbi --help | vbi COMMAND --help\n"
           "  vbi --version\n";
  } else {
    out << "Usage: vbi " << command << " [options] [--SECTION.KEY VALUE ...]\n";
    out << command_options(command) << "\n";
  }
  out << "\nKeys (SI units; in the config file as [section] key = value; on the command line as\n"
         "--section.key VALUE or --section.key=VALUE; the command line wins):\n";
  for (const ParameterInfo& k : parameter_infos()) {
    out << "  " << k.key;
    for (std::size_t pad = k.key.size(); pad < 32; ++pad) out << ' ';
    out << (k.unit.empty() ? "" : "[" + k.unit + "] ") << k.help
        << (k.allowed.empty() ? "" : "; " + k.allowed)
        << " (default: " << (k.default_text.empty() ? "none" : k.default_text) << ")\n";
  }
  return out.str();
}

CommandLine parse_command_line(int argc, const char* const argv[]) {
  CommandLine cl;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && is_command(args.front())) {
    // `ensemble` is the old name of `study`, translated here, once (its keys, ensemble.*, are
    // translated by io's ensemble_shorthand).
    cl.command = args.front() == "ensemble" ? "study" : args.front();
    args.erase(args.begin());
  } else if (!args.empty() && args.front().rfind("-", 0) != 0) {
    throw InputError("command", args.front(), "must be one of run, study, ensemble, merge, modes");
  }
  // vbi merge FOLDER...: the words that are not options are the folders.
  if (cl.command == "merge")
    for (std::size_t i = 0; i < args.size();) {
      if (args[i].rfind("--", 0) == 0) {
        const bool flag = args[i] == "--help" || args[i] == "--overwrite";
        i += args[i].find('=') == std::string::npos && !flag ? 2 : 1;
        continue;
      }
      cl.folders.push_back(args[i]);
      args.erase(args.begin() + static_cast<long>(i));
    }

  // The open study sections (--study.axis.KEY VALUE, ...) name keys of the user's choosing, and a
  // further vehicle's keys (--vehicle.2.speed VALUE) carry its number: they are taken out here,
  // checked when the configuration is read (io/config, io/study_parameters).
  for (std::size_t i = 0; i < args.size();) {
    const std::string& a = args[i];
    const std::size_t eq = a.find('=');
    const std::string name =
        a.rfind("--", 0) == 0 ? a.substr(2, eq == std::string::npos ? eq : eq - 2) : std::string();
    if (name.empty() || (!is_open_study_key(name) && numbered_vehicle_key(name) == name)) {
      ++i;
      continue;
    }
    if (eq != std::string::npos) {
      cl.overrides[name] = a.substr(eq + 1);
      args.erase(args.begin() + static_cast<long>(i));
    } else {
      if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0)
        throw InputError(name, "", "needs a value");
      cl.overrides[name] = args[i + 1];
      args.erase(args.begin() + static_cast<long>(i), args.begin() + static_cast<long>(i) + 2);
    }
  }

  po::options_description all = command_options(cl.command);
  if (cl.command.empty())
    all.add_options()("version", "print the version")("help-keys", po::value<std::string>(),
                                                      "print the key table: text or markdown");
  all.add(key_options());
  po::variables_map vm;
  try {
    // Long options only, so that negative numbers ("--vehicle.start -10") are values.
    const int style = po::command_line_style::unix_style & ~po::command_line_style::allow_short &
                      ~po::command_line_style::allow_guessing;
    // No positional words: a stray word ("vbi run my.ini") is refused, not ignored.
    const po::positional_options_description no_positional;
    po::store(
        po::command_line_parser(args).options(all).positional(no_positional).style(style).run(),
        vm);
  } catch (const po::too_many_positional_options_error&) {
    std::string word;
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (args[i].rfind("--", 0) == 0) {
        // An option's value follows it unless it is given as --key=value or is a flag.
        const bool flag = args[i] == "--help" || args[i] == "--resume" ||
                          args[i] == "--overwrite" || args[i] == "--version";
        if (!flag && args[i].find('=') == std::string::npos) ++i;
        continue;
      }
      word = args[i];
      break;
    }
    throw InputError("command line", word,
                     "unexpected word: options and keys start with -- (a config file is --config "
                     "FILE)");
  } catch (const po::unknown_option& e) {
    const std::string name = e.get_option_name();
    const std::string reason = removed_key_reason(name.rfind("--", 0) == 0 ? name.substr(2) : name);
    if (!reason.empty()) throw InputError(name, "", reason);
    std::vector<std::string> known;
    for (const auto& option : all.options()) known.push_back("--" + option->long_name());
    throw InputError(name, "",
                     "unknown option or key" + did_you_mean(name, known) + " (see vbi --help)");
  } catch (const po::error& e) {
    throw InputError("command line", "", e.what());
  }
  cl.help = vm.count("help") > 0;
  cl.version = vm.count("version") > 0;
  if (vm.count("help-keys")) {
    cl.help_keys = vm["help-keys"].as<std::string>();
    if (cl.help_keys != "markdown" && cl.help_keys != "text")
      throw InputError("--help-keys", cl.help_keys, "must be text or markdown");
  }
  if (vm.count("config")) cl.config_file = vm["config"].as<std::string>();
  cl.out_dir = vm.count("out") ? vm["out"].as<std::string>() : default_out_dir(cl.command);
  if (vm.count("max-memory")) {
    const double gib = parse_number("--max-memory", vm["max-memory"].as<std::string>());
    if (!(gib > 0.0) || gib > 1e6)
      throw InputError("--max-memory", vm["max-memory"].as<std::string>(),
                       "must be > 0 and at most 1e6 [GiB]");
    cl.limits.max_memory_bytes = gib * static_cast<double>(1u << 30);
  }
  if (vm.count("max-time")) {
    const double s = parse_number("--max-time", vm["max-time"].as<std::string>());
    if (!(s > 0.0))
      throw InputError("--max-time", vm["max-time"].as<std::string>(), "must be > 0 [s]");
    cl.limits.max_seconds = s;
  }
  if (vm.count("shapes")) cl.shapes_file = vm["shapes"].as<std::string>();
  if (vm.count("count")) {
    const long n = parse_integer("--count", vm["count"].as<std::string>());
    if (n < 1 || n > 1000000)
      throw InputError("--count", vm["count"].as<std::string>(), "must be 1 .. 1000000");
    cl.count = static_cast<int>(n);
  }
  if (vm.count("threads")) {
    const long n = parse_integer("--threads", vm["threads"].as<std::string>());
    if (n < 1 || n > 4096)
      throw InputError("--threads", vm["threads"].as<std::string>(), "must be 1 .. 4096");
    cl.threads = static_cast<int>(n);
  }
  cl.resume = vm.count("resume") > 0;
  cl.overwrite = vm.count("overwrite") > 0;
  if (cl.resume && cl.overwrite)
    throw InputError("--overwrite", "", "cannot be combined with --resume (continue or replace)");
  if (vm.count("part")) {
    const std::string text = vm["part"].as<std::string>();
    const std::size_t slash = text.find('/');
    const std::string what = "must be k/N with 1 <= k <= N <= 1000000, e.g. 2/8";
    if (slash == std::string::npos) throw InputError("--part", text, what);
    long k = 0, n = 0;
    try {
      k = parse_integer("--part", text.substr(0, slash));
      n = parse_integer("--part", text.substr(slash + 1));
    } catch (const InputError&) {
      throw InputError("--part", text, what);
    }
    if (k < 1 || n < 1 || k > n || n > 1000000) throw InputError("--part", text, what);
    cl.part = static_cast<int>(k);
    cl.n_parts = static_cast<int>(n);
  }
  if (vm.count("indices")) {
    cl.indices = vm["indices"].as<std::string>();
    // An empty selection would read as no selection: the whole study.
    if (trim(cl.indices).empty())
      throw InputError("--indices", cl.indices,
                       "selects no sample: give global sample indices as a comma list of i or "
                       "i-j (e.g. 0-99,250), or leave --indices out to run the whole study");
  }
  if (cl.n_parts > 0 && !cl.indices.empty())
    throw InputError("--indices", cl.indices, "cannot be combined with --part");
  if (cl.command == "merge" && !cl.help && cl.folders.empty())
    throw InputError("vbi merge", "", "needs the study folders to merge: vbi merge --out DIR FOLDER...");
  for (const ParameterInfo& k : parameter_infos())
    if (vm.count(k.key)) cl.overrides[k.key] = vm[k.key].as<std::string>();
  return cl;
}

}  // namespace vbi::app
