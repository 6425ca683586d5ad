#include "lane_runner.hpp"

#include <immintrin.h>

#include <cmath>
#include <memory>

#include "swarm/pso/update.hpp"

namespace swarm::experiment {
namespace {
constexpr int kLanes = 4;
// Swarms of up to 64 particles (one word of informants each); larger ones take the scalar path
// (applies()).
constexpr int kMaxN = 64;
}  // namespace

namespace lanes {
/// Every run's state, lane j of entry [k] belonging to the run in lane j. Plain doubles, so
/// the scalar code that fills and empties a lane needs no vector types.
struct alignas(32) LaneState {
  double x[kMaxN][kLanes], y[kMaxN][kLanes];     // positions
  double vx[kMaxN][kLanes], vy[kMaxN][kLanes];   // velocities
  double px[kMaxN][kLanes], py[kMaxN][kLanes];   // Pbest positions
  double pc[kMaxN][kLanes];                      // Pbest costs
  double tx[kMaxN][kLanes], ty[kMaxN][kLanes];   // targets of the current iteration
  std::uint64_t rng[kLanes];                     // each run's wyrand word
  double w[kLanes];                              // inertia weight (1 for constriction)
  double gbc[kLanes], gbx[kLanes], gby[kLanes];  // Gbest cost and position
  double gbi[kLanes];                            // Gbest particle (a whole number; SPSO 2011)
  double dist[kLanes];                           // TotalD so far
  int run[kLanes];                               // index of the lane's run, -1: idle
  int iteration[kLanes], completed[kLanes], stall[kLanes];
  bool bad[kLanes];  // read a non-finite value: redo on the scalar path
};

/// What the kernel needs besides the state: constants of the set.
struct SetConstants {
  int n = 0;
  bool full = true;  // full topology: L is the Gbest
  bool constriction = false;
  bool spso2011 = false;  // the disc update instead of the per-dimension one
  bool damping = false;   // inertia: w <- lambda w after each velocity update
  bool clamp = false;     // SPSO confinement (else the paper's Constraint 1)
  double clamp_factor = 0.0;
  double c1 = 0.0, c2 = 0.0, k_factor = 1.0, w_damping = 1.0, v_max = 0.0;
  double c = 0.0;  // SPSO 2011's acceleration
  int stall_iterations = 0, max_iterations = 0;
  pso::Box box;
  std::uint64_t informants[kMaxN] = {};
  field::GridLookup lookup{};
  double resolution_db = 0.0;
};

}  // namespace lanes

namespace {
using lanes::LaneState;
using lanes::SetConstants;

/// The scalar reading, exactly as RunWorkspace takes it (cost = -RSSI).
double scalar_cost(const SetConstants& s, const Eigen::Vector2d& p) {
  return -round_reading(s.lookup(p), s.resolution_db);
}

// ---------------------------------------------------------------------------------------------
// The vector code: each function is compiled for AVX2 (and only these; the rest of the program is
// compiled for the baseline and reaches them after LaneRunner::applies() checked the CPU).
#define SWARM_AVX2 __attribute__((target("avx2")))

/// High word xor low word of the 128-bit products a * b, per 64-bit lane (wyrand's mix), from
/// four 32x32->64 bit products.
SWARM_AVX2 inline __m256i mul_mix(__m256i a, __m256i b) {
  const __m256i low32 = _mm256_set1_epi64x(0xffffffffll);
  const __m256i ah = _mm256_srli_epi64(a, 32);
  const __m256i bh = _mm256_srli_epi64(b, 32);
  const __m256i p00 = _mm256_mul_epu32(a, b);
  const __m256i p01 = _mm256_mul_epu32(a, bh);
  const __m256i p10 = _mm256_mul_epu32(ah, b);
  const __m256i p11 = _mm256_mul_epu32(ah, bh);
  // The middle column: at most 3 (2^32 - 1), no overflow; its high part carries into hi.
  const __m256i mid =
      _mm256_add_epi64(_mm256_add_epi64(_mm256_srli_epi64(p00, 32), _mm256_and_si256(p01, low32)),
                       _mm256_and_si256(p10, low32));
  const __m256i lo = _mm256_or_si256(_mm256_slli_epi64(mid, 32), _mm256_and_si256(p00, low32));
  const __m256i hi =
      _mm256_add_epi64(_mm256_add_epi64(p11, _mm256_srli_epi64(p01, 32)),
                       _mm256_add_epi64(_mm256_srli_epi64(p10, 32), _mm256_srli_epi64(mid, 32)));
  return _mm256_xor_si256(hi, lo);
}

/// pso::Rng::u01() per lane: the next word's top 53 bits times 2^-53. The 53-bit integer is
/// converted in two exact halves (AVX2 has no 64-bit integer to double conversion).
SWARM_AVX2 inline __m256d lane_u01(__m256i& state) {
  state =
      _mm256_add_epi64(state, _mm256_set1_epi64x(static_cast<long long>(0xa0761d6478bd642full)));
  const __m256i r = mul_mix(
      state,
      _mm256_xor_si256(state, _mm256_set1_epi64x(static_cast<long long>(0xe7037ed1a0b428dbull))));
  const __m256i bits53 = _mm256_srli_epi64(r, 11);
  const __m256i exponent52 = _mm256_set1_epi64x(0x4330000000000000ll);  // 2^52 as a double
  const __m256d two52 = _mm256_set1_pd(0x1.0p52);
  const __m256d lo =
      _mm256_sub_pd(_mm256_castsi256_pd(_mm256_or_si256(
                        _mm256_and_si256(bits53, _mm256_set1_epi64x(0xffffffffll)), exponent52)),
                    two52);
  const __m256d hi = _mm256_sub_pd(
      _mm256_castsi256_pd(_mm256_or_si256(_mm256_srli_epi64(bits53, 32), exponent52)), two52);
  const __m256d whole = _mm256_add_pd(_mm256_mul_pd(hi, _mm256_set1_pd(0x1.0p32)), lo);
  return _mm256_mul_pd(whole, _mm256_set1_pd(0x1.0p-53));
}

/// std::round (half away from zero) per lane, exactly: the fraction x - trunc(x) is exact.
SWARM_AVX2 inline __m256d lane_round(__m256d x) {
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d t = _mm256_round_pd(x, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
  const __m256d away =
      _mm256_cmp_pd(_mm256_andnot_pd(sign, _mm256_sub_pd(x, t)), _mm256_set1_pd(0.5), _CMP_GE_OQ);
  const __m256d step = _mm256_or_pd(_mm256_and_pd(x, sign), _mm256_set1_pd(1.0));
  return _mm256_blendv_pd(t, _mm256_add_pd(t, step), away);
}

/// GridLookup::operator() per lane, operation for operation.
SWARM_AVX2 inline __m256d lane_lookup(const field::GridLookup& g, __m256d px, __m256d py) {
  const __m256d zero = _mm256_setzero_pd();
  __m256d fx =
      _mm256_mul_pd(_mm256_sub_pd(px, _mm256_set1_pd(g.origin_x_mm)), _mm256_set1_pd(g.inv_step_x));
  __m256d fy =
      _mm256_mul_pd(_mm256_sub_pd(py, _mm256_set1_pd(g.origin_y_mm)), _mm256_set1_pd(g.inv_step_y));
  // maxpd(a, b) is a > b ? a : b and minpd(a, b) is a < b ? a : b: the scalar code's tests, NaN
  // included (it fails the first and becomes 0).
  fx = _mm256_min_pd(_mm256_max_pd(fx, zero), _mm256_set1_pd(g.max_fx));
  fy = _mm256_min_pd(_mm256_max_pd(fy, zero), _mm256_set1_pd(g.max_fy));
  const __m128i ix = _mm_min_epi32(_mm256_cvttpd_epi32(fx), _mm_set1_epi32(g.last_ix));
  const __m128i iy = _mm_min_epi32(_mm256_cvttpd_epi32(fy), _mm_set1_epi32(g.last_iy));
  const __m256d tx = _mm256_sub_pd(fx, _mm256_cvtepi32_pd(ix));
  const __m256d ty = _mm256_sub_pd(fy, _mm256_cvtepi32_pd(iy));
  const __m128i at = _mm_add_epi32(_mm_mullo_epi32(iy, _mm_set1_epi32(g.nx)), ix);
  const double* row0 = g.values;
  const double* row1 = g.values + g.nx;
  // The masked gather with every lane on: the plain one starts from an undefined register,
  // which GCC 12 warns about.
  const __m256d none = _mm256_setzero_pd();
  const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
  const __m256d v00 = _mm256_mask_i32gather_pd(none, row0, at, all, 8);
  const __m256d v01 = _mm256_mask_i32gather_pd(none, row0 + 1, at, all, 8);
  const __m256d v10 = _mm256_mask_i32gather_pd(none, row1, at, all, 8);
  const __m256d v11 = _mm256_mask_i32gather_pd(none, row1 + 1, at, all, 8);
  const __m256d bottom = _mm256_add_pd(v00, _mm256_mul_pd(tx, _mm256_sub_pd(v01, v00)));
  const __m256d top = _mm256_add_pd(v10, _mm256_mul_pd(tx, _mm256_sub_pd(v11, v10)));
  return _mm256_add_pd(bottom, _mm256_mul_pd(ty, _mm256_sub_pd(top, bottom)));
}

SWARM_AVX2 inline __m256d lane_cost(const SetConstants& s, __m256d px, __m256d py) {
  const __m256d v = lane_lookup(s.lookup, px, py);
  const __m256d sign = _mm256_set1_pd(-0.0);
  if (s.resolution_db > 0.0) {
    const __m256d q = _mm256_set1_pd(s.resolution_db);
    return _mm256_xor_pd(_mm256_mul_pd(lane_round(_mm256_div_pd(v, q)), q), sign);
  }
  return _mm256_xor_pd(v, sign);
}

/// Samples every particle at its target (tell() with executed == target): TotalD, x, Pbest.
/// Returns the lanes that read a non-finite value.
SWARM_AVX2 unsigned sample_targets(const SetConstants& s, LaneState& st) {
  __m256d dist = _mm256_load_pd(st.dist);
  __m256d bad = _mm256_setzero_pd();
  for (int k = 0; k < s.n; ++k) {
    const __m256d ax = _mm256_load_pd(st.tx[k]);
    const __m256d ay = _mm256_load_pd(st.ty[k]);
    const __m256d dx = _mm256_sub_pd(ax, _mm256_load_pd(st.x[k]));
    const __m256d dy = _mm256_sub_pd(ay, _mm256_load_pd(st.y[k]));
    dist = _mm256_add_pd(
        dist, _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy))));
    const __m256d cost = lane_cost(s, ax, ay);
    // tell()'s finiteness test: x - x is 0 for finite x, NaN otherwise.
    const __m256d zero_if_finite = _mm256_add_pd(
        _mm256_add_pd(_mm256_sub_pd(ax, ax), _mm256_sub_pd(ay, ay)), _mm256_sub_pd(cost, cost));
    bad = _mm256_or_pd(bad, _mm256_cmp_pd(zero_if_finite, _mm256_setzero_pd(), _CMP_NEQ_UQ));
    _mm256_store_pd(st.x[k], ax);
    _mm256_store_pd(st.y[k], ay);
    const __m256d pc = _mm256_load_pd(st.pc[k]);
    const __m256d better = _mm256_cmp_pd(cost, pc, _CMP_LT_OQ);
    _mm256_store_pd(st.pc[k], _mm256_blendv_pd(pc, cost, better));
    _mm256_store_pd(st.px[k], _mm256_blendv_pd(_mm256_load_pd(st.px[k]), ax, better));
    _mm256_store_pd(st.py[k], _mm256_blendv_pd(_mm256_load_pd(st.py[k]), ay, better));
  }
  _mm256_store_pd(st.dist, dist);
  return static_cast<unsigned>(_mm256_movemask_pd(bad));
}

