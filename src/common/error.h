// The one exception type of coverbal's set-up paths (loading data, reading files, planning). The per-frame
// path never throws: its jobs return false or a status instead.
#pragma once

#include <stdexcept>
#include <string>

namespace coverbal {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace coverbal
