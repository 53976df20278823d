// The temporary files write_file_atomic has in flight, so that a signal that ends the process
// (SIGINT, SIGTERM, SIGHUP) does not leave `X.tmp-PID` files of megabytes behind. The table
// is fixed and made of C strings: the handler may only make async-signal-safe calls.
#pragma once

#include <filesystem>

namespace gb {

// One write in flight: `temp` is removed, and `aside` (the previous output moved out of the
// way) is put back at `target` when `target` is missing, else removed.
class InFlightWrite {
public:
  InFlightWrite(const std::filesystem::path& temp, const std::filesystem::path& aside,
                const std::filesystem::path& target);
  ~InFlightWrite();
  InFlightWrite(const InFlightWrite&) = delete;
  InFlightWrite& operator=(const InFlightWrite&) = delete;

private:
  int slot_ = -1; // -1: the table was full (the write goes on, unprotected)
};

// Installs the handler for SIGINT, SIGTERM and SIGHUP: undo every write in flight, then end
// by the signal with its default action (so the exit status still says which signal).
void install_temp_file_cleanup();

// The handler's work, for a command that installs its own handler (batch's graceful stop):
// async-signal-safe.
void undo_writes_in_flight();

// The names write_file_atomic gives: "<name>.tmp-<pid>" and "<name>.old-<pid>". Returns the
// pid, or 0 when `file_name` is not of that form.
long temp_file_pid(const std::string& file_name);

} // namespace gb
