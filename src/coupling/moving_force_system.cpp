#include "vbi/coupling/moving_force_system.hpp"

#include "vbi/coupling/growth_bounds.hpp"
#include "vbi/structure/modal_analysis.hpp"

namespace vbi {

namespace {
std::vector<Probe> all_probes(const BeamStructure& beam, const SensorLayout& sensors) {
  std::vector<Probe> probes = bridge_probes(beam);
  const std::vector<Probe> deck = sensor_probes(beam, sensors, 1);
  probes.insert(probes.end(), deck.begin(), deck.end());
  return probes;
}
}  // namespace

MovingForceSystem::MovingForceSystem(const Bridge& bridge, const MovingForce& load,
                                     const SensorLayout& sensors)
    : bridge_(bridge),
      load_(load),
      bridge_op_(bridge),
      probes_(all_probes(bridge.beam(), sensors)),
      deck_(bridge.beam(), probes_, 1),
      bounds_(
          deck_displacement_bounds(bridge.beam(), deck_static_scale(bridge.beam(), load.force))) {}

std::string MovingForceSystem::describe_dof(Index i) const {
  return describe_deck_dof(bridge_.beam(), i);
}

void MovingForceSystem::output_row(const State& state, double* row) const {
  const double position = load_.position(state.t);
  deck_.update(&position, &load_.force, &load_.force, 1);
  evaluate_probes(probes_, state, 0, row, [&](const Probe& p) {
    switch (p.quantity) {
      case ProbeQuantity::front_position:
        return position;
      case ProbeQuantity::contact_force:
        return load_.force;
      case ProbeQuantity::road_elevation:
        return 0.0;  // no road
      default:
        return deck_.value(p, state.u);
    }
  });
}

double MovingForceSystem::exit_time() const {
  return load_.motion().time_at(bridge_.beam().length());
}

double MovingForceSystem::highest_circular_frequency() const {
  return vbi::highest_circular_frequency(bridge_.stiffness(), bridge_.mass());
}

void MovingForceSystem::residual(double t, ConstVectorRef u, ConstVectorRef v, ConstVectorRef a,
                                 VectorRef r) {
  r.setZero();
  bridge_.beam().locate(load_.position(t)).scatter(-load_.force, r);
  bridge_op_.subtract_forces(u, v, a, r);
}

void MovingForceSystem::apply(const EffectiveCoefficients& c, double, ConstVectorRef x,
                              VectorRef y) {
  bridge_op_.apply(c, x, y);
}

void MovingForceSystem::solve(const EffectiveCoefficients& c, double, ConstVectorRef b,
                              VectorRef x) {
  bridge_op_.factorize(c);
  // b and x may be views into other storage; CHOLMOD wants contiguous columns, which Ref<> of a
  // vector guarantees (inner stride 1).
  bridge_op_.solve(b.data(), x.data(), 1);
}

}  // namespace vbi
