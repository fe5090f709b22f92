// The beam's keys (bridge.spans .. bridge.support_damage) and its damping's, declared once beside
// the specs they set (BeamSpec, RayleighSpec), with the parsers of their list values: damage
// ranges, support conditions, support damage and factor profiles along the deck.
#include "vbi/structure/beam_keys.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "vbi/core/error.hpp"
#include "vbi/core/number_format.hpp"
#include "vbi/core/xy_file.hpp"

namespace vbi {

namespace {

std::string damage_text(const std::vector<DamageRange>& damage) {
  std::string out;
  for (std::size_t i = 0; i < damage.size(); ++i)
    out += (i ? "," : "") +
           join_numbers({damage[i].x_begin, damage[i].x_end, damage[i].stiffness_factor}, ":");
  return out;
}

/// `x0:x1:factor,...` ranges of `key` (`none` = no range).
std::vector<DamageRange> parse_ranges(const char* k, const std::string& text, const char* what) {
  std::vector<DamageRange> ranges;
  // `none` (a healthy level of a study's condition) is no range, as an empty value.
  const std::string items = trim(text) == "none" ? std::string() : text;
  for (const std::string& item : split_list(k, items)) {
    std::stringstream stream(item);
    std::string part;
    std::vector<double> parts;
    while (std::getline(stream, part, ':')) {
      try {
        parts.push_back(parse_number(k, part));
      } catch (const InputError&) {
        parts.clear();
        break;
      }
    }
    if (parts.size() != 3)
      throw InputError(k, item, "each range must be x0:x1:factor (numbers, x in m)");
    if (!(parts[0] < parts[1])) throw InputError(k, item, "a range x0:x1:factor needs x0 < x1 [m]");
    // A factor of 1e-300 is not a damaged beam but a mechanism: the modes lose all
    // precision (1e-150 Hz from the dense path, a failure from Lanczos).
    if (!(parts[2] > 0.0))
      throw InputError(k, item, std::string("the factor must be > 0 (") + what + " times factor)");
    if (!(parts[2] >= 1e-6 && parts[2] <= 1e6))
      throw InputError(
          k, item, std::string("the factor must be in [1e-6, 1e6] (") + what + " times factor)");
    ranges.push_back({parts[0], parts[1], parts[2]});
  }
  return ranges;
}

/// A support condition: fixed, free or a spring stiffness > 0.
std::optional<SupportCondition> parse_condition(const std::string& text) {
  const std::string t = trim(text);
  if (t == "fixed") return SupportCondition::fixed();
  if (t == "free") return SupportCondition::free();
  const std::optional<double> k = as_number(t);
  if (k && *k > 0.0 && std::isfinite(*k)) return SupportCondition::spring(*k);
  return std::nullopt;
}

std::vector<Support> parse_supports(const std::string& text) {
  std::vector<Support> supports;
  if (trim(text) == "default") return supports;
  const char* allowed =
      "each support is x:pinned, x:clamped or x:VERTICAL:ROTATIONAL with each fixed, free or a "
      "spring stiffness > 0 (N/m, N m/rad), x in m";
  for (const std::string& item : split_list("bridge.supports", text)) {
    std::vector<std::string> parts;
    std::stringstream stream(item);
    std::string part;
    while (std::getline(stream, part, ':')) parts.push_back(trim(part));
    const std::optional<double> x = parts.empty() ? std::nullopt : as_number(parts[0]);
    if (!x || parts.size() < 2 || parts.size() > 3) throw InputError("bridge.supports", item, allowed);
    Support s;
    s.x = *x;
    if (parts.size() == 2) {
      if (parts[1] == "pinned")
        s.rotational = SupportCondition::free();
      else if (parts[1] == "clamped")
        s.rotational = SupportCondition::fixed();
      else
        throw InputError("bridge.supports", item, allowed);
    } else {
      const auto v = parse_condition(parts[1]), r = parse_condition(parts[2]);
      if (!v || !r) throw InputError("bridge.supports", item, allowed);
      s.vertical = *v;
      s.rotational = *r;
    }
    supports.push_back(s);
  }
  return supports;
}

std::string supports_text(const std::vector<Support>& supports) {
  if (supports.empty()) return "default";
  std::string out;
  for (const Support& s : supports)
    out += (out.empty() ? "" : ",") + format_number(s.x) + ":" + to_string(s.vertical) + ":" +
           to_string(s.rotational);
  return out;
}

std::vector<SupportDamage> parse_support_damage(const std::string& text) {
  std::vector<SupportDamage> out;
  const std::string items = trim(text) == "none" ? std::string() : text;
  for (const std::string& item : split_list("bridge.support_damage", items)) {
    std::vector<std::string> parts;
    std::stringstream stream(item);
    std::string part;
    while (std::getline(stream, part, ':')) parts.push_back(trim(part));
    SupportDamage d;
    const std::optional<double> n = parts.size() == 3 ? as_number(parts[0]) : std::nullopt;
    const std::optional<double> f = parts.size() == 3 ? as_number(parts[2]) : std::nullopt;
    if (!n || !f || *n != std::floor(*n) || *n < 1 ||
        (parts[1] != "vertical" && parts[1] != "rotational"))
      throw InputError("bridge.support_damage", item,
                       "each entry is SUPPORT:vertical:FACTOR or SUPPORT:rotational:FACTOR, "
                       "SUPPORT numbered 1.. from the left");
    if (!(*f > 0.0)) throw InputError("bridge.support_damage", item, "the factor must be > 0");
    d.support = static_cast<int>(*n);
    d.rotational = parts[1] == "rotational";
    d.factor = *f;
    out.push_back(d);
  }
  return out;
}

std::string support_damage_text(const std::vector<SupportDamage>& list) {
  std::string out;
  for (const SupportDamage& d : list)
    out += (out.empty() ? "" : ",") + std::to_string(d.support) + ":" +
           (d.rotational ? "rotational" : "vertical") + ":" + format_number(d.factor);
  return out;
}

FactorProfile read_profile(const char* k, const std::string& path) {
  FactorProfile profile;
  if (trim(path).empty() || trim(path) == "none") return profile;
  try {
    XyData data = read_xy_file(path, "x_m", "factor");
    if (data.x.empty()) throw XyFileError("the file has no data rows");
    profile.source = path;
    profile.x = std::move(data.x);
    profile.factor = std::move(data.y);
  } catch (const XyFileError& e) {
    throw InputError(k, path, e.what());
  }
  for (std::size_t i = 0; i < profile.factor.size(); ++i)
    if (!(profile.factor[i] > 0.0))
      throw InputError(k, path,
                       "data row " + std::to_string(i + 1) + ": the factor " +
                           format_number(profile.factor[i]) + " must be > 0");
  return profile;
}

}  // namespace

void declare_beam_keys(ParameterList& l, BeamSpec& beam, RayleighSpec& damping) {
  l.add("bridge.spans", beam.span_lengths, "m",
        "span lengths, comma list for a continuous beam (the default supports are pinned at "
        "every span end)",
        Range::positive(), 1);
  l.add("bridge.elements_per_span", beam.elements_per_span, "",
        "Euler-Bernoulli elements per span (a span split by a support shares them by length)",
        Range::at_least(1));
  l.add("bridge.youngs_modulus", beam.youngs_modulus, "Pa", "Young's modulus E", Range::positive());
  l.add("bridge.second_moment_of_area", beam.second_moment_of_area, "m^4", "second moment of area J",
        Range::positive());
  l.add("bridge.mass_per_length", beam.mass_per_length, "kg/m", "mass per unit length mu",
        Range::positive());
  l.add("bridge.damping_ratio", damping.damping_ratio, "",
        "Rayleigh damping ratio zeta, equal on the two modes below", {0.0, 1.0, false, true});
  l.declare(
      {"bridge.damping_modes", "", "", "two different integers >= 1", "the two modes that get zeta"},
      [&damping](const std::string& text) {
        const auto items = split_list("bridge.damping_modes", text);
        long modes[2] = {0, 0};
        bool ok = items.size() == 2;
        for (std::size_t i = 0; ok && i < 2; ++i) {
          try {
            modes[i] = parse_integer("bridge.damping_modes", items[i]);
          } catch (const InputError&) {
            ok = false;
          }
          ok = ok && modes[i] >= 1 && modes[i] <= std::numeric_limits<int>::max();
        }
        if (!ok || modes[0] == modes[1])
          throw InputError("bridge.damping_modes", text,
                           "must be two different mode numbers i,j (integers >= 1)");
        damping.mode_i = static_cast<int>(modes[0]);
        damping.mode_j = static_cast<int>(modes[1]);
      },
      [&damping] { return std::to_string(damping.mode_i) + "," + std::to_string(damping.mode_j); });
  l.declare(
      {"bridge.supports", "m, N/m, N m/rad", "",
       "default, or x:pinned | x:clamped | x:V:R,... with V, R each fixed, free or a spring "
       "stiffness > 0; 0 <= x <= L, distinct, not a mechanism",
       "the supports (default: pinned at both ends and at every joint between spans); a "
       "node is placed at each"},
      [&beam](const std::string& text) { beam.supports = parse_supports(text); },
      [&beam] { return supports_text(beam.supports); });
  l.declare(
      {"bridge.damage", "m", "",
       "none, or x0:x1:factor,... with 0 <= x0 < x1 <= L, 1e-6 <= factor <= 1e6",
       "EJ times factor over [x0, x1] m; an element partly inside gets 1 + (factor-1) x the "
       "fraction of its length inside"},
      [&beam](const std::string& text) { beam.damage = parse_ranges("bridge.damage", text, "EJ"); },
      [&beam] { return damage_text(beam.damage); });
  l.declare(
      {"bridge.mass_damage", "m", "",
       "none, or x0:x1:factor,... with 0 <= x0 < x1 <= L, 1e-6 <= factor <= 1e6",
       "mass per length mu times factor over [x0, x1] m (overlap fractions as "
       "bridge.damage)"},
      [&beam](const std::string& text) {
        beam.mass_damage = parse_ranges("bridge.mass_damage", text, "mu");
      },
      [&beam] { return damage_text(beam.mass_damage); });
  // A factor profile along the deck (a CSV file), for EJ or for mu.
  const auto declare_profile = [&l](const char* k, FactorProfile& field, const char* quantity) {
    l.declare(
        {k, "", "", "none, or a CSV x_m,factor covering [0, L], x increasing, factors > 0",
         std::string(quantity) +
             "(x) factor, linear between the points; each element gets its mean"},
        [k, &field](const std::string& text) { field = read_profile(k, text); },
        [&field] { return field.source; });
  };
  declare_profile("bridge.stiffness_profile", beam.stiffness_profile, "EJ");
  declare_profile("bridge.mass_profile", beam.mass_profile, "mu");
  l.declare(
      {"bridge.support_damage", "", "",
       "none, or N:vertical:factor | N:rotational:factor,... on a spring of bridge.supports "
       "(N = 1.. from the left), factor > 0",
       "a bearing's stiffness change: that spring times factor"},
      [&beam](const std::string& text) { beam.support_damage = parse_support_damage(text); },
      [&beam] { return support_damage_text(beam.support_damage); });
}

}  // namespace vbi
