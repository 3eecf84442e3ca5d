#pragma once
// Result<T>: the value of an operation on untrusted data or I/O, or an Error that says
// what went wrong and where. Programming errors are asserts; bad input is a Result.

#include <cassert>
#include <string>
#include <utility>
#include <variant>

#include <fmt/format.h>

namespace tessera {

// An error message of the form "<where>: <what>", e.g. "scene.tpk: chunk 3 (CAMERA): ...".
struct Error {
    std::string message;

    // Prefixes the message with a context such as a file name: "ctx: message".
    Error withContext(std::string_view context) const {
        return Error{fmt::format("{}: {}", context, message)};
    }
};

template <class... Args>
Error makeError(fmt::format_string<Args...> format, Args&&... args) {
    return Error{fmt::format(format, std::forward<Args>(args)...)};
}

template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : m_state(std::in_place_index<0>, std::move(value)) {}
    Result(Error error) : m_state(std::in_place_index<1>, std::move(error)) {}

    bool ok() const { return m_state.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & { assert(ok()); return std::get<0>(m_state); }
    const T& value() const& { assert(ok()); return std::get<0>(m_state); }
    T&& value() && { assert(ok()); return std::get<0>(std::move(m_state)); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

    const Error& error() const { assert(!ok()); return std::get<1>(m_state); }

private:
    std::variant<T, Error> m_state;
};

template <>
class [[nodiscard]] Result<void> {
public:
    Result() = default;
    Result(Error error) : m_error(std::move(error)), m_ok(false) {}

    bool ok() const { return m_ok; }
    explicit operator bool() const { return m_ok; }
    const Error& error() const { assert(!m_ok); return m_error; }

private:
    Error m_error;
    bool m_ok = true;
};

using Status = Result<void>;

}  // namespace tessera

#define TESSERA_CONCAT_INNER(a, b) a##b
#define TESSERA_CONCAT(a, b) TESSERA_CONCAT_INNER(a, b)

// TESSERA_TRY(auto x, expr): evaluates expr (a Result<T>); on error returns the error from
// the enclosing function, otherwise binds the value.
#define TESSERA_TRY(decl, expr)                                                     \
    auto TESSERA_CONCAT(tesseraTry_, __LINE__) = (expr);                           \
    if (!TESSERA_CONCAT(tesseraTry_, __LINE__).ok())                               \
        return TESSERA_CONCAT(tesseraTry_, __LINE__).error();                      \
    decl = std::move(TESSERA_CONCAT(tesseraTry_, __LINE__)).value()

// TESSERA_CHECK(status): returns the error of a Status (or any Result) from the enclosing
// function.
#define TESSERA_CHECK(expr)                                                         \
    do {                                                                            \
        auto tesseraCheck_ = (expr);                                                \
        if (!tesseraCheck_.ok()) return tesseraCheck_.error();                      \
    } while (0)