/// Gbest from all Pbests (ties to the lower index); returns the lanes where it improved.
SWARM_AVX2 unsigned update_gbest(const SetConstants& s, LaneState& st) {
  __m256d bc = _mm256_load_pd(st.gbc);
  __m256d bx = _mm256_load_pd(st.gbx);
  __m256d by = _mm256_load_pd(st.gby);
  __m256d bi = _mm256_load_pd(st.gbi);
  __m256d improved = _mm256_setzero_pd();
  for (int k = 0; k < s.n; ++k) {
    const __m256d pc = _mm256_load_pd(st.pc[k]);
    const __m256d better = _mm256_cmp_pd(pc, bc, _CMP_LT_OQ);
    bc = _mm256_blendv_pd(bc, pc, better);
    bi = _mm256_blendv_pd(bi, _mm256_set1_pd(k), better);
    bx = _mm256_blendv_pd(bx, _mm256_load_pd(st.px[k]), better);
    by = _mm256_blendv_pd(by, _mm256_load_pd(st.py[k]), better);
    improved = _mm256_or_pd(improved, better);
  }
  _mm256_store_pd(st.gbc, bc);
  _mm256_store_pd(st.gbx, bx);
  _mm256_store_pd(st.gby, by);
  _mm256_store_pd(st.gbi, bi);
  return static_cast<unsigned>(_mm256_movemask_pd(improved));
}

