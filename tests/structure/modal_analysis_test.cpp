// The sparse shift-invert Lanczos path agrees with the dense path and with the exact series.
#include "vbi/structure/modal_analysis.hpp"

#include <catch2/catch.hpp>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "vbi/core/error.hpp"
#include "vbi/structure/beam_structure.hpp"

using namespace vbi;

TEST_CASE("sparse Lanczos (CHOLMOD shift-invert) on a large mesh", "[structure]") {
  // 300 elements = 600 DOFs: above the dense threshold. FE error of f_10 is ~1e-8 there; below
  // that, round-off in factorising the ill-conditioned K (cond ~ n^4) dominates: with 1000
  // elements f_1 is off by 2e-6, so finer meshes are no more accurate.
  BeamSpec spec;
  spec.elements_per_span = 300;
  const BeamStructure beam(spec);
  const std::vector<double> f = lowest_frequencies_hz(beam.stiffness(), beam.mass(), 10);
  const double c = std::sqrt(3.5e10 * 0.5273 / 28125.0);
  for (int n = 1; n <= 10; ++n) {
    const double exact = n * n * M_PI / (2 * 15.0 * 15.0) * c;
    CHECK(std::abs(f[n - 1] - exact) / exact < 1e-7);
  }
  CHECK_THROWS_AS(lowest_frequencies_hz(beam.stiffness(), beam.mass(), 0), std::invalid_argument);
}

namespace {

/// ω_n = (nπ/L)² √(EJ/μ) [rad/s] of a pinned-pinned span (the seed bridge's EJ, μ).
double exact_pinned_omega(int n, double span) {
  return std::pow(n * M_PI / span, 2) * std::sqrt(3.5e10 * 0.5273 / 28125.0);
}

}  // namespace

TEST_CASE("fine single span: 5e4 elements through the stiffness root", "[structure]") {
  // 10^5 DOFs; cond(K) ~ 7·(5e4)^4 ≈ 4e19 is past 1/eps, so the Cholesky path loses the
  // lowest eigenvalues (it returns a negative one). Through the QR of G and the Rayleigh
  // quotient |G φ|²/(φᵀ M φ) the error is ~1e-11 (measured); 1e-9 is the stated tolerance.
  BeamSpec spec;
  spec.elements_per_span = 50000;
  const BeamStructure beam(spec);
  const Modes modes = lowest_modes(beam, 5, true);
  REQUIRE(modes.omega.size() == 5);
  for (int n = 1; n <= 5; ++n) {
    INFO("mode " << n);
    // FE error (nh/L)^4/720·π^4 < 1e-16 here: the difference is round-off alone.
    CHECK(std::abs(modes.omega[n - 1] - exact_pinned_omega(n, 15.0)) /
              exact_pinned_omega(n, 15.0) <
          1e-9);
  }
  // Shapes: M-orthonormal and sin(nπx/L) with deflection DOFs at the nodes.
  const Matrix gram = modes.shapes.transpose() * (beam.mass() * modes.shapes);
  CHECK((gram - Matrix::Identity(5, 5)).cwiseAbs().maxCoeff() < 1e-8);
  const double mu = 28125.0, span = 15.0;  // μ [kg/m], L [m]
  for (int n = 1; n <= 5; ++n) {
    // M-normalised sin: amplitude √(2/(μ L)); sign: largest entry positive.
    const double amplitude = std::sqrt(2.0 / (mu * span));
    double max_error = 0.0;
    const double sign = modes.shapes(beam.free_dof(12345, 0), n - 1) /
                        std::sin(n * M_PI * beam.node_positions()[12345] / span) > 0 ? 1.0 : -1.0;
    for (int node = 1; node < beam.n_nodes() - 1; node += 97) {
      const double x = beam.node_positions()[node];
      const double w = modes.shapes(beam.free_dof(node, 0), n - 1);
      max_error = std::max(max_error, std::abs(w - sign * amplitude * std::sin(n * M_PI * x / span)));
    }
    INFO("mode " << n);
    CHECK(max_error < 1e-5 * amplitude);  // measured 1.3e-6: Lanczos vectors to tol 1e-10
  }
}

TEST_CASE("stiffness root: Gᵀ G equals K", "[structure]") {
  BeamSpec spec;
  spec.span_lengths = {10.0, 15.0, 12.0};
  spec.elements_per_span = 7;
  spec.damage = {{4.0, 6.0, 0.7}};
  const BeamStructure beam(spec);
  const SparseMatrix g = beam.stiffness_root();
  const Matrix ktk = Matrix(SparseMatrix(g.transpose() * g));
  const Matrix k = Matrix(beam.stiffness());
  CHECK((ktk - k).cwiseAbs().maxCoeff() < 1e-12 * k.cwiseAbs().maxCoeff());
}

