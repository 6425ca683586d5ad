// Colour scales: viridis for values (readable in grey and by colour-blind readers), a
// categorical palette for robots and series.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "swarm/plot/svg.hpp"

namespace swarm::plot {

std::string Colour::hex() const {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r, g, b);
  return buf;
}

Colour sequential_colour(double t) {
  // viridis sampled at 0, 1/8, ..., 1; linear in between.
  static constexpr std::array<std::array<double, 3>, 9> anchors{{{68, 1, 84},
                                                                 {71, 44, 122},
                                                                 {59, 81, 139},
                                                                 {44, 113, 142},
                                                                 {33, 144, 141},
                                                                 {39, 173, 129},
                                                                 {92, 200, 99},
                                                                 {170, 220, 50},
                                                                 {253, 231, 37}}};
  if (!(t >= 0.0)) t = 0.0;  // also NaN
  if (t > 1.0) t = 1.0;
  const double pos = t * 8.0;
  const int i = std::min(7, static_cast<int>(pos));
  const double f = pos - i;
  auto mix = [&](int c) {
    return static_cast<std::uint8_t>(
        std::lround(anchors[i][c] + f * (anchors[i + 1][c] - anchors[i][c])));
  };
  return {mix(0), mix(1), mix(2)};
}

Colour series_colour(std::size_t index) {
  // Tableau 10.
  static constexpr std::array<Colour, 10> palette{{{31, 119, 180},
                                                   {255, 127, 14},
                                                   {44, 160, 44},
                                                   {214, 39, 40},
                                                   {148, 103, 189},
                                                   {140, 86, 75},
                                                   {227, 119, 194},
                                                   {127, 127, 127},
                                                   {188, 189, 34},
                                                   {23, 190, 207}}};
  return palette[index % palette.size()];
}

}  // namespace swarm::plot
