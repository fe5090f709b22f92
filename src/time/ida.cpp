#include "vbi/time/ida.hpp"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_linearsolver.h>

#include <cmath>
#include <string>

#include "sundials_compat.hpp"
#include "vbi/core/error.hpp"

namespace vbi {

void validate(const IdaOptions& o) {
  if (!(o.rtol > 0.0) || !std::isfinite(o.rtol))
    throw InputError("solver.rtol", format_number(o.rtol), "must be > 0");
  if (!(o.atol > 0.0) || !std::isfinite(o.atol))
    throw InputError("solver.atol", format_number(o.atol), "must be > 0");
  if (o.max_order < 1 || o.max_order > 5)
    throw InputError("solver.max_order", std::to_string(o.max_order), "must be 1..5");
}

namespace {
using Map = Eigen::Map<Vector>;
using ConstMap = Eigen::Map<const Vector>;
}  // namespace

struct Ida::Impl {
  IdaOptions options;
  SUNContext context = nullptr;
  void* ida = nullptr;
  N_Vector y = nullptr;
  N_Vector yp = nullptr;
  SUNLinearSolver solver = nullptr;
  SecondOrderSystem* system = nullptr;
  Index n = 0;
  Vector rhs, work;          // linear-solve scratch
  std::exception_ptr error;  // an exception thrown inside a SUNDIALS callback
  double last_cj = -1.0;
  long n_cj_changes = 0, n_linear_solves = 0;

  ~Impl() { release(); }
  void release() {
    if (ida) IDAFree(&ida);
    if (solver) {
      solver->content = nullptr;
      SUNLinSolFreeEmpty(solver);
      solver = nullptr;
    }
    if (y) N_VDestroy(y);
    if (yp) N_VDestroy(yp);
    y = yp = nullptr;
    if (context) SUNContext_Free(&context);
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
      if (IDAGetNonlinearSystemData(self.ida, &t, &yy_pred, &yp_pred, &yy_n, &yp_n, &res, &cj,
                                    &user) != IDA_SUCCESS)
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
    if (flag < 0)
      throw NumericalError(std::string("IDA: ") + call + " failed: " + IDAGetReturnFlagName(flag));
  }

  long counter(int (*get)(void*, long*)) const {
    long value = 0;
    if (ida) get(ida, &value);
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
  m.system = &system;
  m.n = system.n_dofs();
  m.rhs.setZero(m.n);
  m.work.setZero(m.n);

  if (detail::create_context(&m.context) != 0)
    throw NumericalError("IDA: SUNContext_Create failed");
  m.y = N_VNew_Serial(2 * m.n, m.context);
  m.yp = N_VNew_Serial(2 * m.n, m.context);
  Map(N_VGetArrayPointer(m.y), m.n) = state.u;
  Map(N_VGetArrayPointer(m.y) + m.n, m.n) = state.v;
  Map(N_VGetArrayPointer(m.yp), m.n) = state.v;
  Map(N_VGetArrayPointer(m.yp) + m.n, m.n) = state.a;

  m.ida = IDACreate(m.context);
  if (m.ida == nullptr) throw NumericalError("IDA: IDACreate failed");
  m.check(IDAInit(m.ida, &Impl::residual, state.t, m.y, m.yp), "IDAInit");
  m.check(IDASStolerances(m.ida, m.options.rtol, m.options.atol), "IDASStolerances");
  m.check(IDASetUserData(m.ida, &m), "IDASetUserData");
  // IDA would print its failures on stderr; vbi reports them as exceptions instead.
  if (!detail::silence_ida_errors(m.context, m.ida))
    throw NumericalError("IDA: silencing its error output failed");
  m.check(IDASetMaxOrd(m.ida, m.options.max_order), "IDASetMaxOrd");
  m.check(IDASetMaxNumSteps(m.ida, 1000000), "IDASetMaxNumSteps");

  m.solver = SUNLinSolNewEmpty(m.context);
  if (m.solver == nullptr) throw NumericalError("IDA: SUNLinSolNewEmpty failed");
  m.solver->content = &m;
  m.solver->ops->gettype = &Impl::type;
  m.solver->ops->solve = &Impl::solve;
  m.check(IDASetLinearSolver(m.ida, m.solver, nullptr), "IDASetLinearSolver");
}

void Ida::step(SecondOrderSystem& system, double dt, State& state) {
  Impl& m = *impl_;
  if (&system != m.system) throw std::logic_error("Ida::step: initialize() with this system first");
  double t_reached = state.t;
  const int flag = IDASolve(m.ida, state.t + dt, &t_reached, m.y, m.yp, IDA_NORMAL);
  m.check(flag, "IDASolve");
  state.u = ConstMap(N_VGetArrayPointer(m.y), m.n);
  state.v = ConstMap(N_VGetArrayPointer(m.y) + m.n, m.n);
  state.a = ConstMap(N_VGetArrayPointer(m.yp) + m.n, m.n);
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
