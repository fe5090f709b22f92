#pragma once
/// \file
/// The spectra keys (psd.window, psd.n_fft, psd.max_frequency, psd.band_half_width;
/// docs/interface.md), declared beside the PsdSettings they set.

#include "vbi/analysis/spectral_analyzer.hpp"
#include "vbi/core/parameter_list.hpp"

namespace vbi {

/// Binds the psd.* keys to `psd`.
void declare_psd_keys(ParameterList& list, PsdSettings& psd);

}  // namespace vbi
