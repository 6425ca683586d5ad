// Reading the survey CSV format, with errors that point at the file, line and column.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "swarm/core/error.hpp"
#include "swarm/field/survey.hpp"

namespace swarm::field {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> out;
  while (true) {
    const auto comma = line.find(',');
    out.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    line.remove_prefix(comma + 1);
  }
  return out;
}

std::string quoted(std::string_view s) {
  std::string text(s.substr(0, 40));
  if (s.size() > 40) text += "...";
  return "\"" + text + "\"";
}

double parse_number(std::string_view text, const std::string& where, std::string_view column) {
  double value = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (!text.empty() && *first == '+') ++first;  // from_chars does not take a leading '+'
  const auto [end, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc() || end != last) {
    throw_input_error(where, column, "not a number", quoted(text));
  }
  if (!std::isfinite(value)) throw_input_error(where, column, "not a finite number", quoted(text));
  return value;
}

}  // namespace

SurveySamples read_survey_csv(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw_input_error(name, "", "survey file does not exist");
  if (std::filesystem::is_directory(file, ec)) {
    throw_input_error(name, "", "is a directory, expected a survey CSV file");
  }
  std::ifstream in(file);
  if (!in) throw_input_error(name, "", "cannot be read");

  SurveySamples out;
  out.source = name;
  std::size_t columns = 0;
  int col_x = -1, col_y = -1, col_rssi = -1;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view text = trim(line);
    if (text.empty() || text.front() == '#') continue;
    const std::string where = name + ":" + std::to_string(line_no);
    const auto cells = split_commas(text);
    if (columns == 0) {  // the header
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i] == "x_mm") col_x = static_cast<int>(i);
        if (cells[i] == "y_mm") col_y = static_cast<int>(i);
        if (cells[i] == "rssi_dbm") col_rssi = static_cast<int>(i);
      }
      for (auto [col, label] :
           {std::pair{col_x, "x_mm"}, std::pair{col_y, "y_mm"}, std::pair{col_rssi, "rssi_dbm"}}) {
        if (col < 0) {
          throw_input_error(
              where, "header",
              std::string("missing column ") + label + " (expected x_mm,y_mm,rssi_dbm)",
              quoted(text));
        }
      }
      columns = cells.size();
      continue;
    }
    if (cells.size() != columns) {
      throw_input_error(
          where, "",
          "expected " + std::to_string(columns) + " columns, found " + std::to_string(cells.size()),
          quoted(text));
    }
    const double x = parse_number(cells[col_x], where, "x_mm");
    const double y = parse_number(cells[col_y], where, "y_mm");
    const double rssi = parse_number(cells[col_rssi], where, "rssi_dbm");
    out.positions_mm.emplace_back(x, y);
    out.rssi_dbm.push_back(rssi);
  }
  if (columns == 0) throw_input_error(name, "", "no header line x_mm,y_mm,rssi_dbm");

  std::set<std::pair<double, double>> distinct;
  for (const auto& p : out.positions_mm) distinct.emplace(p.x(), p.y());
  if (distinct.size() < 3) {
    throw_input_error(name, "", "needs at least 3 distinct positions",
                      std::to_string(distinct.size()));
  }
  const auto [min_x, max_x] = std::minmax_element(
      distinct.begin(), distinct.end(), [](auto& a, auto& b) { return a.first < b.first; });
  const auto [min_y, max_y] = std::minmax_element(
      distinct.begin(), distinct.end(), [](auto& a, auto& b) { return a.second < b.second; });
  if (min_x->first == max_x->first || min_y->second == max_y->second) {
    throw_input_error(name, "",
                      "all positions lie on one axis-parallel line: the survey covers no area");
  }
  return out;
}

}  // namespace swarm::field
