#pragma once
// The declarations of vbi's keys, by group (parameter_declarations.cpp,
// bridge_parameter_declarations.cpp): each binds its keys to the fields of RunParameters.

#include "vbi/io/parameters.hpp"

namespace vbi {

void declare_bridge(ParameterList& l, RunParameters& p);
void declare_vehicle(ParameterList& l, RunParameters& p);
void declare_traffic(ParameterList& l, RunParameters& p);
/// The changes to a preset, as `prefix` + body_mass, ... (`of_vehicle` ends each help text).
void declare_vehicle_changes(ParameterList& l, VehicleChanges& c, const std::string& prefix,
                             const std::string& of_vehicle);
/// The keys vehicle.<number>.* of a further vehicle.
void declare_further_vehicle(ParameterList& l, FurtherVehicleKeys& v, const std::string& number);
void declare_road(ParameterList& l, RunParameters& p);
void declare_solver(ParameterList& l, RunParameters& p);
void declare_output(ParameterList& l, RunParameters& p);
void declare_ensemble(ParameterList& l, RunParameters& p);
void declare_study(ParameterList& l, RunParameters& p);

}  // namespace vbi
