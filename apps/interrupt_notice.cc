#include "apps/interrupt_notice.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>

namespace tooluse::apps {

namespace {

// Put together before the handlers are installed, and never freed: a
// handler may be reading one when a later call replaces it. The handler
// only reads them and calls write(2) and raise(3), which are
// async-signal-safe.
struct Notice {
  std::string interrupted;  // SIGINT
  std::string terminated;   // SIGTERM
};
std::atomic<const Notice*> notice{nullptr};

void say_and_die(int sig) {
  if (const Notice* n = notice.load()) {
    const std::string& text = sig == SIGINT ? n->interrupted : n->terminated;
    const char* at = text.data();
    std::size_t left = text.size();
    while (left > 0) {
      const ssize_t w = ::write(STDERR_FILENO, at, left);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) break;
      at += w;
      left -= static_cast<std::size_t>(w);
    }
  }
  // SA_RESETHAND gave the signal its default action back, and SA_NODEFER
  // left it unblocked: this ends the process as the signal would have.
  ::raise(sig);
}

}  // namespace

void announce_resume_on_signal(const std::string& who, const std::string& command) {
  const std::string start = isatty(STDERR_FILENO) ? "\n" : "";
  const std::string tail = "; resume it with: " + command + "\n";
  notice.store(new Notice{start + who + ": stopped by SIGINT" + tail,
                          start + who + ": stopped by SIGTERM" + tail});
  struct sigaction action {};
  action.sa_handler = say_and_die;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_NODEFER;
  for (const int sig : {SIGINT, SIGTERM}) {
    // An ignored signal stays ignored (a background job of a script ignores
    // SIGINT): the notice must not make it a fatal one.
    struct sigaction old {};
    if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    sigaction(sig, &action, nullptr);
  }
}

}  // namespace tooluse::apps
