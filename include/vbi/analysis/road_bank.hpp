#pragma once
/// \file
/// The ISO 8608 roads of one study thread, kept by what makes them: the generator's spectrum
/// (class, spatial band, spacing), the seed and the tyre footprint. An ISO 8608 road is shared by
/// every condition level and axis cell of its replicate, and Study::run orders the samples so
/// that those run close together, so a few roads kept are enough for each to be generated (an
/// inverse FFT of the whole coverage) once per thread.

#include <memory>
#include <vector>

#include "vbi/road/iso8608.hpp"
#include "vbi/road/road_features.hpp"

namespace vbi {

class RoadBank {
 public:
  /// Roads over the study's coverage [x_begin, x_end] [m] (every cell's wheel path).
  RoadBank(double x_begin, double x_end) : x_begin_(x_begin), x_end_(x_end) {}

  /// The realisation `seed` of the spectrum of `source` (its seed and coverage not used), moving-
  /// averaged over `footprint` [m] (0 = none), with `features` added: kept, or generated now.
  /// Valid while the bank keeps it (until `capacity` newer roads).
  const SampledProfile& road(const Iso8608Spec& source, unsigned long seed, double footprint,
                             const std::vector<RoadFeature>& features = {});

  /// Roads kept at most (the oldest goes first).
  static constexpr std::size_t capacity = 16;

 private:
  Iso8608Generator& generator(const Iso8608Spec& source);

  struct Kept {
    const Iso8608Generator* generator;
    unsigned long seed;
    double footprint;  ///< [m]
    std::vector<RoadFeature> features;
    std::unique_ptr<const SampledProfile> profile;
  };
  double x_begin_, x_end_;  ///< [m]
  /// One a spectrum met so far (a few: one a road class of the plan), each with its FFT plan.
  std::vector<std::unique_ptr<Iso8608Generator>> generators_;
  std::vector<Kept> kept_;  ///< oldest first
};

}  // namespace vbi
