// Natural frequencies and mode shapes of the articulated vehicle (the tractor_semitrailer preset)
// on rigid ground, against an eigen computation written independently of vbi's assembly.
//
// vbi assembles each spring as k b bᵀ over the coordinates and removes the fifth-wheel hinge by
// expressing one coordinate by the others (q = T p, M = TᵀMT, K = TᵀKT; src/vehicle/vehicle.cpp).
// The reference here does neither: its stiffness matrix is written out entry by entry from the
// textbook equations of a body on axles (a spring between the body's point at lever arm d from
// its centre of mass and an axle: K(y,y) += k, K(y,θ) += k d, K(θ,θ) += k d², K(y,u) −= k,
// K(θ,u) −= k d, K(u,u) += k + k_t), over all nine coordinates
//   [y_tractor, θ_tractor, y_trailer, θ_trailer, y_u1 .. y_u5],
// and the hinge is kept as a constraint with its force as a Lagrange multiplier λ:
//   [K  Bᵀ] [q]        [M  0] [q]
//   [B  0 ] [λ] = ω²   [0  0] [λ],   B q = y_1 + (x_h − x_1) θ_1 − y_2 − (x_h − x_2) θ_2 = 0,
// solved by the QZ algorithm (Eigen::GeneralizedEigenSolver), keeping the finite eigenvalues.
// The vehicle's data are written here as numbers and checked against the preset's file first.
//
// Compared: the 8 frequencies (1.411, 1.589, 5.235, 8.851, 10.54, 11.981, 11.982, 12.13 Hz)
// relative, tolerance 1e-12 (both are direct solves in double precision of the same problem, the
// QZ one on a 10 × 10 pencil; measured ≤ 1.3e-14), and the mode shapes over the nine coordinates
// (vbi's p mapped by T) by the modal assurance criterion MAC = (φᵀψ)² / (φᵀφ ψᵀψ) ≥ 1 − 1e-12 per
// mode (modes 6 and 7, the trailer axles' hop, are 1e-3 Hz apart and still separate); and the
// hinge: each vbi mode satisfies B q = 0 (relative 1e-11).
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "vbi/vehicle/vehicle.hpp"
#include "vbi/vehicle/vehicle_presets.hpp"

using namespace vbi;

namespace {

struct Axle5 {
  int body;  ///< 0 tractor, 1 trailer
  double x, mass, k_s, k_t;
};

// data/vehicles/tractor_semitrailer.ini, written out.
// (VBI-2D's Vehicle_2A3, docs/theory.md §1.2.)
constexpr double m1 = 4500, i1 = 4604, x1 = -0.5;    // tractor
constexpr double m2 = 31450, i2 = 16302, x2 = -8.8;  // semitrailer
constexpr double x_hinge = -2.65;                    // fifth wheel
const std::vector<Axle5> axles{{0, 0.0, 700, 4e5, 1.75e6},    {0, -3.0, 1100, 1e6, 3.5e6},
                               {1, -10.6, 750, 7.5e5, 3.5e6}, {1, -11.7, 750, 7.5e5, 3.5e6},
                               {1, -12.8, 750, 7.5e5, 3.5e6}};

}  // namespace

