// The vehicle as data (vbi/vehicle/vehicle.hpp) against references worked out by hand: static
// tyre loads from the equilibrium of the whole vehicle and of the body, the closed-form
// eigenvalues of the quarter car, the hand-assembled half-car matrices; and bad input.
#include "vbi/vehicle/vehicle.hpp"

#include <Eigen/Cholesky>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "../support/vehicles.hpp"
#include "vbi/core/error.hpp"

using namespace vbi;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

using vbi::test::three_axle_truck;

/// A half car with nothing symmetric about it: the centre of mass is not midway, the two axles
/// differ in mass, springs and dashpots.
VehicleSpec lopsided_half_car() {
  VehicleSpec spec;
  spec.body_mass = 14000;
  spec.body_pitch_inertia = 80000;
  spec.axles = {{2.0, 600, 3e5, 8e3, 1.5e6, 500}, {-3.5, 900, 7e5, 1.5e4, 2.5e6, 900}};
  return spec;
}

VehicleSpec quarter_car(double body_mass, double axle_mass, double suspension_stiffness,
                        double tyre_stiffness) {
  VehicleSpec spec;
  spec.body_mass = body_mass;
  spec.pitch = false;
  spec.axles = {{0.0, axle_mass, suspension_stiffness, 1e4, tyre_stiffness, 0.0}};
  return spec;
}

double total_weight(const VehicleSpec& spec) {
  double mass = spec.body_mass;
  for (const Axle& a : spec.axles) mass += a.unsprung_mass;
  return mass * spec.gravity;
}

double sum(const std::vector<double>& values) {
  double total = 0;
  for (double v : values) total += v;
  return total;
}

