// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file star_queue.h
/// StarQueue: the star lists (and STAR_ATTITUDE frames) and the simulation truth that wait for the
/// IMU to reach their engine time. Kept in time order; released, stars first, when the IMU sample
/// at or just past their time is released; a frame older than the last released sample is late.
/// Memory is bounded by frames and by stars (kMaxFrames, kMaxPendingStars): beyond it the oldest
/// waiting star lists are dropped (and counted by the caller). Deterministic, no I/O.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <optional>

#include "link/link_protocol.h"

namespace starcal::live {

class StarQueue {
 public:
  struct Stars {
    std::int64_t t_ns;  ///< engine ns
    link::StarList list;
    std::optional<std::int64_t> taiNs;           ///< TAI of the time of validity, when the source's clock is related
    std::optional<link::StarAttitude> attitude;  ///< a STAR_ATTITUDE frame instead of a star list
  };
  struct Truth {
    std::int64_t t_ns;  ///< engine ns
    link::SimTruth truth;
  };
  static constexpr std::size_t kMaxFrames = 4096;          ///< star frames (and truth frames) waiting
  static constexpr std::size_t kMaxPendingStars = 100000;  ///< ~10 MB of star lists waiting for the IMU

  /// Engine ns of the last IMU sample released (far in the past before the first).
  std::int64_t released() const { return releasedEng_; }
  /// True when a frame of engine time t comes too late: more than half an IMU period (periodNs)
  /// before the last released sample.
  bool late(std::int64_t t, std::int64_t periodNs) const;
  /// Queues a star frame at its time (after those of the same time); returns how many of the oldest
  /// waiting star frames it dropped to stay within kMaxFrames and kMaxPendingStars.
  std::size_t push(Stars s);
  /// Queues a truth frame at its time; beyond kMaxFrames the oldest is dropped.
  void push(Truth t);
  /// The IMU sample at engine ns upTo is released: hands over, in time order, the star frames and
  /// then the truth up to upTo + periodNs / 2.
  void release(std::int64_t upTo, std::int64_t periodNs, const std::function<void(Stars&&)>& stars,
               const std::function<void(const Truth&)>& truth);
  /// Star frames waiting.
  std::size_t waiting() const { return stars_.size(); }

 private:
  std::deque<Stars> stars_;
  std::size_t starsPending_ = 0;  // stars in stars_
  std::deque<Truth> truth_;
  std::int64_t releasedEng_ = std::numeric_limits<std::int64_t>::min() / 4;  // engine ns of the last sample released
};

}  // namespace starcal::live
