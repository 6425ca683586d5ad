// The SVG writer: documents are well-formed XML (balanced tags, quoted attributes, escaped text)
// and hold the elements each drawing call promises.
#include "swarm/plot/svg.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <string>
#include <vector>

namespace swarm::plot {
namespace {

bool is_entity_at(const std::string& s, std::size_t i) {
  for (const char* e : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"}) {
    if (s.compare(i, std::char_traits<char>::length(e), e) == 0) return true;
  }
  return false;
}

/// "" if `attrs` is a sequence of name="value" pairs with escaped values, else the problem.
std::string attribute_problem(const std::string& attrs) {
  std::size_t i = 0;
  auto name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' ||
           c == '.';
  };
  while (true) {
    while (i < attrs.size() && std::isspace(static_cast<unsigned char>(attrs[i]))) ++i;
    if (i == attrs.size()) return "";
    const std::size_t name_start = i;
    while (i < attrs.size() && name_char(attrs[i])) ++i;
    if (i == name_start) return "bad attribute name at " + attrs.substr(i, 20);
    if (i + 1 >= attrs.size() || attrs[i] != '=' || attrs[i + 1] != '"')
      return "unquoted attribute " + attrs.substr(name_start, 20);
    i += 2;
    while (i < attrs.size() && attrs[i] != '"') {
      if (attrs[i] == '<') return "'<' in attribute";
      if (attrs[i] == '&' && !is_entity_at(attrs, i)) return "bad entity in attribute";
      ++i;
    }
    if (i == attrs.size()) return "unterminated attribute value";
    ++i;
    if (i < attrs.size() && !std::isspace(static_cast<unsigned char>(attrs[i])))
      return "no space between attributes";
  }
}

/// A small XML well-formedness check: every tag closed in order, attributes quoted, no stray '<',
/// '>' or '&' in text. Returns "" when fine, else what is wrong.
std::string xml_problem(const std::string& doc) {
  std::vector<std::string> open;
  std::size_t i = 0;
  while (i < doc.size()) {
    if (doc[i] == '&') {
      if (!is_entity_at(doc, i)) return "bad entity at " + doc.substr(i, 8);
      ++i;
      continue;
    }
    if (doc[i] != '<') {
      if (doc[i] == '>') return "stray '>' at " + std::to_string(i);
      ++i;
      continue;
    }
    const auto end = doc.find('>', i);
    if (end == std::string::npos) return "unterminated tag";
    std::string tag = doc.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.rfind("?xml", 0) == 0) continue;
    if (tag.rfind("!--", 0) == 0) continue;
    if (!tag.empty() && tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1))
        return "unbalanced </" + tag.substr(1) + ">";
      open.pop_back();
      continue;
    }
    const bool self_closing = !tag.empty() && tag.back() == '/';
    if (self_closing) tag.pop_back();
    const auto name_end = tag.find_first_of(" \t\n");
    const std::string name = tag.substr(0, name_end);
    if (name.empty()) return "empty tag name";
    if (name_end != std::string::npos) {
      const std::string problem = attribute_problem(tag.substr(name_end));
      if (!problem.empty()) return "<" + name + ">: " + problem;
    }
    if (!self_closing) open.push_back(name);
  }
  return open.empty() ? "" : "unclosed <" + open.back() + ">";
}

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(Svg, CheckerCatchesBrokenDocuments) {
  EXPECT_EQ(xml_problem("<svg><g></g></svg>"), "");
  EXPECT_NE(xml_problem("<svg><g></svg>"), "");
  EXPECT_NE(xml_problem("<svg><text>a < b</text></svg>"), "");
  EXPECT_NE(xml_problem("<svg x=1/>"), "");
  EXPECT_NE(xml_problem("<svg><text>R&D</text></svg>"), "");
}

