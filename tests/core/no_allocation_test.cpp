// The integrator's right-hand side must not touch the heap: a counting global operator new
// proves it for a 15-segment chain with every joint type and a contact in its unloading memory.
#include "core/contact_forces.hpp"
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
  Model model = test::mixed_chain(15);
  // And an ellipsoid of the root pressed 1 cm into a plane, with a tabular honeycomb-like
  // force, R and G memory and friction.
  Ellipsoid surface;
  surface.name = "surface";
  surface.semi_axes = Vec3(0.1, 0.08, 0.12);
  model.segments[0].ellipsoids.push_back(surface);
  model.planes.push_back({"wall", Vec3(0.09, -1, 1), Vec3(0.09, 1, 1), Vec3(0.09, -1, -1)});
  Contact contact;
  contact.name = "wall";
  contact.force_deflection = table_function({0.0, 0.005, 0.02, 0.1}, {0.0, 2000.0, 4000.0, 4000.0});
  contact.has_energy_absorption = true;
  contact.energy_absorption = constant_function(0.01);
  contact.has_permanent_set = true;
  contact.permanent_set = constant_function(0.95);
  contact.friction = constant_function(0.25);
  model.contacts.push_back(contact);
  State state = make_state(model);
  for (std::size_t j = 1; j < model.joints.size(); j += 4) state.locked[j] = {true, false, true};
  std::vector<double> y(flat_state_size(state)), dydt(y.size());
  store_state(state, y.data());
  state_derivative(model, state, 0.0, y.data(), dydt.data());
  ASSERT_TRUE(state.contacts[0].in_contact);
  accept_contact_step(model, state);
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
