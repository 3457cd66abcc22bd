// The integrator's right-hand side must not touch the heap: a counting global operator new
// proves it for a 15-segment chain with every joint type.
#include "core/simulate.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
} // namespace

void* operator new(std::size_t size) {
  if (counting) ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace cvs {
namespace {

TEST(RightHandSide, AllocatesNothing) {
  const Model model = test::mixed_chain(15);
  State state = make_state(model);
  for (std::size_t j = 1; j < model.joints.size(); j += 4) state.locked[j] = {true, false, true};
  std::vector<double> y(flat_state_size(state)), dydt(y.size());
  store_state(state, y.data());
  state_derivative(model, state, 0.0, y.data(), dydt.data());
  allocations = 0;
  counting = true;
  for (int i = 0; i < 10; ++i) state_derivative(model, state, 0.001 * i, y.data(), dydt.data());
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
  // And the counter does count: a vector of doubles allocates.
  counting = true;
  std::vector<double> probe(100);
  asm volatile("" : : "r"(probe.data()) : "memory");
  counting = false;
  EXPECT_GT(allocations.load(), 0);
}

} // namespace
} // namespace cvs
