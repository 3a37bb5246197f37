// The timeline as files: timeline.json (the contract of ../shared/DESIGN.md: fps, duration, words, marks,
// chunks, gestures with phases, breakpoints and transition, visemes, accents, the wrists' speed and the
// render's warnings), and
// timeline.svg after the paper's Figure 10 (the words placed in time at the bottom with each affiliate in
// parentheses, both wrists' speed profiles above, gesture phases and chunk borders marked).
#pragma once

#include <coverbal/spec.h>
#include <coverbal/timeline.h>

#include <span>
#include <string>

namespace coverbal::render {

// Deterministic JSON text (times rounded to microseconds, speeds to 0.1 mm/s). `diagnostics`: what the render
// said of its input; its warnings are listed as `warnings` [{file, line, column, message}] (line and column
// 0 when unknown).
std::string timeline_json(const Timeline& timeline, std::span<const spec::Diagnostic> diagnostics = {});
std::string timeline_svg(const Timeline& timeline);

}  // namespace coverbal::render
