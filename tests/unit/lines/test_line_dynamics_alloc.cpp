// No heap allocation inside the line time loop: operator new/delete and malloc (Eigen allocates
// with malloc) are replaced in this executable by counting versions, enabled only around the loop.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "coral/lines/line_dynamics.hpp"

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void __libc_free(void*);
}

namespace {
std::atomic<bool> g_count{false};
std::atomic<long> g_allocations{0};
inline void note() {
  if (g_count.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* malloc(size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(size_t a, size_t b) {
  note();
  return __libc_calloc(a, b);
}
void* realloc(void* p, size_t n) {
  note();
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
int posix_memalign(void** p, size_t align, size_t n) {
  note();
  *p = __libc_memalign(align, n);
  return *p ? 0 : 12;  // ENOMEM
}
void* aligned_alloc(size_t align, size_t n) {
  note();
  return __libc_memalign(align, n);
}
void* memalign(size_t align, size_t n) {
  note();
  return __libc_memalign(align, n);
}
}

void* operator new(size_t n) {
  note();
  if (void* p = __libc_malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](size_t n) { return operator new(n); }
void* operator new(size_t n, const std::nothrow_t&) noexcept {
  note();
  return __libc_malloc(n ? n : 1);
}
void* operator new[](size_t n, const std::nothrow_t&) noexcept {
  note();
  return __libc_malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, size_t) noexcept { __libc_free(p); }

using namespace coral;
using namespace coral::lines;

namespace {

LineModel alloc_line() {
  LineModel m;
  m.name = "alloc";
  LineType t;
  t.name = "chain";
  t.diameter = 0.146;
  t.mass_per_length = 445.8;
  t.displaced_area = (445.8 - 385.3) / 1025.0;
  t.ea = 8.05e8;
  t.cd = 2.4;
  t.ca = 1.1;
  t.cd_axial = 0.2;
  m.types = {t};
  m.segments = {{0, 320.0, 12}};
  m.end_a = {LineEnd::Kind::kPinned, Vec3(-250.0, 0.0, -150.0), Vec3::UnitZ(), "anchor"};
  m.end_b = {LineEnd::Kind::kPinned, Vec3(0.0, 0.0, -10.0), Vec3::UnitZ(), "fairlead"};
  m.seabed.enabled = true;
  m.seabed.depth = 150.0;
  m.seabed.stiffness = 1e5;
  m.seabed.damping = 1e3;
  m.seabed.friction = 0.3;
  m.current.heading_rad = 0.2;
  m.current.depth = {0.0, 150.0};
  m.current.speed = {0.6, 0.1};
  m.build();
  return m;
}

long count_steps(bool reuse, bool waves) {
  const LineModel m = alloc_line();
  const StaticSolution st = solve_statics(m);
  DynamicOptions opt;
  opt.dt = 0.1;
  opt.reuse_tangent = reuse;
  opt.axial_damping_ratio = 0.5;
  LineDynamics dyn(m, st.y, opt);
  const AiryWaveField wave = AiryWaveField::regular(4.0, 10.0, 0.3, 150.0);
  if (waves) dyn.set_wave_field(&wave);
  const Vec3 p0 = m.end_b.position;
  for (int k = 1; k <= 5; ++k) dyn.step(p0);  // warm up outside the counted loop
  g_allocations = 0;
  g_count = true;
  for (int k = 1; k <= 100; ++k) {
    const double t = dyn.time() + opt.dt;
    const double c1 = 1.0 - std::cos(0.6 * t), c2 = 1.0 - std::cos(1.1 * t);  // starts at rest
    const Vec3 x = p0 + Vec3(0.75 * c1 * c1, 0.0, 0.25 * c2 * c2);
    dyn.set_end_target(LineDynamics::End::kB, x);
    dyn.trial();
    dyn.set_end_target(LineDynamics::End::kB, x + Vec3(1e-3, 0.0, 0.0));
    dyn.trial();
    (void)dyn.end_stiffness(LineDynamics::End::kB, LineDynamics::End::kB);
    (void)dyn.trial_end_force(LineDynamics::End::kB);
    dyn.commit();
    Vec3 v = Vec3::Zero(), a = Vec3::Zero();
    dyn.step(x, &v, &a);
  }
  g_count = false;
  return g_allocations.load();
}

}  // namespace

TEST(LineDynamicsAllocation, NoHeapAllocationInTheTimeLoop) {
  // Sanity check of the counter itself.
  g_allocations = 0;
  g_count = true;
  auto* probe = new std::vector<double>(100);
  g_count = false;
  delete probe;
  ASSERT_GE(g_allocations.load(), 2) << "the allocation counter does not see operator new / malloc";
  for (bool reuse : {false, true})
    for (bool waves : {false, true}) {
      const long n = count_steps(reuse, waves);
      std::printf("heap allocations in 100 coupled + 100 plain steps (reuse_tangent %d, waves %d): %ld\n", reuse,
                  waves, n);
      EXPECT_EQ(n, 0) << "allocations inside the time loop (reuse_tangent " << reuse << ", waves " << waves << ")";
    }
}
