// The snapshot of a live session (docs/live.md, "Durable state"): the protocol's counters, the
// dispatcher's names and the engine's run (sim/engine_snapshot.cc), with Boost.Serialization.
#include <boost/archive/archive_exception.hpp>
#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/deque.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/unordered_map.hpp>
#include <sstream>

#include "dispatcher/live/live_dispatcher.h"
#include "dispatcher/live/protocol.h"
#include "dispatcher/sim/engine.h"

namespace fleetplan::dispatcher {

bool LiveDispatcher::can_snapshot() const {
  return !finished_ && engine_->can_snapshot();
}

void LiveDispatcher::save(boost::archive::binary_oarchive& archive) {
  index_names();
  archive << next_event_ << task_of_id_ << compacted_ids_ << finished_since_compaction_
          << compactions_ << tasks_compacted_;
  engine_->save(archive);
}

void LiveDispatcher::load(boost::archive::binary_iarchive& archive) {
  archive >> next_event_ >> task_of_id_ >> compacted_ids_ >> finished_since_compaction_ >>
      compactions_ >> tasks_compacted_;
  engine_->load(archive);
  tasks_indexed_ = scenario().tasks.size();  // task_of_id_ has them
  robot_of_name_.clear();                    // the robots that joined are indexed again
  robots_indexed_ = 0;
}

bool LiveSession::can_snapshot() const {
  return !planner_ && !ended_ && dispatcher_->can_snapshot();
}

void LiveSession::save(std::ostream& out) {
  boost::archive::binary_oarchive archive(out);
  archive << line_number_ << last_seq_ << written_;
  dispatcher_->save(archive);
}

void LiveSession::load(const std::string& state) {
  std::istringstream bytes(state);
  try {
    boost::archive::binary_iarchive archive(bytes);
    archive >> line_number_ >> last_seq_ >> written_;
    dispatcher_->load(archive);
  } catch (const boost::archive::archive_exception& e) {
    throw planner::InputError({}, std::string("the snapshot does not read: ") + e.what());
  }
}

}  // namespace fleetplan::dispatcher
