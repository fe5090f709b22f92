#include "vbi/vehicle/multibody_file.hpp"

#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "vbi/core/data_file.hpp"
#include "vbi/core/error.hpp"
#include "vbi/core/text.hpp"

namespace vbi {
namespace {

namespace po = boost::program_options;

/// `key = value` pairs of the text in file order (Boost's INI reader: `[a]` then `b = v` gives
/// "a.b"), without a description of the keys: the sections are checked here.
std::vector<std::pair<std::string, std::string>> entries_of(const std::string& text,
                                                            const std::string& source) {
  std::istringstream in(text);
  po::parsed_options parsed(nullptr);
  try {
    parsed = po::parse_config_file(in, po::options_description(), true);
  } catch (const po::error& e) {
    throw SpecError("vehicle.file", source,
                    std::string("not a vehicle file: ") + e.what());
  }
  std::vector<std::pair<std::string, std::string>> out;
  for (const po::option& o : parsed.options)
    out.emplace_back(o.string_key, o.value.empty() ? std::string() : o.value.front());
  return out;
}

/// The keys of one section as text, each given once.
struct Section {
  std::string kind, name;
  std::map<std::string, std::string> values;
};

class Reader {
 public:
  Reader(const MultibodySpec& spec, const Section& s) : spec_(spec), s_(s) {}

  double number(const std::string& key, std::optional<double> fallback = std::nullopt) const {
    const auto it = s_.values.find(key);
    if (it == s_.values.end()) {
      if (fallback) return *fallback;
      throw error(key, "", "is missing");
    }
    const std::optional<double> v = as_finite_number(it->second);
    if (!v) throw error(key, it->second, "must be a finite number");
    return *v;
  }
  std::string word(const std::string& key) const {
    const auto it = s_.values.find(key);
    if (it == s_.values.end() || it->second.empty()) throw error(key, "", "is missing");
    return trim(it->second);
  }
  /// `bodies = a, b`.
  std::pair<std::string, std::string> two_bodies() const {
    const std::string text = word("bodies");
    const auto comma = text.find(',');
    if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
      throw error("bodies", text, "must name two bodies: bodies = a, b");
    return {trim(text.substr(0, comma)), trim(text.substr(comma + 1))};
  }
  void allow(std::initializer_list<const char*> keys) const {
    for (const auto& [key, value] : s_.values) {
      bool known = false;
      std::string list;
      for (const char* k : keys) {
        known = known || key == k;
        list += (list.empty() ? "" : ", ") + std::string(k);
      }
      if (!known)
        throw error(key, value, "is not a key of a [" + s_.kind + ".*] section (" + list + ")");
    }
  }

 private:
  SpecError error(const std::string& key, const std::string& value,
                  const std::string& allowed) const {
    return SpecError("vehicle.file",
                     spec_.source + ": [" + s_.kind + "." + s_.name + "] " + key +
                         (value.empty() ? "" : " = " + value),
                     allowed);
  }
  const MultibodySpec& spec_;
  const Section& s_;
};

}  // namespace

namespace {

/// A CSV file of rows of numbers (a matrix of a [matrices] section).
Matrix read_matrix(const std::string& path, const std::string& where) {
  if (const std::string problem = data_file_problem(path, std::uintmax_t{256} << 20);
      !problem.empty())
    throw SpecError("vehicle.file", where + " = " + path, problem);
  std::ifstream in(path);
  if (!in) throw SpecError("vehicle.file", where + " = " + path, "cannot be read");
  std::vector<std::vector<double>> rows;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) {
      const std::optional<double> v = as_finite_number(cell);
      if (!v)
        throw SpecError("vehicle.file",
                        where + " = " + path + " line " + std::to_string(line_number),
                        "'" + cell + "' is not a finite number (rows of comma-separated numbers)");
      row.push_back(*v);
    }
    if (!rows.empty() && row.size() != rows.front().size())
      throw SpecError("vehicle.file",
                      where + " = " + path + " line " + std::to_string(line_number),
                      "has " + std::to_string(row.size()) + " numbers, the first row " +
                          std::to_string(rows.front().size()));
    rows.push_back(row);
  }
  Matrix m(static_cast<Index>(rows.size()), rows.empty() ? 0 : static_cast<Index>(rows[0].size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size(); ++j) m(i, j) = rows[i][j];
  return m;
}

std::vector<std::string> names_of(const std::string& text) {
  std::vector<std::string> names;
  std::istringstream in(text);
  std::string name;
  while (std::getline(in, name, ',')) names.push_back(trim(name));
  return names;
}

}  // namespace

