#include "bench/host_yardstick.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <vector>

#include "core/parallel_errors.hpp"

namespace granpipe {

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::int64_t kArithmeticIterations = 4'000'000;
constexpr int kChains = 8;  // independent chains: the loop is throughput-bound, not latency
constexpr double kStreamBytes = 256.0 * 1024 * 1024;

/// kChains chains of x = x * a + b, kept in registers; the result only keeps the loop.
double arithmetic_loop(std::int64_t iterations, double seed) {
    std::array<double, kChains> x{};
    for (int c = 0; c < kChains; ++c) x[c] = seed + 0.1 * c;
    for (std::int64_t i = 0; i < iterations; ++i) {
        for (int c = 0; c < kChains; ++c) x[c] = x[c] * 0.999999 + 1e-7;
    }
    double s = 0.0;
    for (double v : x) s += v;
    return s;
}

/// Sum of a[b, e) in 8 independent partial sums, so that the loop waits on memory and not
/// on the latency of one chain of additions.
double stream_sum(const double* a, std::size_t b, std::size_t e) {
    std::array<double, 8> part{};
    std::size_t k = b;
    for (; k + 8 <= e; k += 8) {
        for (std::size_t c = 0; c < 8; ++c) part[c] += a[k + c];
    }
    for (; k < e; ++k) part[0] += a[k];
    double s = 0.0;
    for (double v : part) s += v;
    return s;
}

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

double host_arithmetic_rate(int threads) {
    std::vector<double> sink(static_cast<std::size_t>(threads), 0.0);
    const auto t0 = Clock::now();
    ParallelErrors errors;
#pragma omp parallel num_threads(threads)
    {
        const int me = omp_get_thread_num();
        errors.run([&] {
            sink[static_cast<std::size_t>(me)] = arithmetic_loop(kArithmeticIterations, 1.0 + me);
        });
    }
    errors.rethrow_first();
    const double seconds = seconds_since(t0);
    volatile double keep = 0.0;
    for (double s : sink) keep = keep + s;
    const double ops = 2.0 * kChains * static_cast<double>(kArithmeticIterations) * threads;
    return ops / seconds;
}

double host_streaming_rate(const Particles& p, int threads) {
    const std::size_t n = p.n_grains;
    if (n == 0) return 0.0;
    std::vector<const double*> arrays;
    p.for_each_motion_array([&](const std::vector<double>& a) { arrays.push_back(a.data()); });
    const double pass_bytes = static_cast<double>(arrays.size() * n * sizeof(double));
    const auto passes = static_cast<int>(std::max(1.0, kStreamBytes / pass_bytes));
    std::vector<double> sink(static_cast<std::size_t>(threads), 0.0);
    const auto t0 = Clock::now();
    ParallelErrors errors;
#pragma omp parallel num_threads(threads)
    {
        const auto team = static_cast<std::size_t>(omp_get_num_threads());
        const auto me = static_cast<std::size_t>(omp_get_thread_num());
        errors.run([&] {
            const std::size_t b = n * me / team, e = n * (me + 1) / team;
            double s = 0.0;
            for (int pass = 0; pass < passes; ++pass) {
                for (const double* a : arrays) s += stream_sum(a, b, e);
            }
            sink[me] = s;
        });
    }
    errors.rethrow_first();
    const double seconds = seconds_since(t0);
    volatile double keep = 0.0;
    for (double s : sink) keep = keep + s;
    return pass_bytes * passes / seconds;
}

}  // namespace granpipe
