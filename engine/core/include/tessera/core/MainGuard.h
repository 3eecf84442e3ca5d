#pragma once
// The backstop of every program's main(): an exception that escapes the program's own error
// handling (std::bad_alloc when an allocation fails under a memory limit, an exception from
// OpenCV or another library) becomes one error line and exit status 1, never an abort with a
// core dump. Bad input is still reported through Result where it is found; this only makes
// sure that a case nobody foresaw does not crash.

#include <exception>
#include <new>
#include <string_view>

#include "tessera/core/Log.h"

namespace tessera {

template <class Body>
int runGuarded(std::string_view program, Body&& body) noexcept {
    try {
        return body();
    } catch (const std::bad_alloc&) {
        logError("{}: out of memory", program);
    } catch (const std::exception& e) {
        logError("{}: unexpected error: {}", program, e.what());
    } catch (...) {
        logError("{}: unexpected error", program);
    }
    return 1;
}

}  // namespace tessera
