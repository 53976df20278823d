// Half-Life name tables (used by QC, MDL and every exporter): the Half-Life SDK's activity list
// (dlls/activity.h, numbers 1..76 as studiomdl's table has them) and the motion/axis names.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace gb {

// ACT_ number of `name` (ASCII case ignored), also for "ACT_<number>"; 0 when unknown.
int activity_number(std::string_view name);
// Canonical name of activity `number` (1..76), empty when outside the table.
std::string activity_name(int number);

// Motion bit of X Y Z XR YR ZR LX LY LZ AX AY AZ AXR AYR AZR (ASCII case ignored); 0 if none.
uint32_t motion_flag(std::string_view name);
// Name of one motion bit; empty for 0 or a combination.
std::string motion_name(uint32_t flag);

} // namespace gb
