#include "vbi/structure/beam_spec.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <string>

#include "vbi/core/error.hpp"

namespace vbi {

double BeamSpec::total_length() const {
  return std::accumulate(span_lengths.begin(), span_lengths.end(), 0.0);
}

std::vector<Support> BeamSpec::effective_supports() const {
  std::vector<Support> out = supports;
  if (out.empty()) {
    // The classic continuous beam: pinned at both ends and over every joint between spans.
    double x = 0.0;
    out.push_back({0.0, SupportCondition::fixed(), SupportCondition::free()});
    for (double span : span_lengths) {
      x += span;
      out.push_back({x, SupportCondition::fixed(), SupportCondition::free()});
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Support& a, const Support& b) { return a.x < b.x; });
  for (const SupportDamage& d : support_damage) {
    if (d.support < 1 || d.support > static_cast<int>(out.size())) continue;  // validate() says
    SupportCondition& c =
        d.rotational ? out[d.support - 1].rotational : out[d.support - 1].vertical;
    if (c.kind == SupportCondition::Kind::spring) c.stiffness *= d.factor;
  }
  return out;
}

std::string to_string(const SupportCondition& c) {
  switch (c.kind) {
    case SupportCondition::Kind::fixed:
      return "fixed";
    case SupportCondition::Kind::free:
      return "free";
    case SupportCondition::Kind::spring:
      break;
  }
  return format_number(c.stiffness);
}

namespace {
bool same(const DamageRange& a, const DamageRange& b) {
  return a.x_begin == b.x_begin && a.x_end == b.x_end && a.stiffness_factor == b.stiffness_factor;
}
bool same(const Support& a, const Support& b) {
  return a.x == b.x && a.vertical == b.vertical && a.rotational == b.rotational;
}
bool same(const SupportDamage& a, const SupportDamage& b) {
  return a.support == b.support && a.rotational == b.rotational && a.factor == b.factor;
}
template <class T>
bool same_list(const std::vector<T>& a, const std::vector<T>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const T& x, const T& y) { return same(x, y); });
}
bool same(const FactorProfile& a, const FactorProfile& b) {
  return a.x == b.x && a.factor == b.factor;
}
}  // namespace

bool operator==(const BeamSpec& a, const BeamSpec& b) {
  return a.span_lengths == b.span_lengths && a.elements_per_span == b.elements_per_span &&
         a.youngs_modulus == b.youngs_modulus &&
         a.second_moment_of_area == b.second_moment_of_area &&
         a.mass_per_length == b.mass_per_length && same_list(a.supports, b.supports) &&
         same_list(a.damage, b.damage) && same_list(a.mass_damage, b.mass_damage) &&
         same(a.stiffness_profile, b.stiffness_profile) && same(a.mass_profile, b.mass_profile) &&
         same_list(a.support_damage, b.support_damage);
}

namespace {
/// Folds values into a 64-bit hash (the boost::hash_combine mixing, widened to 64 bits).
class HashFold {
 public:
  void add(std::size_t v) { h_ ^= v + 0x9e3779b97f4a7c15ULL + (h_ << 6) + (h_ >> 2); }
  // Equal doubles must hash alike: -0 == +0, so both fold as +0.
  void add(double x) { add(std::hash<double>{}(x == 0.0 ? 0.0 : x)); }
  void add(const std::vector<double>& xs) {
    add(xs.size());
    for (double x : xs) add(x);
  }
  void add(const SupportCondition& c) {
    add(static_cast<std::size_t>(c.kind));
    add(c.stiffness);
  }
  void add(const std::vector<DamageRange>& ranges) {
    add(ranges.size());
    for (const DamageRange& r : ranges) {
      add(r.x_begin);
      add(r.x_end);
      add(r.stiffness_factor);
    }
  }
  std::size_t value() const { return h_; }

 private:
  std::size_t h_ = 0;
};
}  // namespace

