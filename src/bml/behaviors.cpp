#include "bml/behaviors.h"

#include <algorithm>
#include <cstddef>

namespace coverbal::bml {
namespace {

using T = AttributeType;

// Sync points (BML 1.0: a behaviour's phases, start first and end last).
constexpr std::string_view kStroke[] = {"start",     "ready", "strokeStart", "stroke",
                                        "strokeEnd", "relax", "end"};
constexpr std::string_view kHold[] = {"start", "ready", "relax", "end"};
constexpr std::string_view kFace[] = {"start", "attackPeak", "relax", "end"};
constexpr std::string_view kStartEnd[] = {"start", "end"};

// Values of enumerations.
constexpr std::string_view kModes[] = {"LEFT_HAND", "RIGHT_HAND", "BOTH_HANDS"};
constexpr std::string_view kInfluences[] = {"EYES", "HEAD", "NECK", "SHOULDER", "WAIST", "WHOLE"};
constexpr std::string_view kDirections[] = {"RIGHT",  "LEFT",      "UP",       "DOWN", "UPRIGHT",
                                            "UPLEFT", "DOWNRIGHT", "DOWNLEFT", "POLAR"};
constexpr std::string_view kSides[] = {"LEFT", "RIGHT", "BOTH"};
constexpr std::string_view kStances[] = {"STANDING", "SITTING", "CROUCHING", "LYING"};
constexpr std::string_view kParts[] = {"ARMS",       "LEFT_ARM", "RIGHT_ARM", "LEFT_HAND",
                                       "RIGHT_HAND", "HEAD",     "WHOLEBODY"};

constexpr AttributeSpec kGesture[] = {
    {"lexeme", T::kString, {}, true, "the gesture's name in the gestuary (BEAT, POINT, ...)"},
    {"mode", T::kEnum, kModes, false, "the hand or hands that perform it"},
};
constexpr AttributeSpec kPointing[] = {
    {"target", T::kString, {}, true, "what is pointed at: a name of the scene's targets"},
    {"mode", T::kEnum, kModes, false, "the hand or hands that point"},
};
constexpr AttributeSpec kHead[] = {
    {"lexeme", T::kString, {}, true, "the movement (NOD, SHAKE, ...)"},
    {"repetition", T::kInteger, {}, false, "how many times the movement is made"},
    {"amount", T::kNumber, {}, false, "how large the movement is"},
};
constexpr AttributeSpec kHeadDirectionShift[] = {
    {"target", T::kString, {}, true, "where the head turns to, from now on"},
};
constexpr AttributeSpec kGaze[] = {
    {"target", T::kString, {}, true, "what is looked at: a name of the scene's targets"},
    {"influence", T::kEnum, kInfluences, false, "the body parts that turn: the eyes, up to the whole body"},
    {"offsetAngle", T::kNumber, {}, false, "degrees away from the target"},
    {"offsetDirection", T::kEnum, kDirections, false, "the direction of offsetAngle"},
};
constexpr AttributeSpec kFaceLexeme[] = {
    {"lexeme", T::kString, {}, true, "the expression (RAISE_BROWS, SMILE, FROWN, ...)"},
    {"amount", T::kNumber, {}, false, "its intensity"},
};
constexpr AttributeSpec kFaceFacs[] = {
    {"au", T::kInteger, {}, true, "the FACS action unit"},
    {"side", T::kEnum, kSides, false, "the side of the face"},
    {"amount", T::kNumber, {}, false, "its intensity"},
};
constexpr AttributeSpec kPosture[] = {
    {"stance.type", T::kEnum, kStances, false, "`<stance type>`: the stance"},
    {"pose.part", T::kEnum, kParts, false, "`<pose part>`: the body part a pose is for"},
    {"pose.lexeme", T::kString, {}, false, "`<pose lexeme>`: the pose of that part"},
};
constexpr AttributeSpec kLocomotion[] = {
    {"target", T::kString, {}, true, "where to go"},
    {"manner", T::kString, {}, false, "how (WALK, RUN, ...)"},
};
constexpr AttributeSpec kActivate[] = {
    {"target", T::kId, {}, true, "the preplanned block to start"},
};
constexpr AttributeSpec kInterrupt[] = {
    {"target", T::kId, {}, true, "the block to stop"},
    {"include", T::kIdList, {}, false, "only these behaviours of it"},
    {"exclude", T::kIdList, {}, false, "all of its behaviours but these"},
};
constexpr AttributeSpec kParameterValueChange[] = {
    {"target", T::kString, {}, true, "block:behaviour whose parameter changes"},
    {"paramId", T::kString, {}, true, "the parameter (volume, rate, ...)"},
    {"trajectory.type", T::kString, {}, false, "`<bmla:trajectory type>`: how the value goes (linear, ...)"},
    {"trajectory.initialValue",
     T::kNumber,
     {},
     false,
     "`<bmla:trajectory initialValue>`: the value at start"},
    {"trajectory.targetValue", T::kNumber, {}, false, "`<bmla:trajectory targetValue>`: the value at end"},
};
constexpr AttributeSpec kTransition[] = {
    {"class", T::kString, {}, false, "how it interpolates (SlerpTransition, ...)"},
    {"parameter.name", T::kString, {}, false, "`<bmlt:parameter name>`: `joints`"},
    {"parameter.value", T::kString, {}, false, "`<bmlt:parameter value>`: the joints' names (H-Anim)"},
};

constexpr std::string_view kBml = kBmlNamespace;
constexpr std::string_view kBmla = kBmlaNamespace;
constexpr std::string_view kMurml = kMurmlNamespace;
constexpr std::string_view kBmlt = kBmltNamespace;
using K = BehaviorKind;

constexpr BehaviorSpec kSpecs[] = {
    {K::kSpeech,
     "speech",
     kBml,
     kStartEnd,
     {},
     "words to say: `<text>` with `<sync id>` marks between the words"},
    {K::kGesture, "gesture", kBml, kStroke, kGesture, "a gesture of the gestuary"},
    {K::kPointing, "pointing", kBml, kStroke, kPointing, "pointing at a target"},
    {K::kHead, "head", kBml, kStroke, kHead, "a head movement"},
    {K::kHeadDirectionShift, "headDirectionShift", kBml, kStartEnd, kHeadDirectionShift,
     "turns the head's rest direction"},
    {K::kGaze, "gaze", kBml, kHold, kGaze, "looking at a target for a while"},
    {K::kGazeShift, "gazeShift", kBml, kStartEnd, kGaze, "looking at a target from now on"},
    {K::kFaceLexeme, "faceLexeme", kBml, kFace, kFaceLexeme, "a facial expression for a while"},
    {K::kFaceFacs, "faceFacs", kBml, kFace, kFaceFacs, "a FACS action unit for a while"},
    {K::kFaceShift, "faceShift", kBml, kStartEnd, kFaceLexeme, "a facial expression from now on"},
    {K::kPosture, "posture", kBml, kHold, kPosture, "a posture for a while (`<stance>`, `<pose>` inside)"},
    {K::kPostureShift, "postureShift", kBml, kStartEnd, kPosture,
     "a posture from now on (`<stance>`, `<pose>` inside)"},
    {K::kLocomotion, "locomotion", kBml, kStartEnd, kLocomotion, "moving the body to a target"},
    {K::kWait, "wait", kBml, kStartEnd, {}, "nothing, for a time (a behaviour others can be timed to)"},
    {K::kMurmlGesture, "murmlgesture", kMurml, kStroke, {}, "a gesture given by its form in MURML"},
    {K::kMurmlFace, "murmlface", kMurml, kFace, {}, "a facial movement given in MURML (keyframes)"},
    {K::kActivate, "activate", kBmla, kStartEnd, kActivate, "BMLA: starts a preplanned block"},
    {K::kInterrupt, "interrupt", kBmla, kStartEnd, kInterrupt,
     "BMLA: stops a block or some of its behaviours"},
    {K::kParameterValueChange, "parametervaluechange", kBmla, kStartEnd, kParameterValueChange,
     "BMLA: changes a parameter of a running behaviour (`<bmla:trajectory>` inside)"},
    {K::kTransition, "transition", kBmlt, kStartEnd, kTransition,
     "BMLT: a smooth transition of some joints into what the next behaviour makes of them"},
    {K::kExtension, "", "", kStartEnd, {}, "an element of another namespace: kept with its attributes"},
};

}  // namespace

std::string_view to_string(AttributeType type) {
  switch (type) {
    case T::kNumber:
      return "number";
    case T::kInteger:
      return "integer";
    case T::kEnum:
      return "one of";
    case T::kId:
      return "id";
    case T::kIdList:
      return "ids";
    case T::kString:
      return "text";
  }
  return "text";
}

std::span<const BehaviorSpec> behavior_specs() { return kSpecs; }

const BehaviorSpec& behavior_spec(BehaviorKind kind) {
  static_assert(std::size(kSpecs) == static_cast<std::size_t>(K::kExtension) + 1);
  return kSpecs[static_cast<std::size_t>(kind)];
}

const AttributeSpec* attribute_spec(BehaviorKind kind, std::string_view name) {
  const auto attributes = behavior_spec(kind).attributes;
  const auto it = std::find_if(attributes.begin(), attributes.end(),
                               [&](const AttributeSpec& a) { return a.name == name; });
  return it == attributes.end() ? nullptr : &*it;
}

}  // namespace coverbal::bml
