// The contact-point response (Yang et al.): recovered from the axle's response and its tyre force
// by the signal catalogue, against an independent computation from the coupled state itself —
// the deck's deflection under the wheel (the beam's shape functions at the wheel's position) plus
// the road's elevation there.
#include <catch2/catch.hpp>
#include <cmath>

#include "vbi/analysis/scenario.hpp"
#include "vbi/analysis/signal_catalogue.hpp"
#include "vbi/coupling/vehicle_bridge_system.hpp"
#include "vbi/recording/vehicle_crossing_recorder.hpp"
#include "vbi/road/road_profile.hpp"
#include "vbi/structure/bridge.hpp"
#include "vbi/time/integrator_registry.hpp"
#include "vbi/time/time_loop.hpp"

using namespace vbi;

namespace {

/// Records the history rows and, independently, u_c(t) = w(x_1(t), t) + r(x_1(t)).
class Recorder final : public Observer {
 public:
  Recorder(VehicleCrossingRecorder& rows, const Bridge& bridge, const RoadProfile& road,
           const VehicleMotion& motion, HistoryTable& table)
      : rows_(rows), bridge_(bridge), road_(road), motion_(motion), table_(table) {}
  void observe(const State& s) override {
    rows_.write_row(s, table_.append_row());
    const double x = motion_.start + motion_.speed * s.t;  // the front (first) axle
    const BeamLocation loc = bridge_.beam().locate(x);
    contact.push_back((loc.on_beam ? loc.interpolate(s.u) : 0.0) + road_.elevation(x));
  }
  std::vector<double> contact;

 private:
  VehicleCrossingRecorder& rows_;
  const Bridge& bridge_;
  const RoadProfile& road_;
  VehicleMotion motion_;
  HistoryTable& table_;
};

struct Run {
  HistoryTable history{{}, 0};
  std::vector<double> contact;
  Scenario scenario;
  std::vector<Probe> probes;
};

Run run(double tyre_damping) {
  Run out;
  Scenario& s = out.scenario;
  s.load = find_vehicle_preset("quarter_car")->spec;
  std::get<VehicleSpec>(s.load).axles[0].tyre_damping = tyre_damping;
  s.motion.start = -2.0;
  s.road.source = Iso8608RoadSource{};
  std::get<Iso8608RoadSource>(s.road.source).iso.seed = 5;
  const Bridge bridge(s.beam, s.damping);
  const Vehicle vehicle(std::get<VehicleSpec>(s.load));
  const auto road = make_road_profile(s.road, -10.0, 40.0);
  VehicleBridgeSystem system(bridge, vehicle, *road, s.motion);
  VehicleCrossingRecorder rows(system);
  out.probes = rows.probes();
  const double end = (16.0 - s.motion.start) / s.motion.speed;  // 1 m past the exit
  const long n = step_count(end, s.solver.dt);
  out.history = HistoryTable(probe_names(out.probes), static_cast<std::size_t>(n + 1));
  Recorder recorder(rows, bridge, *road, s.motion, out.history);
  auto integrator = make_integrator(s.solver.integrator);
  State state;
  state.u = Vector::Zero(system.n_dofs());
  state.v = Vector::Zero(system.n_dofs());
  state.a = Vector::Zero(system.n_dofs());
  integrate(system, *integrator, state, s.solver.dt, n, recorder);
  out.contact = std::move(recorder.contact);
  return out;
}

double rms(const std::vector<double>& x) {
  double ss = 0;
  for (double v : x) ss += v * v;
  return std::sqrt(ss / static_cast<double>(x.size()));
}

}  // namespace

TEST_CASE("contact point: displacement and acceleration against the deck under the wheel",
          "[analysis][contact]") {
  for (const double c_t : {0.0, 2000.0}) {
    INFO("tyre damping " << c_t << " N s/m");
    const Run r = run(c_t);
    const SignalCatalogue catalogue(r.probes, vehicle_of(r.scenario));
    const CrossingGeometry g = crossing_geometry(r.scenario);
    const double dt = r.scenario.solver.dt;
    const std::vector<double> disp =
        extract_signal(r.history, g, *catalogue.find("contact1_disp"), dt);
    const std::vector<double> acc =
        extract_signal(r.history, g, *catalogue.find("contact1_acc"), dt);
    // The same window of the independent series: rows while axle 1 is on the bridge.
    const std::size_t first = static_cast<std::size_t>(std::ceil((-g.start / g.speed) / dt - 1e-9));
    REQUIRE(first + disp.size() + 1 < r.contact.size());
    std::vector<double> disp_error(disp.size()), acc_error, reference_acc;
    // The axle's entry and exit instants lie on the time grid here (t = k dt exactly): there the
    // contact velocity jumps by v w'(0 or L) with tyre damping, and a second difference across the
    // jump is not an acceleration, so those samples' accelerations are not compared.
    const double entry = -g.start / g.speed, exit = (g.bridge_length - g.start) / g.speed;
    for (std::size_t i = 0; i < disp.size(); ++i) {
      const std::size_t k = first + i;
      disp_error[i] = disp[i] - r.contact[k];
      const double t = static_cast<double>(k) * dt;
      if (c_t > 0 && (std::abs(t - entry) < 1e-9 || std::abs(t - exit) < 1e-9)) continue;
      reference_acc.push_back((r.contact[k - 1] - 2 * r.contact[k] + r.contact[k + 1]) / (dt * dt));
      acc_error.push_back(acc[i] - reference_acc.back());
    }
    std::vector<double> reference_disp(r.contact.begin() + first,
                                       r.contact.begin() + first + disp.size());
    // c_t = 0: an identity of the tyre law (round-off only). c_t > 0: the tyre's first-order
    // filter by the trapezoid rule, O(dt^2) against the state's own values.
    CHECK(rms(disp_error) <= (c_t == 0 ? 1e-9 : 1e-2) * rms(reference_disp));
    // Acceleration: the axle's integrated acceleration against a second difference of its
    // displacement, O(dt^2) apart (found: 1.1 % of the RMS for c_t = 0); with c_t > 0 the second
    // difference also amplifies the tyre filter's O(dt^2) error (found: 4.3 %).
    CHECK(rms(acc_error) <= (c_t == 0 ? 0.02 : 0.06) * rms(reference_acc));
  }
}
