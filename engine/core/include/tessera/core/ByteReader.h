#pragma once
// ByteReader: a bounded, little-endian cursor over untrusted bytes. Every read checks the
// remaining size first (written as `n > remaining()`, which cannot wrap), so a malformed
// input can only produce an Error, never an out-of-bounds read. Safe for untrusted input.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "tessera/core/Result.h"

namespace tessera {

class ByteReader {
public:
    // `what` names the input in errors; it is copied, so a temporary (such as a path's
    // string()) is safe to pass.
    ByteReader(std::span<const std::byte> bytes, std::string what)
        : m_bytes(bytes), m_what(std::move(what)) {}

    size_t offset() const { return m_offset; }
    size_t remaining() const { return m_bytes.size() - m_offset; }
    bool atEnd() const { return m_offset == m_bytes.size(); }

    // Reads a trivially copyable value (copied out: never reinterprets the buffer).
    template <class T>
    Result<T> read() {
        static_assert(std::is_trivially_copyable_v<T>);
        if (sizeof(T) > remaining())
            return makeError("{}: truncated at byte {} (need {} more, have {})", m_what,
                             m_offset, sizeof(T), remaining());
        T value;
        std::memcpy(&value, m_bytes.data() + m_offset, sizeof(T));
        m_offset += sizeof(T);
        return value;
    }

    // Returns a view of the next n bytes and advances.
    Result<std::span<const std::byte>> take(size_t n) {
        if (n > remaining())
            return makeError("{}: truncated at byte {} (need {} more, have {})", m_what,
                             m_offset, n, remaining());
        auto view = m_bytes.subspan(m_offset, n);
        m_offset += n;
        return view;
    }

    Status skip(size_t n) {
        if (n > remaining())
            return makeError("{}: truncated at byte {} (skip {}, have {})", m_what, m_offset,
                             n, remaining());
        m_offset += n;
        return {};
    }

private:
    std::span<const std::byte> m_bytes;
    std::string m_what;
    size_t m_offset = 0;
};

// Overflow-safe helpers for sizes computed from untrusted counts.
inline bool mulOverflows(uint64_t a, uint64_t b, uint64_t& out) {
    return __builtin_mul_overflow(a, b, &out);
}
inline bool addOverflows(uint64_t a, uint64_t b, uint64_t& out) {
    return __builtin_add_overflow(a, b, &out);
}
// True when [offset, offset + size) lies inside [0, total).
inline bool rangeInside(uint64_t offset, uint64_t size, uint64_t total) {
    return offset <= total && size <= total - offset;
}

}  // namespace tessera