/// spso2011_centre per lane and coordinate: x + c (p - x) / 2 where `own`, else
/// x + c ((p + l) - 2x) / 3.
SWARM_AVX2 inline __m256d spso2011_centre(__m256d c, __m256d own, __m256d x, __m256d p, __m256d l) {
  const __m256d two = _mm256_set1_pd(2.0);
  const __m256d alone = _mm256_add_pd(x, _mm256_div_pd(_mm256_mul_pd(c, _mm256_sub_pd(p, x)), two));
  const __m256d shared = _mm256_add_pd(
      x, _mm256_div_pd(_mm256_mul_pd(c, _mm256_sub_pd(_mm256_add_pd(p, l), _mm256_mul_pd(two, x))),
                       _mm256_set1_pd(3.0)));
  return _mm256_blendv_pd(shared, alone, own);
}

/// SPSO 2011's velocity of particle k per lane (velocity_spso2011 with spso2011_centre and
/// Rng::unit_disc): G = x + c (p - x) / 2 where the particle is its own best informant (`own`),
/// else x + c (p + l - 2x) / 3; x' = G + |G - x| u with u uniform in the unit disc, drawn by
/// rejection from the square (each lane draws until its own point is accepted, so every lane
/// consumes exactly the numbers the scalar engine does); v' = w v + x' - x. Returns vx, sets vy.
SWARM_AVX2 __m256d spso2011_velocity(const SetConstants& s, const LaneState& st, __m256i& rng,
                                     unsigned live, __m256d w, __m256d x, __m256d px, __m256d lx,
                                     __m256d y, __m256d py, __m256d ly, __m256d own, int k,
                                     __m256d& vy) {
  const __m256d c = _mm256_set1_pd(s.c);
  const __m256d two = _mm256_set1_pd(2.0), one = _mm256_set1_pd(1.0);
  const __m256d gx = spso2011_centre(c, own, x, px, lx), gy = spso2011_centre(c, own, y, py, ly);
  const __m256d dx = _mm256_sub_pd(gx, x), dy = _mm256_sub_pd(gy, y);
  const __m256d radius =
      _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)));
  __m256d ua = _mm256_setzero_pd(), ub = _mm256_setzero_pd();
  // Lanes without a run draw nothing (their numbers are never used).
  unsigned pending = live;
  while (pending != 0) {
    const __m256d want = _mm256_castsi256_pd(_mm256_set_epi64x(
        -static_cast<long long>(pending >> 3 & 1u), -static_cast<long long>(pending >> 2 & 1u),
        -static_cast<long long>(pending >> 1 & 1u), -static_cast<long long>(pending & 1u)));
    __m256i tried = rng;
    const __m256d a = _mm256_sub_pd(_mm256_mul_pd(two, lane_u01(tried)), one);
    const __m256d b = _mm256_sub_pd(_mm256_mul_pd(two, lane_u01(tried)), one);
    rng = _mm256_castpd_si256(
        _mm256_blendv_pd(_mm256_castsi256_pd(rng), _mm256_castsi256_pd(tried), want));
    const __m256d inside = _mm256_and_pd(
        want,
        _mm256_cmp_pd(_mm256_add_pd(_mm256_mul_pd(a, a), _mm256_mul_pd(b, b)), one, _CMP_LE_OQ));
    ua = _mm256_blendv_pd(ua, a, inside);
    ub = _mm256_blendv_pd(ub, b, inside);
    pending &= ~static_cast<unsigned>(_mm256_movemask_pd(inside));
  }
  // v' = (w v + x') - x, x' = G + radius u, as Eigen evaluates w * v + x_prime - x.
  const __m256d xpx = _mm256_add_pd(gx, _mm256_mul_pd(radius, ua));
  const __m256d xpy = _mm256_add_pd(gy, _mm256_mul_pd(radius, ub));
  vy = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(w, _mm256_load_pd(st.vy[k])), xpy), y);
  return _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(w, _mm256_load_pd(st.vx[k])), xpx), x);
}

