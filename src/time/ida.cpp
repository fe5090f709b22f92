#include "vbi/time/ida.hpp"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_linearsolver.h>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <type_traits>

#include "sundials_compat.hpp"
#include "vbi/core/error.hpp"

namespace vbi {

void validate(const IdaOptions& o) {
  if (!(o.rtol > 0.0) || !std::isfinite(o.rtol))
    throw PreconditionError("IdaOptions", "rtol = " + format_number(o.rtol), "must be > 0");
  if (!(o.atol > 0.0) || !std::isfinite(o.atol))
    throw PreconditionError("IdaOptions", "atol = " + format_number(o.atol), "must be > 0");
  if (o.max_order < 1 || o.max_order > 5)
    throw PreconditionError("IdaOptions", "max_order = " + std::to_string(o.max_order),
                            "must be 1..5");
}

namespace {
using Map = Eigen::Map<Vector>;
using ConstMap = Eigen::Map<const Vector>;

// Owners of the SUNDIALS handles: each is freed exactly once, by its unique_ptr, on every path
// (normal release, re-initialisation, an exception half-way through setting IDA up).
struct ContextDeleter {
  void operator()(SUNContext context) const { SUNContext_Free(&context); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct IdaMemoryDeleter {
  void operator()(void* ida) const { IDAFree(&ida); }
};
/// The linear solver is an empty shell whose content is the Ida::Impl (not owned) and whose ops
/// are Impl's static functions: only the shell is freed.
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver solver) const {
    solver->content = nullptr;
    SUNLinSolFreeEmpty(solver);
  }
};
struct FreeDeleter {
  void operator()(char* p) const { std::free(p); }
};
using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using IdaMemoryPtr = std::unique_ptr<void, IdaMemoryDeleter>;
using LinearSolverPtr =
    std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;

/// Everything one IDA run owns. Members are destroyed in reverse order: the IDA memory first, then
/// the linear solver and the vectors it was given, the context they were all created in last.
struct IdaHandles {
  ContextPtr context;
  VectorPtr y, yp;
  LinearSolverPtr solver;
  IdaMemoryPtr ida;
};

/// IDAGetReturnFlagName's name for `flag` (it returns a malloc'd string, freed here).
std::string flag_name(int flag) {
  const std::unique_ptr<char, FreeDeleter> name(IDAGetReturnFlagName(flag));
  return name ? std::string(name.get()) : std::to_string(flag);
}

}  // namespace

struct Ida::Impl {
  IdaOptions options;
  std::optional<IdaHandles> handles;  ///< engaged from a successful resume() on
  SecondOrderSystem* system = nullptr;
  Index n = 0;
  Vector rhs, work;          // linear-solve scratch
  std::exception_ptr error;  // an exception thrown inside a SUNDIALS callback
  double last_cj = -1.0;
  long n_cj_changes = 0, n_linear_solves = 0;

  void release() {
    handles.reset();
    system = nullptr;
  }

  // F(t, y, ẏ) = [u̇ − v; −(f − M v̇ − C v − K u)].
  static int residual(double t, N_Vector y, N_Vector yp, N_Vector f, void* user) {
    Impl& self = *static_cast<Impl*>(user);
    try {
      const Index n = self.n;
      const double* yd = N_VGetArrayPointer(y);
      const double* ypd = N_VGetArrayPointer(yp);
      double* fd = N_VGetArrayPointer(f);
      ConstMap u(yd, n), v(yd + n, n), udot(ypd, n), vdot(ypd + n, n);
      Map f_u(fd, n), f_v(fd + n, n);
      f_u = udot - v;
      self.system->residual(t, u, v, vdot, f_v);
      f_v = -f_v;
      if (!f_u.allFinite() || !f_v.allFinite()) return 1;  // recoverable: IDA cuts the step
      return 0;
    } catch (...) {
      self.error = std::current_exception();
      return -1;
    }
  }

  static SUNLinearSolver_Type type(SUNLinearSolver) { return SUNLINEARSOLVER_MATRIX_EMBEDDED; }

  static int solve(SUNLinearSolver ls, SUNMatrix, N_Vector x, N_Vector b, double) {
    Impl& self = *static_cast<Impl*>(ls->content);
    try {
      double t = 0.0, cj = 0.0;
      N_Vector yy_pred, yp_pred, yy_n, yp_n, res;
      void* user = nullptr;
      if (IDAGetNonlinearSystemData(self.handles->ida.get(), &t, &yy_pred, &yp_pred, &yy_n, &yp_n,
                                    &res, &cj, &user) != IDA_SUCCESS)
        return detail::linear_solver_unrecoverable_failure;
      if (cj != self.last_cj) {
        self.last_cj = cj;
        ++self.n_cj_changes;
      }
      const Index n = self.n;
      const double* bd = N_VGetArrayPointer(b);
      double* xd = N_VGetArrayPointer(x);
      ConstMap b_u(bd, n), b_v(bd + n, n);
      Map x_u(xd, n), x_v(xd + n, n);
      // (K + cj C + cj² M) x_u = b_v + (C + cj M) b_u ;  x_v = cj x_u − b_u.
      self.system->apply({cj, 1.0, 0.0}, t, b_u, self.work);
      self.rhs = b_v + self.work;
      self.system->solve({cj * cj, cj, 1.0}, t, self.rhs, x_u);
      x_v = cj * x_u - b_u;
      ++self.n_linear_solves;
      return x_u.allFinite() ? detail::linear_solver_success
                             : detail::linear_solver_recoverable_failure;
    } catch (...) {
      self.error = std::current_exception();
      return detail::linear_solver_unrecoverable_failure;
    }
  }

