#include "pgm.hpp"

#include <cctype>
#include <sstream>

#include "swarm/core/error.hpp"

namespace swarm::map::detail {
namespace {

/// Reads the header's tokens: whitespace separates them, '#' starts a comment to the line's end.
class HeaderReader {
 public:
  HeaderReader(const std::string& bytes, const std::string& source)
      : bytes_(bytes), source_(source) {}

  long number(const char* field) {
    const std::string token = next(field);
    long value = 0;
    for (char c : token) {
      if (!std::isdigit(static_cast<unsigned char>(c))) {
        throw_input_error(source_, field, "not a whole number", token);
      }
      value = value * 10 + (c - '0');
      if (value > 1'000'000) throw_input_error(source_, field, "too large", token);
    }
    return value;
  }

  std::string next(const char* field) {
    skip_space_and_comments();
    std::string token;
    while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_])) &&
           bytes_[pos_] != '#') {
      token += bytes_[pos_++];
    }
    if (token.empty()) throw_input_error(source_, field, "the header ends before it");
    return token;
  }

  /// After the last header value: exactly one whitespace byte, then the samples (P5).
  std::size_t binary_start() const { return pos_ + 1; }
  std::size_t position() const { return pos_; }

 private:
  void skip_space_and_comments() {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else {
        return;
      }
    }
  }

  const std::string& bytes_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

}  // namespace

GreyImage parse_pgm(const std::string& bytes, const std::string& source) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    throw_input_error(source, "magic", "not a PGM image (P5 binary or P2 ASCII)",
                      bytes.substr(0, std::min<std::size_t>(bytes.size(), 2)));
  }
  const bool binary = bytes[1] == '5';
  HeaderReader header(bytes, source);
  header.next("magic");
  GreyImage image;
  image.width = static_cast<int>(header.number("width"));
  image.height = static_cast<int>(header.number("height"));
  image.max_value = static_cast<int>(header.number("maxval"));
  if (image.width <= 0) throw_input_error(source, "width", "must be positive", "0");
  if (image.height <= 0) throw_input_error(source, "height", "must be positive", "0");
  if (image.max_value <= 0 || image.max_value > 65535) {
    throw_input_error(source, "maxval", "must be 1..65535", std::to_string(image.max_value));
  }
  const std::size_t count =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  const std::string expected = std::to_string(image.width) + " x " + std::to_string(image.height) +
                               " = " + std::to_string(count);
  image.samples.reserve(count);
  if (binary) {
    const std::size_t bytes_per_sample = image.max_value > 255 ? 2 : 1;
    const std::size_t start = header.binary_start();
    const std::size_t available = bytes.size() > start ? bytes.size() - start : 0;
    if (available != count * bytes_per_sample) {
      throw_input_error(source, "samples",
                        "the image's size does not match its header (" + expected + " samples)",
                        std::to_string(available / bytes_per_sample) + " samples");
    }
    for (std::size_t i = 0; i < count; ++i) {
      const auto* p =
          reinterpret_cast<const unsigned char*>(bytes.data() + start + i * bytes_per_sample);
      const std::uint16_t v = bytes_per_sample == 2 ? static_cast<std::uint16_t>(p[0] << 8 | p[1])
                                                    : static_cast<std::uint16_t>(p[0]);
      image.samples.push_back(v);
    }
  } else {
    std::istringstream rest(bytes.substr(header.position()));
    long v = 0;
    while (rest >> v) {
      if (v < 0 || v > image.max_value) {
        throw_input_error(source, "samples[" + std::to_string(image.samples.size()) + "]",
                          "outside 0..maxval", std::to_string(v));
      }
      image.samples.push_back(static_cast<std::uint16_t>(v));
    }
    if (!rest.eof() || image.samples.size() != count) {
      throw_input_error(source, "samples",
                        "the image's size does not match its header (" + expected + " samples)",
                        std::to_string(image.samples.size()) + " samples" +
                            (rest.eof() ? "" : " and then text that is not a number"));
    }
  }
  for (std::uint16_t v : image.samples) {
    if (v > image.max_value) {
      throw_input_error(source, "samples", "a sample exceeds maxval", std::to_string(v));
    }
  }
  return image;
}

}  // namespace swarm::map::detail
