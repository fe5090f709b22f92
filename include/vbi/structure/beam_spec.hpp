#pragma once
/// \file
/// What the user says about the bridge: the `bridge.*` keys of docs/interface.md, in SI units.
/// A straight beam over one or more spans; supports anywhere on it, each with a vertical and a
/// rotational condition; damage as factors on EJ and μ over ranges or as profiles of x, and as
/// changes of a bearing's stiffness. docs/theory.md §2.4–2.5.

#include <cstddef>
#include <string>
#include <vector>

namespace vbi {

/// Elements overlapping [x_begin, x_end] get their bending stiffness EJ (or their mass per length
/// μ) multiplied by 1 + (factor − 1)·φ, φ the fraction of the element's length inside the range:
/// exactly `factor` for an element wholly inside, the length-weighted mean for one partly inside
/// (`bridge.damage = x0:x1:factor`, `bridge.mass_damage`).
struct DamageRange {
  double x_begin = 0.0;           ///< [m]
  double x_end = 0.0;             ///< [m], > x_begin
  double stiffness_factor = 1.0;  ///< [-], > 0 (the factor, on EJ or on μ)
};

/// A factor as a function of x: linear between the points, which must cover the whole deck
/// (`bridge.stiffness_profile`, `bridge.mass_profile`: a CSV x_m,factor). Each element gets the
/// mean of the factor over its length (exact integral of the piecewise-linear function).
struct FactorProfile {
  std::string source;      ///< the file it was read from (for messages and run.json)
  std::vector<double> x;   ///< [m], strictly increasing, x.front() <= 0, x.back() >= L
  std::vector<double> factor;  ///< [-], > 0, one per point
  bool empty() const { return x.empty(); }
  /// The mean of the factor over [a, b] (a < b inside the profile's range).
  double mean(double a, double b) const;
};

/// One direction of a support: restrained, free, or an elastic spring.
struct SupportCondition {
  enum class Kind { fixed, free, spring };
  Kind kind = Kind::fixed;
  double stiffness = 0.0;  ///< spring only: [N/m] (vertical) or [N m/rad] (rotational), > 0
  static SupportCondition fixed() { return {Kind::fixed, 0.0}; }
  static SupportCondition free() { return {Kind::free, 0.0}; }
  static SupportCondition spring(double k) { return {Kind::spring, k}; }
  bool operator==(const SupportCondition& o) const {
    return kind == o.kind && stiffness == o.stiffness;
  }
};

/// A support at x on the deck (a node of the mesh is placed there): pinned = vertical fixed,
/// rotation free; clamped = both fixed; an elastic bearing = a vertical spring.
struct Support {
  double x = 0.0;  ///< [m], 0 <= x <= L
  SupportCondition vertical = SupportCondition::fixed();
  SupportCondition rotational = SupportCondition::free();
};

/// A bearing's stiffness change (`bridge.support_damage = number:direction:factor`): the spring of
/// support `support` (1-based, left to right) in `direction` is multiplied by `factor`.
struct SupportDamage {
  int support = 1;        ///< 1-based index into the supports, ordered by x
  bool rotational = false;  ///< false: the vertical spring
  double factor = 1.0;    ///< [-], > 0
};

/// Defaults: the seed study's 15 m bridge (Li 2006 T-beam table, docs/theory.md §1.2), pinned at
/// both ends.
struct BeamSpec {
  std::vector<double> span_lengths{15.0};  ///< [m], each > 0; the deck is their sum
  int elements_per_span = 20;              ///< Euler–Bernoulli elements per span, ≥ 1
  double youngs_modulus = 3.5e10;          ///< E [Pa]
  double second_moment_of_area = 0.5273;   ///< J [m^4]
  double mass_per_length = 28125.0;        ///< μ [kg/m]
  /// Empty: pinned at both deck ends and at every joint between spans (a continuous beam).
  std::vector<Support> supports;
  std::vector<DamageRange> damage;       ///< EJ factors over ranges
  std::vector<DamageRange> mass_damage;  ///< μ factors over ranges
  FactorProfile stiffness_profile;       ///< EJ(x) factor, empty = none
  FactorProfile mass_profile;            ///< μ(x) factor, empty = none
  std::vector<SupportDamage> support_damage;

  double total_length() const;  ///< [m]
  /// The supports in use, ordered by x: `supports`, or the default pinned ones; support damage
  /// applied.
  std::vector<Support> effective_supports() const;
};

/// The invariants between the fields: at least one span; supports on the deck, at distinct points,
/// restraining the beam (no mechanism: at least two vertical restraints, or one vertical and one
/// rotational); damage ranges on the deck with x0 < x1; profiles covering the deck; support damage
/// on an existing spring. SpecError naming the parameter. Single values are checked by io/.
void validate(const BeamSpec& spec);

/// The factor of element `e` of a beam with these spans (0-based, left to right over the mesh of
/// BeamStructure): what an element's EJ or μ is multiplied by, from the ranges and the profile.
double element_factor(const std::vector<DamageRange>& ranges, const FactorProfile& profile,
                      double x_left, double x_right);

/// A support condition as text: fixed, free or the spring stiffness.
std::string to_string(const SupportCondition& condition);

/// Field-by-field equality (two specs that build the same structure).
bool operator==(const BeamSpec& a, const BeamSpec& b);
inline bool operator!=(const BeamSpec& a, const BeamSpec& b) { return !(a == b); }

/// A hash of every field operator== compares, equal for equal specs (+0 and -0 hash alike), so
/// that many specs are told apart in one pass instead of each compared with every other.
std::size_t structure_hash(const BeamSpec& spec);

}  // namespace vbi
