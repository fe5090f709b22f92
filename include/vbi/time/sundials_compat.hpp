#pragma once
/// \file
/// The one place that knows about SUNDIALS version differences. vbi is written against
/// SUNDIALS 6.x (Debian 12 ships 6.4): SUNContext exists, realtype is double, IDA's
/// matrix-embedded linear solvers are supported (6.0+).

#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>

#if SUNDIALS_VERSION_MAJOR < 6
#error "vbi needs SUNDIALS >= 6.0 (SUNContext, matrix-embedded linear solvers)"
#endif

namespace vbi::detail {

#if SUNDIALS_VERSION_MAJOR >= 7
using sundials_comm_type = SUNComm;
inline constexpr SUNComm sundials_no_comm = SUN_COMM_NULL;
#else
using sundials_comm_type = void*;
inline constexpr void* sundials_no_comm = nullptr;
#endif

}  // namespace vbi::detail
