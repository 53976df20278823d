// Run-length encoding of one bone channel's quantised frame values into the engine's
// mstudioanimvalue_t items (mdl-v10.md §13.1), with exactly studiomdl's block rule
// (studiomdl-behaviour.md §10.12) so that Valve-compiled streams re-encode byte for byte.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace gb::compile {

// Items of one channel: headers (byte 0 = valid, byte 1 = total) followed by `valid` values.
// Returns an empty vector when the whole channel is one block holding the single value 0:
// the file then stores offset 0, which the engine reads as "the bone default".
std::vector<uint16_t> encode_anim_channel(std::span<const int16_t> values);

} // namespace gb::compile