std::size_t structure_hash(const BeamSpec& spec) {
  HashFold h;
  h.add(spec.span_lengths);
  h.add(static_cast<std::size_t>(spec.elements_per_span));
  h.add(spec.youngs_modulus);
  h.add(spec.second_moment_of_area);
  h.add(spec.mass_per_length);
  h.add(spec.supports.size());
  for (const Support& s : spec.supports) {
    h.add(s.x);
    h.add(s.vertical);
    h.add(s.rotational);
  }
  h.add(spec.damage);
  h.add(spec.mass_damage);
  for (const FactorProfile* profile : {&spec.stiffness_profile, &spec.mass_profile}) {
    h.add(profile->x);
    h.add(profile->factor);
  }
  h.add(spec.support_damage.size());
  for (const SupportDamage& d : spec.support_damage) {
    h.add(static_cast<std::size_t>(d.support));
    h.add(static_cast<std::size_t>(d.rotational));
    h.add(d.factor);
  }
  return h.value();
}

double FactorProfile::mean(double a, double b) const {
  // ∫_a^b f dx / (b − a) of the piecewise-linear f through the points, segment by segment
  // (the trapezoid rule is exact on each linear piece).
  if (x.size() == 1) return factor.front();
  const auto value = [&](std::size_t i, double at) {  // f on segment [x_i, x_{i+1}]
    return factor[i] + (at - x[i]) / (x[i + 1] - x[i]) * (factor[i + 1] - factor[i]);
  };
  const auto first = std::upper_bound(x.begin(), x.end(), a) - x.begin() - 1;
  double integral = 0.0;
  for (std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, first));
       i + 1 < x.size() && x[i] < b; ++i) {
    const double lo = std::max(a, x[i]), hi = std::min(b, x[i + 1]);
    if (hi > lo) integral += 0.5 * (value(i, lo) + value(i, hi)) * (hi - lo);
  }
  return integral / (b - a);
}

double element_factor(const std::vector<DamageRange>& ranges, const FactorProfile& profile,
                      double x_left, double x_right) {
  const double length = x_right - x_left;
  double factor = 1.0;
  for (const DamageRange& d : ranges) {
    const double overlap = std::min(x_right, d.x_end) - std::max(x_left, d.x_begin);
    if (overlap > 0.0) factor *= 1.0 + (d.stiffness_factor - 1.0) * (overlap / length);
  }
  if (!profile.empty()) factor *= profile.mean(x_left, x_right);
  return factor;
}

namespace {

void validate_ranges(const char* parameter, const std::vector<DamageRange>& ranges, double length) {
  for (const DamageRange& d : ranges) {
    const std::string text = format_number(d.x_begin) + ":" + format_number(d.x_end) + ":" +
                             format_number(d.stiffness_factor);
    if (!(d.x_begin < d.x_end))
      throw SpecError(parameter, text,
                      "a range x0:x1:factor needs x0 < x1 [m] (a range of no length damages "
                      "nothing)");
    if (d.x_begin < 0.0 || d.x_end > length)
      throw SpecError(
          parameter, text,
          "the range must lie on the deck, within [0, " + format_number(length) + "] m");
    if (!(d.stiffness_factor > 0.0) || !std::isfinite(d.stiffness_factor))
      throw SpecError(parameter, text, "the factor must be a finite number > 0");
  }
}

void validate_profile(const char* parameter, const FactorProfile& p, double length) {
  if (p.empty()) return;
  const std::string& name = p.source.empty() ? std::string("the profile") : p.source;
  if (p.x.size() != p.factor.size()) throw SpecError(parameter, name, "needs one factor per point");
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    if (!std::isfinite(p.x[i]) || !(p.factor[i] > 0.0) || !std::isfinite(p.factor[i]))
      throw SpecError(parameter, name,
                      "point " + std::to_string(i + 1) +
                          ": x must be finite and the factor a "
                          "finite number > 0");
    if (i > 0 && !(p.x[i] > p.x[i - 1]))
      throw SpecError(parameter, name,
                      "x must increase strictly (point " + std::to_string(i + 1) + " at " +
                          format_number(p.x[i]) + " m)");
  }
  if (p.x.front() > 0.0 || p.x.back() < length)
    throw SpecError(parameter, name,
                    "the profile covers [" + format_number(p.x.front()) + ", " +
                        format_number(p.x.back()) + "] m but must cover the whole deck [0, " +
                        format_number(length) + "] m");
}

