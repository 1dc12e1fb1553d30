// main() of the LAMMPS-level tests: MPI around GoogleTest, output from rank 0 only, and a test that
// fails on any rank fails on all (the exit code is reduced over the ranks).
#include "gmock/gmock.h"
#include "gtest/gtest.h"

#include <mpi.h>

#include <cstdio>

namespace {
// On ranks other than 0 the default printer is silent; this one prints only what failed there,
// with the rank, so that "a test failed on another rank" can be followed up.
class OtherRankFailures : public ::testing::EmptyTestEventListener {
 public:
  explicit OtherRankFailures(int rank) : rank(rank) {}
  void OnTestPartResult(const ::testing::TestPartResult &r) override
  {
    if (!r.failed()) return;
    const auto *test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::printf("[  FAILED  ] rank %d, %s.%s, %s:%d\n%s\n", rank, test ? test->test_suite_name() : "?",
                test ? test->name() : "?", r.file_name() ? r.file_name() : "?", r.line_number(), r.summary());
    std::fflush(stdout);
  }

 private:
  int rank;
};
}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleMock(&argc, argv);
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me != 0) {
    auto &listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new OtherRankFailures(me));
  }
  int failed = RUN_ALL_TESTS() != 0 ? 1 : 0;
  int any_failed = 0;
  MPI_Allreduce(&failed, &any_failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (me == 0 && any_failed && !failed) std::printf("[  FAILED  ] a test failed on another rank\n");
  MPI_Finalize();
  return any_failed;
}