/// The velocity update, Constraint 2 and the confinement for every particle of every lane
/// (Engine::update_swarm for the classic variants and SPSO 2006); `live`: lanes with a run.
// (A template on the update rule, so the classic loop carries no test of it per particle: that
// test cost about 3 % of the benchmark's runs per second.)
template <bool kSpso2011>
SWARM_AVX2 void update_swarm(const SetConstants& s, LaneState& st, unsigned live) {
  __m256i rng = _mm256_load_si256(reinterpret_cast<const __m256i*>(st.rng));
  const __m256d w = _mm256_load_pd(st.w);
  const __m256d c1 = _mm256_set1_pd(s.c1), c2 = _mm256_set1_pd(s.c2);
  const __m256d k_factor = _mm256_set1_pd(s.k_factor);
  const __m256d v_max = _mm256_set1_pd(s.v_max);
  const __m256d v_max2 = _mm256_set1_pd(s.v_max * s.v_max);
  const __m256d lo_x = _mm256_set1_pd(s.box.lo.x()), lo_y = _mm256_set1_pd(s.box.lo.y());
  const __m256d hi_x = _mm256_set1_pd(s.box.hi.x()), hi_y = _mm256_set1_pd(s.box.hi.y());
  const __m256d gbx = _mm256_load_pd(st.gbx), gby = _mm256_load_pd(st.gby);
  const __m256d gbi = _mm256_load_pd(st.gbi);
  for (int k = 0; k < s.n; ++k) {
    // L: the Gbest (which is the Pbest of the Gbest particle), or the best informant, scanned in
    // index order from the particle itself as Engine::lbest_index does; `li` is its index.
    __m256d lx = gbx, ly = gby, li = gbi;
    if (!s.full) {
      __m256d bc = _mm256_load_pd(st.pc[k]);
      lx = _mm256_load_pd(st.px[k]);
      ly = _mm256_load_pd(st.py[k]);
      li = _mm256_set1_pd(k);
      for (std::uint64_t m = s.informants[k]; m != 0; m &= m - 1) {
        const int i = __builtin_ctzll(m);
        const __m256d pc = _mm256_load_pd(st.pc[i]);
        const __m256d better = _mm256_cmp_pd(pc, bc, _CMP_LT_OQ);
        bc = _mm256_blendv_pd(bc, pc, better);
        lx = _mm256_blendv_pd(lx, _mm256_load_pd(st.px[i]), better);
        ly = _mm256_blendv_pd(ly, _mm256_load_pd(st.py[i]), better);
        li = _mm256_blendv_pd(li, _mm256_set1_pd(i), better);
      }
    }
    const __m256d x = _mm256_load_pd(st.x[k]), y = _mm256_load_pd(st.y[k]);
    const __m256d px = _mm256_load_pd(st.px[k]), py = _mm256_load_pd(st.py[k]);
    __m256d vx, vy;
    if constexpr (kSpso2011) {
      vx = spso2011_velocity(s, st, rng, live, w, x, px, lx, y, py, ly,
                             _mm256_cmp_pd(li, _mm256_set1_pd(k), _CMP_EQ_OQ), k, vy);
    } else {
      const __m256d r1x = lane_u01(rng);
      const __m256d r1y = lane_u01(rng);
      const __m256d r2x = lane_u01(rng);
      const __m256d r2y = lane_u01(rng);
      // velocity_inertia: w v + (c1 r1)(p - x) + (c2 r2)(l - x), added left to right.
      vx = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(w, _mm256_load_pd(st.vx[k])),
                                       _mm256_mul_pd(_mm256_mul_pd(c1, r1x), _mm256_sub_pd(px, x))),
                         _mm256_mul_pd(_mm256_mul_pd(c2, r2x), _mm256_sub_pd(lx, x)));
      vy = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(w, _mm256_load_pd(st.vy[k])),
                                       _mm256_mul_pd(_mm256_mul_pd(c1, r1y), _mm256_sub_pd(py, y))),
                         _mm256_mul_pd(_mm256_mul_pd(c2, r2y), _mm256_sub_pd(ly, y)));
      if (s.constriction) {  // w is 1 here: K times the bracket of eq. (7)
        vx = _mm256_mul_pd(k_factor, vx);
        vy = _mm256_mul_pd(k_factor, vy);
      }
    }
    // Constraint 2 (limit_speed): kept where |v|^2 <= v_max^2, else scaled by v_max / |v|.
    const __m256d n2 = _mm256_add_pd(_mm256_mul_pd(vx, vx), _mm256_mul_pd(vy, vy));
    const __m256d keep = _mm256_cmp_pd(n2, v_max2, _CMP_LE_OQ);
    if ((~static_cast<unsigned>(_mm256_movemask_pd(keep)) & live) != 0) {
      const __m256d scale = _mm256_div_pd(v_max, _mm256_sqrt_pd(n2));
      vx = _mm256_blendv_pd(_mm256_mul_pd(vx, scale), vx, keep);
      vy = _mm256_blendv_pd(_mm256_mul_pd(vy, scale), vy, keep);
    }
    // Confinement: x + v where it stays in the box; the lanes that leave it take the scalar
    // rule of update.hpp (a few percent of steps), which also sets v to the step taken.
    __m256d tx = _mm256_add_pd(x, vx), ty = _mm256_add_pd(y, vy);
    const __m256d inside = _mm256_and_pd(
        _mm256_and_pd(_mm256_cmp_pd(tx, lo_x, _CMP_GE_OQ), _mm256_cmp_pd(tx, hi_x, _CMP_LE_OQ)),
        _mm256_and_pd(_mm256_cmp_pd(ty, lo_y, _CMP_GE_OQ), _mm256_cmp_pd(ty, hi_y, _CMP_LE_OQ)));
    const unsigned outside = ~static_cast<unsigned>(_mm256_movemask_pd(inside)) & live;
    _mm256_store_pd(st.vx[k], vx);
    _mm256_store_pd(st.vy[k], vy);
    _mm256_store_pd(st.tx[k], tx);
    _mm256_store_pd(st.ty[k], ty);
    for (unsigned m = outside; m != 0; m &= m - 1) {
      const int j = __builtin_ctz(m);
      const Eigen::Vector2d at(st.x[k][j], st.y[k][j]);
      Eigen::Vector2d v(st.vx[k][j], st.vy[k][j]);
      const Eigen::Vector2d target = s.clamp ? pso::confine_clamp(at, v, s.box, s.clamp_factor)
                                             : pso::confine_along_ray(at, v, s.box);
      st.vx[k][j] = v.x();
      st.vy[k][j] = v.y();
      st.tx[k][j] = target.x();
      st.ty[k][j] = target.y();
    }
  }
  _mm256_store_si256(reinterpret_cast<__m256i*>(st.rng), rng);
  // Eq. (6), once per iteration after the velocity update.
  if (s.damping) _mm256_store_pd(st.w, _mm256_mul_pd(w, _mm256_set1_pd(s.w_damping)));
}

