// step() does not allocate: every global operator new is counted, and Eigen's own allocator is
// switched off (EIGEN_RUNTIME_NO_MALLOC, which asserts on any Eigen heap allocation).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "nanfsmc/nanfsmc.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace nanfsmc;

namespace {
template <typename Controller, typename Scalar>
long allocations_during_steps(Controller& c) {
  // warm-up outside the counted region
  c.step(Scalar(10), Scalar(0), Scalar(0.01));
  g_allocations = 0;
  Eigen::internal::set_is_malloc_allowed(false);
  g_counting = true;
  Scalar y = 0;
  for (int k = 0; k < 3000; ++k) {  // crosses the 11 s start-up switch
    const Scalar meas = (k % 97 == 0) ? Scalar(NAN) : y;  // bad samples too
    const auto r = c.step(Scalar(10), meas, Scalar(0.01));
    y += Scalar(0.01) * (Scalar(0.3) * r.u_V - Scalar(0.02) * y);
  }
  c.step(Scalar(10), y, Scalar(-1));  // bad dt
  g_counting = false;
  Eigen::internal::set_is_malloc_allowed(true);
  return g_allocations;
}
}  // namespace

TEST(NoAlloc, CountingAllocatorSeesAllocations) {  // the instrument works
  g_allocations = 0;
  g_counting = true;
  auto* p = new int(3);
  g_counting = false;
  delete p;
  EXPECT_EQ(g_allocations, 1);
}

TEST(NoAlloc, NanfsmcStep) {
  paper::NanfsmcController<double> c(paper::nanfsmc<double>());
  EXPECT_EQ((allocations_during_steps<decltype(c), double>(c)), 0);
  paper::NanfsmcController<float> f(paper::nanfsmc<float>());
  EXPECT_EQ((allocations_during_steps<decltype(f), float>(f)), 0);
}

TEST(NoAlloc, AnsmcStep) {
  paper::AnsmcController<double> c(paper::ansmc<double>());
  EXPECT_EQ((allocations_during_steps<decltype(c), double>(c)), 0);
  paper::AnsmcController<float> f(paper::ansmc<float>());
  EXPECT_EQ((allocations_during_steps<decltype(f), float>(f)), 0);
}

TEST(NoAlloc, PidStep) {
  Pid<double> c(paper::pid<double>(1));
  EXPECT_EQ((allocations_during_steps<decltype(c), double>(c)), 0);
  Pid<float> f(paper::pid<float>(1));
  EXPECT_EQ((allocations_during_steps<decltype(f), float>(f)), 0);
}
