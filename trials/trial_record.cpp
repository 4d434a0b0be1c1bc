#include "trials/trial_record.h"

namespace etasim {

std::string_view ToString(TrialEvent::Type t) {
  switch (t) {
    case TrialEvent::Type::kCollision:
      return "collision";
    case TrialEvent::Type::kNearMiss:
      return "near_miss";
    case TrialEvent::Type::kFall:
      return "fall";
    case TrialEvent::Type::kWarningSent:
      return "warning_sent";
    case TrialEvent::Type::kWarningPerceived:
      return "warning_perceived";
    case TrialEvent::Type::kMisread:
      return "misread";
    case TrialEvent::Type::kStop:
      return "stop";
    case TrialEvent::Type::kCaneContact:
      return "cane_contact";
    case TrialEvent::Type::kGoal:
      return "goal";
    case TrialEvent::Type::kTurnedBack:
      return "turned_back";
    case TrialEvent::Type::kTimeout:
      return "timeout";
    case TrialEvent::Type::kWarningIgnored:
      return "warning_ignored";
    case TrialEvent::Type::kFalseAlarm:
      return "false_alarm";
  }
  return "stop";
}

}  // namespace etasim