TEST_CASE("sparse modes with shapes agree with the dense solver", "[structure]") {
  // 3 unequal spans, 60 elements each: 361 DOFs, above the dense limit. The two sparse paths
  // (Cholesky of K, QR of G) agree to 1e-10; the dense generalised solver is the less accurate
  // one here (its error is ~eps·λ_max/λ on λ: ~2e-9 measured on ω₁), so it is held to 1e-8.
  BeamSpec spec;
  spec.span_lengths = {10.0, 15.0, 12.0};
  spec.elements_per_span = 60;
  const BeamStructure beam(spec);
  REQUIRE(beam.n_dofs() > dense_modal_limit);
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> dense(Matrix(beam.stiffness()),
                                                         Matrix(beam.mass()));
  const SparseMatrix root = beam.stiffness_root();
  const Modes by_root = lowest_modes(beam.stiffness(), beam.mass(), 8, true, &root);
  const Modes by_cholesky = lowest_modes(beam.stiffness(), beam.mass(), 8, true);
  const Matrix gram = by_root.shapes.transpose() * (beam.mass() * by_root.shapes);
  CHECK((gram - Matrix::Identity(8, 8)).cwiseAbs().maxCoeff() < 1e-10);
  for (const Modes* modes : {&by_root, &by_cholesky}) {
    for (int i = 0; i < 8; ++i) {
      const double reference = by_root.omega[i], exact = std::sqrt(dense.eigenvalues()[i]);
      CHECK(std::abs(modes->omega[i] - reference) / reference < 1e-10);
      CHECK(std::abs(modes->omega[i] - exact) / exact < 1e-8);
      Vector phi = dense.eigenvectors().col(i);
      if (phi.dot(modes->shapes.col(i)) < 0) phi = -phi;
      CHECK((modes->shapes.col(i) - phi).cwiseAbs().maxCoeff() < 1e-6 * phi.cwiseAbs().maxCoeff());
      Index at = 0;
      modes->shapes.col(i).cwiseAbs().maxCoeff(&at);
      CHECK(modes->shapes(at, i) > 0.0);
    }
  }
}

TEST_CASE("equal spans: a clustered spectrum converges", "[structure]") {
  // 60 equal spans of 10 elements (1 199 DOFs): the lowest 60 frequencies lie in one band
  // from the single-span ω_1 up; the lowest is exactly the pinned-pinned ω_1 of one span
  // (the mode alternates span by span), up to the 10-element FE error (< 1e-6).
  BeamSpec spec;
  spec.span_lengths.assign(60, 15.0);
  spec.elements_per_span = 10;
  const BeamStructure beam(spec);
  const Modes modes = lowest_modes(beam, 10, false);
  CHECK(std::abs(modes.omega[0] - exact_pinned_omega(1, 15.0)) / exact_pinned_omega(1, 15.0) < 1e-5);
  // Against the dense solver, whose own error is ~1e-9 at this size (see above).
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> dense(Matrix(beam.stiffness()),
                                                         Matrix(beam.mass()), Eigen::EigenvaluesOnly);
  for (int i = 0; i < 10; ++i) {
    const double exact = std::sqrt(dense.eigenvalues()[i]);
    CHECK(std::abs(modes.omega[i] - exact) / exact < 1e-8);
  }
}

TEST_CASE("band path and general sparse path agree, singular K throws on both", "[structure]") {
  // The beams number their DOFs along the axis (half-bandwidth 3): lowest_modes takes the band
  // path. The same problem with its DOFs permuted (i -> 37 i mod n, P K Pᵀ: a wide band) takes the
  // general sparse path (CHOLMOD, SuiteSparseQR). Same eigenvalues exactly; the two paths agree
  // to 1e-10 (measured ~1e-13) and with the dense solver to 1e-8 (its own error, see above).
  BeamSpec spec;
  spec.span_lengths = {10.0, 15.0, 12.0};
  spec.elements_per_span = 60;
  const BeamStructure beam(spec);
  const Index n = beam.n_dofs();
  REQUIRE(n > dense_modal_limit);
  REQUIRE(n % 37 != 0);
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p(static_cast<int>(n));
  for (Index i = 0; i < n; ++i) p.indices()[i] = static_cast<int>((37 * i) % n);
  const SparseMatrix k = beam.stiffness(), m = beam.mass(), root = beam.stiffness_root();
  const SparseMatrix kp = p * k * p.transpose(), mp = p * m * p.transpose();
  const SparseMatrix rootp = root * p.transpose();
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> dense(Matrix(k), Matrix(m),
                                                         Eigen::EigenvaluesOnly);
  const Modes band = lowest_modes(k, m, 8, true, &root);
  const Modes band_cholesky = lowest_modes(k, m, 8, false);
  const Modes general = lowest_modes(kp, mp, 8, true, &rootp);
  const Modes general_cholesky = lowest_modes(kp, mp, 8, false);
  for (int i = 0; i < 8; ++i) {
    INFO("mode " << i + 1);
    const double exact = std::sqrt(dense.eigenvalues()[i]);
    CHECK(std::abs(band.omega[i] - general.omega[i]) / general.omega[i] < 1e-10);
    CHECK(std::abs(band_cholesky.omega[i] - general.omega[i]) / general.omega[i] < 1e-10);
    CHECK(std::abs(general_cholesky.omega[i] - general.omega[i]) / general.omega[i] < 1e-10);
    CHECK(std::abs(band.omega[i] - exact) / exact < 1e-8);
    // The band path's shapes (recovered from the standard form) are the general path's ones.
    const Vector phi = p.transpose() * general.shapes.col(i);
    CHECK((band.shapes.col(i) - phi).cwiseAbs().maxCoeff() < 1e-6 * phi.cwiseAbs().maxCoeff());
  }
  const Matrix gram = band.shapes.transpose() * (m * band.shapes);
  CHECK((gram - Matrix::Identity(8, 8)).cwiseAbs().maxCoeff() < 1e-10);

  // A free first DOF (its column of G zeroed, its row and column of K too): K is singular.
  SparseMatrix root0 = root;
  for (SparseMatrix::InnerIterator it(root0, 0); it; ++it) it.valueRef() = 0.0;
  SparseMatrix k0 = SparseMatrix(root0.transpose() * root0);
  k0.makeCompressed();
  CHECK_THROWS_AS(lowest_modes(k0, m, 4, false, &root0), NumericalError);
  CHECK_THROWS_AS(lowest_modes(k0, m, 4, false), NumericalError);
  SparseMatrix root0p = root0 * p.transpose();
  const SparseMatrix k0p = p * k0 * p.transpose();
  CHECK_THROWS_AS(lowest_modes(k0p, mp, 4, false, &root0p), NumericalError);
}
