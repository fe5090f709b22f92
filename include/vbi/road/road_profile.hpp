#pragma once
/// \file
/// Road profiles r(x): the elevation the tyres ride over, in bridge coordinates.

#include <cstddef>
#include <vector>

namespace vbi {

/// r(x): road elevation [m], upward positive, x in bridge coordinates [m] (x = 0 is the left
/// support, negative x is the approach road). The slope is part of the interface because tyre
/// damping acts on the rate dr/dt = v dr/dx.
class RoadProfile {
 public:
  virtual ~RoadProfile() = default;
  virtual double elevation(double x) const = 0;  ///< r(x) [m], x [m]
  virtual double slope(double x) const = 0;      ///< dr/dx [-], x [m]
  virtual double amplitude() const = 0;          ///< max |r| over the profile [m]
};

/// A perfectly smooth road: r = 0 everywhere, defined for every x.
class SmoothRoad final : public RoadProfile {
 public:
  double elevation(double /*x*/) const override { return 0.0; }  ///< [m]
  double slope(double /*x*/) const override { return 0.0; }      ///< [-]
  double amplitude() const override { return 0.0; }              ///< [m]
};

/// A profile sampled on the uniform grid x_i = x_begin + i dx, i = 0 .. n-1, and interpolated
/// linearly between samples, so lookups are O(1) (the time loop asks for every wheel every step).
///
/// The profile is defined on [x_begin, x_end] only, x_end = x_begin + (n-1) dx. A query outside it
/// throws vbi::InputError with key "road" naming x and the covered range: silently extrapolating
/// (or reading past the buffer) would hide a scenario whose vehicle path is longer than the road.
/// Queries within 1e-6 dx of an end are clamped to it, so that x_end computed by the caller with
/// a different rounding still works.
class SampledProfile final : public RoadProfile {
 public:
  /// Precondition (else vbi::InputError, key "road"): x_begin finite, dx > 0 finite, at least two
  /// elevations, all finite.
  SampledProfile(double x_begin, double dx, std::vector<double> elevations);

  /// Linear interpolation of the samples [m].
  double elevation(double x) const override;
  /// Slope [-]: the backward difference (r_i - r_{i-1}) / dx at sample i (the first interval's at
  /// x_begin), linear between samples, as VBI-2D's profile rate (continuous in x; the tyre
  /// damper acts on v times it).
  double slope(double x) const override;
  double amplitude() const override { return amplitude_; }  ///< max |r_i| [m]

  double x_begin() const { return x_begin_; }  ///< first sample [m]
  double x_end() const;                        ///< last sample [m]
  double dx() const { return dx_; }            ///< sample spacing [m]
  std::size_t n_samples() const { return elevations_.size(); }
  const std::vector<double>& elevations() const { return elevations_; }  ///< r(x_i) [m]

 private:
  /// The interval index i and the fraction t in [0, 1] with x = x_begin + (i + t) dx; throws
  /// InputError when x is outside the covered range.
  void locate(double x, std::size_t& i, double& t) const;

  double x_begin_;                  ///< [m]
  double dx_;                       ///< [m]
  std::vector<double> elevations_;  ///< [m]
  double amplitude_ = 0.0;          ///< max |r_i| [m]
};

}  // namespace vbi
