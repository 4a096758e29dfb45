#pragma once
// Cancellation of a run that the caller owns (C++17 has no std::stop_token). The caller keeps a
// StopSource and hands its token to simulate(); request_stop() may be called from any thread and
// from a signal handler (a lock-free atomic store), so a command line can map Ctrl-C onto it without
// the library ever touching the process's signal handlers.
#include <atomic>
#include <memory>

namespace kanegen {

class StopToken;

class StopSource {
 public:
  StopSource() : flag_(std::make_shared<std::atomic<bool>>(false)) {}
  // Async-signal-safe: an atomic store through a pointer that does not change.
  void request_stop() const noexcept { flag_->store(true, std::memory_order_relaxed); }
  bool stop_requested() const noexcept { return flag_->load(std::memory_order_relaxed); }
  StopToken token() const;

 private:
  static_assert(std::atomic<bool>::is_always_lock_free, "request_stop() must be async-signal-safe");
  std::shared_ptr<std::atomic<bool>> flag_;
};

// A default-constructed token never stops.
class StopToken {
 public:
  StopToken() = default;
  bool stop_requested() const noexcept { return flag_ && flag_->load(std::memory_order_relaxed); }

 private:
  friend class StopSource;
  explicit StopToken(std::shared_ptr<const std::atomic<bool>> flag) : flag_(std::move(flag)) {}
  std::shared_ptr<const std::atomic<bool>> flag_;
};

inline StopToken StopSource::token() const { return StopToken(flag_); }

}  // namespace kanegen
