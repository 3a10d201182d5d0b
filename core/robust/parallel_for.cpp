#include "core/robust/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace avcosim::robust {

namespace {

std::atomic<std::size_t> chosenThreads{0};  // 0: not set by setParallelThreads

std::size_t defaultThreads() {
    const char* text = std::getenv(kThreadsVariable);
    if (!text) return std::max(1u, std::thread::hardware_concurrency());
    std::size_t threads = 0;
    const char* end = text + std::strlen(text);
    const auto [stop, error] = std::from_chars(text, end, threads);
    if (error != std::errc() || stop != end || threads == 0)
        throw std::invalid_argument(std::string(kThreadsVariable) + "=\"" + text +
                                    "\": the number of threads must be a positive integer");
    return threads;
}

}  // namespace

std::size_t parallelThreads() {
    if (const std::size_t chosen = chosenThreads.load()) return chosen;
    static const std::size_t fromEnvironment = defaultThreads();
    return fromEnvironment;
}

void setParallelThreads(std::size_t threads) { chosenThreads.store(threads); }

void parallelFor(std::size_t count, const std::function<void(std::size_t)>& work) {
    const std::size_t threads = std::min(count, parallelThreads());
    if (threads <= 1) {
        for (std::size_t i = 0; i < count; ++i) work(i);
        return;
    }
    std::vector<std::exception_ptr> failures(count);
    // Indices are handed out one at a time: the cost per frequency varies several-fold.
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i = next++; i < count; i = next++) {
            try {
                work(i);
            } catch (...) {
                failures[i] = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);
    for (std::size_t t = 1; t < threads; ++t) {
        try {
            pool.emplace_back(worker);
        } catch (const std::system_error&) {
            break;  // no more threads to be had: those running and this one share the work
        }
    }
    worker();
    for (auto& t : pool) t.join();
    for (const auto& failure : failures)
        if (failure) std::rethrow_exception(failure);
}

}  // namespace avcosim::robust
