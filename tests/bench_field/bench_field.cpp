// Prints how long one rssi_dbm() call takes through the Field interface (random positions, so the
// cache sees what a swarm does) and how long building each kind of field takes.
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "swarm/field/survey.hpp"
#include "swarm/field/synthetic.hpp"
#include "swarm/field/theoretical.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void time_evaluation(const char* name, const swarm::field::Field& f) {
  const auto b = f.bounds();
  std::mt19937_64 rng(1);
  std::vector<Eigen::Vector2d> points(4096);
  auto u01 = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  for (auto& p : points)
    p = {b.min_x_mm + u01() * b.width_mm(), b.min_y_mm + u01() * b.height_mm()};
  constexpr int kCalls = 20'000'000;
  double sink = 0.0;
  const auto t0 = Clock::now();
  for (int i = 0; i < kCalls; ++i) sink += f.rssi_dbm(points[static_cast<std::size_t>(i) & 4095]);
  const double s = seconds_since(t0);
  std::printf("%-28s %6.2f ns per rssi_dbm() call (%d calls, checksum %.1f)\n", name,
              1e9 * s / kCalls, kCalls, sink);
}

}  // namespace

int main() {
  auto t0 = Clock::now();
  const auto map = swarm::field::make_synthetic(swarm::field::default_map_params());
  std::printf("build default map (101x101 grid): %.2f ms\n", 1e3 * seconds_since(t0));
  t0 = Clock::now();
  const auto survey = swarm::field::load_survey(SWARM_SHARED_DIR "/data/surveys/flat-ble-a1.csv");
  std::printf("load + grid survey flat-ble-a1.csv: %.2f ms\n", 1e3 * seconds_since(t0));
  const auto theory = swarm::field::make_theoretical({});
  time_evaluation("default map (grid)", *map);
  time_evaluation("survey flat-ble-a1 (grid)", *survey);
  time_evaluation("theoretical (closed form)", *theory);
  return 0;
}
