#include "cli/mpi.h"

#include <mpi.h>

#include <cstdlib>

namespace cli::mpi {

namespace {

constexpr int kCancelTag = 7301;

bool startedByLauncher()
{
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"})
        if (std::getenv(name))
            return true;
    return false;
}

} // namespace

struct Session::Requests
{
    MPI_Request cancelReceive = MPI_REQUEST_NULL;
    char cancelByte = 0;
    std::vector<MPI_Request> cancelSends;
    char sendByte = 1;
};

Session::Session()
{
    if (!startedByLauncher())
        return;
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    initialised_ = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm local;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local);
    MPI_Comm_size(local, &localSize_);
    MPI_Comm_free(&local);
    sentCancelTo_.assign(static_cast<std::size_t>(size_), 0);
    requests_ = std::make_unique<Requests>();
    if (size_ > 1)
        MPI_Irecv(&requests_->cancelByte, 1, MPI_CHAR, MPI_ANY_SOURCE, kCancelTag, MPI_COMM_WORLD,
                  &requests_->cancelReceive);
}

Session::~Session()
{
    if (!initialised_)
        return;
    if (requests_ && requests_->cancelReceive != MPI_REQUEST_NULL)
    {
        // Only reached when gather() was not called (an early error exit).
        MPI_Cancel(&requests_->cancelReceive);
        MPI_Wait(&requests_->cancelReceive, MPI_STATUS_IGNORE);
    }
    requests_.reset();
    MPI_Finalize();
}

bool Session::peerCancelled()
{
    if (cancelReceived_ || !requests_ || requests_->cancelReceive == MPI_REQUEST_NULL)
        return cancelReceived_;
    int done = 0;
    MPI_Test(&requests_->cancelReceive, &done, MPI_STATUS_IGNORE);
    cancelReceived_ = done != 0;
    return cancelReceived_;
}

void Session::sendCancel()
{
    if (size_ <= 1 || !requests_->cancelSends.empty())
        return;
    for (int r = 0; r < size_; ++r)
        if (r != rank_)
        {
            requests_->cancelSends.emplace_back();
            MPI_Isend(&requests_->sendByte, 1, MPI_CHAR, r, kCancelTag, MPI_COMM_WORLD, &requests_->cancelSends.back());
            sentCancelTo_[static_cast<std::size_t>(r)] = 1;
        }
}

std::vector<std::string> Session::gather(const std::string& mine)
{
    if (size_ <= 1)
        return {mine};
    const int length = static_cast<int>(mine.size());
    std::vector<int> lengths(static_cast<std::size_t>(size_), 0), offsets(static_cast<std::size_t>(size_), 0);
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::string all;
    if (rank_ == 0)
    {
        int total = 0;
        for (int r = 0; r < size_; ++r)
        {
            offsets[static_cast<std::size_t>(r)] = total;
            total += lengths[static_cast<std::size_t>(r)];
        }
        all.resize(static_cast<std::size_t>(total));
    }
    MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0,
                MPI_COMM_WORLD);

    // Settle cancellation messages: everyone learns how many it was sent, receives
    // exactly those, and completes its own sends.
    std::vector<int> sent(sentCancelTo_.begin(), sentCancelTo_.end()), received(static_cast<std::size_t>(size_), 0);
    MPI_Alltoall(sent.data(), 1, MPI_INT, received.data(), 1, MPI_INT, MPI_COMM_WORLD);
    int expected = 0;
    for (const int n : received)
        expected += n;
    if (expected > 0)
    {
        MPI_Wait(&requests_->cancelReceive, MPI_STATUS_IGNORE);
        for (int k = 1; k < expected; ++k)
        {
            char byte = 0;
            MPI_Recv(&byte, 1, MPI_CHAR, MPI_ANY_SOURCE, kCancelTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        }
    }
    else if (requests_->cancelReceive != MPI_REQUEST_NULL)
    {
        MPI_Cancel(&requests_->cancelReceive);
        MPI_Wait(&requests_->cancelReceive, MPI_STATUS_IGNORE);
    }
    requests_->cancelReceive = MPI_REQUEST_NULL;
    if (!requests_->cancelSends.empty())
        MPI_Waitall(static_cast<int>(requests_->cancelSends.size()), requests_->cancelSends.data(),
                    MPI_STATUSES_IGNORE);

    std::vector<std::string> parts;
    if (rank_ == 0)
        for (int r = 0; r < size_; ++r)
            parts.push_back(all.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]),
                                       static_cast<std::size_t>(lengths[static_cast<std::size_t>(r)])));
    return parts;
}

int Session::broadcast(int value)
{
    if (size_ > 1)
        MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return value;
}

std::string Session::broadcast(const std::string& value)
{
    if (size_ <= 1)
        return value;
    int length = static_cast<int>(value.size());
    MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::string text = rank_ == 0 ? value : std::string(static_cast<std::size_t>(length), '\0');
    MPI_Bcast(text.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
    return text;
}

void Session::send(int to, int tag, const std::string& text)
{
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

void Session::send(int to, int tag, int value)
{
    MPI_Send(&value, 1, MPI_INT, to, tag, MPI_COMM_WORLD);
}

int Session::probe(int tag, bool wait)
{
    if (size_ <= 1)
        return -1;
    int waiting = 1;
    MPI_Status status;
    if (wait)
        MPI_Probe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &status);
    else
        MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &waiting, &status);
    return waiting ? status.MPI_SOURCE : -1;
}

std::string Session::receiveText(int from, int tag)
{
    MPI_Status status;
    MPI_Probe(from, tag, MPI_COMM_WORLD, &status);
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string text(static_cast<std::size_t>(length), '\0');
    MPI_Recv(text.data(), length, MPI_CHAR, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return text;
}

int Session::receiveInt(int from, int tag)
{
    int value = 0;
    MPI_Recv(&value, 1, MPI_INT, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return value;
}

} // namespace cli::mpi
