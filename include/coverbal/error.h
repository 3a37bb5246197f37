// The one exception type coverbal throws: on bad data files (a model that cannot be built), a file that
// cannot be written, or a broken environment. Bad MURML is never thrown: it comes back as diagnostics. The
// per-frame path never throws.
#pragma once

#include <stdexcept>

namespace coverbal {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace coverbal
