// The BML behaviours coverbal reads, one table entry per behaviour kind: the element, its sync points in the
// order they must occur, and its attributes with their types. The reader validates by it; docs/bml.md is
// generated from it (bml/docs.h), so the list users read is the list the code uses.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "bml/block.h"

namespace coverbal::bml {

enum class AttributeType : std::uint8_t {
  kNumber,   // a finite number ("0.5", "-1")
  kInteger,  // a whole number ("2")
  kEnum,     // one of `values`, case as written there
  kId,       // a name without white space (a block or behaviour id)
  kIdList,   // ids separated by spaces or commas
  kString,   // any text (lexemes: the data files decide later which exist)
};
std::string_view to_string(AttributeType type);

struct AttributeSpec {
  std::string_view name;  // "lexeme", or a child element's "stance.type"
  AttributeType type = AttributeType::kString;
  std::span<const std::string_view> values;  // kEnum
  bool required = false;
  std::string_view meaning;
};

struct BehaviorSpec {
  BehaviorKind kind = BehaviorKind::kExtension;
  std::string_view element;            // the local name ("" for kExtension)
  std::string_view element_namespace;  // kBmlNamespace, kBmlaNamespace or kMurmlNamespace
  std::span<const std::string_view> sync_points;
  std::span<const AttributeSpec> attributes;  // besides id and the timing attributes
  std::string_view meaning;
};

// Every kind in BehaviorKind order (kExtension last).
std::span<const BehaviorSpec> behavior_specs();
const BehaviorSpec& behavior_spec(BehaviorKind kind);
// The attribute `name` of a kind's table, or nullptr.
const AttributeSpec* attribute_spec(BehaviorKind kind, std::string_view name);

}  // namespace coverbal::bml
