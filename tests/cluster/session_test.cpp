// The cluster module in one process (no launcher): no MPI at all, rank 0 of
// 1, every item worked through in the order given, the first failure ends
// the work. Under mpirun the same calls are checked by mpi/cluster_mpi_check.cpp.

#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include <glint/cluster/session.h>

namespace glint::cluster {
namespace {

TEST(ClusterSession, WithoutALauncherItIsOneProcess) {
  ASSERT_FALSE(launched_by_mpi()) << "run this test without mpirun";
  const Session session;
  EXPECT_FALSE(session.uses_mpi());
  EXPECT_EQ(session.rank(), 0);
  EXPECT_EQ(session.size(), 1);
  EXPECT_TRUE(session.is_root());
  std::vector<std::uint8_t> bytes = {1, 2, 3};
  session.broadcast(bytes);
  EXPECT_EQ(bytes, (std::vector<std::uint8_t>{1, 2, 3}));
  EXPECT_EQ(session.first_failure(make_error("bad", "here")).error().message(), "here: bad");
}

TEST(ClusterSession, OneProcessWorksThroughTheItemsInTheirOrder) {
  const Session session;
  const std::vector<std::size_t> order = {4, 0, 3, 1, 2};
  std::vector<std::size_t> seen, reported;
  const Status status = share_work(
      session, order,
      [&](std::size_t item) {
        seen.push_back(item);
        return Status{};
      },
      [&](const WorkProgress& p) {
        reported.push_back(p.item);
        EXPECT_EQ(p.total, order.size());
        EXPECT_EQ(p.done, reported.size());
        EXPECT_EQ(p.rank, 0);
      });
  EXPECT_TRUE(status);
  EXPECT_EQ(seen, order);
  EXPECT_EQ(reported, order);
}

TEST(ClusterSession, TheFirstFailureEndsTheWork) {
  const Session session;
  const std::vector<std::size_t> order = {0, 1, 2, 3};
  std::vector<std::size_t> seen;
  const Status status = share_work(session, order, [&](std::size_t item) -> Status {
    seen.push_back(item);
    if (item == 1) return make_error("no space left on device", "frame-0001.png");
    return {};
  });
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().message(), "frame-0001.png: no space left on device");
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1}));
}

TEST(ClusterSession, OneProcessStreamsItsItemsInOrder) {
  const Session session;
  std::vector<std::size_t> made;
  std::vector<std::uint8_t> taken;
  const Status status = stream_in_order(
      session, 4,
      [&](std::size_t item) -> Result<std::vector<std::uint8_t>> {
        made.push_back(item);
        return std::vector<std::uint8_t>{static_cast<std::uint8_t>(10 + item)};
      },
      [&](const NextItem& next) -> Status {
        for (int k = 0; k < 4; ++k) {
          auto item = next();
          if (!item) return item.error();
          taken.push_back(item->at(0));
        }
        return {};
      });
  EXPECT_TRUE(status);
  EXPECT_EQ(made, (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(taken, (std::vector<std::uint8_t>{10, 11, 12, 13}));
  const Status failed = stream_in_order(
      session, 4,
      [&](std::size_t item) -> Result<std::vector<std::uint8_t>> {
        if (item == 2) return make_error("out of memory", "band 2");
        return std::vector<std::uint8_t>{1};
      },
      [&](const NextItem& next) -> Status {
        for (int k = 0; k < 4; ++k) GLINT_TRY(next().ok() ? Status{} : Status(make_error("stopped")));
        return {};
      });
  ASSERT_FALSE(failed);
  EXPECT_EQ(failed.error().message(), "band 2: out of memory");  // the make's failure, not the consumer's
}

}  // namespace
}  // namespace glint::cluster
