#pragma once
// A 64-bit hash of everything that decides a world's future, for determinism
// checks. Words are folded in with a multiply-rotate mix (not cryptographic;
// it only has to make accidental equality between different states unlikely).

#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>

namespace mote::detail {

struct EmitterInstance;

class StateHasher {
public:
    void add_word(std::uint64_t word) {
        h_ ^= word * 0x9E3779B97F4A7C15ull;
        h_ = (h_ << 27 | h_ >> 37) * 0xBF58476D1CE4E5B9ull + 0x94D049BB133111EBull;
    }

    template <typename T>
    requires std::is_trivially_copyable_v<T>
    void add(const T& value) { add_bytes(&value, sizeof(T)); }

    template <typename T>
    void add_span(std::span<const T> values) {
        add(static_cast<std::uint64_t>(values.size()));
        add_bytes(values.data(), values.size_bytes());
    }

    void add_bytes(const void* data, std::size_t size) {
        const auto* bytes = static_cast<const unsigned char*>(data);
        std::size_t i = 0;
        for (; i + 8 <= size; i += 8) {
            std::uint64_t word;
            std::memcpy(&word, bytes + i, 8);
            add_word(word);
        }
        std::uint64_t tail = 0;
        if (i < size) std::memcpy(&tail, bytes + i, size - i);
        add_word(tail ^ (static_cast<std::uint64_t>(size) << 56));
    }

    std::uint64_t value() const {
        std::uint64_t z = h_;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

private:
    std::uint64_t h_ = 0x243F6A8885A308D3ull;
};

void hash_instance(StateHasher& hasher, const EmitterInstance& instance);

}  // namespace mote::detail
