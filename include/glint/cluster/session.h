#pragma once
// Running one job over several processes with MPI (Open MPI, or any MPI an
// `mpirun`/`srun` starts), never a scheduler of glint's own: the launcher
// starts R copies of the program (ranks 0 .. R-1), and this module shares
// work out among them, broadcasts what one rank computed, and makes every
// rank end the same way.
//
// A program not started by a launcher makes no MPI call at all and is rank
// 0 of 1: everything below then runs in this process, as it would without
// MPI. Rank 0 (the root) is the one that prints; the others stay silent.
//
// Waiting ranks poll (every millisecond) instead of spinning in MPI's
// blocking calls, so that a rank waiting for the root leaves its cores to
// the rendering threads beside it.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <glint/core/result.h>

namespace glint::cluster {

// Whether an MPI launcher started this process (it sets OMPI_COMM_WORLD_SIZE,
// PMIX_RANK, PMI_RANK or PMI_SIZE in the environment).
bool launched_by_mpi();

// This process's rank as its launcher set it in the environment
// (OMPI_COMM_WORLD_RANK, PMIX_RANK or PMI_RANK), known before MPI starts;
// -1 when none is set or it is not a number.
int launcher_rank();

// This process's part in the job. One per process: MPI is initialised (with
// threads, serialised: the root calls MPI from a thread of its own while it
// renders) when launched_by_mpi(), and finalised when the session ends.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool is_root() const { return rank_ == 0; }
  [[nodiscard]] bool uses_mpi() const { return mpi_; }
  // Whether MPI may be called from a thread other than the main one (Open
  // MPI grants it); without it the root hands out work and does none.
  [[nodiscard]] bool threaded() const { return threaded_; }

  // The root's `bytes` on every rank (any size: sent in pieces under 2^30
  // bytes). Every rank must call it, in the same order as the others.
  void broadcast(std::vector<std::uint8_t>& bytes) const;

  // The root's status on every rank (its error message, or success).
  Status broadcast(const Status& status) const;

  // The element-wise sums (of integers: exact, whatever the order) and
  // minima of every rank's `values`, on every rank, in place. Every rank
  // must call it with as many values.
  void sum(std::span<std::uint64_t> values) const;
  void min(std::span<std::uint32_t> values) const;

  // The first failure of any rank, on every rank: ranks that failed give
  // their error, the others success; all of them get the failure of the
  // lowest-numbered failing rank, or success. Every rank must call it.
  Status first_failure(const Status& mine) const;

 private:
  bool mpi_ = false, threaded_ = false;
  int rank_ = 0, size_ = 1;
};

// What share_work tells the root as items finish.
struct WorkProgress {
  std::size_t done = 0, total = 0;
  std::size_t item = 0;  // the item just finished
  int rank = 0;          // the rank that did it
};

// Runs work(item) once for every item of `order` over all ranks, each rank
// in its own process with its own threads: an idle rank asks the root for
// the next item of `order` (so put the costliest first: the longest then
// start at once and the short ones fill the gaps at the end). The root
// renders too, handing out from a thread of its own. progress (root only,
// calls serialised) hears of each finished item. The first failure stops
// the handing out (items in progress finish) and every rank returns it, the
// root's message: "item 7 on rank 2: ...". Every rank must call it with
// the same `order`.
Status share_work(const Session& session, std::span<const std::size_t> order,
                  const std::function<Status(std::size_t item)>& work,
                  const std::function<void(const WorkProgress&)>& progress = {});

// Items 0 .. count-1 made on the ranks in turn (item i on rank i mod R)
// and taken on the root in order: the rows of a poster, rendered apart and
// written top to bottom. The root calls consume(next) once, and next()
// gives the next item's bytes (made there or received) each time it is
// called. Each rank holds one item at a time (its send waits for the root
// to take it), so memory stays bounded on every rank however many items
// there are. The first failure, of a make or of consume, stops every rank
// and is returned on every rank. Every rank must call it with the same count.
using NextItem = std::function<Result<std::vector<std::uint8_t>>()>;
Status stream_in_order(const Session& session, std::size_t count,
                       const std::function<Result<std::vector<std::uint8_t>>(std::size_t item)>& make,
                       const std::function<Status(const NextItem& next)>& consume);

}  // namespace glint::cluster
