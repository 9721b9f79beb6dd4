// polyview core: ends the process without running the static destructors of the libraries it
// loaded. OpenImageIO pulls in OpenVDB and with it log4cplus, whose exit-time teardown frees its
// thread-local key while its pool threads still clean up: seen as a rare SIGSEGV (exit 139) in
// log4cplus::threadCleanup after polyview had already printed its result (docs/BATCH.md, Exit codes).
#pragma once

namespace pv {

// Flushes every C and C++ standard stream, then calls std::_Exit(code). Call it only once
// everything the process wrote is complete: files closed, worker threads joined.
[[noreturn]] void exit_without_teardown(int code);

}  // namespace pv
