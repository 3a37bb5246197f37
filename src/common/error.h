// The one exception type of coverbal's set-up paths (loading data, reading files, planning): the public
// coverbal::Error. The per-frame path never throws: its jobs return false or a status instead.
#pragma once

#include <coverbal/error.h>

#include <string>
