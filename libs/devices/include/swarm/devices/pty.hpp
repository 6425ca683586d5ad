#pragma once
// A pseudo-terminal pair in raw mode, for device emulators: the emulator keeps the master side,
// the code under test opens slave_path() as if it were /dev/ttyUSB0.
#include <string>

namespace swarm::devices {

class PseudoTerminal {
 public:
  /// Throws std::system_error if no pty can be opened.
  PseudoTerminal();
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  /// Hands the master fd over (the caller closes it); -1 afterwards.
  int release_master();
  int master_fd() const { return master_; }
  const std::string& slave_path() const { return slave_path_; }

 private:
  int master_ = -1;
  int slave_ = -1;  // kept open so the master never sees EIO while no client has the slave open
  std::string slave_path_;
};

}  // namespace swarm::devices
