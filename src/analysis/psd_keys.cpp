// The spectra keys (psd.*: psd_keys.hpp), declared beside PsdSettings.
#include "vbi/analysis/psd_keys.hpp"

#include "vbi/core/error.hpp"

namespace vbi {

void declare_psd_keys(ParameterList& l, PsdSettings& psd) {
  l.declare(
      {"psd.window", "", "", "hann | rectangular", "data window of the periodograms"},
      [&psd](const std::string& text) {
        const std::string t = trim(text);
        if (t == "hann")
          psd.window = Window::hann;
        else if (t == "rectangular")
          psd.window = Window::rectangular;
        else
          throw InputError("psd.window", text, "must be hann or rectangular");
      },
      [&psd] { return std::string(psd.window == Window::hann ? "hann" : "rectangular"); });
  // At most 2^24 points: the DFT's complex buffer is then 256 MiB (16 B a point; a thread each in
  // a study), and a record of 2^24 samples is 4.7 h at 1 kHz, past any crossing. Above, it was
  // allocated until bad_alloc.
  l.add("psd.n_fft", psd.n_fft, "",
        "zero-padded DFT length (a common frequency grid for every signal)", {2.0, 16777216.0});
  l.add("psd.max_frequency", psd.max_frequency_hz, "Hz", "psd.csv rows up to this frequency",
        Range::positive());
  l.add("psd.band_half_width", psd.band_half_width_hz, "Hz",
        "band power = PSD integrated over f1 +- this", Range::positive());
}

}  // namespace vbi
