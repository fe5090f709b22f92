#pragma once
/// \file
/// What the user says about the bridge: the `bridge.*` keys of docs/interface.md, in SI units.

#include <vector>

namespace vbi {

/// Elements whose centre lies in [x_begin, x_end] get their bending stiffness EJ multiplied by
/// `stiffness_factor` (a crack or loss of section; `bridge.damage = x0:x1:factor`).
struct DamageRange {
  double x_begin = 0.0;           ///< [m]
  double x_end = 0.0;             ///< [m]
  double stiffness_factor = 1.0;  ///< [-], > 0
};

/// A straight prismatic beam over one or more spans, pinned at every support (simply supported for
/// one span, continuous over intermediate supports). Defaults: the seed study's 15 m bridge
/// (Li 2006 T-beam table, docs/theory.md §1.2).
struct BeamSpec {
  std::vector<double> span_lengths{15.0};  ///< [m], each > 0
  int elements_per_span = 20;              ///< Euler–Bernoulli elements per span, ≥ 1
  double youngs_modulus = 3.5e10;          ///< E [Pa]
  double second_moment_of_area = 0.5273;   ///< J [m^4]
  double mass_per_length = 28125.0;        ///< μ [kg/m]
  std::vector<DamageRange> damage;         ///< EJ reductions

  double total_length() const;  ///< [m]
};

/// The invariants between the fields (at least one span, damage ranges on the bridge, each range
/// holding at least one element centre: a range between two centres would damage nothing):
/// SpecError(bridge_spans / bridge_damage). Single values are checked by io/.
void validate(const BeamSpec& spec);

/// The elements (0-based, left to right over the spans) whose centre lies in damage range `range`
/// — the elements whose EJ it multiplies.
std::vector<int> damaged_elements(const BeamSpec& spec, const DamageRange& range);

}  // namespace vbi
