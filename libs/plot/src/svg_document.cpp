// Element-level SVG writing: escaping, number formatting, one helper per element.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "swarm/plot/svg.hpp"

namespace swarm::plot {

std::string escape_xml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string number_text(double v, int decimals) {
  if (!std::isfinite(v)) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

namespace {
std::string points_text(const std::vector<Eigen::Vector2d>& pixels) {
  std::string out;
  for (const auto& p : pixels) {
    if (!out.empty()) out += ' ';
    out += number_text(p.x()) + "," + number_text(p.y());
  }
  return out;
}
}  // namespace

SvgDocument::SvgDocument(double width_px, double height_px)
    : width_(width_px), height_(height_px) {}

void SvgDocument::raw(std::string markup) { body_ += std::move(markup); }

void SvgDocument::rect(double x, double y, double w, double h, std::string_view fill,
                       std::string_view extra_attributes) {
  body_ += "<rect x=\"" + number_text(x) + "\" y=\"" + number_text(y) + "\" width=\"" +
           number_text(w) + "\" height=\"" + number_text(h) + "\" fill=\"" + escape_xml(fill) +
           "\"";
  if (!extra_attributes.empty()) body_ += " " + std::string(extra_attributes);
  body_ += "/>\n";
}

void SvgDocument::line(double x1, double y1, double x2, double y2, std::string_view stroke,
                       double width) {
  body_ += "<line x1=\"" + number_text(x1) + "\" y1=\"" + number_text(y1) + "\" x2=\"" +
           number_text(x2) + "\" y2=\"" + number_text(y2) + "\" stroke=\"" + escape_xml(stroke) +
           "\" stroke-width=\"" + number_text(width) + "\"/>\n";
}

void SvgDocument::text(double x, double y, std::string_view content, double size_px,
                       std::string_view anchor, double rotate_deg) {
  body_ += "<text x=\"" + number_text(x) + "\" y=\"" + number_text(y) + "\" font-size=\"" +
           number_text(size_px) + "\" text-anchor=\"" + escape_xml(anchor) + "\"";
  if (rotate_deg != 0.0) {
    body_ += " transform=\"rotate(" + number_text(rotate_deg) + " " + number_text(x) + " " +
             number_text(y) + ")\"";
  }
  body_ += ">" + escape_xml(content) + "</text>\n";
}

void SvgDocument::polyline(const std::vector<Eigen::Vector2d>& pixels, std::string_view stroke,
                           double width) {
  body_ += "<polyline points=\"" + points_text(pixels) + "\" fill=\"none\" stroke=\"" +
           escape_xml(stroke) + "\" stroke-width=\"" + number_text(width) +
           "\" stroke-linejoin=\"round\"/>\n";
}

void SvgDocument::polygon(const std::vector<Eigen::Vector2d>& pixels, std::string_view fill,
                          double opacity, std::string_view stroke) {
  body_ += "<polygon points=\"" + points_text(pixels) + "\" fill=\"" + escape_xml(fill) +
           "\" fill-opacity=\"" + number_text(opacity) + "\" stroke=\"" + escape_xml(stroke) +
           "\"/>\n";
}

void SvgDocument::circle(double cx, double cy, double r, std::string_view fill,
                         std::string_view stroke, double stroke_width) {
  body_ += "<circle cx=\"" + number_text(cx) + "\" cy=\"" + number_text(cy) + "\" r=\"" +
           number_text(r) + "\" fill=\"" + escape_xml(fill) + "\" stroke=\"" + escape_xml(stroke) +
           "\" stroke-width=\"" + number_text(stroke_width) + "\"/>\n";
}

void SvgDocument::star(double cx, double cy, double r, std::string_view fill,
                       std::string_view stroke) {
  std::vector<Eigen::Vector2d> pts;
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < 10; ++i) {
    const double radius = i % 2 == 0 ? r : 0.42 * r;
    const double a = -pi / 2 + i * pi / 5;  // first point straight up
    pts.emplace_back(cx + radius * std::cos(a), cy + radius * std::sin(a));
  }
  body_ += "<polygon class=\"star\" points=\"" + points_text(pts) + "\" fill=\"" +
           escape_xml(fill) + "\" stroke=\"" + escape_xml(stroke) + "\" stroke-width=\"1\"/>\n";
}

std::string SvgDocument::str() const {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
         number_text(width_) + "\" height=\"" + number_text(height_) + "\" viewBox=\"0 0 " +
         number_text(width_) + " " + number_text(height_) +
         "\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n"
         "<rect x=\"0\" y=\"0\" width=\"" +
         number_text(width_) + "\" height=\"" + number_text(height_) + "\" fill=\"#ffffff\"/>\n" +
         body_ + "</svg>\n";
}

void SvgDocument::save(const std::filesystem::path& file) const {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  const std::string text = str();
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw std::runtime_error(file.string() + ": cannot write SVG");
}

}  // namespace swarm::plot
