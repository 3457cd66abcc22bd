// The integrator's right-hand side must not touch the heap: a counting global operator new
// proves it for a 15-segment chain with every joint type and a contact in its unloading memory,
// for the same chain wearing a harness (its right-hand side and its rebalance at belt updates),
// and for the forward sensitivities' right-hand side.
#include "core/airbag_forces.hpp"
#include "core/contact_forces.hpp"
#include "core/forward_sensitivities.hpp"
#include "core/effects/effect_library.hpp"
#include "core/harness_rebalance.hpp"
#include "core/kinematics.hpp"
#include "core/simulate.hpp"
#include "core/standard_belt_forces.hpp"
#include "tests/core/harness_test_models.hpp"

#include <cvodes/cvodes.h>
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>

#include <atomic>
#include <cstdlib>
#include <new>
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
// The nothrow forms too (std::stable_sort's buffer uses them), so that every plain new and delete
// goes through malloc and free: a sanitizer checks that they pair.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (counting) ++allocations;
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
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

// The 15-segment chain without gravity, an ellipsoid on each of `segments` for belts to wrap.
Model chain_for_belts(std::initializer_list<int> segments) {
  Model model = test::mixed_chain(15);
  model.gravity = Vec3::Zero();
  Ellipsoid surface;
  surface.name = "surface";
  surface.semi_axes = Vec3(0.1, 0.08, 0.12);
  for (const int segment : segments) model.segments[segment].ellipsoids.push_back(surface);
  return model;
}

TEST(HarnessBelts, RightHandSideAndRebalanceAllocateNothing) {
  Model model = chain_for_belts({0, 3});
  // Two belts over the root's ellipsoid and one over segment 3's, meeting at a tie on the root;
  // friction, R and G memory, a limiter and pretension.
  Harness harness;
  harness.name = "harness";
  harness.ties.push_back({"latch", 0, 0, Vec3(0.1, 0.0, 0.05), 0.5});
  std::array<std::ptrdiff_t, 3> owner{0, 0, 3};
  for (int b = 0; b < 3; ++b) {
    HarnessBelt belt;
    belt.name = "belt" + std::to_string(b);
    belt.first.position = Vec3(0.5, b == 1 ? 0.4 : -0.4, b == 2 ? -0.5 : 0.1);
    belt.first.limiter = {3000.0, 0.1};
    belt.last.kind = BeltEnd::Kind::tie;
    belt.last.tie = 0;
    for (int p = 0; p < 3; ++p)
      belt.points.push_back({static_cast<int>(owner[b]), 0, Vec3(0.1, (b == 1 ? 0.03 : -0.03) * (p + 1), 0.0), 0.5, 1.0, false});
    belt.webbing = test::linear_webbing(1e5);
    belt.has_energy_absorption = true;
    belt.energy_absorption = constant_function(0.3);
    belt.has_permanent_set = true;
    belt.permanent_set = constant_function(0.8);
    belt.slack = -0.01;
    harness.belts.push_back(belt);
  }
  model.harnesses.push_back(harness);
  // With the belt effects: the chest's series compliance, the friction along one belt, a limiter's level.
  enable_effect(model, {"chest_belt_compliance", "belt0", test::effect_parameters({600.0 * pound_per_inch, 0.5, 2.0 * inch_in_meters})});
  enable_effect(model, {"belt_slip_friction", "belt1", test::effect_parameters({0.3})});
  enable_effect(model, {"load_limiter_level", "belt2", test::effect_parameters({5000.0})});
  State state = make_state(model);
  compute_kinematics(model, state);
  initialize_harnesses(model, state);
  std::vector<double> y(flat_state_size(state)), dydt(y.size());
  store_state(state, y.data());
  state_derivative(model, state, 0.0, y.data(), dydt.data());
  ASSERT_GT(state.harnesses[0].belts[0].end_force[0], 0.0);
  allocations = 0;
  counting = true;
  for (int i = 0; i < 10; ++i) {
    state_derivative(model, state, 0.001 * i, y.data(), dydt.data());
    compute_kinematics(model, state);
    accept_harness_step(model, state, 0.001);
  }
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
}

TEST(StandardBelts, RightHandSideAndAcceptedStepsAllocateNothing) {
  Model model = chain_for_belts({0});
  // A taut frictional belt over the root's ellipsoid, one anchor in the vehicle and one in segment 3.
  StandardBelt belt;
  belt.name = "lap";
  belt.fixed_point = Vec3(-0.1, 0.0, 0.0);
  belt.anchor_a = {reference_frame, Vec3(0.4, -0.4, 0.05)};
  // Anchor B in segment 3 where it sits in front of the root at the start.
  {
    State probe = make_state(model);
    compute_kinematics(model, probe);
    belt.anchor_b = {3, probe.segments[3].attitude * (Vec3(0.4, 0.4, 0.05) - probe.segments[3].position)};
  }
  belt.webbing = test::linear_webbing(1e5);
  belt.has_energy_absorption = true;
  belt.energy_absorption = constant_function(0.3);
  belt.friction = true;
  belt.total_length = 0.5;
  model.standard_belts.push_back(belt);
  State state = make_state(model);
  compute_kinematics(model, state);
  initialize_standard_belts(model, state);
  // The root 2 cm back from where the belt was put on: taut.
  state.positions.segment<3>(state.layout[0].position_offset) -= Vec3(0.02, 0.0, 0.0);
  std::vector<double> y(flat_state_size(state)), dydt(y.size());
  store_state(state, y.data());
  state_derivative(model, state, 0.0, y.data(), dydt.data());
  ASSERT_EQ(state.standard_belts[0].failure, 0);
  ASSERT_GT(state.standard_belts[0].force[0], 0.0);
  allocations = 0;
  counting = true;
  for (int i = 0; i < 10; ++i) {
    state_derivative(model, state, 0.001 * i, y.data(), dydt.data());
    compute_kinematics(model, state);
    const std::string stop = accept_standard_belt_step(model, state);
    asm volatile("" : : "r"(stop.data()) : "memory");
  }
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
  EXPECT_TRUE(state.standard_belts[0].taken_up);
}

