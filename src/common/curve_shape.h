// The overall form of a curvilinear movement (Kopp & Wachsmuth 2004: "left/right C, left/right S"; MURML's
// shape value of a curve): the one enum the MURML resolver and the motor layer share, with its names, its
// side and number of arcs, and its mirror image.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace coverbal {

// Seen from the side the movement plane's normal points to, a C bulges to one side of the direction of
// motion (Left: the mover's left, normal x direction), an S first to that side and then to the other.
enum class CurveShape : std::uint8_t { kLeftC, kRightC, kLeftS, kRightS };

// Every shape, in MURML's order.
std::span<const CurveShape> curve_shapes();
// MURML's name: "LeftC", "RightC", "LeftS", "RightS".
std::string_view to_string(CurveShape shape);
// The shape of that name (exactly, case-sensitive), or nullopt.
std::optional<CurveShape> curve_shape_from_string(std::string_view name);
// "LeftC, RightC, LeftS or RightS": what a message expects.
std::string curve_shape_choices();

// +1 when the (first) arc bulges to the left, -1 to the right.
int side(CurveShape shape);
// 1 for a C, 2 for an S.
int arcs(CurveShape shape);

// The shape seen in a mirror: a reflection at a plane turns a left curve into a right one of the same
// number of arcs (the normal and the direction are reflected too, but their cross product is not).
CurveShape mirrored(CurveShape shape);
// After `reflections` reflections at planes: mirrored when odd, the same when even (two reflections are a
// rotation).
CurveShape reflected(CurveShape shape, int reflections);

}  // namespace coverbal
