// The feedback a BML realizer sends, as the judge reads it: feedback.xml (one <feedback> root in the BML 1.0
// namespace holding every element in the order sent), or elements one by one as a live client receives them.
#pragma once

#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace coverbal::bml_judge {

class FeedbackError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class FeedbackKind { kBlockStart, kBlockEnd, kSyncPoint, kWarning, kPrediction };

struct FeedbackItem {
  FeedbackKind kind = FeedbackKind::kWarning;
  std::string id;         // as sent: "bml1:start", "bml1:g1:stroke", "bml1:g1", "bml1"
  std::string block;      // the id's first part
  std::string behaviour;  // kSyncPoint, and a warning naming a behaviour
  std::string sync;       // kSyncPoint
  double time = std::numeric_limits<double>::quiet_NaN();         // kSyncPoint: seconds in the block
  double global_time = std::numeric_limits<double>::quiet_NaN();  // NaN where absent (warnings, predictions)
  std::string type;                                               // kWarning
  std::string text;                                               // kWarning: its text
  std::string character_id;                                       // characterId, when given
  int position = 0;                                               // index in the stream, from 0
};

struct Feedback {
  std::vector<FeedbackItem> items;  // in the order sent
  // Appends elements as a live client receives them (see parse_feedback_elements); positions continue.
  void add(std::vector<FeedbackItem> more);
};

// One or more feedback elements (blockProgress, syncPointProgress, warningFeedback, predictionFeedback) in
// the given text, without a <feedback> root. Throws FeedbackError naming source and the element.
std::vector<FeedbackItem> parse_feedback_elements(std::string_view xml,
                                                  const std::string& source = "feedback");

// A whole feedback document: <feedback xmlns="http://www.bml-initiative.org/bml/bml-1.0"> ... </feedback>.
Feedback parse_feedback(std::string_view xml, const std::string& source = "feedback");
Feedback read_feedback(const std::filesystem::path& path);

std::string describe(
    const FeedbackItem& item);  // "syncPointProgress bml1:g1:stroke (time 1.25, globalTime 1.25)"

}  // namespace coverbal::bml_judge