  void check(int flag, const char* call) {
    if (error) {
      std::exception_ptr e = error;
      error = nullptr;
      std::rethrow_exception(e);
    }
    if (flag < 0) throw NumericalError(std::string("IDA: ") + call + " failed: " + flag_name(flag));
  }

  long counter(int (*get)(void*, long*)) const {
    long value = 0;
    if (handles) get(handles->ida.get(), &value);
    return value;
  }
};

Ida::Ida(const IdaOptions& options) : impl_(std::make_unique<Impl>()) {
  validate(options);
  impl_->options = options;
}

Ida::~Ida() = default;

void Ida::resume(SecondOrderSystem& system, State& state) {
  Impl& m = *impl_;
  m.release();
  m.n = system.n_dofs();
  m.rhs.setZero(m.n);
  m.work.setZero(m.n);

  // Set up in a local: should anything below throw, it frees what was made so far and leaves
  // this integrator released (step() then refuses to run) rather than half set up.
  IdaHandles h;
  {
    SUNContext context = nullptr;
    const int flag = detail::create_context(&context);
    h.context.reset(context);
    if (flag != 0 || !h.context) throw NumericalError("IDA: SUNContext_Create failed");
  }
  h.y.reset(N_VNew_Serial(2 * m.n, h.context.get()));
  h.yp.reset(N_VNew_Serial(2 * m.n, h.context.get()));
  if (!h.y || !h.yp) throw NumericalError("IDA: N_VNew_Serial failed");
  double* y = N_VGetArrayPointer(h.y.get());
  double* yp = N_VGetArrayPointer(h.yp.get());
  Map(y, m.n) = state.u;
  Map(y + m.n, m.n) = state.v;
  Map(yp, m.n) = state.v;
  Map(yp + m.n, m.n) = state.a;

  h.ida.reset(IDACreate(h.context.get()));
  void* ida = h.ida.get();
  if (ida == nullptr) throw NumericalError("IDA: IDACreate failed");
  m.check(IDAInit(ida, &Impl::residual, state.t, h.y.get(), h.yp.get()), "IDAInit");
  m.check(IDASStolerances(ida, m.options.rtol, m.options.atol), "IDASStolerances");
  m.check(IDASetUserData(ida, &m), "IDASetUserData");
  // IDA would print its failures on stderr; vbi reports them as exceptions instead.
  if (!detail::silence_ida_errors(h.context.get(), ida))
    throw NumericalError("IDA: silencing its error output failed");
  m.check(IDASetMaxOrd(ida, m.options.max_order), "IDASetMaxOrd");
  m.check(IDASetMaxNumSteps(ida, 1000000), "IDASetMaxNumSteps");

  h.solver.reset(SUNLinSolNewEmpty(h.context.get()));
  if (!h.solver) throw NumericalError("IDA: SUNLinSolNewEmpty failed");
  h.solver->content = &m;
  h.solver->ops->gettype = &Impl::type;
  h.solver->ops->solve = &Impl::solve;
  m.check(IDASetLinearSolver(ida, h.solver.get(), nullptr), "IDASetLinearSolver");

  m.handles.emplace(std::move(h));
  m.system = &system;
}

void Ida::step(SecondOrderSystem& system, double dt, State& state) {
  Impl& m = *impl_;
  if (!m.handles || &system != m.system)
    throw std::logic_error("Ida::step: initialize() with this system first");
  IdaHandles& h = *m.handles;
  double t_reached = state.t;
  const int flag =
      IDASolve(h.ida.get(), state.t + dt, &t_reached, h.y.get(), h.yp.get(), IDA_NORMAL);
  m.check(flag, "IDASolve");
  state.u = ConstMap(N_VGetArrayPointer(h.y.get()), m.n);
  state.v = ConstMap(N_VGetArrayPointer(h.y.get()) + m.n, m.n);
  state.a = ConstMap(N_VGetArrayPointer(h.yp.get()) + m.n, m.n);
  check_finite(state);
  state.t = t_reached;
  ++state.step;
}

std::vector<IntegratorStatistic> Ida::statistics() const {
  const Impl& m = *impl_;
  return {{"ida_steps", m.counter(&IDAGetNumSteps)},
          {"ida_residual_evaluations", m.counter(&IDAGetNumResEvals)},
          {"ida_nonlinear_iterations", m.counter(&IDAGetNumNonlinSolvIters)},
          {"ida_error_test_failures", m.counter(&IDAGetNumErrTestFails)},
          {"ida_linear_solves", m.n_linear_solves},
          {"ida_cj_changes", m.n_cj_changes}};
}

}  // namespace vbi
