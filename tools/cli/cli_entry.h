#pragma once
/// @file cli_entry.h
/// The boundary between the `lesplan` executable (launcher.cpp: libc only) and the command-line
/// tool's library liblesplan_cli.so (main.cpp and the *_command.cpp files, which link the
/// framework). The executable answers `lesplan --version` itself and loads the library, by this
/// fixed name from next to itself or from the install libdir, for everything else.

#include "process_clock.h"

/// The library's file and its entry function.
#define LESPLAN_CLI_LIBRARY "liblesplan_cli.so"
#define LESPLAN_CLI_ENTRY "lesplan_cli_main"

/// Runs the command line `argv` (what main() would) and returns the exit status. `start` is the
/// point the process started at (processSeconds() counts from it).
extern "C" int lesplan_cli_main(int argc, char** argv, const lesplan::cli::ProcessStart* start);
using LesplanCliEntry = int (*)(int, char**, const lesplan::cli::ProcessStart*);
