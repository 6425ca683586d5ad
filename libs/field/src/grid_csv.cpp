#include "swarm/field/grid_csv.hpp"

#include <charconv>
#include <fstream>

#include "swarm/core/error.hpp"
#include "swarm/field/grid_field.hpp"

namespace swarm::field {
namespace {

/// Shortest decimal text that parses back to exactly v.
void put(std::ofstream& out, double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.write(buf, res.ptr - buf);
}

}  // namespace

void write_grid_csv(const Field& field, const std::filesystem::path& file, double step_mm) {
  const GridGeometry g = GridGeometry::spanning(field.bounds(), step_mm);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw_input_error(file.string(), "", "cannot be opened for writing");
  out << "# Regular-grid RSSI survey written by swarm::field::write_grid_csv.\n"
      << "# Field: " << field.describe() << "\n"
      << "# Grid: " << g.nx << " x " << g.ny << " nodes, step " << g.step_x_mm << " x "
      << g.step_y_mm << " mm, from (" << g.origin_x_mm << ", " << g.origin_y_mm
      << ") mm. Between nodes the field is "
      << "bilinear; max " << field.max_dbm() << " dBm at (" << field.argmax_mm().x() << ", "
      << field.argmax_mm().y() << ") mm.\n"
      << "x_mm,y_mm,rssi_dbm\n";
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const Eigen::Vector2d p = g.node_mm(ix, iy);
      put(out, p.x());
      out << ',';
      put(out, p.y());
      out << ',';
      put(out, field.rssi_dbm(p));
      out << '\n';
    }
  }
  out.flush();
  if (!out) throw_input_error(file.string(), "", "write failed");
}

}  // namespace swarm::field
