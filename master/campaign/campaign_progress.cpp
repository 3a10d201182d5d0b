#include "master/campaign/campaign_progress.hpp"

#include <cstdio>

namespace avcosim::campaign {

CampaignProgress::CampaignProgress(std::size_t total, std::string label, std::chrono::duration<double> interval)
    : total_(total), label_(std::move(label)), interval_(interval), start_(Clock::now()), lastLine_(start_) {}

void CampaignProgress::caseDone() {
    ++done_;
    if (Clock::now() - lastLine_ >= interval_) print(false);
}

void CampaignProgress::finish() { print(true); }

double CampaignProgress::elapsedSeconds() const {
    return std::chrono::duration<double>(Clock::now() - start_).count();
}

void CampaignProgress::print(bool final) {
    lastLine_ = Clock::now();
    const double elapsed = elapsedSeconds();
    const double rate = elapsed > 0.0 ? double(done_) / elapsed : 0.0;
    if (final) {
        std::fprintf(stderr, "%s: %zu/%zu cases done in %.1f s, %.2f cases/s\n", label_.c_str(), done_, total_, elapsed,
                     rate);
    } else {
        const double left = rate > 0.0 ? double(total_ - done_) / rate : 0.0;
        std::fprintf(stderr, "%s: %zu/%zu cases, %.2f cases/s, about %.0f s left\n", label_.c_str(), done_, total_,
                     rate, left);
    }
}

}  // namespace avcosim::campaign