std::string support_text(const Support& s) {
  return format_number(s.x) + ":" + to_string(s.vertical) + ":" + to_string(s.rotational);
}

bool restrains(const SupportCondition& c) { return c.kind != SupportCondition::Kind::free; }

}  // namespace

void validate(const BeamSpec& spec) {
  // Single values (spans > 0, E, J, mu > 0) are checked where the keys are read; here the
  // invariants between them.
  if (spec.span_lengths.empty())
    throw SpecError("bridge.spans", "", "give at least one span length [m]");
  const double length = spec.total_length();

  // Supports: on the deck, distinct, each restraining something, together no mechanism.
  std::vector<Support> supports = spec.supports;
  std::stable_sort(supports.begin(), supports.end(),
                   [](const Support& a, const Support& b) { return a.x < b.x; });
  const double coincident = 1e-9 * length;  // [m]
  for (std::size_t i = 0; i < supports.size(); ++i) {
    const Support& s = supports[i];
    if (!(s.x >= 0.0 && s.x <= length))
      throw SpecError(
          "bridge.supports", support_text(s),
          "the support must lie on the deck, within [0, " + format_number(length) + "] m");
    if (i > 0 && s.x - supports[i - 1].x <= coincident)
      throw SpecError("bridge.supports", support_text(s),
                      "two supports at one point (" + format_number(s.x) +
                          " m); give each point one support with both its conditions");
    if (!restrains(s.vertical) && !restrains(s.rotational))
      throw SpecError("bridge.supports", support_text(s),
                      "the support restrains nothing (free:free); remove it");
    for (const SupportCondition* c : {&s.vertical, &s.rotational})
      if (c->kind == SupportCondition::Kind::spring &&
          !(c->stiffness > 0.0 && std::isfinite(c->stiffness)))
        throw SpecError("bridge.supports", support_text(s),
                        "a spring stiffness must be a finite number > 0 [N/m or N m/rad]");
  }
  const std::vector<Support> effective = spec.effective_supports();
  // A planar beam's rigid motions are w = a + b x: a vertical restraint at x_i removes
  // a + b x_i, a rotational one removes b. The beam is held when these span both (rank 2).
  int vertical = 0, rotational = 0;
  for (const Support& s : effective) {
    vertical += restrains(s.vertical);
    rotational += restrains(s.rotational);
  }
  if (!(vertical >= 2 || (vertical >= 1 && rotational >= 1))) {
    std::string listed;
    for (const Support& s : effective) listed += (listed.empty() ? "" : ",") + support_text(s);
    throw SpecError("bridge.supports", listed,
                    "the beam is a mechanism (it can move as a rigid body): it needs two vertical "
                    "restraints (fixed or spring) at different points, or one vertical and one "
                    "rotational");
  }

  // Support damage: an existing support's spring.
  for (const SupportDamage& d : spec.support_damage) {
    const std::string text = std::to_string(d.support) + ":" +
                             (d.rotational ? "rotational" : "vertical") + ":" +
                             format_number(d.factor);
    if (d.support < 1 || d.support > static_cast<int>(effective.size()))
      throw SpecError("bridge.support_damage", text,
                      "there are " + std::to_string(effective.size()) +
                          " supports (numbered 1.. from the left)");
    if (!(d.factor > 0.0) || !std::isfinite(d.factor))
      throw SpecError("bridge.support_damage", text,
                      "the factor must be a finite number > 0");
    const SupportCondition& c =
        d.rotational ? effective[d.support - 1].rotational : effective[d.support - 1].vertical;
    if (c.kind != SupportCondition::Kind::spring)
      throw SpecError("bridge.support_damage", text,
                      "support " + std::to_string(d.support) + " is " + to_string(c) + " in " +
                          (d.rotational ? "rotation" : "the vertical") +
                          "; only a spring's stiffness can change (give it one in "
                          "bridge.supports)");
  }

  validate_ranges("bridge.damage", spec.damage, length);
  validate_ranges("bridge.mass_damage", spec.mass_damage, length);
  validate_profile("bridge.stiffness_profile", spec.stiffness_profile, length);
  validate_profile("bridge.mass_profile", spec.mass_profile, length);
}

}  // namespace vbi
