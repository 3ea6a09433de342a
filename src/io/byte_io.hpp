#pragma once
// Little-endian bytes, whatever the machine: every integer is written byte
// by byte, every float as the little-endian bytes of its IEEE-754 bits.

#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mote::io::detail {

class ByteWriter {
public:
    void u8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
    void u32(std::uint32_t v) {
        for (int k = 0; k < 4; ++k) u8(static_cast<std::uint8_t>(v >> (8 * k)));
    }
    void u64(std::uint64_t v) {
        for (int k = 0; k < 8; ++k) u8(static_cast<std::uint8_t>(v >> (8 * k)));
    }
    void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
    void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
    void raw(std::string_view bytes) { bytes_.append(bytes); }

    std::string& bytes() { return bytes_; }

private:
    std::string bytes_;
};

/// Where a binary read failed: the field, what it needed, at which byte.
struct ByteError {
    std::string path;
    std::string rule;
    std::string value;
    std::size_t offset = 0;  ///< from the start of the file
};

/// Reads from a payload, checking every read against the bytes left. After
/// the first failure every read fails: the rest of a damaged payload means
/// nothing, so only the first problem is reported.
class ByteReader {
public:
    ByteReader(std::string_view bytes, std::size_t file_offset) : bytes_(bytes), base_(file_offset) {}

    bool u8(std::uint8_t& v) {
        if (!need(1)) return false;
        v = static_cast<std::uint8_t>(bytes_[at_++]);
        return true;
    }
    bool u32(std::uint32_t& v) {
        if (!need(4)) return false;
        v = 0;
        for (int k = 0; k < 4; ++k) v |= std::uint32_t{static_cast<std::uint8_t>(bytes_[at_++])} << (8 * k);
        return true;
    }
    bool u64(std::uint64_t& v) {
        if (!need(8)) return false;
        v = 0;
        for (int k = 0; k < 8; ++k) v |= std::uint64_t{static_cast<std::uint8_t>(bytes_[at_++])} << (8 * k);
        return true;
    }
    bool f32(float& v) {
        std::uint32_t bits = 0;
        if (!u32(bits)) return false;
        v = std::bit_cast<float>(bits);
        return true;
    }
    bool f64(double& v) {
        std::uint64_t bits = 0;
        if (!u64(bits)) return false;
        v = std::bit_cast<double>(bits);
        return true;
    }
    bool raw(std::size_t n, std::string& out) {
        if (!need(n)) return false;
        out.assign(bytes_.substr(at_, n));
        at_ += n;
        return true;
    }
    /// Whether `count` items of `size` bytes each fit in what is left; checked
    /// before allocating room for them.
    bool fits(std::uint64_t count, std::uint64_t size, const char* what) {
        if (failed()) return false;
        if (size != 0 && count > remaining() / size) {
            fail("truncated: " + std::to_string(count) + " " + what + " need " + std::to_string(count * size) +
                     " bytes, " + std::to_string(remaining()) + " left",
                 "");
            return false;
        }
        return true;
    }

    /// The next byte, not consumed; empty at the end or after a failure.
    std::optional<std::uint8_t> peek() const {
        if (failed() || remaining() == 0) return std::nullopt;
        return static_cast<std::uint8_t>(bytes_[at_]);
    }
    std::size_t remaining() const { return bytes_.size() - at_; }
    /// Where the next read starts, from the start of the file.
    std::size_t offset() const { return base_ + at_; }
    bool failed() const { return error_.has_value(); }
    const std::optional<ByteError>& error() const { return error_; }

    void fail(std::string rule, std::string value) {
        if (failed()) return;
        std::string path;
        for (const std::string& segment : path_) path += segment;
        error_ = ByteError{std::move(path), std::move(rule), std::move(value), base_ + at_};
    }
    /// Field paths for messages: push ".name" or "[3]" (a leading "." is dropped).
    void push(std::string segment) {
        if (path_.empty() && !segment.empty() && segment[0] == '.') segment.erase(0, 1);
        path_.push_back(std::move(segment));
    }
    void pop() { path_.pop_back(); }

private:
    bool need(std::size_t n) {
        if (failed()) return false;
        if (n > remaining()) {
            fail("truncated: needs " + std::to_string(n) + " more bytes, " + std::to_string(remaining()) + " left", "");
            return false;
        }
        return true;
    }

    std::string_view bytes_;
    std::size_t base_;
    std::size_t at_ = 0;
    std::vector<std::string> path_;
    std::optional<ByteError> error_;
};

}  // namespace mote::io::detail
