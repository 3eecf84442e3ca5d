#pragma once
// ByteWriter: appends little-endian values to a growing byte buffer.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>
#include <vector>

namespace tessera {

class ByteWriter {
public:
    template <class T>
    void write(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        const size_t at = m_bytes.size();
        m_bytes.resize(at + sizeof(T));
        std::memcpy(m_bytes.data() + at, &value, sizeof(T));
    }
    void append(std::span<const std::byte> bytes) {
        m_bytes.insert(m_bytes.end(), bytes.begin(), bytes.end());
    }
    void padTo(size_t alignment) {
        while (m_bytes.size() % alignment != 0) m_bytes.push_back(std::byte{0});
    }
    size_t size() const { return m_bytes.size(); }
    std::vector<std::byte>& bytes() { return m_bytes; }
    std::vector<std::byte> take() { return std::move(m_bytes); }

private:
    std::vector<std::byte> m_bytes;
};

}  // namespace tessera
