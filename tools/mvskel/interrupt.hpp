#pragma once
// How the mvskel program ends on SIGINT, SIGTERM or SIGHUP (Ctrl-C, `timeout`, a batch scheduler,
// a closed terminal): never with a half-written output or a hidden temporary left behind.
//
// main() installs one handler for every subcommand. By default a signal ends the process at
// once: the handler removes every temporary the atomic writers hold (core/io/atomic_file.hpp,
// remove_pending_temporaries) and re-raises the signal with its default action, so the exit
// status is the signal's (128 + N in a shell) and earlier files of the same name are unchanged,
// since only complete files are ever renamed into place. This is what `fuse` and `detect` want:
// their outputs are committed whole or not at all.
//
// A command with a safe stopping point of its own (render: between two captures, so the folder
// keeps every complete frame) holds a StopAtSafePoint while it runs: the first signal only
// records itself, and the command stops at its next safe point; a second signal, or one while no
// StopAtSafePoint is held, ends the process as above.
#include <csignal>

namespace mvskel::cli {

void install_interrupt_handlers();

class StopAtSafePoint {
 public:
  StopAtSafePoint();
  ~StopAtSafePoint();
  StopAtSafePoint(const StopAtSafePoint&) = delete;
  StopAtSafePoint& operator=(const StopAtSafePoint&) = delete;

  // The signal that asked to stop, or 0.
  int requested() const;
};

}  // namespace mvskel::cli
