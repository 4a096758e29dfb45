#include "signal_stop.hpp"

#include <stdexcept>

namespace kanegen::cli {

namespace {

// The one source a signal may stop; a handler can reach nothing but a global.
const StopSource* g_source = nullptr;

extern "C" void on_stop_signal(int /*signal*/) {
  if (g_source) g_source->request_stop();
}

}  // namespace

SignalStop::SignalStop() {
  if (g_source) throw std::logic_error("SignalStop: one at a time");
  g_source = &source_;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // one request; the second signal gets the default action
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

SignalStop::~SignalStop() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
  g_source = nullptr;
}

}  // namespace kanegen::cli