TEST_CASE("articulated vehicle: modes of the tractor-semitrailer against a Lagrange-multiplier "
          "eigen solve",
          "[validation]") {
  // The preset still holds the values written above.
  const VehiclePreset* preset = find_vehicle_preset("tractor_semitrailer");
  REQUIRE(preset != nullptr);
  const auto multibody = multibody_of(*preset);
  REQUIRE(multibody);
  const MultibodySpec& data = *multibody;
  REQUIRE(data.bodies.size() == 2);
  CHECK(data.bodies[0].mass == m1);
  CHECK(data.bodies[0].pitch_inertia == i1);
  CHECK(data.bodies[0].x == x1);
  CHECK(data.bodies[1].mass == m2);
  CHECK(data.bodies[1].pitch_inertia == i2);
  CHECK(data.bodies[1].x == x2);
  REQUIRE(data.hinges.size() == 1);
  CHECK(data.hinges[0].x == x_hinge);
  REQUIRE(data.axles.size() == axles.size());
  for (std::size_t i = 0; i < axles.size(); ++i) {
    CHECK(data.axles[i].x == axles[i].x);
    CHECK(data.axles[i].mass == axles[i].mass);
    CHECK(data.axles[i].suspension_stiffness == axles[i].k_s);
    CHECK(data.axles[i].tyre_stiffness == axles[i].k_t);
  }

  // The reference: nine coordinates, the hinge as a constraint.
  const int n = 4 + static_cast<int>(axles.size());
  Matrix k = Matrix::Zero(n, n), m = Matrix::Zero(n, n);
  m(0, 0) = m1;
  m(1, 1) = i1;
  m(2, 2) = m2;
  m(3, 3) = i2;
  for (std::size_t i = 0; i < axles.size(); ++i) {
    const Axle5& a = axles[i];
    const int y = 2 * a.body, th = y + 1, u = 4 + static_cast<int>(i);
    const double d = a.x - (a.body == 0 ? x1 : x2);  // lever arm from the body's centre of mass
    m(u, u) = a.mass;
    k(y, y) += a.k_s;
    k(y, th) += a.k_s * d;
    k(th, y) += a.k_s * d;
    k(th, th) += a.k_s * d * d;
    k(y, u) -= a.k_s;
    k(u, y) -= a.k_s;
    k(th, u) -= a.k_s * d;
    k(u, th) -= a.k_s * d;
    k(u, u) += a.k_s + a.k_t;
  }
  Vector b = Vector::Zero(n);
  b[0] = 1.0;
  b[1] = x_hinge - x1;
  b[2] = -1.0;
  b[3] = -(x_hinge - x2);
  Matrix a_pencil = Matrix::Zero(n + 1, n + 1), b_pencil = Matrix::Zero(n + 1, n + 1);
  a_pencil.topLeftCorner(n, n) = k;
  a_pencil.block(0, n, n, 1) = b;
  a_pencil.block(n, 0, 1, n) = b.transpose();
  b_pencil.topLeftCorner(n, n) = m;
  Eigen::GeneralizedEigenSolver<Matrix> qz(a_pencil, b_pencil, true);
  REQUIRE(qz.info() == Eigen::Success);
  struct Mode {
    double omega2;
    Vector shape;
  };
  std::vector<Mode> reference;
  for (Index j = 0; j < n + 1; ++j) {
    const std::complex<double> alpha = qz.alphas()[j];
    const double beta = qz.betas()[j];
    if (std::abs(beta) < 1e-12 * std::abs(alpha)) continue;  // the multiplier's infinite ones
    const std::complex<double> lambda = alpha / beta;
    REQUIRE(std::abs(lambda.imag()) < 1e-9 * std::abs(lambda.real()));
    reference.push_back({lambda.real(), qz.eigenvectors().col(j).head(n).real()});
  }
  std::sort(reference.begin(), reference.end(),
            [](const Mode& p, const Mode& q) { return p.omega2 < q.omega2; });

  // vbi.
  const Vehicle vehicle(preset_vehicle(*preset));
  REQUIRE(vehicle.n_dofs() == n - 1);
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> eig(vehicle.stiffness(), vehicle.mass());
  const std::vector<double> f_hz = vehicle.rigid_ground_frequencies_hz();
  REQUIRE(reference.size() == static_cast<std::size_t>(vehicle.n_dofs()));
  // vbi's coordinates are in the same order (bodies' bounce and pitch, then the axles front first).
  for (Index j = 0; j < vehicle.n_dofs(); ++j) {
    const double f_ref = std::sqrt(reference[j].omega2) / (2 * M_PI);
    const Vector phi = vehicle.coordinate_map() * eig.eigenvectors().col(j);
    const Vector& psi = reference[j].shape;
    const double mac = std::pow(phi.dot(psi), 2) / (phi.squaredNorm() * psi.squaredNorm());
    INFO("mode " << j + 1 << ": vbi " << f_hz[j] << " Hz, reference " << f_ref << " Hz, MAC "
                 << mac);
    CHECK(std::abs(f_hz[j] - f_ref) <= 1e-12 * f_ref);
    CHECK(mac >= 1 - 1e-12);
    CHECK(std::abs(b.dot(phi)) <= 1e-11 * phi.cwiseAbs().maxCoeff());
  }
}
