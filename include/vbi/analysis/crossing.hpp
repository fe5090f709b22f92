#pragma once
/// \file
/// One crossing from start to end: builds the system, integrates, records the history.

#include <memory>
#include <utility>
#include <vector>

#include "vbi/analysis/history_table.hpp"
#include "vbi/analysis/scenario.hpp"
#include "vbi/recording/probe.hpp"
#include "vbi/structure/bridge.hpp"
#include "vbi/time/integrator.hpp"

namespace vbi {

class Approach;

struct CrossingResult {
  HistoryTable history{{}, 0};
  std::vector<Probe> probes;  ///< what each history column is (name, unit, window)
  long n_steps = 0;
  SystemCounters counters;    ///< bridge factorisations, vehicle-only solves
  long n_approach_steps = 0;  ///< steps integrating the vehicle alone (approach)
  std::vector<IntegratorStatistic> integrator_statistics;
  double end_time = 0.0;                  ///< [s]
  std::vector<double> static_axle_loads;  ///< [N]
};

/// Runs `scenario` on `bridge` (which must match scenario.beam / damping) over `road`.
/// History rows are kept from `record_from` [s] on (0: every step; an ensemble that analyses the
/// time on the bridge only skips the approach rows). Throws SpecError for input the run refuses
/// (a step above the stability limit), NumericalError with the step for failures.
/// `shared_solver` (a vehicle crossing only): `bridge`'s solver kept by the caller across
/// crossings, so its factorisation is reused (VehicleBridgeSystem). `approach` (a vehicle
/// crossing only): this crossing's approach, driven by the caller for several crossings that
/// drive the same vehicles over the same road (analysis/approach.hpp), instead of its own; it
/// must have this crossing's steps and vehicle DOFs and keep its states from record_from on
/// (PreconditionError otherwise).
CrossingResult simulate_crossing(const Bridge& bridge, const Scenario& scenario,
                                 const RoadProfile& road, double record_from = 0.0,
                                 BridgeSolver* shared_solver = nullptr,
                                 const Approach* approach = nullptr);

/// The same, building the bridge and the road from the scenario.
CrossingResult simulate_crossing(const Scenario& scenario);

/// The x-range the wheels travel over [m]: from the rear axle at t = 0 to the front axle at the
/// last time the integrator evaluates the system (the road profile must cover it).
std::pair<double, double> wheel_path(const Scenario& scenario, double end_time);

/// The end time of `scenario` [s]: solver.end, or when the last axle of the last vehicle leaves
/// the bridge.
double crossing_end_time(const Scenario& scenario);

/// The time from which a crossing that keeps its rows from `record_from` [s] records with step
/// `dt` [s]: half a step before the first step at or after record_from (slack for round-off), or
/// -1 for every row (record_from <= 0).
double record_start_time(double record_from, double dt);

/// The first time a wheel of any vehicle is on the bridge [s] (0 if one is at t = 0).
double first_entry_time(const Scenario& scenario);

}  // namespace vbi
