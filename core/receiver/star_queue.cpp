// SPDX-License-Identifier: GPL-3.0-or-later
#include "receiver/star_queue.h"

#include <algorithm>

#include "receiver/time_sync.h"

namespace starcal::live {

bool StarQueue::late(std::int64_t t, std::int64_t periodNs) const { return t < tsub(releasedEng_, periodNs / 2); }

std::size_t StarQueue::push(Stars ps) {
  const std::int64_t t = ps.t_ns;
  auto it =
      std::upper_bound(stars_.begin(), stars_.end(), t, [](std::int64_t a, const Stars& b) { return a < b.t_ns; });
  starsPending_ += ps.list.stars.size();
  stars_.insert(it, std::move(ps));
  // Bounded by frames and by stars (bytes): future-stamped 1724-star lists pinned 355 MB.
  std::size_t dropped = 0;
  while (stars_.size() > kMaxFrames || starsPending_ > kMaxPendingStars) {
    starsPending_ -= stars_.front().list.stars.size();
    stars_.pop_front();
    ++dropped;
  }
  return dropped;
}

void StarQueue::push(Truth tr) {
  const std::int64_t t = tr.t_ns;
  auto it =
      std::upper_bound(truth_.begin(), truth_.end(), t, [](std::int64_t a, const Truth& b) { return a < b.t_ns; });
  truth_.insert(it, std::move(tr));
  while (truth_.size() > kMaxFrames) truth_.pop_front();
}

void StarQueue::release(std::int64_t upTo, std::int64_t periodNs, const std::function<void(Stars&&)>& stars,
                        const std::function<void(const Truth&)>& truth) {
  const std::int64_t lim = upTo + periodNs / 2;
  releasedEng_ = upTo;
  while (!stars_.empty() && stars_.front().t_ns <= lim) {
    Stars p = std::move(stars_.front());
    stars_.pop_front();
    starsPending_ -= p.list.stars.size();
    stars(std::move(p));
  }
  while (!truth_.empty() && truth_.front().t_ns <= lim) {
    truth(truth_.front());
    truth_.pop_front();
  }
}

}  // namespace starcal::live
