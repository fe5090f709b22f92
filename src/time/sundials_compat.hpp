#pragma once
/// \file
/// The one place that knows about SUNDIALS version differences (private to src/time/ida.cpp).
/// vbi is written against SUNDIALS 6.x (Debian 12 ships 6.4: SUNContext exists, realtype is
/// double, IDA supports matrix-embedded linear solvers) and builds with 7.x, whose breaking
/// changes (SUNDIALS CHANGELOG, "Changes to SUNDIALS in release v7.0.0") touch ida.cpp in three
/// places:
///   - SUNContext_Create takes a SUNComm (SUN_COMM_NULL without MPI) instead of a void*;
///   - SUNLS_SUCCESS and SUNLS_PACKAGE_FAIL_UNREC are gone, replaced by SUN_SUCCESS and
///     SUN_ERR_EXT_FAIL (SUNLS_PACKAGE_FAIL_REC stays; IDA's idaLsSolve maps SUN_ERR_EXT_FAIL to
///     an unrecoverable failure, as 6.x did SUNLS_PACKAGE_FAIL_UNREC);
///   - IDASetErrHandlerFn is gone: IDA hands its errors to the SUNContext's stack of error
///     handlers (SUNContext_PushErrHandler / PopErrHandler / ClearErrHandlers), whose default,
///     SUNLogErrHandlerFn, prints them through the context's SUNLogger on stderr.
/// Everything else ida.cpp calls (IDACreate/Init/Solve/Free, IDAGetNonlinearSystemData, the
/// IDAGet* counters, N_VNew_Serial, SUNLinSolNewEmpty/FreeEmpty, the SUNLinearSolver ops
/// gettype/solve) has the same signature in 6.x and 7.x.

#include <ida/ida.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

#if SUNDIALS_VERSION_MAJOR < 6
#error "vbi needs SUNDIALS >= 6.0 (SUNContext, matrix-embedded linear solvers)"
#endif
#if SUNDIALS_VERSION_MAJOR >= 7
#include <sundials/sundials_errors.h>
#endif

namespace vbi::detail {

/// Return codes of a SUNLinearSolver's solve operation.
#if SUNDIALS_VERSION_MAJOR >= 7
inline constexpr int linear_solver_success = SUN_SUCCESS;
inline constexpr int linear_solver_unrecoverable_failure = SUN_ERR_EXT_FAIL;
#else
inline constexpr int linear_solver_success = SUNLS_SUCCESS;
inline constexpr int linear_solver_unrecoverable_failure = SUNLS_PACKAGE_FAIL_UNREC;
#endif
inline constexpr int linear_solver_recoverable_failure = SUNLS_PACKAGE_FAIL_REC;

/// SUNContext_Create without an MPI communicator; 0 on success. On failure `*context` is left
/// null (or holds what SUNContext_Create left there: the caller owns it either way).
inline int create_context(SUNContext* context) {
#if SUNDIALS_VERSION_MAJOR >= 7
  return SUNContext_Create(SUN_COMM_NULL, context);
#else
  return SUNContext_Create(nullptr, context);
#endif
}

/// Keeps IDA from printing its errors on stderr: vbi reports them as exceptions, from the flags
/// IDA returns (which this does not change). `context` is the one `ida_memory` was created with.
/// Returns true on success.
inline bool silence_ida_errors(SUNContext context, void* ida_memory) {
#if SUNDIALS_VERSION_MAJOR >= 7
  // Every handler on the stack is called, so pushing a silent one would not stop the default
  // from printing: empty the stack instead (the context is this integrator's own). IDA's
  // warnings go to the SUNLogger's warning stream, not through the handlers; IDA issues them
  // only for inactive root functions and iterative linear solvers, neither used here.
  (void)ida_memory;
  return SUNContext_ClearErrHandlers(context) == SUN_SUCCESS;
#else
  (void)context;
  return IDASetErrHandlerFn(
             ida_memory, [](int, const char*, const char*, char*, void*) {}, nullptr) ==
         IDA_SUCCESS;
#endif
}

}  // namespace vbi::detail
