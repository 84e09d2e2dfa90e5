// The cluster module under mpirun (run by ctest with -n 2 and -n 3, label
// mpi): every item is worked exactly once over all ranks, the root's bytes
// reach every rank whole (with a piece boundary crossed when asked), sums
// and minima reach every rank, and a failure on one rank reaches every rank
// as one message. Exits 0 when all hold on every rank; the root prints what
// failed.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <mpi.h>

#include <glint/cluster/session.h>

namespace {

using glint::Status;
using glint::cluster::Session;

int failures = 0;

void check(bool ok, const Session& session, const std::string& what) {
  if (ok) return;
  ++failures;
  std::fprintf(stderr, "cluster_mpi_check: rank %d: %s\n", session.rank(), what.c_str());
}

// Each rank's count of each item, summed over the ranks.
std::vector<int> summed(const std::vector<int>& mine) {
  std::vector<int> total(mine.size(), 0);
  MPI_Allreduce(mine.data(), total.data(), static_cast<int>(mine.size()), MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  return total;
}

}  // namespace

int main() {
  const Session session;
  check(session.uses_mpi() && session.size() >= 2, session, "not started by mpirun with 2 or more ranks");

  std::vector<std::uint8_t> bytes;
  if (session.is_root())
    for (int i = 0; i < 100003; ++i) bytes.push_back(static_cast<std::uint8_t>(i * 7));
  session.broadcast(bytes);
  bool whole = bytes.size() == 100003;
  for (std::size_t i = 0; whole && i < bytes.size(); ++i) whole = bytes[i] == static_cast<std::uint8_t>(i * 7);
  check(whole, session, "broadcast bytes differ from the root's");

  // Sums past 32 bits and minima, element by element, on every rank.
  {
    const auto r = static_cast<std::uint64_t>(session.rank());
    std::vector<std::uint64_t> sums{r, (std::uint64_t{1} << 40) + r};
    std::vector<std::uint32_t> mins{100 - static_cast<std::uint32_t>(r), 7 + static_cast<std::uint32_t>(r)};
    session.sum(sums);
    session.min(mins);
    const auto ranks = static_cast<std::uint64_t>(session.size());
    const std::uint64_t rank_sum = ranks * (ranks - 1) / 2;
    check(sums[0] == rank_sum && sums[1] == ranks * (std::uint64_t{1} << 40) + rank_sum, session,
          "sums differ from the ranks' totals");
    check(mins[0] == 100 - (ranks - 1) && mins[1] == 7, session, "minima differ from the ranks' least");
  }

  // 40 items of unequal cost: each done once, by more than one rank.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < 40; ++i) order.push_back(39 - i);
  std::vector<int> done(40, 0), by_rank(static_cast<std::size_t>(session.size()), 0);
  std::size_t reported = 0;
  Status status = share_work(
      session, order,
      [&](std::size_t item) {
        ++done[item];
        ++by_rank[static_cast<std::size_t>(session.rank())];
        const double until = MPI_Wtime() + 0.002 * static_cast<double>(item % 5);
        while (MPI_Wtime() < until) {}
        return Status{};
      },
      [&](const glint::cluster::WorkProgress& p) { reported = p.done; });
  check(static_cast<bool>(status), session, "share_work failed without a failure");
  const std::vector<int> total = summed(done);
  for (std::size_t i = 0; i < total.size(); ++i)
    check(total[i] == 1, session, "item " + std::to_string(i) + " done " + std::to_string(total[i]) + " times");
  const std::vector<int> ranks_busy = summed(by_rank);
  int busy = 0;
  for (int n : ranks_busy) busy += n > 0 ? 1 : 0;
  check(busy >= 2, session, "only one rank did any work");
  if (session.is_root()) check(reported == 40, session, "the root heard of " + std::to_string(reported) + " items");

  // The last rank fails the first item it gets (the others take 5 ms over
  // each, so it gets one); everyone gets its message.
  const int failing = session.size() - 1;
  status = share_work(session, order, [&](std::size_t item) -> Status {
    if (session.rank() == failing) return glint::make_error("disk full", "frame " + std::to_string(item));
    const double until = MPI_Wtime() + 0.005;
    while (MPI_Wtime() < until) {}
    return {};
  });
  if (status) {
    check(false, session, "a failure on rank " + std::to_string(failing) + " was not reported");
  } else {
    const std::string message = status.error().message();
    check(message.rfind("rank " + std::to_string(failing) + ": frame ", 0) == 0 &&
              message.find("disk full") != std::string::npos,
          session, "unexpected failure message: " + message);
  }

  const Status first = session.first_failure(session.rank() == 1 ? Status(glint::make_error("one")) : Status{});
  check(!first && first.error().message() == "one", session, "first_failure did not carry rank 1's message");

  // Items made round the ranks arrive on the root in order; a make failing
  // on the last rank stops the stream on every rank.
  std::vector<std::uint8_t> arrived;
  status = glint::cluster::stream_in_order(
      session, 23,
      [&](std::size_t item) -> glint::Result<std::vector<std::uint8_t>> {
        return std::vector<std::uint8_t>(item + 1, static_cast<std::uint8_t>(item));
      },
      [&](const glint::cluster::NextItem& next) -> Status {
        for (std::size_t k = 0; k < 23; ++k) {
          auto item = next();
          if (!item) return item.error();
          if (item->size() != k + 1) return glint::make_error("item " + std::to_string(k) + " has the wrong size");
          arrived.push_back(item->front());
        }
        return {};
      });
  check(static_cast<bool>(status), session, "stream_in_order failed: " + (status ? "" : status.error().message()));
  if (session.is_root()) {
    bool in_order = arrived.size() == 23;
    for (std::size_t k = 0; in_order && k < arrived.size(); ++k) in_order = arrived[k] == k;
    check(in_order, session, "stream_in_order's items arrived out of order");
  }
  status = glint::cluster::stream_in_order(
      session, 23,
      [&](std::size_t item) -> glint::Result<std::vector<std::uint8_t>> {
        if (session.rank() == failing && item >= 10)
          return glint::make_error("no memory", "band " + std::to_string(item));
        return std::vector<std::uint8_t>(1000, 1);
      },
      [&](const glint::cluster::NextItem& next) -> Status {
        for (std::size_t k = 0; k < 23; ++k) {
          auto item = next();
          if (!item) return item.error();
        }
        return {};
      });
  check(!status && status.error().message().find("no memory") != std::string::npos &&
            status.error().message().rfind("rank " + std::to_string(failing) + ": band ", 0) == 0,
        session,
        "a failing make did not stop the stream with its message: " + (status ? "" : status.error().message()));

  int all_failures = 0;
  MPI_Allreduce(&failures, &all_failures, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (session.is_root() && all_failures == 0)
    std::printf("cluster_mpi_check: %d ranks: all checks hold\n", session.size());
  return all_failures == 0 ? 0 : 1;
}
