// The campaign's processes: MPI (Open MPI) when started by mpirun, one process otherwise (MPI
// starts as a singleton then). The only place that calls MPI. Waiting for the other ranks polls
// with short sleeps instead of MPI's busy wait, so that a rank that finished its cases leaves its
// core to the others.
#pragma once

#include <string>
#include <vector>

namespace avcosim::campaign {

class MpiSession {
public:
    // MPI_Init; throws std::runtime_error when it fails.
    MpiSession();
    // MPI_Finalize.
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }

    // Returns when every rank has called it.
    void barrier() const;
    // Every rank's text, by rank, on rank 0; empty on the others.
    std::vector<std::string> gatherToRoot(const std::string& mine) const;
    // Ends every rank of the job (after an error on one of them, so that no rank waits forever).
    [[noreturn]] void abort(int code) const;

private:
    int rank_ = 0, size_ = 1;
};

}  // namespace avcosim::campaign