#undef SWARM_AVX2
// ---------------------------------------------------------------------------------------------

}  // namespace

bool LaneRunner::applies(const pso::Params& params) {
  using pso::Variant;
  const bool variant_ok =
      params.variant == Variant::kOriginal || params.variant == Variant::kInertia ||
      params.variant == Variant::kConstriction || params.variant == Variant::kSpso2006 ||
      params.variant == Variant::kSpso2011;
  // Re-measurement holds particles back per particle: the scalar path takes it.
  return variant_ok && !params.remeasure && params.swarm_size <= kMaxN &&
         params.topology != pso::Topology::kAdaptiveRandom && __builtin_cpu_supports("avx2");
}

LaneRunner::LaneRunner(const pso::Params& params, const field::GridField& grid,
                       double rssi_resolution_db)
    : seeder_(params, search_box(grid), 0), state_(std::make_unique<LaneState>()) {
  auto s = std::make_unique<SetConstants>();
  s->n = params.swarm_size;
  s->full = params.topology == pso::Topology::kFull;
  s->constriction = params.variant == pso::Variant::kConstriction;
  s->spso2011 = params.variant == pso::Variant::kSpso2011;
  s->c = params.c;
  s->damping = params.variant == pso::Variant::kInertia;
  s->clamp = params.confinement == pso::Confinement::kSpso;
  s->clamp_factor = params.variant == pso::Variant::kSpso2006 ? 0.0 : -0.5;
  const bool spso = params.variant == pso::Variant::kSpso2006;
  s->c1 = spso ? params.c : params.c1;
  s->c2 = spso ? params.c : params.c2;
  s->k_factor = s->constriction ? pso::constriction_k(params.c1 + params.c2) : 1.0;
  s->w_damping = params.w_damping;
  s->v_max = params.v_max_mm;
  s->stall_iterations = params.stall_iterations;
  s->max_iterations = params.max_iterations;
  s->box = seeder_.box();
  // Fixed topologies only (applies()): the links never change, whatever the seed.
  for (int k = 0; k < s->n; ++k) s->informants[k] = seeder_.informants_of(k).word(0);
  s->lookup = grid.lookup();
  s->resolution_db = rssi_resolution_db;
  set_ = std::move(s);
}

