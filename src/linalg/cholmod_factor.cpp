#include "vbi/linalg/cholmod_factor.hpp"

#include <cholmod.h>

#include <algorithm>
#include <cassert>
#include <memory>
#include <string>
#include <vector>

#include "cholmod_view.hpp"
#include "vbi/core/error.hpp"

namespace vbi {
namespace {

/// Lends a unique_ptr's pointer to a C function that may free it and store another in its place
/// (a `T**` in-out argument, like C++23 std::inout_ptr); the unique_ptr owns the result again
/// when this goes out of scope.
template <class Ptr>
class InOutPtr {
 public:
  explicit InOutPtr(Ptr& owner) : owner_(owner), raw_(owner.release()) {}
  ~InOutPtr() { owner_.reset(raw_); }
  InOutPtr(const InOutPtr&) = delete;
  InOutPtr& operator=(const InOutPtr&) = delete;
  operator typename Ptr::pointer *() { return &raw_; }

 private:
  Ptr& owner_;
  typename Ptr::pointer raw_;
};

// Owners of the CHOLMOD handles. A factor or a dense matrix is freed through the cholmod_common it
// was made with, which its deleter points to.
struct CommonDeleter {
  void operator()(cholmod_common* common) const {
    cholmod_finish(common);
    delete common;
  }
};
struct FactorDeleter {
  cholmod_common* common = nullptr;
  void operator()(cholmod_factor* factor) const { cholmod_free_factor(&factor, common); }
};
struct DenseDeleter {
  cholmod_common* common = nullptr;
  void operator()(cholmod_dense* dense) const { cholmod_free_dense(&dense, common); }
};
using CommonPtr = std::unique_ptr<cholmod_common, CommonDeleter>;
using FactorPtr = std::unique_ptr<cholmod_factor, FactorDeleter>;
using DensePtr = std::unique_ptr<cholmod_dense, DenseDeleter>;

/// cholmod_solve2's solution and workspaces for one number of right-hand sides.
struct SolveWorkspace {
  explicit SolveWorkspace(cholmod_common* common)
      : x(nullptr, DenseDeleter{common}),
        y(nullptr, DenseDeleter{common}),
        e(nullptr, DenseDeleter{common}) {}
  DensePtr x, y, e;
};

}  // namespace

struct CholmodFactor::Impl {
  Impl() : common(new cholmod_common), factor(nullptr, FactorDeleter{common.get()}) {
    cholmod_start(common.get());
    // vbi reports failures through exceptions; keep CHOLMOD quiet on stderr.
    common->print = 0;
    common->error_handler = nullptr;
  }

  SolveWorkspace& workspace(int n_rhs) {
    if (static_cast<int>(workspaces.size()) < n_rhs) {
      workspaces.reserve(n_rhs);
      while (static_cast<int>(workspaces.size()) < n_rhs) workspaces.emplace_back(common.get());
    }
    return workspaces[n_rhs - 1];
  }

  // Members go in reverse order: the workspaces and the factor, then the cholmod_common (declared
  // first, so it is destroyed last).
  CommonPtr common;
  FactorPtr factor;
  std::vector<SolveWorkspace> workspaces;  ///< indexed by n_rhs - 1
};

CholmodFactor::CholmodFactor() : impl_(std::make_unique<Impl>()) {}

CholmodFactor::~CholmodFactor() = default;

void CholmodFactor::analyze(const SparseMatrix& matrix) {
  if (matrix.rows() != matrix.cols() || matrix.rows() == 0)
    throw NumericalError("CHOLMOD: matrix to factorise must be square and non-empty");
  impl_->factor.reset();
  cholmod_sparse view = cholmod_view(matrix, 1);  // the upper triangle
  impl_->factor.reset(cholmod_analyze(&view, impl_->common.get()));
  if (impl_->factor == nullptr || impl_->common->status < CHOLMOD_OK)
    throw NumericalError("CHOLMOD symbolic analysis failed (status " +
                         std::to_string(impl_->common->status) + ")");
  n_ = matrix.rows();
  factorized_ = false;
  ++n_symbolic_analyses_;
}

void CholmodFactor::factorize(const SparseMatrix& matrix) {
  if (impl_->factor == nullptr) analyze(matrix);
  assert(matrix.rows() == n_);
  cholmod_sparse view = cholmod_view(matrix, 1);  // the upper triangle
  const int ok = cholmod_factorize(&view, impl_->factor.get(), impl_->common.get());
  ++n_numeric_factorizations_;
  if (!ok || impl_->common->status == CHOLMOD_NOT_POSDEF || impl_->common->status < CHOLMOD_OK) {
    factorized_ = false;
    throw NumericalError("CHOLMOD: matrix is not positive definite (leading minor of order " +
                         std::to_string(impl_->factor->minor) + " of " + std::to_string(n_) + ")");
  }
  factorized_ = true;
}

void CholmodFactor::solve(const double* rhs, double* solution, int n_rhs) {
  assert(factorized_ && n_rhs >= 1);
  cholmod_dense b{};
  b.nrow = static_cast<size_t>(n_);
  b.ncol = static_cast<size_t>(n_rhs);
  b.nzmax = b.nrow * b.ncol;
  b.d = b.nrow;
  b.x = const_cast<double*>(rhs);
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  SolveWorkspace& w = impl_->workspace(n_rhs);
  // cholmod_solve2 reuses X, Y and E when their sizes fit, else frees and reallocates them.
  const int ok = cholmod_solve2(CHOLMOD_A, impl_->factor.get(), &b, nullptr, InOutPtr(w.x), nullptr,
                                InOutPtr(w.y), InOutPtr(w.e), impl_->common.get());
  if (!ok)
    throw NumericalError("CHOLMOD solve failed (status " + std::to_string(impl_->common->status) +
                         ")");
  const double* x = static_cast<const double*>(w.x->x);
  std::copy(x, x + n_ * n_rhs, solution);
  ++n_solves_;
}

}  // namespace vbi
