// Must NOT compile: structure sits below analysis (docs/layers.md), so its sources cannot see
// analysis headers. The test layering_enforced expects exactly this "No such file" error.
#include "vbi/analysis/history_table.hpp"

int structure_includes_analysis() { return 0; }