TEST(Svg, EscapesTextAndAttributes) {
  EXPECT_EQ(escape_xml("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  SvgDocument doc(100, 50);
  doc.text(10, 10, "Gbest <dBm> & \"more\"");
  doc.rect(0, 0, 10, 10, "#ff0000");
  const std::string s = doc.str();
  EXPECT_EQ(xml_problem(s), "");
  EXPECT_NE(s.find("Gbest &lt;dBm&gt; &amp; &quot;more&quot;"), std::string::npos);
  EXPECT_EQ(s.rfind("<?xml", 0), 0u);
  EXPECT_NE(s.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
}

TEST(Svg, NumberTextIsShortAndLocaleFree) {
  EXPECT_EQ(number_text(12.5), "12.5");
  EXPECT_EQ(number_text(3.0), "3");
  EXPECT_EQ(number_text(-0.0001), "0");
  EXPECT_EQ(number_text(1.23456, 3), "1.235");
  EXPECT_EQ(number_text(NAN), "0");
}

TEST(Svg, NiceTicksAreRoundAndCoverTheRange) {
  EXPECT_EQ(nice_ticks(0, 5000, 6), (std::vector<double>{0, 1000, 2000, 3000, 4000, 5000}));
  const auto t = nice_ticks(-61.3, -28, 8);
  ASSERT_GE(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t.front(), -60);
  EXPECT_DOUBLE_EQ(t.back(), -30);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 5);
}

TEST(Svg, NiceRangeEndsOnTicksAtOrBeyondTheData) {
  const AxisRange r = nice_range(0.0, 220.5, 6);  // ticks of 50 stop at 200
  EXPECT_DOUBLE_EQ(r.lo, 0.0);
  EXPECT_DOUBLE_EQ(r.hi, 250.0);
  const AxisRange n = nice_range(-61.3, -28.0, 8);
  EXPECT_DOUBLE_EQ(n.lo, -65.0);
  EXPECT_DOUBLE_EQ(n.hi, -25.0);
  const AxisRange exact = nice_range(0.0, 1.1, 11);  // 1.1 / 0.1 rounds to 11.000000000000002
  EXPECT_DOUBLE_EQ(exact.hi, 1.1);
  EXPECT_DOUBLE_EQ(nice_range(3.0, 3.0).hi, 3.0);
}

TEST(Svg, ColourScalesAreOrderedAndDistinct) {
  EXPECT_EQ(sequential_colour(0).hex(), "#440154");
  EXPECT_EQ(sequential_colour(1).hex(), "#fde725");
  EXPECT_EQ(sequential_colour(-3).hex(), sequential_colour(0).hex());
  EXPECT_FALSE(series_colour(0) == series_colour(1));
  EXPECT_TRUE(series_colour(0) == series_colour(10));
}

ScalarGrid bump() {
  return sample_grid(
      [](const Eigen::Vector2d& p) {
        return -28.0 - 0.004 * (p - Eigen::Vector2d(1000, 500)).norm();
      },
      0, 0, 2000, 1000, 100);
}

TEST(MapPlot, HeatmapTrajectoriesObstaclesAndSourceAreAllThere) {
  const ScalarGrid grid = bump();
  ASSERT_EQ(grid.nx, 21);
  ASSERT_EQ(grid.ny, 11);
  MapPlot map(0, 0, 2000, 1000, {560, "bump <test>", "RSSI (dBm)"});
  map.heatmap(grid);
  map.polygon({{200, 200}, {400, 200}, {300, 400}});
  map.trajectory({{100, 100}, {500, 300}, {900, 450}}, 0, "robot 1");
  map.trajectory({{1900, 900}, {1200, 600}}, 1, "robot 2");
  map.star({1000, 500});
  map.point({1500, 200}, series_colour(3), 4, "anchor");
  const std::string s = map.svg();
  EXPECT_EQ(xml_problem(s), "");
  EXPECT_EQ(count(s, "<svg "), 1);
  EXPECT_EQ(count(s, "class=\"heatmap\""), 1);
  EXPECT_GE(count(s, "<rect"), 64);  // the colour bar's strips
  const auto heat = s.substr(s.find("class=\"heatmap\""));
  EXPECT_GE(count(heat.substr(0, heat.find("</g>")), "M"), 11);  // at least one run per row
  EXPECT_EQ(count(s, "class=\"trajectory\""), 2);
  EXPECT_EQ(count(s, "<polyline"), 2);
  EXPECT_EQ(count(s, "class=\"obstacle\""), 1);
  EXPECT_EQ(count(s, "class=\"star\""), 1);
  EXPECT_NE(s.find("RSSI (dBm)"), std::string::npos);
  EXPECT_NE(s.find("x (mm)"), std::string::npos);
  EXPECT_NE(s.find(">robot 2</text>"), std::string::npos);
  EXPECT_NE(s.find("bump &lt;test&gt;"), std::string::npos);
  EXPECT_NE(s.find(">2000</text>"), std::string::npos);  // x axis tick label in mm
  // The colours of the strongest and weakest cells appear (viridis ends).
  EXPECT_NE(s.find(sequential_colour(1).hex()), std::string::npos);
  EXPECT_NE(s.find(sequential_colour(0).hex()), std::string::npos);
}

TEST(MapPlot, MapsMillimetresToPixelsWithYUp) {
  MapPlot map(0, 0, 5000, 5000, {500, "", "dBm"});
  const auto a = map.to_pixels({0, 0}), b = map.to_pixels({5000, 5000});
  EXPECT_DOUBLE_EQ(b.x() - a.x(), 500);
  EXPECT_DOUBLE_EQ(a.y() - b.y(), 500);  // y grows upwards on the floor, downwards in SVG
}

TEST(MapPlot, QuantizedRowsAreRunLengthEncoded) {
  ScalarGrid g;
  g.nx = 10;
  g.ny = 2;
  g.values = {-30, -30, -30, -30, -30, -40, -40, -40, -40, -40,  //
              -30, -30, -30, -30, -30, -30, -30, -30, -30, -30};
  MapPlot map(0, 0, 9, 1);
  map.heatmap(g);
  const std::string s = map.svg();
  const auto start = s.find("class=\"heatmap\""), end = s.find("</g>", start);
  const std::string heat = s.substr(start, end - start);
  EXPECT_EQ(count(heat, "<path"), 2);  // one per colour
  EXPECT_EQ(count(heat, "M"), 3);      // one per run: 5 x -30, 5 x -40, 10 x -30
  EXPECT_NE(heat.find("M0 1h10v1h-10z"), std::string::npos);
}

TEST(LineChart, SeriesAxesLabelsAndLegend) {
  LineChart chart("Gbest per iteration", "iteration", "Gbest (dBm)");
  chart.add_series("SPSO", {-40, -33, -30, -28.5, -28});
  chart.add_series("inertia w1=5", {1, 2, 3}, {-45, -38, -29});
  const std::string s = chart.svg();
  EXPECT_EQ(xml_problem(s), "");
  EXPECT_EQ(count(s, "class=\"series\""), 2);
  EXPECT_EQ(count(s, "<polyline"), 2);
  EXPECT_NE(s.find(">iteration</text>"), std::string::npos);
  EXPECT_NE(s.find(">Gbest (dBm)</text>"), std::string::npos);
  EXPECT_NE(s.find(">inertia w1=5</text>"), std::string::npos);
  EXPECT_NE(s.find(series_colour(1).hex()), std::string::npos);
  EXPECT_THROW(chart.add_series("bad", {1, 2}, {1}), std::invalid_argument);
}

TEST(LineChart, EmptyAndFlatChartsStillRender) {
  EXPECT_EQ(xml_problem(LineChart("empty", "x", "y").svg()), "");
  LineChart flat("flat", "x", "y");
  flat.add_series("const", {-28, -28, -28});
  EXPECT_EQ(xml_problem(flat.svg()), "");
}

}  // namespace
}  // namespace swarm::plot