/// Largest |A − Aᵀ| relative to the largest |A|.
double asymmetry(const Matrix& a) {
  return (a - a.transpose()).cwiseAbs().maxCoeff() / a.cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("vehicle: static loads, frequencies, bad input", "[vehicle]") {
  VehicleSpec half;
  half.axles = {{2.75, 700, 4e5, 1e4, 1.75e6, 0}, {-2.75, 700, 4e5, 1e4, 1.75e6, 0}};
  const Vehicle v(half);
  CHECK(v.static_axle_loads()[0] == Approx(86328.0).epsilon(1e-12));  // (16200/2 + 700) 9.81
  const auto f = v.rigid_ground_frequencies_hz();                     // docs/theory.md §1.2, T2
  CHECK(f[0] == Approx(1.0075).epsilon(1e-4));
  CHECK(f[1] == Approx(1.1558).epsilon(1e-4));
  CHECK(f[2] == Approx(8.8338).epsilon(1e-4));
  CHECK(f[3] == Approx(8.8381).epsilon(1e-4));
  // A three-axle truck: the static loads balance the weight.
  const Vehicle truck(three_axle_truck(0));
  double total = 0;
  for (double w : truck.static_axle_loads()) total += w;
  CHECK(total == Approx((20000 + 700 + 1100 + 1100) * 9.81).epsilon(1e-12));
  // Single values are checked where the keys are read (tests/io/config_test.cpp); validate()
  // holds the invariants between fields.
  VehicleSpec bad = half;
  bad.axles[1].offset = 3.0;
  try {
    validate(bad);
    FAIL("no exception");
  } catch (const SpecError& e) {
    CHECK(e.key() == "vehicle.axle_offsets");
  }
  bad = half;
  bad.axles.back().offset = 1.0;  // centre of mass behind both axles
  CHECK_THROWS_AS(validate(bad), SpecError);
}

TEST_CASE("vehicle: the static tyre loads add up to the whole weight (m_s + sum m_u) g",
          "[vehicle]") {
  // Vertical equilibrium of the whole vehicle on a rigid road, whatever its springs: the
  // identity is exact, the loads come out of a linear solve, so allow a few rounding errors
  // (relative 1e-12).
  VehicleSpec on_mars = three_axle_truck(2e3);
  on_mars.gravity = 3.71;
  const VehicleSpec specs[] = {quarter_car(16200, 700, 4e5, 1.75e6), quarter_car(450, 40, 3e4, 2e5),
                               lopsided_half_car(), three_axle_truck(0), on_mars};
  for (const VehicleSpec& spec : specs) {
    const Vehicle vehicle(spec);
    INFO(vehicle.n_axles() << " axle(s), g = " << spec.gravity);
    REQUIRE(vehicle.static_axle_loads().size() == spec.axles.size());
    CHECK(sum(vehicle.static_axle_loads()) == Approx(total_weight(spec)).epsilon(1e-12));
    for (double w : vehicle.static_axle_loads()) CHECK(w > 0);
  }
  // One axle: it carries everything.
  const VehicleSpec quarter = quarter_car(16200, 700, 4e5, 1.75e6);
  CHECK(Vehicle(quarter).static_axle_loads()[0] == Approx((16200.0 + 700.0) * 9.81).epsilon(1e-12));
}

TEST_CASE("vehicle: a half car's static loads split the body weight by the lever arms",
          "[vehicle]") {
  // Two axles are statically determinate: moments about the centre of mass give the body's share
  // W_f,s = m_s g (−d_r)/(d_f − d_r), W_r,s = m_s g d_f/(d_f − d_r), independent of the springs;
  // each axle adds its own weight m_u g. Relative tolerance 1e-12.
  const VehicleSpec spec = lopsided_half_car();
  const double g = spec.gravity, ms = spec.body_mass;
  const double df = spec.axles[0].offset, dr = spec.axles[1].offset;  // 2.0, -3.5
  const double front = ms * g * (-dr) / (df - dr) + spec.axles[0].unsprung_mass * g;
  const double rear = ms * g * df / (df - dr) + spec.axles[1].unsprung_mass * g;
  const Vehicle vehicle(spec);
  CHECK(vehicle.static_axle_loads()[0] == Approx(front).epsilon(1e-12));
  CHECK(vehicle.static_axle_loads()[1] == Approx(rear).epsilon(1e-12));
  // The same with ten times stiffer front springs: the split does not move.
  VehicleSpec stiff = spec;
  stiff.axles[0].suspension_stiffness *= 10;
  stiff.axles[0].tyre_stiffness *= 10;
  const Vehicle stiffer(stiff);
  CHECK(stiffer.static_axle_loads()[0] == Approx(front).epsilon(1e-12));
  CHECK(stiffer.static_axle_loads()[1] == Approx(rear).epsilon(1e-12));
  // 14000 kg with the centre of mass 2 m behind the front axle, 3.5 m ahead of the rear one:
  // 7/11 of the body on the front axle.
  CHECK(front == Approx((14000.0 * 3.5 / 5.5 + 600.0) * 9.81).epsilon(1e-14));
}

TEST_CASE("vehicle: quarter-car rigid-ground frequencies are the closed-form 2-DOF ones",
          "[vehicle]") {
  // M = diag(m_s, m_u), K = [k_s, −k_s; −k_s, k_s + k_t]: det(K − ω² M) = 0 is
  //   m_s m_u ω⁴ − (k_s m_u + (k_s + k_t) m_s) ω² + k_s k_t = 0,
  // solved without cancellation (larger root from the formula, smaller by Vieta). The vehicle
  // solves a generalised eigenproblem instead: relative tolerance 1e-10.
  struct Case {
    double ms, mu, ks, kt;
  };
  for (const Case c :
       {Case{16200, 700, 4e5, 1.75e6}, Case{450, 40, 3e4, 2e5}, Case{1000, 1000, 1e6, 1e6}}) {
    const double a = c.ms * c.mu, b = c.ks * c.mu + (c.ks + c.kt) * c.ms, k = c.ks * c.kt;
    const double high = (b + std::sqrt(b * b - 4 * a * k)) / (2 * a);
    const double low = k / (a * high);
    const Vehicle vehicle(quarter_car(c.ms, c.mu, c.ks, c.kt));
    const std::vector<double> f = vehicle.rigid_ground_frequencies_hz();
    INFO("m_s " << c.ms << " m_u " << c.mu << " k_s " << c.ks << " k_t " << c.kt);
    REQUIRE(f.size() == 2);
    CHECK(f[0] == Approx(std::sqrt(low) / (2 * M_PI)).epsilon(1e-10));
    CHECK(f[1] == Approx(std::sqrt(high) / (2 * M_PI)).epsilon(1e-10));
  }
  // And the closed form itself against the classic decoupled estimates, good to 0.1 % for a
  // light axle (m_u / m_s = 0.043): body bounce on the two springs in series,
  // sqrt(k_s k_t / (k_s + k_t) / m_s) / 2π = 0.7135 Hz, wheel hop on both springs with the body
  // held, sqrt((k_s + k_t) / m_u) / 2π = 8.8204 Hz.
  const double ms = 16200, mu = 700, ks = 4e5, kt = 1.75e6;
  const std::vector<double> f = Vehicle(quarter_car(ms, mu, ks, kt)).rigid_ground_frequencies_hz();
  CHECK(f[0] == Approx(std::sqrt(ks * kt / (ks + kt) / ms) / (2 * M_PI)).epsilon(2e-3));
  CHECK(f[1] == Approx(std::sqrt((ks + kt) / mu) / (2 * M_PI)).epsilon(2e-3));
}

TEST_CASE(
    "vehicle: mass, damping and stiffness are symmetric, mass and stiffness positive definite",
    "[vehicle]") {
  // Each suspension adds k b bᵀ, each tyre a diagonal term: symmetric up to rounding (a few ulps
  // of the largest entry; exact without fused multiply-adds).
  for (const VehicleSpec& spec :
       {quarter_car(16200, 700, 4e5, 1.75e6), lopsided_half_car(), three_axle_truck(3e3)}) {
    const Vehicle vehicle(spec);
    INFO(vehicle.n_axles() << " axle(s)");
    const Index n = vehicle.n_dofs();
    for (const Matrix* m : {&vehicle.mass(), &vehicle.damping(), &vehicle.stiffness(),
                            &vehicle.suspension_damping(), &vehicle.suspension_stiffness()}) {
      REQUIRE(m->rows() == n);
      REQUIRE(m->cols() == n);
      CHECK(asymmetry(*m) <= 4 * eps);
    }
    CHECK(Eigen::LLT<Matrix>(vehicle.mass()).info() == Eigen::Success);
    CHECK(Eigen::LLT<Matrix>(vehicle.stiffness()).info() == Eigen::Success);
  }
}

TEST_CASE("vehicle: half-car matrices are the hand-assembled ones", "[vehicle]") {
  // DOFs [y_s, θ, y_uf, y_ur]; suspension i stretches by y_s + d_i θ − y_ui.
  const VehicleSpec spec = lopsided_half_car();
  const Axle &f = spec.axles[0], &r = spec.axles[1];
  const double df = f.offset, dr = r.offset;
  Matrix m = Matrix::Zero(4, 4), k = Matrix::Zero(4, 4), c = Matrix::Zero(4, 4);
  m.diagonal() << spec.body_mass, spec.body_pitch_inertia, f.unsprung_mass, r.unsprung_mass;
  const auto fill = [&](Matrix& a, double sf, double sr, double tf, double tr) {
    a(0, 0) = sf + sr;
    a(0, 1) = a(1, 0) = sf * df + sr * dr;
    a(1, 1) = sf * df * df + sr * dr * dr;
    a(0, 2) = a(2, 0) = -sf;
    a(0, 3) = a(3, 0) = -sr;
    a(1, 2) = a(2, 1) = -sf * df;
    a(1, 3) = a(3, 1) = -sr * dr;
    a(2, 2) = sf + tf;
    a(3, 3) = sr + tr;
  };
  fill(k, f.suspension_stiffness, r.suspension_stiffness, f.tyre_stiffness, r.tyre_stiffness);
  fill(c, f.suspension_damping, r.suspension_damping, f.tyre_damping, r.tyre_damping);
  const Vehicle vehicle(spec);
  REQUIRE(vehicle.n_dofs() == 4);
  CHECK(vehicle.axle_dof(0) == 2);
  CHECK(vehicle.axle_dof(1) == 3);
  CHECK(vehicle.mass() == m);  // copied, no arithmetic
  CHECK((vehicle.stiffness() - k).cwiseAbs().maxCoeff() <= 1e-14 * k.cwiseAbs().maxCoeff());
  CHECK((vehicle.damping() - c).cwiseAbs().maxCoeff() <= 1e-14 * c.cwiseAbs().maxCoeff());
  // Without the tyres: the suspension-only matrices.
  Matrix ks = k, cs = c;
  ks(2, 2) -= f.tyre_stiffness;
  ks(3, 3) -= r.tyre_stiffness;
  cs(2, 2) -= f.tyre_damping;
  cs(3, 3) -= r.tyre_damping;
  CHECK((vehicle.suspension_stiffness() - ks).cwiseAbs().maxCoeff() <=
        1e-14 * k.cwiseAbs().maxCoeff());
  CHECK((vehicle.suspension_damping() - cs).cwiseAbs().maxCoeff() <=
        1e-14 * c.cwiseAbs().maxCoeff());
  CHECK(vehicle.length() == 5.5);
  CHECK(vehicle.distance_behind_front(1) == 5.5);
}
