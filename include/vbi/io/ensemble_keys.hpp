#pragma once
/// \file
/// The ensemble.* keys: the first study plan's spelling (damping levels over road realisations,
/// speeds, vehicles, road classes), kept working as a shorthand of the study.* keys and
/// translated in one place (src/io/ensemble_shorthand.cpp); and the options of the kept
/// histories and stores, which have no other spelling.

#include <cstddef>
#include <string>
#include <vector>

#include "vbi/core/parameter_list.hpp"

namespace vbi {

struct EnsembleKeys {
  std::vector<double> damping_ratios{0.0, 0.01, 0.02, 0.03, 0.04, 0.05};
  std::size_t profiles = 20;
  std::vector<double> speeds;             ///< [m/s]; empty = vehicle.speed
  std::vector<std::string> vehicles;      ///< empty = vehicle.model
  std::vector<std::string> road_classes;  ///< empty = road.class
  std::vector<std::string> signals;       ///< empty = axle1_acc (+ axle_difference)
  double noise = 0.0;                     ///< RMS, in the signal's unit
  double speed_scatter = 0.0;             ///< RMS [m/s]
  unsigned long seed = 1;
  bool keep_histories = false;
  std::string history_format = "hdf5";  ///< of the kept histories: hdf5 or csv
  int history_compression = 1;          ///< deflate level of the kept HDF5 histories, 0 to 9
  int spectra_compression = 0;          ///< deflate level of the spectra store, 0 (plain) to 9
};

/// Binds the ensemble.* keys to `ensemble`.
void declare_ensemble_keys(ParameterList& list, EnsembleKeys& ensemble);

}  // namespace vbi
