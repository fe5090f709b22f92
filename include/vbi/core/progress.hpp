#pragma once
/// \file
/// How a long phase of work reports how far it is: `phase` names it ("reading the records",
/// "spectra quantiles", ...), `done` of `total` units are finished. Called from the thread that
/// runs the phase, never from inside a parallel region; an empty function reports nothing.

#include <cstddef>
#include <functional>

namespace vbi {

using ProgressCallback = std::function<void(const char* phase, std::size_t done, std::size_t total)>;

}  // namespace vbi