LaneRunner::~LaneRunner() = default;

void LaneRunner::run(const std::uint64_t* seeds, int count, RunResult* out) {
  const SetConstants& s = *set_;
  LaneState* const st = state_.get();
  const int n = s.n;

  // Run i's placement by the scalar engine; true: the run goes on in lane j.
  const auto place = [&](int j, int i) {
    pso::Engine& e = seeder_;
    e.restart(seeds[i]);
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d at = e.target(k);
      if (e.tell(k, at, scalar_cost(s, at)) != pso::TellStatus::kAccepted) {
        out[i].samples = -1;  // a non-finite reading: the scalar path handles it
        return false;
      }
    }
    if (e.finished()) {
      out[i] = RunResult{e.gbest_cost(), e.gbest_position(), e.completed_iterations(), 0.0, n,
                         e.stop_reason()};
      return false;
    }
    for (int k = 0; k < n; ++k) {
      st->x[k][j] = e.position(k).x();
      st->y[k][j] = e.position(k).y();
      st->vx[k][j] = e.velocity(k).x();
      st->vy[k][j] = e.velocity(k).y();
      st->px[k][j] = e.pbest_position(k).x();
      st->py[k][j] = e.pbest_position(k).y();
      st->pc[k][j] = e.pbest_cost(k);
      st->tx[k][j] = e.target(k).x();
      st->ty[k][j] = e.target(k).y();
    }
    st->rng[j] = e.rng().word();
    st->w[j] = e.inertia();
    st->gbc[j] = e.gbest_cost();
    st->gbx[j] = e.gbest_position().x();
    st->gbi[j] = e.gbest_particle();
    st->gby[j] = e.gbest_position().y();
    st->dist[j] = 0.0;
    st->iteration[j] = e.iteration();
    st->completed[j] = e.completed_iterations();
    st->stall[j] = e.stall_count();
    st->bad[j] = false;
    return true;
  };
  int next = 0;
  unsigned live = 0;
  const auto refill = [&](int j) {
    st->run[j] = -1;
    while (next < count) {
      const int i = next++;
      if (place(j, i)) {
        st->run[j] = i;
        live |= 1u << j;
        return;
      }
    }
    live &= ~(1u << j);
  };
  for (int j = 0; j < kLanes; ++j) refill(j);

  pso::StopReason stop[kLanes];
  while (live != 0) {
    const unsigned bad = sample_targets(s, *st) & live;
    for (unsigned m = bad; m != 0; m &= m - 1) st->bad[__builtin_ctz(m)] = true;
    const unsigned improved = update_gbest(s, *st);
    // Engine::complete_iteration's bookkeeping, per lane.
    unsigned ended = 0;
    for (unsigned m = live; m != 0; m &= m - 1) {
      const int j = __builtin_ctz(m);
      st->completed[j] = st->iteration[j];
      st->stall[j] = (improved >> j & 1u) ? 0 : st->stall[j] + 1;
      if (st->stall[j] >= s.stall_iterations) {
        stop[j] = pso::StopReason::kStalled;
      } else if (st->iteration[j] >= s.max_iterations) {
        stop[j] = pso::StopReason::kIterationCap;
      } else {
        ++st->iteration[j];
        continue;
      }
      ended |= 1u << j;
    }
    // Lanes that ended compute one update too many; it is thrown away with the refill.
    if ((live & ~ended) != 0) {
      s.spso2011 ? update_swarm<true>(s, *st, live & ~ended)
                 : update_swarm<false>(s, *st, live & ~ended);
    }
    for (unsigned m = ended; m != 0; m &= m - 1) {
      const int j = __builtin_ctz(m);
      RunResult& r = out[st->run[j]];
      r = RunResult{st->gbc[j],  {st->gbx[j], st->gby[j]},   st->completed[j],
                    st->dist[j], n * (st->completed[j] + 1), stop[j]};
      if (st->bad[j]) r.samples = -1;
      refill(j);
    }
  }
}

}  // namespace swarm::experiment
