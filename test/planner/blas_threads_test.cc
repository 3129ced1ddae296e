// LimitBlasThreads finds OpenBLAS under Ipopt's MUMPS at run time and sets
// its thread count, unless the user chose one.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "planner/blas_threads.h"
#include "planner/ipopt_solver.h"

namespace spatula::planner {
namespace {

// The BLAS comes with Ipopt's MUMPS: a call into the Ipopt adapter keeps
// Ipopt, and with it the BLAS, linked into this test.
class BlasThreadsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(ValidateIpoptOptions({}, &error)) << error;
  }
};

TEST_F(BlasThreadsTest, OpenBlasIsLimitedToTheThreadsAsked) {
  if (BlasThreads() == 0) GTEST_SKIP() << "the BLAS in this process is not OpenBLAS";
  if (std::getenv("OPENBLAS_NUM_THREADS") != nullptr || std::getenv("OMP_NUM_THREADS") != nullptr) {
    GTEST_SKIP() << "the environment chooses the thread count";
  }
  EXPECT_EQ(LimitBlasThreads(1), 1);
  EXPECT_EQ(BlasThreads(), 1);
}

TEST_F(BlasThreadsTest, TheEnvironmentsChoiceIsKept) {
  if (BlasThreads() == 0) GTEST_SKIP() << "the BLAS in this process is not OpenBLAS";
  LimitBlasThreads(1);
  ::setenv("OPENBLAS_NUM_THREADS", "2", 1);
  // Set after start-up, the variable is not OpenBLAS's count, but it is the
  // user's choice: LimitBlasThreads leaves the count as it is.
  EXPECT_EQ(LimitBlasThreads(3), 1);
  ::unsetenv("OPENBLAS_NUM_THREADS");
}

}  // namespace
}  // namespace spatula::planner
