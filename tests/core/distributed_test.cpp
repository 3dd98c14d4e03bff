// distributed_test.cpp: the processes of a run (core/distributed.h) in one process (the default
// build, or a PAA_MPI build outside mpirun): every collective is the identity, distributed_for
// is the caller's parallel loop over every index with no encoding, on_root runs its function
// and throws what it throws. The split over ranks is checked under mpirun by .ci/mpi_check.sh
// (paa sweep and paa optimize serial against 2 ranks, byte for byte).
#include "core/distributed.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "core/parallel.h"

namespace paa {
namespace {

TEST(Distributed, OneProcessIsRankZeroOfOne) {
  EXPECT_EQ(process_rank(), 0);
  EXPECT_EQ(process_count(), 1);
  EXPECT_EQ(gather_texts_to_all("a:b"), std::vector<std::string>{"a:b"});
  std::string text = "rank 0's";
  broadcast_text(&text);
  EXPECT_EQ(text, "rank 0's");
  // The local sums are the totals.
  const std::vector<long> sums = distributed_for(
      0, [](long, const std::function<void(long)>&) {}, [](long) {},
      [](long) { return std::string(); }, [](long, std::string_view) {},
      [] {
        return std::vector<long>{3, -4};
      });
  EXPECT_EQ(sums, (std::vector<long>{3, -4}));
}

TEST(Distributed, OneProcessRunsEveryIndexOnTheCallersThreadsWithoutEncoding) {
  const long n = 37;
  std::vector<int> hits(n, 0);
  long local_calls = 0;
  const LocalFor on_two_threads = [&](long m, const std::function<void(long)>& body) {
    ++local_calls;
    EXPECT_EQ(m, n);  // the whole range: this process's share is everything
    parallel_for(m, 2, body);
  };
  distributed_for(
      n, on_two_threads, [&](long i) { ++hits[i]; },
      [](long) -> std::string {
        ADD_FAILURE() << "encoded in one process";
        return {};
      },
      [](long, std::string_view) { ADD_FAILURE() << "decoded in one process"; });
  EXPECT_EQ(local_calls, 1);
  for (long i = 0; i < n; ++i) EXPECT_EQ(hits[i], 1) << i;
}

TEST(Distributed, TheFirstExceptionOfABodyReachesTheCaller) {
  const LocalFor serial = [](long m, const std::function<void(long)>& body) {
    for (long i = 0; i < m; ++i) body(i);
  };
  EXPECT_THROW(distributed_for(
                   5, serial,
                   [](long i) {
                     if (i == 3) throw std::invalid_argument("index 3");
                   },
                   [](long) { return std::string(); }, [](long, std::string_view) {}),
               std::invalid_argument);
}

TEST(Distributed, OnRootRunsItsFunctionAndThrowsWhatItThrows) {
  int runs = 0;
  on_root([&] { ++runs; });
  EXPECT_EQ(runs, 1);
  EXPECT_THROW(on_root([] { throw std::out_of_range("refused"); }), std::out_of_range);
}

}  // namespace
}  // namespace paa
