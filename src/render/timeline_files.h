// The timeline as files: timeline.json (the contract of ../shared/DESIGN.md: fps, duration, words, marks,
// chunks, gestures with phases, breakpoints and transition, visemes, accents, and the wrists' speed), and
// timeline.svg after the paper's Figure 10 (the words placed in time at the bottom with each affiliate in
// parentheses, both wrists' speed profiles above, gesture phases and chunk borders marked).
#pragma once

#include <coverbal/timeline.h>

#include <string>

namespace coverbal::render {

// Deterministic JSON text (times rounded to microseconds, speeds to 0.1 mm/s).
std::string timeline_json(const Timeline& timeline);
std::string timeline_svg(const Timeline& timeline);

}  // namespace coverbal::render
