// Must compile: structure depends on linalg (docs/layers.md). The control of layering_enforced,
// so that the expected failures cannot come from a broken test harness.
#include "vbi/linalg/band.hpp"
#include "vbi/structure/beam_spec.hpp"

int structure_includes_linalg() { return static_cast<int>(vbi::BeamSpec{}.span_lengths.size()); }
