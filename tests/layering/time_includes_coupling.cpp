// Must NOT compile: the integrators (time) sit below the coupled systems that implement their
// SecondOrderSystem interface (docs/layers.md). The test layering_enforced expects exactly this
// "No such file" error.
#include "vbi/coupling/traffic.hpp"

int time_includes_coupling() { return 0; }
