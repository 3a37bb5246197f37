#include "bml/docs.h"

#include <sstream>

#include "bml/behaviors.h"
#include "bml/translate.h"
#include "murml/text.h"

namespace coverbal::bml {
namespace {

std::string_view namespace_name(std::string_view ns) {
  if (ns == kBmlNamespace) return "BML";
  if (ns == kBmlaNamespace) return "BMLA";
  if (ns == kMurmlNamespace) return "MURML";
  if (ns == kBmltNamespace) return "BMLT";
  return "any other";
}

std::string attribute_text(const AttributeSpec& a) {
  std::string out = "`" + std::string(a.name) + "` (";
  if (a.type == AttributeType::kEnum) {
    out += murml::join(a.values, 20);
  } else {
    out += to_string(a.type);
  }
  out += a.required ? ", required): " : "): ";
  return out + std::string(a.meaning);
}

}  // namespace

std::string behaviors_markdown() {
  std::ostringstream md;
  md << "| element | namespace | sync points, in order | attributes | what it is | what coverbal does |\n";
  md << "| --- | --- | --- | --- | --- | --- |\n";
  for (const BehaviorSpec& s : behavior_specs()) {
    md << "| " << (s.element.empty() ? std::string("any") : "`<" + std::string(s.element) + ">`") << " | "
       << namespace_name(s.element_namespace) << " | ";
    if (s.kind == BehaviorKind::kSpeech) {
      md << "start, its `<sync>` ids, end";
    } else {
      md << murml::join(s.sync_points);
    }
    md << " | ";
    if (s.attributes.empty()) md << "—";
    for (std::size_t i = 0; i < s.attributes.size(); ++i) {
      md << (i > 0 ? "; " : "") << attribute_text(s.attributes[i]);
    }
    md << " | " << s.meaning << " | " << describe(performance(s.kind)) << " |\n";
  }
  return md.str();
}

}  // namespace coverbal::bml
