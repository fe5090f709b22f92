#pragma once
// The declarations of vbi's keys, by group (parameter_declarations.cpp,
// bridge_parameter_declarations.cpp): each binds its keys to the fields of RunParameters.

#include "vbi/io/parameters.hpp"

namespace vbi {

void declare_bridge(ParameterList& l, RunParameters& p);
void declare_vehicle(ParameterList& l, RunParameters& p);
void declare_traffic(ParameterList& l, RunParameters& p);
void declare_road(ParameterList& l, RunParameters& p);
void declare_solver(ParameterList& l, RunParameters& p);
void declare_output(ParameterList& l, RunParameters& p);
void declare_ensemble(ParameterList& l, RunParameters& p);
void declare_study(ParameterList& l, RunParameters& p);

}  // namespace vbi
