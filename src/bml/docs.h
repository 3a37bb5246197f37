// The BML behaviours coverbal reads as Markdown, generated from the table the reader validates by
// (bml/behaviors.h) and from how translate() performs each (bml/translate.h: performance()). docs/bml.md
// holds it between `<!-- behaviors:begin -->` and `<!-- behaviors:end -->`; a test keeps the two equal.
#pragma once

#include <string>

namespace coverbal::bml {

std::string behaviors_markdown();

}  // namespace coverbal::bml
