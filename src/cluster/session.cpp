#include <glint/cluster/session.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>
#include <thread>

#include <mpi.h>

namespace glint::cluster {
namespace {

constexpr int tag_report = 1;   // rank -> root: {outcome, item}
constexpr int tag_assign = 2;   // root -> rank: the next item, or no_item
constexpr int tag_message = 3;  // rank -> root: a failure's message
constexpr int tag_item = 4;     // rank -> root: {kind, item, size}, then the item's bytes (kind item_made)
constexpr int tag_bytes = 5;
constexpr int tag_stop = 6;  // root -> rank: make no more
constexpr std::int64_t item_made = 0, item_failed = 1, items_ended = 2;
constexpr std::int64_t no_item = -1;
constexpr std::int64_t outcome_ready = 0, outcome_failed = 1;
constexpr std::size_t broadcast_piece = std::size_t{1} << 30;

// Waits for `request` by polling: MPI's blocking calls spin on a core.
// Each test also moves the transfer on, so for its first 100 ms a wait
// tests back to back, yielding the core to any thread ready to run (a
// transfer whose peer is ready runs at full speed), and then every
// millisecond (a peer still computing costs nothing).
void wait_politely(MPI_Request& request) {
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    int done = 0;
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done != 0) return;
    if (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(100))
      std::this_thread::yield();
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void barrier_politely() {
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Ibarrier(MPI_COMM_WORLD, &request);
  wait_politely(request);
}

void send_text(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

std::string receive_text(int from, int tag) {
  MPI_Status status;
  MPI_Probe(from, tag, MPI_COMM_WORLD, &status);
  int size = 0;
  MPI_Get_count(&status, MPI_CHAR, &size);
  std::string text(static_cast<std::size_t>(size), '\0');
  MPI_Recv(text.data(), size, MPI_CHAR, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

// Messages sent between ranks stay well under MPI's int counts.
std::string bounded(std::string text) {
  constexpr std::size_t most = 1 << 16;
  if (text.size() > most) text.resize(most);
  return text;
}

// The items of `order` as the root hands them out, shared by its own
// worker (the main thread) and the thread answering the other ranks.
class Dispenser {
 public:
  Dispenser(std::span<const std::size_t> order, const std::function<void(const WorkProgress&)>& progress)
      : order_(order), progress_(progress) {}

  std::int64_t next() {
    const std::lock_guard guard(lock_);
    if (failed_ || next_ == order_.size()) return no_item;
    return static_cast<std::int64_t>(order_[next_++]);
  }
  void finished(std::size_t item, int rank) {
    const std::lock_guard guard(lock_);
    ++done_;
    if (progress_) progress_(WorkProgress{done_, order_.size(), item, rank});
  }
  void failed(int rank, const std::string& message) {
    const std::lock_guard guard(lock_);
    if (failed_) return;
    failed_ = true;
    failure_ = make_error(message, "rank " + std::to_string(rank));
  }
  Status failure() {
    const std::lock_guard guard(lock_);
    return failed_ ? Status(failure_) : Status{};
  }

 private:
  std::mutex lock_;
  std::span<const std::size_t> order_;
  const std::function<void(const WorkProgress&)>& progress_;
  std::size_t next_ = 0, done_ = 0;
  bool failed_ = false;
  Error failure_;
};

// The root's thread for the other ranks: answers each report with the next
// item until every rank has been told there is none.
void answer_ranks(int ranks, Dispenser& dispenser) {
  int working = ranks - 1;
  while (working > 0) {
    std::int64_t report[2] = {0, 0};
    MPI_Request request = MPI_REQUEST_NULL;
    MPI_Irecv(report, 2, MPI_INT64_T, MPI_ANY_SOURCE, tag_report, MPI_COMM_WORLD, &request);
    MPI_Status status;
    for (int done = 0; done == 0;) {
      MPI_Test(&request, &done, &status);
      if (done == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const int from = status.MPI_SOURCE;
    if (report[0] == outcome_failed) {
      dispenser.failed(from, receive_text(from, tag_message));
    } else if (report[1] != no_item) {
      dispenser.finished(static_cast<std::size_t>(report[1]), from);
    }
    const std::int64_t item = dispenser.next();
    MPI_Send(&item, 1, MPI_INT64_T, from, tag_assign, MPI_COMM_WORLD);
    if (item == no_item) --working;
  }
}

// A rank's loop: each report (ready, done, or failed with its message) asks
// for the next item.
void work_for_root(const std::function<Status(std::size_t)>& work) {
  std::int64_t report[2] = {outcome_ready, no_item};
  std::string failure;
  for (;;) {
    MPI_Send(report, 2, MPI_INT64_T, 0, tag_report, MPI_COMM_WORLD);
    if (report[0] == outcome_failed) send_text(failure, 0, tag_message);
    std::int64_t item = no_item;
    MPI_Request request = MPI_REQUEST_NULL;
    MPI_Irecv(&item, 1, MPI_INT64_T, 0, tag_assign, MPI_COMM_WORLD, &request);
    wait_politely(request);
    if (item == no_item) return;
    const Status status = work(static_cast<std::size_t>(item));
    report[0] = status ? outcome_ready : outcome_failed;
    report[1] = item;
    if (!status) failure = bounded(status.error().message());
  }
}

void receive_politely(void* data, int count, MPI_Datatype type, int from, int tag) {
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Irecv(data, count, type, from, tag, MPI_COMM_WORLD, &request);
  wait_politely(request);
}

// A rank's part of stream_in_order: its items in turn until the root says stop.
void make_for_root(const Session& session, std::size_t count,
                   const std::function<Result<std::vector<std::uint8_t>>(std::size_t)>& make) {
  bool stopped = false;
  for (std::size_t item = static_cast<std::size_t>(session.rank()); item < count && !stopped;
       item += static_cast<std::size_t>(session.size())) {
    int stop = 0;
    MPI_Iprobe(0, tag_stop, MPI_COMM_WORLD, &stop, MPI_STATUS_IGNORE);
    if (stop != 0) break;
    auto made = make(item);
    std::int64_t header[3] = {made ? item_made : item_failed, static_cast<std::int64_t>(item), 0};
    if (!made) {
      MPI_Send(header, 3, MPI_INT64_T, 0, tag_item, MPI_COMM_WORLD);
      send_text(bounded(made.error().message()), 0, tag_message);
      break;
    }
    header[2] = static_cast<std::int64_t>(made->size());
    MPI_Request request = MPI_REQUEST_NULL;  // synchronous: returns once the root takes it
    MPI_Issend(header, 3, MPI_INT64_T, 0, tag_item, MPI_COMM_WORLD, &request);
    wait_politely(request);
    MPI_Isend(made->data(), static_cast<int>(made->size()), MPI_BYTE, 0, tag_bytes, MPI_COMM_WORLD, &request);
    wait_politely(request);
  }
  std::int64_t stop = 0;
  receive_politely(&stop, 1, MPI_INT64_T, 0, tag_stop);
  const std::int64_t ended[3] = {items_ended, 0, 0};
  MPI_Send(ended, 3, MPI_INT64_T, 0, tag_item, MPI_COMM_WORLD);
}

// The root's receipt of one message from a rank making items: the header,
// and the bytes or the failure's message after it.
struct Received {
  std::int64_t kind = items_ended;
  std::size_t item = 0;
  std::vector<std::uint8_t> bytes;
  std::string failure;
};

Received receive_item(int from) {
  std::int64_t header[3] = {0, 0, 0};
  receive_politely(header, 3, MPI_INT64_T, from, tag_item);
  Received r;
  r.kind = header[0];
  r.item = static_cast<std::size_t>(header[1]);
  if (r.kind == item_made) {
    r.bytes.resize(static_cast<std::size_t>(header[2]));
    receive_politely(r.bytes.data(), static_cast<int>(r.bytes.size()), MPI_BYTE, from, tag_bytes);
  } else if (r.kind == item_failed) {
    r.failure = receive_text(from, tag_message);
  }
  return r;
}

}  // namespace

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

int launcher_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}) {
    const char* value = std::getenv(name);
    if (value == nullptr) continue;
    int rank = 0;
    const char* end = value + std::strlen(value);
    const auto [at, error] = std::from_chars(value, end, rank);
    return error == std::errc{} && at == end && rank >= 0 ? rank : -1;
  }
  return -1;
}

Session::Session() {
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  threaded_ = provided >= MPI_THREAD_SERIALIZED;
}

Session::~Session() {
  if (mpi_) MPI_Finalize();
}

void Session::broadcast(std::vector<std::uint8_t>& bytes) const {
  if (!mpi_ || size_ == 1) return;
  // Waiting for the root (which may be computing what it sends) politely;
  // then the transfer in MPI's own blocking broadcast, at full speed.
  barrier_politely();
  std::uint64_t size = bytes.size();
  MPI_Bcast(&size, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  bytes.resize(static_cast<std::size_t>(size));
  for (std::size_t at = 0; at < bytes.size(); at += broadcast_piece) {
    const int piece = static_cast<int>(std::min(broadcast_piece, bytes.size() - at));
    MPI_Bcast(bytes.data() + at, piece, MPI_BYTE, 0, MPI_COMM_WORLD);
  }
}

Status Session::broadcast(const Status& status) const {
  if (!mpi_ || size_ == 1) return status;
  std::string text = status ? std::string() : "!" + bounded(status.error().message());
  std::vector<std::uint8_t> bytes(text.begin(), text.end());
  broadcast(bytes);
  if (bytes.empty()) return {};
  // The root's message, already placed ("rank 2: ..."): passed on whole.
  return make_error(std::string(bytes.begin() + 1, bytes.end()));
}

void Session::sum(std::span<std::uint64_t> values) const {
  if (!mpi_ || size_ == 1 || values.empty()) return;
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Iallreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD,
                 &request);
  wait_politely(request);
}

void Session::min(std::span<std::uint32_t> values) const {
  if (!mpi_ || size_ == 1 || values.empty()) return;
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Iallreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_UINT32_T, MPI_MIN, MPI_COMM_WORLD,
                 &request);
  wait_politely(request);
}

Status Session::first_failure(const Status& mine) const {
  if (!mpi_ || size_ == 1) return mine;
  const int candidate = mine ? std::numeric_limits<int>::max() : rank_;
  int lowest = 0;
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Iallreduce(&candidate, &lowest, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD, &request);
  wait_politely(request);
  if (lowest == std::numeric_limits<int>::max()) return {};
  std::string text = rank_ == lowest ? bounded(mine.error().message()) : std::string();
  std::vector<std::uint8_t> bytes(text.begin(), text.end());
  if (lowest != 0) {  // the failing rank tells the root, which broadcasts it
    if (rank_ == lowest) send_text(text, 0, tag_message);
    if (rank_ == 0) {
      text = receive_text(lowest, tag_message);
      bytes.assign(text.begin(), text.end());
    }
  }
  broadcast(bytes);
  return make_error(std::string(bytes.begin(), bytes.end()));
}

Status share_work(const Session& session, std::span<const std::size_t> order,
                  const std::function<Status(std::size_t item)>& work,
                  const std::function<void(const WorkProgress&)>& progress) {
  Dispenser dispenser(order, progress);
  if (!session.uses_mpi() || session.size() == 1) {
    for (std::int64_t item = dispenser.next(); item != no_item; item = dispenser.next()) {
      const Status status = work(static_cast<std::size_t>(item));
      if (!status) return status;
      dispenser.finished(static_cast<std::size_t>(item), 0);
    }
    return {};
  }
  if (session.is_root() && !session.threaded()) {
    answer_ranks(session.size(), dispenser);
  } else if (session.is_root()) {
    std::thread answering([&] { answer_ranks(session.size(), dispenser); });
    for (std::int64_t item = dispenser.next(); item != no_item; item = dispenser.next()) {
      const Status status = work(static_cast<std::size_t>(item));
      if (!status) {
        dispenser.failed(0, status.error().message());
        break;
      }
      dispenser.finished(static_cast<std::size_t>(item), 0);
    }
    answering.join();
  } else {
    work_for_root(work);
  }
  barrier_politely();
  return session.broadcast(session.is_root() ? dispenser.failure() : Status{});
}

}  // namespace glint::cluster

namespace glint::cluster {

Status stream_in_order(const Session& session, std::size_t count,
                       const std::function<Result<std::vector<std::uint8_t>>(std::size_t item)>& make,
                       const std::function<Status(const NextItem& next)>& consume) {
  const int ranks = session.uses_mpi() ? session.size() : 1;
  if (!session.is_root()) {
    make_for_root(session, count, make);
    return session.broadcast(Status{});
  }
  std::size_t item = 0;
  Status failure;
  const NextItem next = [&]() -> Result<std::vector<std::uint8_t>> {
    if (!failure) return failure.error();
    if (item >= count) return make_error("asked for item " + std::to_string(item) + " of " + std::to_string(count));
    const int owner = static_cast<int>(item % static_cast<std::size_t>(ranks));
    ++item;
    if (owner == 0) {
      auto made = make(item - 1);
      if (!made) failure = made.error();
      return made;
    }
    Received r = receive_item(owner);
    if (r.kind != item_made) {
      failure = make_error(r.kind == item_failed ? r.failure : "stopped early", "rank " + std::to_string(owner));
      return failure.error();
    }
    return std::move(r.bytes);
  };
  const Status consumed = consume(next);
  Status outcome = failure ? consumed : failure;
  // Every rank is told to stop and its items in flight are taken (and
  // dropped), until it says it has ended.
  for (int rank = 1; rank < ranks; ++rank) {
    const std::int64_t stop = 1;
    MPI_Request request = MPI_REQUEST_NULL;
    MPI_Isend(&stop, 1, MPI_INT64_T, rank, tag_stop, MPI_COMM_WORLD, &request);
    for (Received r = receive_item(rank); r.kind != items_ended; r = receive_item(rank))
      if (r.kind == item_failed && outcome) outcome = make_error(r.failure, "rank " + std::to_string(rank));
    wait_politely(request);
  }
  return session.broadcast(outcome);
}

}  // namespace glint::cluster
