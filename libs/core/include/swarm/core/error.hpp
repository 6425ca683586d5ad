#pragma once
// The first of three error tiers: bad input (a file, a field, a value, a flag) is reported by
// throwing InputError from parsers and constructors; main() catches it, prints one line and
// exits with kExitBadInput. Loops and callbacks never throw: they log, count and drop.
#include <stdexcept>
#include <string>
#include <string_view>

namespace swarm {

/// Exit code for bad input (configuration, command line, data files).
inline constexpr int kExitBadInput = 2;
/// Exit code for a failure at run time that is not the user's input (DDS, I/O).
inline constexpr int kExitRuntime = 1;

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "<where>: <field>: <problem> (got <value>)"; empty parts are left out.
/// where is a file (optionally file:line), field a JSON path like "robots[2].rate_hz".
std::string describe_input_problem(std::string_view where, std::string_view field,
                                   std::string_view problem, std::string_view value = {});

[[noreturn]] void throw_input_error(std::string_view where, std::string_view field,
                                    std::string_view problem, std::string_view value = {});

}  // namespace swarm
