#include "swarm/core/error.hpp"

namespace swarm {

std::string describe_input_problem(std::string_view where, std::string_view field,
                                   std::string_view problem, std::string_view value) {
  std::string out;
  auto append = [&out](std::string_view part) {
    if (part.empty()) return;
    if (!out.empty()) out += ": ";
    out += part;
  };
  append(where);
  append(field);
  append(problem);
  if (!value.empty()) {
    out += " (got ";
    out += value;
    out += ")";
  }
  return out;
}

void throw_input_error(std::string_view where, std::string_view field, std::string_view problem,
                       std::string_view value) {
  throw InputError(describe_input_problem(where, field, problem, value));
}

}  // namespace swarm
