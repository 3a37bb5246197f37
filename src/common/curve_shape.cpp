#include "common/curve_shape.h"

#include <iterator>

namespace coverbal {
namespace {

constexpr CurveShape kShapes[] = {CurveShape::kLeftC, CurveShape::kRightC, CurveShape::kLeftS,
                                  CurveShape::kRightS};

}  // namespace

std::span<const CurveShape> curve_shapes() { return kShapes; }

std::string_view to_string(CurveShape shape) {
  switch (shape) {
    case CurveShape::kLeftC:
      return "LeftC";
    case CurveShape::kRightC:
      return "RightC";
    case CurveShape::kLeftS:
      return "LeftS";
    case CurveShape::kRightS:
      return "RightS";
  }
  return "?";
}

std::optional<CurveShape> curve_shape_from_string(std::string_view name) {
  for (const CurveShape s : kShapes) {
    if (to_string(s) == name) return s;
  }
  return std::nullopt;
}

std::string curve_shape_choices() {
  std::string out;
  for (std::size_t i = 0; i < std::size(kShapes); ++i) {
    if (i > 0) out += i + 1 == std::size(kShapes) ? " or " : ", ";
    out += to_string(kShapes[i]);
  }
  return out;
}

int side(CurveShape shape) { return shape == CurveShape::kLeftC || shape == CurveShape::kLeftS ? 1 : -1; }

int arcs(CurveShape shape) { return shape == CurveShape::kLeftS || shape == CurveShape::kRightS ? 2 : 1; }

CurveShape mirrored(CurveShape shape) {
  switch (shape) {
    case CurveShape::kLeftC:
      return CurveShape::kRightC;
    case CurveShape::kRightC:
      return CurveShape::kLeftC;
    case CurveShape::kLeftS:
      return CurveShape::kRightS;
    case CurveShape::kRightS:
      return CurveShape::kLeftS;
  }
  return shape;
}

CurveShape reflected(CurveShape shape, int reflections) {
  return reflections % 2 != 0 ? mirrored(shape) : shape;
}

}  // namespace coverbal
