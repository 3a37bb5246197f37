// The built-in model's parts, which the benchmarks measure with (built once per process, as in a program).
#pragma once

#include "production/model_parts.h"

namespace coverbal::bench {

inline const Model::Parts& model() { return Model::builtin()->parts(); }

}  // namespace coverbal::bench
