#include "core/temp_files.h"

#include <atomic>
#include <csignal>
#include <cstring>
#include <string>
#include <unistd.h>

namespace gb {

namespace {

constexpr int kSlots = 256; // batch's -j is at most 1024, but each worker writes one file at a time
constexpr size_t kPathBytes = 4096; // PATH_MAX on Linux

struct Slot {
  std::atomic<bool> taken{false}; // owned by a writer
  std::atomic<bool> ready{false}; // the paths below are complete: the handler may use them
  char temp[kPathBytes];
  char aside[kPathBytes];
  char target[kPathBytes];
};

Slot g_slots[kSlots];

bool copy_path(char* to, const std::filesystem::path& from) {
  const std::string& text = from.native();
  if (text.size() + 1 > kPathBytes) return false;
  std::memcpy(to, text.c_str(), text.size() + 1);
  return true;
}

extern "C" void undo_and_end(int signal_number) {
  undo_writes_in_flight();
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number); // blocked until this handler returns, then ends the process
}

} // namespace

InFlightWrite::InFlightWrite(const std::filesystem::path& temp, const std::filesystem::path& aside,
                             const std::filesystem::path& target) {
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (!g_slots[i].taken.compare_exchange_strong(expected, true)) continue;
    Slot& slot = g_slots[i];
    if (copy_path(slot.temp, temp) && copy_path(slot.aside, aside) &&
        copy_path(slot.target, target)) {
      slot.ready.store(true, std::memory_order_release);
      slot_ = i;
    } else {
      slot.taken.store(false);
    }
    return;
  }
}

InFlightWrite::~InFlightWrite() {
  if (slot_ < 0) return;
  g_slots[slot_].ready.store(false, std::memory_order_release);
  g_slots[slot_].taken.store(false, std::memory_order_release);
}

void undo_writes_in_flight() {
  for (Slot& slot : g_slots) {
    if (!slot.ready.load(std::memory_order_acquire)) continue;
    ::unlink(slot.temp);
    // Moved aside and the new file not yet in place: the old output goes back.
    if (::access(slot.target, F_OK) != 0)
      ::rename(slot.aside, slot.target);
    else
      ::unlink(slot.aside);
  }
}

void install_temp_file_cleanup() {
  struct sigaction action {};
  action.sa_handler = undo_and_end;
  sigemptyset(&action.sa_mask);
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    sigaction(signal_number, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue; // nohup, a background job: it stays ignored
    sigaction(signal_number, &action, nullptr);
  }
}

long temp_file_pid(const std::string& file_name) {
  for (const char* marker : {".tmp-", ".old-"}) {
    const size_t at = file_name.rfind(marker);
    if (at == std::string::npos || at == 0) continue;
    const std::string digits = file_name.substr(at + 5);
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    return std::stol(digits);
  }
  return 0;
}

} // namespace gb
