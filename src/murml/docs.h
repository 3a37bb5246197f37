// The supported MURML vocabulary as Markdown, generated from the same tables the reader and resolver use
// (docs/murml.md holds it between `<!-- vocabulary:begin -->` and `<!-- vocabulary:end -->`; a test keeps the
// two equal; `coverbal vocabulary --markdown` prints it).
#pragma once

#include <string>

#include "murml/body_vocabulary.h"

namespace coverbal::murml {

std::string vocabulary_markdown(const BodyVocabulary& vocabulary);

}  // namespace coverbal::murml
