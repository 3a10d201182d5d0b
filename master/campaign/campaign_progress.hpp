// Progress of a running campaign on stderr: cases done out of the total, cases per second and the
// estimated time left, one line every few seconds (not per case) and one at the end.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace avcosim::campaign {

class CampaignProgress {
public:
    // total: the cases this process runs; label: the line's prefix ("campaign", "campaign rank 1/2").
    CampaignProgress(std::size_t total, std::string label, std::chrono::duration<double> interval = std::chrono::seconds(5));

    // One more case done; prints when the interval has passed since the last line.
    void caseDone();
    // Prints the final line.
    void finish();
    double elapsedSeconds() const;

private:
    void print(bool final);
    using Clock = std::chrono::steady_clock;
    std::size_t total_, done_ = 0;
    std::string label_;
    std::chrono::duration<double> interval_;
    Clock::time_point start_, lastLine_;
};

}  // namespace avcosim::campaign
