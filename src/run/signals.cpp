#include "run/signals.hpp"

#include <csignal>

namespace granpipe {

namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_stop_signal(int sig) {
    g_signal = sig;
}
}  // namespace

void install_stop_handlers() {
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

int pending_stop_signal() {
    return g_signal;
}
void clear_stop_signal() {
    g_signal = 0;
}

}  // namespace granpipe