TEST(Airbags, RightHandSideOfADeployingAndAFullBagAllocatesNothing) {
  // The chain's root pressing into a bag deploying from just ahead of it, before and after full.
  Model model = chain_for_belts({0});
  Airbag bag;
  bag.name = "bag";
  bag.semi_axes = Vec3(0.2, 0.3, 0.2);
  bag.orientation.row(0) = Vec3(-1.0, 0.0, 0.0).transpose();
  bag.orientation.row(1) = Vec3(0.0, -1.0, 0.0).transpose();
  bag.inflating = true;
  bag.deployment_point = Vec3(0.45, 0.0, 0.0);
  bag.supply.supply_gauge_pressure = 2.0e7;
  bag.supply.throat_area = 2.0e-4;
  // A supply able to deliver 2 % more than the bag holds.
  bag.supply.cylinder_volume = 1.02 * ellipsoid_volume(bag.semi_axes) * 1.4 * bag.supply.ambient_pressure /
                               (bag.supply.ambient_pressure + bag.supply.supply_gauge_pressure);
  bag.vent = {0.0, 1e-4};
  bag.contacts.push_back({"root", AirbagContact::Target::ellipsoid, 0, 0, 0});
  model.airbags.push_back(bag);
  State state = make_state(model);
  compute_kinematics(model, state);
  initialize_airbags(model, state);
  std::vector<double> y(flat_state_size(state)), dydt(y.size());
  store_state(state, y.data());
  state_derivative(model, state, 0.001, y.data(), dydt.data());
  allocations = 0;
  counting = true;
  for (int i = 0; i < 10; ++i) {
    state_derivative(model, state, 0.001 * i, y.data(), dydt.data());
    accept_airbag_step(model, state, 0.001);
  }
  // Full once nearly all is delivered.
  fill_airbag(model, state, 0, 1.0);
  for (int i = 0; i < 10; ++i) {
    state_derivative(model, state, 1.0 + 0.001 * i, y.data(), dydt.data());
    accept_airbag_step(model, state, 0.001);
  }
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
  EXPECT_GT(state.airbags[0].penetration_volume, 0.0) << "the root presses into the bag";
  EXPECT_GT(state.airbags[0].gauge_pressure, 0.0);
}

int no_right_hand_side(sunrealtype, N_Vector, N_Vector, void*) { return 0; }

TEST(SensitivityRightHandSide, AllocatesNothing) {
  // The forward sensitivities' right-hand side (core/forward_sensitivities) on the 15-segment
  // chain with two perturbed models, once CVODES holds its vectors.
  Model model = test::mixed_chain(15);
  std::vector<Model> perturbed(2, model);
  perturbed[0].segments[3].mass *= 1.0 + 1e-6;
  perturbed[1].joints[2].axes[0].spring.linear += 1e-3;
  finalize_model(perturbed[0]);
  finalize_model(perturbed[1]);
  const State state = make_state(model);
  const int size = flat_state_size(state);
  SUNContext context = nullptr;
  ASSERT_EQ(SUNContext_Create(nullptr, &context), 0);
  N_Vector y = N_VNew_Serial(size, context), ydot = N_VNew_Serial(size, context);
  store_state(state, N_VGetArrayPointer(y));
  void* memory = CVodeCreate(CV_ADAMS, context);
  ASSERT_EQ(CVodeInit(memory, no_right_hand_side, 0.0, y), 0);
  ASSERT_EQ(CVodeSStolerances(memory, 1e-8, 1e-10), 0);
  {
    ForwardSensitivities sensitivities(perturbed, {1e-6, 1e-6});
    sensitivities.attach(model, state, memory, context, true, nullptr);
    N_Vector* s = N_VCloneVectorArray(2, y);
    N_Vector* ds = N_VCloneVectorArray(2, y);
    for (int i = 0; i < 2; ++i) N_VConst(0.01 * (i + 1), s[i]);
    State nominal = make_state(model);
    state_derivative(model, nominal, 0.0, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    sensitivities.derivatives(0.0, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), s, ds);
    allocations = 0;
    counting = true;
    for (int i = 0; i < 10; ++i)
      sensitivities.derivatives(0.001 * i, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), s, ds);
    counting = false;
    EXPECT_EQ(allocations.load(), 0);
    N_VDestroyVectorArray(s, 2);
    N_VDestroyVectorArray(ds, 2);
  }
  CVodeFree(&memory);
  N_VDestroy(y);
  N_VDestroy(ydot);
  SUNContext_Free(&context);
}

} // namespace
} // namespace cvs