MultibodySpec parse_multibody(const std::string& text, const std::string& source,
                              const std::string& folder) {
  MultibodySpec spec;
  spec.source = source;
  std::vector<Section> sections;
  for (const auto& [full_key, value] : entries_of(text, source)) {
    if (full_key == "description") continue;
    const auto first = full_key.find('.');
    const auto last = full_key.rfind('.');
    if (first == std::string::npos || (first == last && full_key.rfind("matrices.", 0) != 0))
      throw SpecError("vehicle.file", source + ": " + full_key,
                      "is not in a section: the sections are [body.NAME], [axle.NAME], "
                      "[spring.NAME] and [hinge.NAME], or [matrices] and [wheel.NAME]");
    Section probe{full_key.substr(0, first), full_key.substr(first + 1, last - first - 1), {}};
    std::string key = full_key.substr(last + 1);
    if (first == std::string::npos || first == last) {
      // [matrices] has no name: "matrices.mass".
      probe = Section{full_key.substr(0, first), "", {}};
      key = full_key.substr(first + 1);
    }
    if (probe.kind != "body" && probe.kind != "axle" && probe.kind != "spring" &&
        probe.kind != "hinge" && probe.kind != "wheel" && probe.kind != "matrices")
      throw SpecError("vehicle.file",
                      source + ": [" + probe.kind + "." + probe.name + "]",
                      "is not a section of a vehicle: [body.NAME], [axle.NAME], [spring.NAME], "
                      "[hinge.NAME], or [matrices] with [wheel.NAME]");
    auto it = std::find_if(sections.begin(), sections.end(), [&](const Section& s) {
      return s.kind == probe.kind && s.name == probe.name;
    });
    if (it == sections.end()) it = sections.insert(sections.end(), probe);
    if (!it->values.emplace(key, value).second)
      throw SpecError("vehicle.file",
                      source + ": [" + probe.kind + "." + probe.name + "] " + key,
                      "is given twice");
  }
  struct NamedWheel {
    std::string name, dof;
    double x, tyre_stiffness, tyre_damping;
  };
  std::vector<NamedWheel> wheels;
  for (const Section& s : sections) {
    const Reader r(spec, s);
    if (s.kind == "body") {
      r.allow({"mass", "pitch_inertia", "x", "front", "rear"});
      BodySpec b;
      b.name = s.name;
      b.mass = r.number("mass");
      b.pitch_inertia = r.number("pitch_inertia", 0.0);
      b.x = r.number("x");
      b.front = r.number("front");
      b.rear = r.number("rear");
      spec.bodies.push_back(b);
    } else if (s.kind == "axle") {
      r.allow({"body", "x", "mass", "suspension_stiffness", "suspension_damping", "tyre_stiffness",
               "tyre_damping"});
      AxleSpec a;
      a.name = s.name;
      a.body = r.word("body");
      a.x = r.number("x");
      a.mass = r.number("mass");
      a.suspension_stiffness = r.number("suspension_stiffness");
      a.suspension_damping = r.number("suspension_damping", 0.0);
      a.tyre_stiffness = r.number("tyre_stiffness");
      a.tyre_damping = r.number("tyre_damping", 0.0);
      spec.axles.push_back(a);
    } else if (s.kind == "spring") {
      r.allow({"bodies", "x", "stiffness", "damping"});
      SpringSpec sp;
      sp.name = s.name;
      std::tie(sp.body_a, sp.body_b) = r.two_bodies();
      sp.x = r.number("x");
      sp.stiffness = r.number("stiffness");
      sp.damping = r.number("damping", 0.0);
      spec.springs.push_back(sp);
    } else if (s.kind == "matrices") {
      r.allow({"mass", "damping", "stiffness", "dofs"});
      MatrixModelSpec m;
      const auto file = [&](const char* key) {
        const std::string path = r.word(key);
        return read_matrix(path.front() == '/' ? path : folder + "/" + path,
                           source + ": [matrices] " + key);
      };
      m.mass = file("mass");
      m.damping = file("damping");
      m.stiffness = file("stiffness");
      m.dof_names = names_of(r.word("dofs"));
      spec.matrices = m;
    } else if (s.kind == "wheel") {
      r.allow({"dof", "x", "tyre_stiffness", "tyre_damping"});
      wheels.push_back({s.name, r.word("dof"), r.number("x"), r.number("tyre_stiffness"),
                        r.number("tyre_damping", 0.0)});
    } else {
      r.allow({"bodies", "x"});
      HingeSpec h;
      h.name = s.name;
      std::tie(h.body_a, h.body_b) = r.two_bodies();
      h.x = r.number("x");
      spec.hinges.push_back(h);
    }
  }
  if (!wheels.empty() && !spec.matrices)
    throw SpecError("vehicle.file", source + ": [wheel." + wheels.front().name + "]",
                    "a [wheel.NAME] belongs to a vehicle given as [matrices] (a body's tyres are "
                    "[axle.NAME] sections)");
  if (spec.matrices) {
    const std::vector<std::string>& names = spec.matrices->dof_names;
    for (const NamedWheel& w : wheels) {
      const auto it = std::find(names.begin(), names.end(), w.dof);
      if (it == names.end())
        throw SpecError("vehicle.file",
                        source + ": [wheel." + w.name + "] dof = " + w.dof,
                        "is not one of the [matrices] dofs");
      spec.matrices->wheels.push_back(
          {w.name, static_cast<Index>(it - names.begin()), w.x, w.tyre_stiffness, w.tyre_damping});
    }
  }
  validate(spec);
  return spec;
}

MultibodySpec read_multibody_file(const std::string& path) {
  if (const std::string problem = data_file_problem(path, std::uintmax_t{16} << 20);
      !problem.empty())
    throw SpecError("vehicle.file", path, problem);
  std::ifstream in(path);
  if (!in) throw SpecError("vehicle.file", path, "cannot be read (no such file?)");
  std::ostringstream text;
  text << in.rdbuf();
  const auto slash = path.rfind('/');
  return parse_multibody(text.str(), path,
                         slash == std::string::npos ? "." : path.substr(0, slash));
}

}  // namespace vbi
