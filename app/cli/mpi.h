// verstak-cli as one process of an MPI job (mpirun -n K verstak-cli ...).
//
// MPI is initialised only when a launcher started the process (OpenMPI's
// OMPI_COMM_WORLD_SIZE, or PMI/PMIx variables), so a plain run needs no MPI runtime at
// all. Only the main thread calls MPI (MPI_THREAD_FUNNELED): the core's worker threads
// never do, and progress callbacks run on the main thread.
//
// Cancellation: a process that is interrupted tells every other one with a small message
// they poll for at each progress report, so all stop promptly and still meet in the one
// collective exchange — no process is left waiting for another.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace cli::mpi {

class Session
{
public:
    Session();
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    /// Processes of this job on this machine (they share its cores).
    int localSize() const { return localSize_; }

    /// True once another process said it was cancelled (polls; main thread only).
    bool peerCancelled();
    /// Tell every other process to stop; only the first call sends.
    void sendCancel();

    /// Gather one string from every process at rank 0 (in rank order; empty elsewhere).
    /// Every process calls it exactly once, after its work or its failure; it also
    /// settles the cancellation messages, so nothing is left in flight.
    std::vector<std::string> gather(const std::string& mine);
    /// Rank 0's value on every process.
    int broadcast(int value);
    /// Rank 0's string on every process.
    std::string broadcast(const std::string& value);

    // Point-to-point messages for dealing out parts on demand (main thread only).
    void send(int to, int tag, const std::string& text);
    void send(int to, int tag, int value);
    /// The rank of a process whose message with `tag` is waiting: −1 if none (without
    /// `wait`), else blocks until one arrives.
    int probe(int tag, bool wait = false);
    std::string receiveText(int from, int tag);
    int receiveInt(int from, int tag);

private:
    bool initialised_ = false;
    int rank_ = 0;
    int size_ = 1;
    int localSize_ = 1;
    bool cancelReceived_ = false;
    std::vector<char> sentCancelTo_;
    struct Requests;
    std::unique_ptr<Requests> requests_;
};

} // namespace cli::mpi
