#pragma once
// Monte-Carlo runs of ideal robots on a grid field, four runs at a time in the lanes of AVX2
// vectors: the same results, bit for bit, as RunWorkspace::run() of each seed (asserted for every
// variant, topology and confinement it takes, in tests/experiment/lane_runner_test.cpp).
//
// Why lanes and not a faster scalar loop: one run is a chain of dependent iterations, and the
// scalar fast path (Engine::run_ideal) already retires about three instructions per cycle, so
// only doing more work per instruction is left. Separate runs are independent, so four of them
// share every vector instruction. Bit-exactness holds because each lane does exactly the scalar
// operations, in the scalar order: IEEE add, mul, div and sqrt round the same in a vector lane as
// in a scalar register; no FMA is enabled (it would round a*b+c once instead of twice; this file
// is also compiled with -ffp-contract=off); wyrand's 64x64->128 bit product is built from four
// 32x32->64 bit products; the rare branchy steps (a step leaving the search space) call the
// scalar functions of swarm/pso/update.hpp for the lanes concerned.
//
// Each lane runs one run; a lane whose run ends is refilled with the next seed. The placement
// (iteration 0) of every run is done by a scalar Engine, whose state is then copied into the
// lane: seeding and the initial draws stay defined in one place.
//
// Covered: every variant (SPSO 2011's rejection-sampled disc point too: each lane draws until its
// own point is accepted) with the full or ring topology, either confinement, exact or rounded
// readings. The adaptive random topology (64-bit modulo draws, per-lane informant sets) takes the
// scalar path, as does a CPU without AVX2.
#include <cstdint>
#include <memory>
#include <vector>

#include "swarm/experiment/runner.hpp"
#include "swarm/field/grid_field.hpp"
#include "swarm/pso/engine.hpp"

namespace swarm::experiment {

namespace lanes {
struct SetConstants;  // the set's coefficients, box, informants and field, derived once
struct LaneState;     // every lane's run state (about 20 KB), reused by every batch
}  // namespace lanes

class LaneRunner {
 public:
  /// True when runs of `params` on a grid field can take the lanes on this CPU.
  static bool applies(const pso::Params& params);

  /// `grid` must outlive the runner; `params` must satisfy applies() and be valid on the grid.
  LaneRunner(const pso::Params& params, const field::GridField& grid, double rssi_resolution_db);
  ~LaneRunner();

  /// Runs seeds[i] into out[i] for i < count. A run that read a non-finite value (which a
  /// validated grid cannot give, but the check is cheap) gets samples = -1: the caller redoes it
  /// on the scalar path, which handles such readings.
  void run(const std::uint64_t* seeds, int count, RunResult* out);

 private:
  pso::Engine seeder_;  // places each run (iteration 0) before its state moves into a lane
  std::unique_ptr<const lanes::SetConstants> set_;
  std::unique_ptr<lanes::LaneState> state_;
};

}  // namespace swarm::experiment
