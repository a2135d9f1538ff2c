#include "slammot/tracking/fixed_lag_output.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace slammot {
namespace {

const TrackOutput* findTrack(const std::vector<TrackOutput>& tracks, int id) {
  const auto it =
      std::find_if(tracks.begin(), tracks.end(), [id](const TrackOutput& t) { return t.id == id; });
  return it == tracks.end() ? nullptr : &*it;
}

}  // namespace

FixedLagOutput::FixedLagOutput(int lag_frames) : lag_frames_(lag_frames) {
  if (lag_frames < 0) {
    throw std::invalid_argument("FixedLagOutput: lag_frames must be >= 0, got " +
                                std::to_string(lag_frames));
  }
}

std::vector<FixedLagOutput::FinalFrame> FixedLagOutput::push(
    std::vector<TrackOutput> reported, std::vector<TrackOutput> unreported,
    const std::vector<TrackRevision>& revisions) {
  pending_.push_back({std::move(reported), std::move(unreported)});
  if (lag_frames_ > 0) revise(revisions);
  std::vector<FinalFrame> out;
  if (pending_.size() > static_cast<std::size_t>(lag_frames_)) {
    out.emplace_back(next_final_++, finalizeFront());
    pending_.pop_front();
  }
  return out;
}

std::vector<FixedLagOutput::FinalFrame> FixedLagOutput::flush() {
  std::vector<FinalFrame> out;
  while (!pending_.empty()) {
    out.emplace_back(next_final_++, finalizeFront());
    pending_.pop_front();
  }
  return out;
}

void FixedLagOutput::revise(const std::vector<TrackRevision>& revisions) {
  for (const TrackRevision& r : revisions) {
    if (r.frames_ago < 1 || static_cast<std::size_t>(r.frames_ago) >= pending_.size()) continue;
    Pending& p = pending_[pending_.size() - 1 - static_cast<std::size_t>(r.frames_ago)];
    for (auto* list : {&p.reported, &p.unreported}) {
      for (TrackOutput& t : *list) {
        if (t.id == r.id) t.box_world = r.box_world;
      }
    }
  }
}

bool FixedLagOutput::keepCoast(int id) const {
  bool reported_last = true;  // at f itself: a reported coast
  for (std::size_t g = 1; g < pending_.size(); ++g) {
    const TrackOutput* later = findTrack(pending_[g].reported, id);
    if (later != nullptr && later->updated) return true;  // the gap was bridged
    if (later == nullptr && findTrack(pending_[g].unreported, id) == nullptr) return false;  // died
    reported_last = later != nullptr;
  }
  // Undecided within the lag: kept while still reported (as online), dropped once the report
  // rule has let the track go.
  return reported_last;
}

bool FixedLagOutput::reportedLater(int id) const {
  for (std::size_t g = 1; g < pending_.size(); ++g) {
    if (findTrack(pending_[g].reported, id) != nullptr) return true;
    if (findTrack(pending_[g].unreported, id) == nullptr) return false;  // the track died
  }
  return false;
}

std::vector<TrackOutput> FixedLagOutput::finalizeFront() const {
  const Pending& front = pending_.front();
  if (lag_frames_ == 0) return front.reported;
  std::vector<TrackOutput> out;
  for (const TrackOutput& t : front.reported) {
    if (t.updated || keepCoast(t.id)) out.push_back(t);
  }
  for (const TrackOutput& t : front.unreported) {
    if (reportedLater(t.id)) out.push_back(t);
  }
  return out;
}

}  // namespace slammot
