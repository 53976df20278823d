// The child process every Assimp import runs in first, so that libassimp's crash or hang on a
// hostile file ends only that child (README, "Hostile input").
//
// The child is goldbridge itself, started again (core/child_process.h: fork and exec, nothing
// run between them) on a hidden command that reads the model's bytes from its standard input,
// runs the same Assimp read and discards it; the caller imports the file only when the child
// read it. A new program image holds none of the caller's locks, which a bare fork() of a
// threaded goldbridge (batch -j) would have copied in whatever state other threads left them.
#pragma once

#include <string>
#include <string_view>

namespace gb {

// `goldbridge __assimp-check NAME [FOLDER]`, not listed in --help: the bytes of the model named
// NAME (its extension is Assimp's format hint) on standard input; companions (.mtl, .bin) are
// looked up in FOLDER when given. Exit status 0: Assimp read it; 3: Assimp refused it, its
// message on standard output; anything else (a signal, another status) is a crash. It ignores
// SIGINT and SIGTERM (its caller decides when to stop) and ends itself past the time limit.
inline constexpr std::string_view kAssimpCheckCommand = "__assimp-check";

// The hidden command; argv holds the arguments after its name. Never returns.
[[noreturn]] void run_assimp_check(int argc, char** argv);

// The program each guarded import starts with kAssimpCheckCommand: goldbridge's main sets its
// own executable; other programs (tests, benchmarks, fuzz targets) get the goldbridge named by
// the environment variable GOLDBRIDGE_CLI, as CTest sets it. Empty, or neither set: imports
// run in the calling process alone, unguarded (a crash of libassimp is the caller's crash).
// Set it before the first import.
void set_assimp_guard_program(std::string program);

} // namespace gb
