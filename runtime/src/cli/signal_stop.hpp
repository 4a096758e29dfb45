#pragma once
// Ctrl-C as a request, not a kill, for the command line only (the library never touches signal
// handlers): while a SignalStop lives, SIGINT and SIGTERM request a stop through its StopSource, so
// a run stops cleanly at its next evaluation and keeps its partial output. The handlers reset to the
// default action after the first signal, so a second Ctrl-C terminates the usual way. The handlers
// found at construction are restored at destruction.
#include <csignal>

#include "kanegen/engine/stop_token.hpp"

namespace kanegen::cli {

class SignalStop {
 public:
  SignalStop();
  ~SignalStop();
  SignalStop(const SignalStop&) = delete;
  SignalStop& operator=(const SignalStop&) = delete;
  StopToken token() const { return source_.token(); }

 private:
  StopSource source_;
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace kanegen::cli
