// How avcosim ends when a unit crashes or never returns: one line on stderr naming the instance,
// its model, the FMI call and the simulation time, and every whole CSV row recorded so far saved
// (CrashSafeFile). The process cannot go on: a crashed unit may have corrupted memory, and a hung
// call cannot be taken back from the unit's code; running each unit in a process of its own would
// let the master survive, at the price of an inter-process round trip on every call, many times
// the cost of a plant step (about 0.2 us).
#pragma once

#include "master/importer/unit_call.hpp"

#include <memory>

namespace avcosim::cli {

// Handles SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT, on a stack of its own (so that a stack
// overflow is caught too): writes "avcosim: error: instance 'NAME' (MODEL): FUNCTION crashed
// (SIGNAL) at t=TIME; ...", saves the rows, then raises the signal again with its default action,
// so that the exit status (128 + signal) and any core dump are those of the crash. Throws
// std::runtime_error when the handlers cannot be installed.
void installCrashReport();

// --timeout: a watchdog that, when one unit call has lasted more than `seconds`, writes
// "avcosim: error: instance 'NAME' (MODEL): FUNCTION did not return within S s (--timeout) at
// t=TIME; ...", saves the rows and ends the process with exit code 1. Throws
// std::invalid_argument unless seconds > 0.
std::unique_ptr<importer::HangWatchdog> startHangWatchdog(double seconds);

}  // namespace avcosim::cli
