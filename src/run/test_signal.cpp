#include "run/test_signal.hpp"

#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/error.hpp"
#include "io/number_text.hpp"

namespace granpipe::test_signal {

namespace {

constexpr const char* kVariable = "GRANPIPE_TEST_SIGNAL";

struct Hook {
    int signal = 0;
    Point point = Point::Start;
    std::int64_t step = 0;
};

std::atomic<bool> g_fired{false};  // the hook fires once (an ensemble runs in threads)

int signal_named(std::string_view name) {
    if (name == "INT") return SIGINT;
    if (name == "TERM") return SIGTERM;
    if (name == "KILL") return SIGKILL;
    if (name == "STOP") return SIGSTOP;
    return 0;
}

std::optional<Hook> parse(std::string_view text) {
    const auto at = text.find('@');
    if (at == std::string_view::npos) return std::nullopt;
    Hook hook;
    hook.signal = signal_named(text.substr(0, at));
    const std::string_view when = text.substr(at + 1);
    std::string_view number = when;
    if (when == "start") {
        hook.point = Point::Start;
        number = {};
    } else if (when == "post-run") {
        hook.point = Point::PostRun;
        number = {};
    } else if (when.starts_with("checkpoint-")) {
        hook.point = Point::CheckpointWrite;
        number = when.substr(11);
    } else {
        hook.point = Point::Step;
    }
    if (!number.empty()) {
        const auto n = parse_int64(number);
        if (!n || *n < 0) return std::nullopt;
        hook.step = *n;
    }
    if (hook.signal == 0) return std::nullopt;
    return hook;
}

/// The hook of this process (read once), or nullptr.
const Hook* hook() {
    static const std::optional<Hook> h = []() -> std::optional<Hook> {
        const char* text = std::getenv(kVariable);
        if (text == nullptr || *text == '\0') return std::nullopt;
        auto parsed = parse(text);
        if (!parsed)
            throw InputError(fmt::format(
                "{}={}: expected <INT|TERM|KILL|STOP>@<step|start|checkpoint-step|post-run>",
                kVariable, text));
        return parsed;
    }();
    return h ? &*h : nullptr;
}

}  // namespace

void at(Point point, std::int64_t step) {
    const Hook* h = hook();
    if (h == nullptr || h->point != point) return;
    if ((point == Point::Step || point == Point::CheckpointWrite) && h->step != step) return;
    if (g_fired.exchange(true)) return;
    std::raise(h->signal);
}

std::optional<std::int64_t> pending_step() {
    const Hook* h = hook();
    if (h == nullptr || g_fired.load() || h->point != Point::Step) return std::nullopt;
    return h->step;
}

}  // namespace granpipe::test_signal
